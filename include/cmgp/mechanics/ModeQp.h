#pragma once

/**
 * \file
 * \brief CLOSEST-FEASIBLE-VEL: the object twist closest to a desired one that is consistent with a
 * contact mode and quasi-statically feasible, with its contact forces (paper eqs. 2-6,
 * docs/mechanics.md section 5.3).
 *
 * Departures from the paper: forces are cone-generator variables (no "force = 0" rows); fingers
 * are always fixed (friction cone with the manipulator's mu, optional normal-force limit); strict
 * inequalities become small relative margins and the achieved mode is relabelled from the returned
 * twist; the objective is a weighted SE(2) norm; in the vertical world the QP is decoupled into a
 * 3-variable velocity projection and a force-feasibility QP; in the planar world the support is the
 * ellipsoidal limit surface about the centre of mass.
 */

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
    /// [normal, tangential] [N] per finger / environment contact, contact frame (t = (n_y, -n_x)).
    std::vector<Vector2> fingerForces;
    std::vector<Vector2> environmentForces;  ///< [normal, tangential] [N] per environment contact, contact frame
    ContactMode achievedMode;  ///< the mode of V_O at the environment contacts (relabelled); the requested one if infeasible

    /// \brief Whether the mode is realisable.
    /// @return status == QpStatus::kOptimal
    bool feasible() const { return status == QpStatus::kOptimal; }
};

/// \brief Mode QPs for one problem. Holds a QP workspace: not thread-safe, use one per thread.
class ModeQp {
public:
    /**
     * \brief Validates the model and the tunables and precomputes the limit-surface metric.
     * @param[in] model physical constants of the problem
     * @param[in] parameters regularisation, margins and depth gain
     * @throws cmgp::Exception if characteristicLength or forceScale is not positive and finite, a
     * friction coefficient is negative or not finite, the finger force limit is negative, gravity
     * or the centre of mass is not finite, a planar model lacks positive finite support limits,
     * forceRegularization is not positive, velocityMargin or frictionMargin is outside [0, 1), or
     * depthGain is outside [0, 1]
     */
    explicit ModeQp(MechanicsModel model, ModeQpParameters parameters = {});

    /// \brief The physical constants.
    /// @return the model given at construction
    const MechanicsModel& model() const { return model_; }
    /// \brief The tunables.
    /// @return the parameters given at construction
    const ModeQpParameters& parameters() const { return parameters_; }

    /**
     * \brief The feasible body displacement closest to V_desired (weighted norm diag(1, 1, l^2))
     * under `mode`, with the contact forces.
     * @param[in] X_WO object pose in the world (sets the gravity direction in O)
     * @param[in] environment_O environment contacts: points p_OC [m], normals n_O into the object,
     * signed distances d [m]
     * @param[in] mode one state per environment contact, in the order of environment_O
     * @param[in] fingers_O finger contacts: points p_OC on the outline [m], inward normals n_O
     * @param[in] V_desired desired body displacement of one step (v_x [m], v_y [m], omega [rad]) in O
     * @return the displacement V_O, the forces and the achieved mode; status kInfeasible when no
     * forces can realise any motion of the mode (then V_O = 0)
     * @throws cmgp::Exception if mode.size() differs from environment_O.size(), V_desired or X_WO is
     * not finite, or a contact is not finite or has a zero normal
     *
     * Contacting contacts close their gap d in the step (a.V = -beta d), separating ones may
     * approach by it (a.V >= -beta d + margin). When the mode admits no progress toward V_desired
     * (the strict margins would force a motion away from it) the margin-free motion that only
     * satisfies the depth terms is returned instead (zero when all d = 0), labelled with the face
     * it lies on. achievedMode is the mode of V_O with the depth terms taken into account (for
     * zero distances exactly classifyTwist with tolerance ~1e-6 |V|); the requested mode or a face
     * of it. Forces are the physical ones: vertical, the minimum-norm generator magnitudes
     * balancing gravity at the centre of mass; planar, contact forces balancing the exact
     * limit-surface wrench supportWrench(V_O) (zero for a zero twist), finger limits checked after
     * the rescaling (the linear support K = k D of docs/mechanics.md 5.4 uses k = f_max / v_ref
     * with v_ref = |V_desired|_W, which keeps the QP positively homogeneous in the step).
     */
    ModeQpResult closestFeasibleVelocity(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                         const ContactMode& mode, const std::vector<Contact>& fingers_O,
                                         const Twist2& V_desired);

