#pragma once

/// \file
/// \brief The paper's extension step, written once for every planner and the path simplifier.

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <functional>
#include <vector>

#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/qp/ActiveSetQpSolver.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief Where an extension starts: a pose at rest with its fingers and environment contacts.
struct ExtensionSource {
    const ompl::base::State* state{nullptr};  ///< the object pose and the fingers (ManipulationStateSpace)
    Pose2 pose;                               ///< X_WO of `state`
    std::vector<Contact> environment_O;       ///< the environment contacts at `pose`, object frame
};

/// \brief One extension: the fingers the motion holds (relocated or the source's) and the motion.
struct ExtensionEdge {
    bool relocated{false};  ///< the fingers were relocated at the source pose before the motion
    /// The source pose with the motion's fingers; the engine's state, so copy it to keep it.
    const ompl::base::State* fingers{nullptr};
    IntegrationResult motion;  ///< FORWARD-INTEGRATE's result, at least one step
};

/// \brief Work and wall time of an engine's calls; safe to read while another thread extends.
struct ExtensionStatistics {
    std::atomic<std::size_t> integrations{0};      ///< FORWARD-INTEGRATE calls
    std::atomic<std::size_t> integrationSteps{0};  ///< steps taken in all of them
    std::atomic<std::size_t> relocations{0};       ///< relocated candidates integrated
    std::atomic<double> integrationSeconds{0.0};   ///< in FORWARD-INTEGRATE [s]
    /// equilibrium tests, finger sampling and first-step mode QPs of relocation candidates [s]
    std::atomic<double> relocationSeconds{0.0};

    /// \brief Zeroes every counter and total.
    void reset();
};

/// \brief The extension step of Algorithms 2 and 3 (docs/mechanics.md section 7): from a source at
/// rest toward a target pose under one environment contact mode. Every integration ends where the
/// object enters the goal (setGoal()) or before a finger leaves its workspace, inside the integrator,
/// so an edge's steps replay exactly. One engine per planner or simplifier (it owns a QP workspace and
/// a scratch state); not thread-safe, except for reading statistics().
class ModeGuidedExtension {
public:
    /// \brief The tunables every caller shares.
    struct Settings {
        unsigned int relocationAttempts{8};       ///< finger subsets tried per mode
        double stabilityMarginThreshold{-1.0};    ///< [N] minimum geometric stability margin; < 0: none
        /// Relocated grasps integrated before they are offered, nearest-ending first; 1: each as it comes.
        unsigned int graspCandidates{1};
    };

    /// Draws of a collision-free outline point for one relocated finger before the attempt fails.
    static constexpr int kPlacementDraws = 20;

    /// \brief An engine over `si`, which must outlive it.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit ModeGuidedExtension(const ompl::base::SpaceInformation* si);
    ~ModeGuidedExtension();
    ModeGuidedExtension(const ModeGuidedExtension&) = delete;
    ModeGuidedExtension& operator=(const ModeGuidedExtension&) = delete;

    /// \brief The tunables, for writing; every call reads them.
    Settings& settings() { return settings_; }
    /// \brief The tunables.
    const Settings& settings() const { return settings_; }
    /// \brief Where every integration stops: `goal(X_WO)` holds in the goal region; empty: nowhere.
    void setGoal(std::function<bool(const Pose2& X_WO)> goal) { goal_ = std::move(goal); }

    /// \brief The source at `state`, which must outlive it; `contacts_W`: its environment contacts, world frame.
    ExtensionSource source(const ompl::base::State* state, const std::vector<Contact>& contacts_W) const;

    /// \brief The authors' kinematic pre-check: the body displacements [m, m, rad] toward `target`
    /// (short and long turn) that `mode`'s velocity cone over the touching contacts allows. Empty: no
    /// finger placement can move the object toward the target under `mode`.
    std::vector<Twist2> progressDirections(const ExtensionSource& source, const ContactMode& mode,
                                           const Pose2& target);

    /// \brief CLOSEST-FEASIBLE-VEL and FORWARD-INTEGRATE with the source's fingers held if they pass
    /// the stability filter; no steps when they cannot move the object or there are none.
    IntegrationResult extendHeld(const ExtensionSource& source, const ContactMode& mode, const Pose2& target,
                                 const std::function<bool()>& terminate);

    /// \brief CHANGE-MANIP-CONTACT then FORWARD-INTEGRATE: relocates up to Settings::relocationAttempts
    /// random finger subsets (the empty one, keeping every finger, only if `allowKeepAll`: Algorithm 3)
    /// and integrates each candidate the kept fingers hold, whose first mode-QP step moves toward one
    /// of `directions` (progressDirections(), not empty) and that passes the stability filter. Offers
    /// them to `accept` (false rejects, e.g. a duplicate node) as they come or, with graspCandidates
    /// K > 1, the first K nearest-ending first; true once one is taken. Polls `terminate` throughout.
    bool extendRelocated(const ExtensionSource& source, const ContactMode& mode, const Pose2& target,
                         const std::vector<Twist2>& directions, bool allowKeepAll, ompl::RNG& rng,
                         const std::function<bool(const ExtensionEdge&)>& accept,
                         const std::function<bool()>& terminate);

    /// \brief CHANGE-MANIP-CONTACT's sampling alone: if the fingers outside `subset` (bit i: finger i
    /// moves; 0 moves none and tests nothing) and the environment hold the object at rest at `pose`,
    /// writes a collision-free outline point for each finger of `subset` into `fingers` (whose pose is
    /// unused). False if they do not hold it or a finger finds no point in kPlacementDraws draws.
    bool relocateFingers(const Pose2& pose, const std::vector<Contact>& environment_O, int subset,
                         ompl::base::State* fingers, ompl::RNG& rng);

    /// \brief FORWARD-INTEGRATE of `command` (ForwardIntegrator::moveCommand()) from X_WO `pose` with
    /// the fingers of `fingers` held and this engine's stops; `maxSteps` 0: the integrator's default.
    IntegrationResult integrate(const Pose2& pose, const MoveCommand& command, const ompl::base::State* fingers,
                                std::size_t maxSteps, const std::function<bool()>& terminate);

    /// \brief Work and time since construction or resetStatistics().
    const ExtensionStatistics& statistics() const { return statistics_; }
    /// \brief Zeroes the statistics.
    void resetStatistics() { statistics_.reset(); }

private:
    IntegrationResult integrateToward(const ExtensionSource& source, const ContactMode& mode, const Pose2& target,
                                      const FingerContacts& fingers, const std::function<bool()>& terminate);
    bool fingersCanMove(const ExtensionSource& source, const ContactMode& mode, const ompl::base::State* fingers,
                        const std::vector<Contact>& fingers_O, const std::vector<Twist2>& directions);
    bool passesStabilityFilter(const ExtensionSource& source, const ContactMode& mode,
                               const std::vector<Contact>& fingers_O) const;

    const ompl::base::SpaceInformation* si_;
    const ManipulationStateSpace* space_;
    ManipulationData data_;  ///< this engine's QP workspace: one engine per planner and thread
    Settings settings_;
    std::function<bool(const Pose2&)> goal_;
    ompl::base::State* candidate_;  ///< the relocated fingers of the attempt under way
    ActiveSetQpSolver kinematicSolver_;  ///< progressDirections()' projection (workspace reused)
    QpProblem kinematicQp_;
    ExtensionStatistics statistics_;
};

}  // namespace cmgp
