#pragma once

/**
 * \file
 * \brief The paper's extension step, once: the kinematic pre-check of a mode, CLOSEST-FEASIBLE-VEL
 * with the fingers held, CHANGE-MANIP-CONTACT and FORWARD-INTEGRATE with the edge's stops. Every
 * planner and the path simplifier drive this one engine.
 */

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
    /// the source pose with the fingers of the motion (owned by the engine: copy it to keep it)
    const ompl::base::State* fingers{nullptr};
    IntegrationResult motion;  ///< FORWARD-INTEGRATE's result, at least one step
};

/// \brief Work and wall time of an engine's calls; safe to read while another thread extends.
struct ExtensionStatistics {
    std::atomic<std::size_t> integrations{0};      ///< FORWARD-INTEGRATE calls
    std::atomic<std::size_t> integrationSteps{0};  ///< steps taken in all of them
    std::atomic<std::size_t> relocations{0};       ///< relocated candidates integrated
    std::atomic<double> integrationSeconds{0.0};   ///< in FORWARD-INTEGRATE [s]
    /// equilibrium tests, finger sampling and the first-step mode QP of relocation candidates [s]
    std::atomic<double> relocationSeconds{0.0};

    /// \brief Zeroes every counter and total.
    void reset();
};

/**
 * \brief The extension step of Algorithms 2 and 3 (docs/mechanics.md section 7): from a source at
 * rest toward a target pose under one environment contact mode.
 *
 * - progressDirections(): the authors' kinematic pre-check, the twists toward the target that the
 *   mode's velocity cone does not rule out before any finger is considered;
 * - extendHeld(): CLOSEST-FEASIBLE-VEL and FORWARD-INTEGRATE with the source's fingers held;
 * - extendRelocated(): CHANGE-MANIP-CONTACT (random finger subsets moved to random collision-free
 *   outline points while the kept fingers and the environment hold the object), each candidate
 *   screened by the first step's mode QP and the stability filter, then integrated;
 * - every integration ends where it enters the goal (setGoal()) or where a finger would leave its
 *   workspace: the stops are decided inside the integrator, not cut afterwards.
 *
 * One engine per planner or simplifier (it keeps a QP workspace and a scratch state); not
 * thread-safe, except for reading statistics().
 */
class ModeGuidedExtension {
public:
    /// \brief The tunables every caller shares.
    struct Settings {
        unsigned int relocationAttempts{8};       ///< finger subsets tried per mode
        double stabilityMarginThreshold{-1.0};    ///< [N] minimum geometric stability margin; < 0: none
        /// Grasp choice: relocated grasps integrated before one is offered, the one ending nearest
        /// the target first; 1: the first grasp that moves the object is offered.
        unsigned int graspCandidates{1};
    };

    /// Draws of a collision-free outline point for one relocated finger before the attempt fails.
    static constexpr int kPlacementDraws = 20;

    /**
     * \brief An engine over `si`'s ManipulationStateSpace.
     * @param[in] si space information over a ManipulationStateSpace; must outlive the engine
     * @throws cmgp::Exception if the state space is not a ManipulationStateSpace
     */
    explicit ModeGuidedExtension(const ompl::base::SpaceInformation* si);
    ~ModeGuidedExtension();
    ModeGuidedExtension(const ModeGuidedExtension&) = delete;
    ModeGuidedExtension& operator=(const ModeGuidedExtension&) = delete;

    /// \brief The tunables, for writing (read at every call).
    /// @return the settings
    Settings& settings() { return settings_; }
    /// \brief The tunables.
    /// @return the settings
    const Settings& settings() const { return settings_; }
    /// \brief The goal region every integration stops in; empty: none.
    /// @param[in] goal whether the object at X_WO satisfies the goal
    void setGoal(std::function<bool(const Pose2& X_WO)> goal) { goal_ = std::move(goal); }

    /**
     * \brief The source of an extension at `state`: its pose and its environment contacts.
     * @param[in] state a ManipulationStateSpace state
     * @param[in] contacts_W the environment contacts at its pose, world frame
     * @return the source (it refers to `state`, which must outlive it)
     */
    ExtensionSource source(const ompl::base::State* state, const std::vector<Contact>& contacts_W) const;