    /**
     * \brief Static equilibrium with the given fingers and every touching environment contact sticking
     * (the acceptance test of CHANGE-MANIP-CONTACT): forces if some exist. Fixed contacts use the
     * friction margin. In the planar world an object at rest needs no force: always feasible, with
     * zero forces. V_O = 0; achievedMode is fixed for the contacts within MechanicsModel::forceGap
     * and separate for the rest, which carry no force (in every mode QP).
     * @param[in] X_WO object pose in the world (sets the gravity direction in O)
     * @param[in] environment_O environment contacts: points p_OC [m], normals n_O into the object
     * @param[in] fingers_O finger contacts: points p_OC on the outline [m], inward normals n_O
     * @return feasible() with [normal, tangential] forces [N] per contact when an equilibrium exists
     * @throws cmgp::Exception if X_WO is not finite, or a contact is not finite or has a zero normal
     */
    ModeQpResult staticEquilibrium(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                   const std::vector<Contact>& fingers_O);

    /**
     * \brief Forces that make a given motion quasi-static under a given mode: the force part of
     * CLOSEST-FEASIBLE-VEL alone, for a displacement already chosen (the integrator's re-solve for
     * the mode a step actually realises). Fingers stick with the manipulator's cone and force
     * limit, fixed contacts use the friction margin, sliding contacts the cone edge opposing their
     * slip, separating contacts carry nothing; the minimum-norm generator magnitudes balance
     * gravity (vertical) or the exact limit-surface wrench supportWrench(V_O) (planar; nothing for
     * a zero motion).
     * @param[in] X_WO object pose in the world (sets the gravity direction in O)
     * @param[in] environment_O environment contacts: points p_OC [m], normals n_O into the object
     * @param[in] mode one state per environment contact
     * @param[in] fingers_O finger contacts: points p_OC on the outline [m], inward normals n_O
     * @param[in] V_O the body displacement (v_x, v_y, omega) [m, m, rad]; only its direction matters
     * @return feasible() with [normal, tangential] forces [N] per contact when they exist; V_O and
     * achievedMode as given
     * @throws cmgp::Exception if mode.size() differs from environment_O.size(), X_WO or V_O is not
     * finite, or a contact is not finite or has a zero normal
     */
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

/**
 * \brief The gravity wrench on the object.
 * @param[in] model gravity force m g (world frame) and centre of mass (object frame)
 * @param[in] X_WO object pose in the world
 * @return F_O = (f_x [N], f_y [N], tau [N m]) about O's origin, in O; zero in the planar world
 */
Wrench2 gravityWrench(const MechanicsModel& model, const Pose2& X_WO);

/**
 * \brief The support friction wrench of the ellipsoidal limit surface for the body twist V_O
 * (planar world), about the object origin in the object frame: w = -f_max D xi_G / sqrt(xi_G' D
 * xi_G) with xi_G the twist of the centre of mass and D = diag(1, 1, (m_max / f_max)^2), its torque
 * moved to the origin (docs/mechanics.md 5.4). Zero for a zero twist and in the vertical world.
 * @param[in] model support limits f_max [N], m_max [N m] and centre of mass (object frame)
 * @param[in] V_O body twist (v_x, v_y, omega), any positive scale (the result is homogeneous of
 * degree 0)
 * @return F_O = (f_x [N], f_y [N], tau [N m]) about O's origin, in O
 */
Wrench2 supportWrench(const MechanicsModel& model, const Twist2& V_O);

/**
 * \brief The wrench of a contact force on the object.
 * @param[in] contact_O contact with point p_OC [m] and unit normal n_O, object frame
 * @param[in] force [normal, tangential] [N] in the contact frame, tangent t = (n_y, -n_x)
 * @return F_O = (f_x [N], f_y [N], tau [N m]) about O's origin, in O
 */
Wrench2 contactWrench(const Contact& contact_O, const Vector2& force);

}  // namespace cmgp
