#pragma once

/// \file
/// \brief FORWARD-INTEGRATE: drive the object toward a target pose under a fixed contact mode and
/// fixed fingers, by repeated mode QPs and the exact SE(2) exponential (paper eq. 7,
/// docs/mechanics.md section 7).

#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/math/Pose2.h"
#include "cmgp/mechanics/Fingers.h"
#include "cmgp/mechanics/ManipulationData.h"
#include "cmgp/mechanics/ModeQp.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// \brief Tunables of the integrator (lengths relative to the object's characteristic length l).
struct ForwardIntegratorParameters {
    double stepLength{0.1};       ///< h / l: per-step bound on |(v_xy, l omega)|
    double maxStepL1{0.2};        ///< per-step bound on |dx| + |dy| + |dtheta| (the plan limit is 0.25)
    double reachedTolerance{1e-3};  ///< stop when the weighted distance to the target <= this * l
    double fixedPointRatio{1e-6}; ///< stop when |V|_W <= this * |V_desired|_W (projection fixed point)
    double fingerTolerance{1e-3}; ///< a finger disk may penetrate the environment by at most this [m]
    /// A contact feature matched across a step may move at most this * l (in the frame it is fixed in)...
    double contactMatchDistance{0.1};
    double contactMatchNormalDot{0.85};  ///< ... and its normal turn by at most acos(this)
    /// [m]: a back-off bisection ends with the new contact in [-this, 0]; a contact outside the mode
    /// within [-this, this] counts as made; maintained contacts may not penetrate deeper than this.
    double backoffWindow{1e-4};
};

/// \brief Why an integration stopped.
enum class IntegrationStop {
    kReachedTarget,       ///< within reachedTolerance of the target
    kFixedPoint,          ///< the mode-constrained projection of the desired motion vanished
    kNoFeasibleMotion,    ///< the mode QP is infeasible (equilibrium lost) at the current pose
    kChattering,          ///< successive twists oppose each other (crossing the optimum)
    kNewContact,          ///< a new environment contact appeared (backed off onto its boundary)
    kContactLost,         ///< a contact the mode keeps contacting vanished
    kFingerCollision,     ///< the next step would push a finger disk into the environment
    kEnteredGoal,         ///< the last step entered the goal region (EdgeStops::goal)
    kLeftWorkspace,       ///< the next step would take finger i out of workspace i
    kStepLimit,           ///< the step budget was used up
    kTerminated,          ///< the caller asked to stop
};

/// \brief The enumerator's name in kebab case without the k ("reached-target", "new-contact", ...),
/// a static string, for logs and statistics.
const char* integrationStopName(IntegrationStop stop);

/// \brief One state of the dense path.
struct IntegrationState {
    Pose2 pose;                        ///< X_WO
    std::vector<Contact> contacts_W;   ///< environment contacts at this pose, world frame
    /// Mode of the motion to the next state, per contact of contacts_W, true of the exact motion
    /// (docs/mechanics.md 7.3 item 8); for the last state, the mode it rests under.
    ContactMode mode;
    FingerForces fingerForces;  ///< per finger (empty while off the object), balancing that motion
    std::vector<Vector2> environmentForces;  ///< [normal, tangential] [N], per environment contact
};

/// \brief The state one environment contact, identified by its features, takes during a motion.
struct FeatureMode {
    ContactFeature feature;                    ///< the touching features that identify the contact
    ContactState state{ContactState::kFixed};  ///< its state under the motion
};

/// \brief What a step needs besides the pose and fingers: the mode per contact feature (it survives
/// contacts reordering or vanishing) and the target with an unwrapped theta (the turn direction is
/// fixed once), so OMPL's step-wise propagation replays an edge (docs/mechanics.md 7.3 items 6, 9).
struct MoveCommand {
    std::vector<FeatureMode> mode;  ///< one entry per environment contact at the start pose
    Pose2 target;  ///< X_WO to move toward; v_d uses target.theta - theta, theta unwrapped around thetaCentre
    double thetaCentre{0.0};  ///< [rad] the middle of the commanded turn, start theta + turn / 2
};

