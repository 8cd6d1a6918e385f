#pragma once

/// \file
/// \brief CLOSEST-FEASIBLE-VEL: the object twist closest to a desired one that is consistent with a
/// contact mode and quasi-statically feasible, with its contact forces (paper eqs. 2-6; cmgp's
/// departures from the paper in docs/mechanics.md sections 5.3 and 5.4).

#include <optional>
#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/math/Pose2.h"
#include "cmgp/mechanics/MechanicsModel.h"
#include "cmgp/modes/ContactMode.h"
#include "cmgp/qp/ActiveSetQpSolver.h"

namespace cmgp {

/// \brief Tunables of the mode QP; every margin stays far below the planner's clearance.
struct ModeQpParameters {
    double forceRegularization{1e-4};  ///< epsilon on squared generator magnitudes (forces scaled by weight)
    double velocityMargin{1e-3};       ///< kappa: strict velocity inequalities as >= kappa |V_desired|_W
    double frictionMargin{0.02};       ///< delta_mu: fixed contacts use the cone of (1 - delta_mu) mu
    double depthGain{1.0};             ///< beta: contacting rows a.V = -beta d close a gap d per step
};

/// \brief Result of CLOSEST-FEASIBLE-VEL or of a static-equilibrium test.
struct ModeQpResult {
    QpStatus status{QpStatus::kInfeasible};  ///< kOptimal when feasible; the failing QP's status otherwise
    Twist2 V_O{Twist2::Zero()};  ///< body displacement of one step [m, m, rad]
    std::vector<Vector2> fingerForces;  ///< [normal, tangential] [N] per finger, contact frame (t = (n_y, -n_x))
    std::vector<Vector2> environmentForces;  ///< [normal, tangential] [N] per environment contact, contact frame
    ContactMode achievedMode;  ///< the mode of V_O at the environment contacts (relabelled); the requested one if infeasible

    /// \brief Whether the mode is realisable: status == QpStatus::kOptimal.
    bool feasible() const { return status == QpStatus::kOptimal; }
};

/// \brief Mode QPs for one problem. Holds a QP workspace: not thread-safe, use one per thread.
class ModeQp {
public:
    /// \brief Validates the model and the tunables and precomputes the limit-surface metric.
    /// @throws cmgp::Exception if characteristicLength or forceScale is not positive and finite, a
    /// friction coefficient is negative or not finite, the finger force limit is negative, gravity
    /// or the centre of mass is not finite, a planar model lacks positive finite support limits,
    /// forceRegularization is not positive, velocityMargin or frictionMargin is outside [0, 1), or
    /// depthGain is outside [0, 1]
    explicit ModeQp(MechanicsModel model, ModeQpParameters parameters = {});

    const MechanicsModel& model() const { return model_; }  ///< the physical constants given at construction
    const ModeQpParameters& parameters() const { return parameters_; }  ///< the tunables given at construction

    /// \brief The body displacement V_O of one step (v_x [m], v_y [m], omega [rad], in O) closest to
    /// V_desired in the norm diag(1, 1, l^2) under `mode`, with its forces (docs/mechanics.md 5.3,
    /// 5.4); achievedMode is the requested mode or a face of it, V_O = 0 when infeasible. X_WO only
    /// orients gravity in O.
    /// @throws cmgp::Exception if mode.size() differs from environment_O.size(), V_desired or X_WO is
    /// not finite, or a contact is not finite or has a zero normal
    ModeQpResult closestFeasibleVelocity(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                         const ContactMode& mode, const std::vector<Contact>& fingers_O,
                                         const Twist2& V_desired);

    /// \brief Static equilibrium with the fingers and the contacts within MechanicsModel::forceGap
    /// sticking, the rest separate (the acceptance test of CHANGE-MANIP-CONTACT); V_O = 0. Always
    /// feasible, with zero forces, in the planar world.
    /// @throws cmgp::Exception if X_WO is not finite, or a contact is not finite or has a zero normal
    ModeQpResult staticEquilibrium(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                   const std::vector<Contact>& fingers_O);

