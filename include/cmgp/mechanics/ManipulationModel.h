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
#include "cmgp/io/Problem.h"
#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/mechanics/ModeQp.h"
#include "cmgp/modes/ModeEnumeration.h"

namespace cmgp {

/// All physics tunables of one planning setup (shared by planner, propagator and checker).
struct PhysicsParameters {
    ContactDetectorParameters contacts;
    ForwardIntegratorParameters integrator;
    ModeQpParameters modeQp;
    ModeEnumerationParameters enumeration;
};

/**
 * \brief A problem prepared for planning. Const methods are thread-safe; the integrator pool hands
 * each thread its own ForwardIntegrator (they hold QP workspaces).
 */
class ManipulationModel {
public:
    /// @throws cmgp::Exception if the parameters are invalid (e.g. contact band > 1e-2 m)
    explicit ManipulationModel(Problem problem, PhysicsParameters parameters = {});
    ~ManipulationModel();

    const Problem& problem() const { return problem_; }
    const PhysicsParameters& parameters() const { return parameters_; }
    const ContactDetector& detector() const { return *detector_; }
    const MechanicsModel& mechanics() const { return mechanics_; }

    /// The finger perimeter: arcs [s0, s1] of the object outline fingers may touch (forbidden
    /// segments removed), sorted, within [0, L].
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }

    /// The finger contact at arc coordinate s: point on the outline and inward normal, object frame.
    Contact fingerContact(double s) const;

    /// Environment contacts at X_WO, world frame (detector order).
    std::vector<Contact> contacts(const Pose2& X_WO) const { return detector_->contacts(X_WO); }

    /// Every feasible mode of the contacts at X_WO.
    std::vector<EnumeratedMode> modes(const std::vector<Contact>& contacts_W, const Pose2& X_WO) const;

    /// True when a finger at arc coordinate s is clear of the environment (within the integrator's
    /// finger tolerance) and inside its workspace at pose X_WO.
    bool fingerPlacementValid(unsigned int finger, double s, const Pose2& X_WO) const;

    /// True when X_WO does not penetrate the environment beyond the detector's tolerance.
    bool poseValid(const Pose2& X_WO) const;

    /// A ForwardIntegrator lent to the calling thread; returned to the pool on destruction.
    class IntegratorLease {
    public:
        IntegratorLease(const ManipulationModel& model, std::unique_ptr<ForwardIntegrator> integrator);
        ~IntegratorLease();
        IntegratorLease(IntegratorLease&&) noexcept = default;
        IntegratorLease(const IntegratorLease&) = delete;
        IntegratorLease& operator=(const IntegratorLease&) = delete;
        IntegratorLease& operator=(IntegratorLease&&) = delete;
        ForwardIntegrator& operator*() const { return *integrator_; }
        ForwardIntegrator* operator->() const { return integrator_.get(); }

    private:
        const ManipulationModel* model_;
        std::unique_ptr<ForwardIntegrator> integrator_;
    };

    /// Lends an integrator (creating one if the pool is empty).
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