/// \brief Outcome of one integration step.
struct StepResult {
    bool moved{false};  ///< false when the step holds the pose; then `stop` says why
    IntegrationStop stop{IntegrationStop::kNoFeasibleMotion};  ///< why the step held (read when !moved)
    bool landedOnContact{false};  ///< the step ends on the boundary of a new contact (|d| <= backoffWindow)
    IntegrationState from;  ///< the start state with contacts, mode and forces; only its pose if the step holds
    Pose2 next;  ///< the pose after the step (== from.pose when !moved), theta in [-pi, pi) like OMPL's SO(2)
    Twist2 V_O{Twist2::Zero()};   ///< the body displacement taken
    Twist2 V_desired{Twist2::Zero()};  ///< the desired displacement of this step
};

/// \brief The caller's own ends of an edge, as tests on the pose a step reaches (may be empty). Steps
/// do not depend on them, so a replay of the steps taken without them gives the same path.
struct EdgeStops {
    std::function<bool(const Pose2& X_WO)> goal;  ///< ends the edge at the first pose where it holds (kEnteredGoal)
};

/// \brief The dense path of one integration; path.front() is the start state.
struct IntegrationResult {
    IntegrationStop stop{IntegrationStop::kNoFeasibleMotion};  ///< why the integration ended
    MoveCommand command;  ///< the command that was integrated (replay it with step() / integrate())
    std::vector<IntegrationState> path;  ///< the start state, then one state per step taken
    /// \brief path.size() - 1, or 0 for an empty path.
    std::size_t steps() const { return path.empty() ? 0 : path.size() - 1; }
};

/// \brief Forward integration for one problem, immutable once built and shared between threads: a call
/// that solves a mode QP writes only the ManipulationData it is given, one per thread.
class ForwardIntegrator {
public:
    /// \brief Copies what the steps need from the problem (finger radius and workspaces, length and
    /// force-gap scales, the slip the plan rules allow); `detector` must outlive this.
    /// @throws cmgp::Exception if stepLength is not positive and finite, maxStepL1 is outside
    /// (0, 0.25], reachedTolerance or fingerTolerance is negative or not finite, fixedPointRatio is
    /// outside [0, 1), contactMatchDistance is not positive, contactMatchNormalDot is outside
    /// (-1, 1], or backoffWindow is outside (0, detector maxPenetration)
    ForwardIntegrator(const Problem& problem, const ContactDetector& detector,
                      ForwardIntegratorParameters parameters = {});

    /// \brief The parameters given at construction.
    const ForwardIntegratorParameters& parameters() const { return parameters_; }

    /// \brief The command for moving from `start` toward `target` (its angle modulo 2 pi) under `mode`,
    /// one state per contact at `start` in detector order; theta turns the short way, or by the
    /// complement the other way when `longWayRound`, and is unwrapped to start.theta + turn [rad].
    /// @throws cmgp::Exception if mode.size() differs from the number of contacts at `start`
    MoveCommand moveCommand(const Pose2& start, const ContactMode& mode, const Pose2& target,
                            bool longWayRound = false) const;

    /// \brief One step from `pose` (X_WO) with the fingers fixed, as docs/mechanics.md 7.3 describes.
    /// Every pose it evaluates and returns has theta in [-pi, pi), so it is the same function of a pose
    /// from integrate() or from an OMPL state. `data` is the calling thread's workspace.
    /// @throws cmgp::Exception if the pose, the target or a finger contact is not finite (ModeQp), or
    /// there are more fingers than finger workspaces
    StepResult step(ManipulationData& data, const Pose2& pose, const FingerContacts& fingers_O,
                    const MoveCommand& command) const;