    /// \brief The force part of CLOSEST-FEASIBLE-VEL alone, for a chosen V_O (only its direction
    /// matters): the integrator's re-solve for the mode a step realises. V_O and mode as given.
    /// @throws cmgp::Exception if mode.size() differs from environment_O.size(), X_WO or V_O is not
    /// finite, or a contact is not finite or has a zero normal
    ModeQpResult balancingForces(const Pose2& X_WO, const std::vector<Contact>& environment_O, const ContactMode& mode,
                                 const std::vector<Contact>& fingers_O, const Twist2& V_O);

private:
    /// The force variables of one contact: `count` cone generators starting at variable `first`.
    struct ForceBlock {
        int first{0};
        int count{0};            ///< 0 separate, 1 sliding, 2 fixed
        double mu{0.0};          ///< friction coefficient of the generators (margin included if fixed)
        double slideSign{0.0};   ///< +1 right-slide, -1 left-slide (friction along -slideSign t)
        double normalLimit{-1.0};  ///< max normal force [N]; negative = unlimited
    };

    void buildForceBlocks(const std::vector<Contact>& environment_O, const ContactMode* mode,
                          const std::vector<Contact>& fingers_O);
    void buildVelocityRows(const std::vector<Contact>& environment_O, const ContactMode& mode);
    bool solveForces(const Wrench2& externalWrench_O, bool withLimits);
    bool solveVelocity(const Vector3& u_desired, double margin, double scale, Vector3& u);
    bool solveCoupled(const Vector3& u_desired, double margin, double scale, Vector3& u, VectorX& forces);
    void writeForces(const VectorX& alpha, std::size_t fingerCount, ModeQpResult& result) const;
    ContactMode relabel(const Vector3& V_scaled, double tolerance) const;
    double objective(const Vector3& u, const Vector3& u_desired) const { return 0.5 * (u - u_desired).squaredNorm(); }

    MechanicsModel model_;
    ModeQpParameters parameters_;
    ActiveSetQpSolver solver_;
    Matrix3 supportMetric_{Matrix3::Zero()};  ///< S^-1 T' D T S^-1 of the limit surface (scaled twists)
    // Workspace, reused across calls (resized only when the shapes change).
    std::vector<ForceBlock> blocks_;
    Eigen::Matrix<double, 3, Eigen::Dynamic> generators_;  ///< scaled wrench (f_x, f_y, tau / l) per unit
    VectorX alpha_, coupledForces_, shiftForces_;
    std::vector<Vector3> rowsE_, rowsI_;     ///< unit rows on scaled twists (v_x, v_y, l omega)
    std::vector<double> rhsE_, rhsI_;        ///< their right-hand sides [m] (depth terms)
    std::vector<char> marginI_;              ///< inequality i carries the strict velocity margin
    std::vector<Vector3> unitA_, unitB_;     ///< unit normal / tangent rows per environment contact
    std::vector<double> normalShift_;        ///< beta d / |a_scaled| per environment contact [m]
    QpProblem velocityQp_, forceQp_, coupledQp_;
};

/// \brief The gravity wrench F_O = (f_x [N], f_y [N], tau [N m]) about O's origin, in O; zero in the
/// planar world.
Wrench2 gravityWrench(const MechanicsModel& model, const Pose2& X_WO);

/// \brief The support friction wrench F_O about O's origin, in O, of the limit surface for the body
/// twist V_O at any positive scale (docs/mechanics.md 5.4); zero for V_O = 0 or a vertical world.
Wrench2 supportWrench(const MechanicsModel& model, const Twist2& V_O);

/// \brief The wrench F_O about O's origin, in O, of a [normal, tangential] force [N] at contact_O
/// (p_OC [m], unit n_O), tangent t = (n_y, -n_x).
Wrench2 contactWrench(const Contact& contact_O, const Vector2& force);

}  // namespace cmgp
