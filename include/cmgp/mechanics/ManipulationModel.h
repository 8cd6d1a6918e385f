#pragma once

/**
 * \file
 * \brief One problem with everything the planners, propagators and validity checkers share: the
 * contact detector, the physics parameters, the finger perimeter and a pool of integrators.
 */

#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/mechanics/ModeQp.h"
#include "cmgp/modes/ModeEnumeration.h"

namespace cmgp {

/// \brief All physics tunables of one planning setup (shared by planner, propagator and checker).
struct PhysicsParameters {
    ContactDetectorParameters contacts;      ///< contact band and tolerated penetration [m]
    ForwardIntegratorParameters integrator;  ///< step bounds, stopping tolerances, contact tracking
    ModeQpParameters modeQp;                 ///< regularisation, margins and depth gain of the mode QP
    /// Sign tolerance of mode enumeration; its characteristicLength is replaced by the problem's.
    ModeEnumerationParameters enumeration;

    /**
     * \brief The defaults for a problem: the tolerated penetrations and the back-off window scale
     * with the object where its eps_pen (plan rule 2) is below the fixed defaults.
     * @param[in] problem a validated problem
     * @return maxPenetration and fingerTolerance = min(1e-3, eps_pen / 2), backoffWindow =
     * min(1e-4, eps_pen / 20) [m], everything else at its default
     */
    static PhysicsParameters forProblem(const Problem& problem);
};

/**
 * \brief A problem prepared for planning. Const methods are thread-safe; the integrator pool hands
 * each thread its own ForwardIntegrator (they hold QP workspaces).
 */
class ManipulationModel {
public:
    /**
     * \brief Builds the contact detector and the finger perimeter of a problem.
     * @param[in] problem a validated problem (taken over)
     * @param[in] parameters physics tunables; the integrator and mode-QP ones are validated when the
     * first integrator is leased
     * @throws cmgp::Exception if contactBand is outside (0, 1e-2] m or maxPenetration outside
     * (0, eps_pen) (the plan checker's limits), the ContactDetector rejects the geometry, a
     * forbidden segment is not on the object outline, or the forbidden segments cover the whole
     * outline
     */
    ManipulationModel(Problem problem, PhysicsParameters parameters);
    /// \brief A problem prepared with PhysicsParameters::forProblem().
    /// @param[in] problem a validated problem (taken over)
    /// @throws cmgp::Exception as the constructor with parameters
    explicit ManipulationModel(Problem problem);
    /// \brief Destroys the detector and the pooled integrators; no lease may outlive the model.
    ~ManipulationModel();

    /// \brief The problem.
    /// @return the problem given at construction
    const Problem& problem() const { return problem_; }
    /// \brief The physics tunables.
    /// @return the parameters, with enumeration.characteristicLength set to the problem's
    const PhysicsParameters& parameters() const { return parameters_; }
    /// \brief The contact detector of the problem's object and environment.
    /// @return the shared, thread-safe detector
    const ContactDetector& detector() const { return *detector_; }
    /// \brief The physical constants.
    /// @return MechanicsModel::fromProblem(problem())
    const MechanicsModel& mechanics() const { return mechanics_; }

    /// \brief The finger perimeter: the parts of the object outline fingers may touch.
    /// @return arcs [s0, s1] [m] (forbidden segments removed), sorted, within [0, L], never empty
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }

    /// \brief The finger contact at an arc coordinate of the object outline.
    /// @param[in] s arc coordinate [m], wrapped into [0, L)
    /// @return point p_OC on the outline [m] and inward normal n_O, object frame, distance 0
    Contact fingerContact(double s) const;

    /// \brief Environment contacts at a pose (ContactDetector::contacts()).
    /// @param[in] X_WO object pose in the world
    /// @return contacts with points p_WC [m] and normals n_W, world frame, in detector order
    std::vector<Contact> contacts(const Pose2& X_WO) const { return detector_->contacts(X_WO); }

    /// \brief Every feasible mode of the contacts at a pose: enumerateContactModes() of the touching
    /// contacts (gap <= MechanicsModel::forceGap), every other contact separate.
    /// @param[in] contacts_W contacts at X_WO, world frame, e.g. from contacts()
    /// @param[in] X_WO object pose in the world
    /// @return the feasible modes, one state per contact of contacts_W, sorted by letters, with
    /// witness body twists of the touching contacts' modes
    /// @throws cmgp::Exception if a contact is not finite or has a zero normal, or
    /// parameters().enumeration.tolerance is negative or not finite
    std::vector<EnumeratedMode> modes(const std::vector<Contact>& contacts_W, const Pose2& X_WO) const;

    /**
     * \brief Whether a finger may be placed at an arc coordinate.
     * @param[in] finger finger index; < the number of finger workspaces when the problem has any
     * (not checked)
     * @param[in] s arc coordinate on the object outline [m], wrapped
     * @param[in] X_WO object pose in the world
     * @return true when the finger disk is clear of the environment within the integrator's finger
     * tolerance and its centre is inside the finger's workspace (if any)
     */
    bool fingerPlacementValid(unsigned int finger, double s, const Pose2& X_WO) const;

    /// \brief Whether the object may be at a pose.
    /// @param[in] X_WO object pose in the world
    /// @return true when the penetration depth is at most the detector's maxPenetration
    bool poseValid(const Pose2& X_WO) const;

    /// \brief A ForwardIntegrator lent to the calling thread; returned to the pool on destruction.
    class IntegratorLease {
    public:
        /// \brief A lease of `integrator`, returned to `model`'s pool on destruction.
        /// @param[in] model the model whose pool takes the integrator back; must outlive the lease
        /// @param[in] integrator the integrator lent
        IntegratorLease(const ManipulationModel& model, std::unique_ptr<ForwardIntegrator> integrator);
        /// \brief Returns the integrator to the pool (thread-safe).
        ~IntegratorLease();
        /// \brief Takes over another lease; `other` returns nothing to the pool.
        /// @param[in,out] other the lease moved from
        IntegratorLease(IntegratorLease&& other) noexcept = default;
        IntegratorLease(const IntegratorLease&) = delete;
        IntegratorLease& operator=(const IntegratorLease&) = delete;
        IntegratorLease& operator=(IntegratorLease&&) = delete;
        /// \brief The lent integrator.
        /// @return a reference valid while the lease lives
        ForwardIntegrator& operator*() const { return *integrator_; }
        /// \brief The lent integrator.
        /// @return a pointer valid while the lease lives
        ForwardIntegrator* operator->() const { return integrator_.get(); }

    private:
        const ManipulationModel* model_;
        std::unique_ptr<ForwardIntegrator> integrator_;
    };

    /**
     * \brief Lends an integrator, creating one if the pool is empty (thread-safe).
     * @return the lease; keep it on one thread
     * @throws cmgp::Exception if a new ForwardIntegrator rejects parameters().integrator or
     * parameters().modeQp
     */
    IntegratorLease leaseIntegrator() const;

private:
    Problem problem_;
    PhysicsParameters parameters_;
    MechanicsModel mechanics_;
    std::unique_ptr<ContactDetector> detector_;
    std::vector<std::pair<double, double>> allowedArcs_;
    mutable std::mutex poolMutex_;
    mutable std::vector<std::unique_ptr<ForwardIntegrator>> pool_;
};

}  // namespace cmgp