    /// \brief Repeats step() until a stop of docs/mechanics.md 7.3 holds, and ends the path at the last
    /// pose where the object rests, so that fingers may be relocated or a plan may end there.
    /// `maxSteps` 0 means ceil(10 dist / h) + 10 (dist to the target [m], weighted; h = stepLength l);
    /// `terminate` is polled before every step.
    /// @throws cmgp::Exception as step()
    IntegrationResult integrate(ManipulationData& data, const Pose2& start, const FingerContacts& fingers_O,
                                const MoveCommand& command, std::size_t maxSteps = 0,
                                const std::function<bool()>& terminate = {}, const EdgeStops& stops = {}) const;

    /// \brief moveCommand() then integrate(), retried once the long way round in theta when the first
    /// step cannot move; `mode` has one state per contact the detector finds at `start`, in its order.
    /// @throws cmgp::Exception if mode.size() differs from the number of contacts at `start`, or as
    /// step()
    IntegrationResult integrate(ManipulationData& data, const Pose2& start, const ContactMode& mode,
                                const FingerContacts& fingers_O, const Pose2& target, std::size_t maxSteps = 0,
                                const std::function<bool()>& terminate = {}, const EdgeStops& stops = {}) const;

    /// \brief A recorded edge of any planner's tree, exactly: `steps` steps of `command` from `start`
    /// with no stop of its own (fewer only if a step holds), ending with restState() at the last pose,
    /// or unsupportedState() when nothing holds the object (a stock planner's edge may end anywhere).
    /// @throws cmgp::Exception as step()
    IntegrationResult replay(ManipulationData& data, const Pose2& start, const FingerContacts& fingers_O,
                             const MoveCommand& command, std::size_t steps) const;

    /// \brief The object at rest at X_WO (ModeQp::staticEquilibrium(), plan rules 4 and 5): touching
    /// contacts fixed, the others separate; empty when nothing holds the object there.
    std::optional<IntegrationState> restState(ManipulationData& data, const Pose2& X_WO,
                                              const FingerContacts& fingers_O) const;

    /// \brief A state where nothing holds the object: the rest labels and zero forces on the fingers
    /// on the object, which a plan check reports as unbalanced.
    IntegrationState unsupportedState(const Pose2& X_WO, const FingerContacts& fingers_O) const;

private:
    struct PoseContacts;  // the contacts at a pose matched to a command (defined in the .cpp)
    struct Candidate;     // the checks of a candidate end pose of a step

    PoseContacts analyse(const Pose2& X_WO, const MoveCommand& command) const;
    Candidate evaluate(const Pose2& X_WO, const PoseContacts& from, const MoveCommand& command) const;
    IntegrationState moveState(const PoseContacts& here, const FingerContacts& fingers_O, const ModeQpResult& qp) const;
    void endAtRest(ManipulationData& data, IntegrationResult& result, Pose2 X_WO,
                   const FingerContacts& fingers_O) const;
    Pose2 advance(const Pose2& X_WO, const Twist2& V) const;
    std::optional<IntegrationStop> fingerStop(const Pose2& X_WO, const FingerContacts& fingers_O) const;
    Twist2 limitL1(const Pose2& X_WO, Twist2 V) const;
    Twist2 desired(const Pose2& X_WO, const MoveCommand& command) const;
    double weightedDot(const Twist2& a, const Twist2& b) const;
    double weightedNorm(const Twist2& V) const { return std::sqrt(weightedDot(V, V)); }

    const ContactDetector& detector_;
    ForwardIntegratorParameters parameters_;
    double fingerRadius_{0.0};          ///< [m]
    std::vector<Box2> fingerWorkspaces_;  ///< world frame; empty = unbounded, else one per finger
    double l_{1.0};  ///< characteristic length [m]
    double h_{0.1};  ///< step bound [m] on |(v_xy, l omega)|
    double forceGap_{0.0};   ///< [m] a contact carries force only within this gap (MechanicsModel::forceGap)
    double slipLimit_{0.0};  ///< [m] the slip per step a contact's state allows it the wrong way
};

}  // namespace cmgp