    /**
     * \brief The kinematic pre-check: the desired displacements toward `target` (the short and the
     * long turn) that `mode`'s velocity cone over the touching contacts does not rule out. Empty: no
     * finger placement can move the object toward the target in this mode.
     * @param[in] source where the motion starts
     * @param[in] mode one state per environment contact of the source
     * @param[in] target target pose X_WO
     * @return body displacements [m, m, rad] in the source's object frame
     */
    std::vector<Twist2> progressDirections(const ExtensionSource& source, const ContactMode& mode,
                                           const Pose2& target);

    /**
     * \brief CLOSEST-FEASIBLE-VEL and FORWARD-INTEGRATE with the source's fingers held, if they pass
     * the stability filter.
     * @param[in] source where the motion starts
     * @param[in] mode one state per environment contact of the source
     * @param[in] target target pose X_WO
     * @param[in] terminate polled inside the integration
     * @return the motion; no steps when the fingers cannot move the object (or there are none)
     */
    IntegrationResult extendHeld(const ExtensionSource& source, const ContactMode& mode, const Pose2& target,
                                 const std::function<bool()>& terminate);

    /**
     * \brief CHANGE-MANIP-CONTACT then FORWARD-INTEGRATE: up to Settings::relocationAttempts random
     * finger subsets (non-empty unless `allowKeepAll`) relocated, each candidate that the kept
     * fingers hold, that the first step's mode QP moves toward one of `directions` and that passes
     * the stability filter integrated; with Settings::graspCandidates = 1 each is offered to
     * `accept` as it comes, otherwise up to that many are integrated first and offered nearest the
     * target first, until `accept` takes one.
     * @param[in] source where the motion starts
     * @param[in] mode one state per environment contact of the source
     * @param[in] target target pose X_WO
     * @param[in] directions progressDirections() of the source, mode and target (not empty)
     * @param[in] allowKeepAll the empty subset (keep every finger) may be drawn, as in Algorithm 3
     * @param[in,out] rng the caller's random numbers (subsets and placements)
     * @param[in] accept takes an edge (true) or rejects it (false, e.g. a duplicate node)
     * @param[in] terminate polled between attempts and inside the integrations
     * @return whether an edge was accepted
     */
    bool extendRelocated(const ExtensionSource& source, const ContactMode& mode, const Pose2& target,
                         const std::vector<Twist2>& directions, bool allowKeepAll, ompl::RNG& rng,
                         const std::function<bool(const ExtensionEdge&)>& accept,
                         const std::function<bool()>& terminate);

    /**
     * \brief CHANGE-MANIP-CONTACT's sampling alone: if the fingers outside `subset` and the
     * environment hold the object at `pose` in static equilibrium, draws a collision-free outline
     * point (kPlacementDraws tries) for every finger in `subset`.
     * @param[in] pose X_WO, at rest
     * @param[in] environment_O the environment contacts at `pose`, object frame
     * @param[in] subset bit i set: finger i is relocated; 0: nothing moves (no equilibrium test)
     * @param[in,out] fingers in: a state with the current fingers; out: the relocated ones (its
     * pose is not used)
     * @param[in,out] rng the caller's random numbers
     * @return false when the kept fingers do not hold the object or a finger finds no point
     */
    bool relocateFingers(const Pose2& pose, const std::vector<Contact>& environment_O, int subset,
                         ompl::base::State* fingers, ompl::RNG& rng);

    /**
     * \brief FORWARD-INTEGRATE from `pose` with the fingers of `fingers` held, stopping in the goal
     * (setGoal()) and before a finger leaves its workspace.
     * @param[in] pose X_WO at the start
     * @param[in] command the mode and target (ForwardIntegrator::moveCommand())
     * @param[in] fingers a state whose fingers the motion holds
     * @param[in] maxSteps step budget; 0: the integrator's default
     * @param[in] terminate polled inside the integration
     * @return the motion
     */
    IntegrationResult integrate(const Pose2& pose, const MoveCommand& command, const ompl::base::State* fingers,
                                std::size_t maxSteps, const std::function<bool()>& terminate);

    /// \brief Work and time since construction or resetStatistics().
    /// @return the statistics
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
