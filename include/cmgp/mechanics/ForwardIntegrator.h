#pragma once

/**
 * \file
 * \brief FORWARD-INTEGRATE: drive the object toward a target pose under a fixed contact mode and
 * fixed fingers, by repeated mode QPs and the exact SE(2) exponential (paper eq. 7,
 * docs/mechanics.md section 7).
 */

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
    /// Contacts are tracked by ContactFeature; a feature match across a step is accepted only if the
    /// point moved at most this * l (in the object or world frame, whichever the feature is fixed in) ...
    double contactMatchDistance{0.1};
    double contactMatchNormalDot{0.85};  ///< ... and the normal turned by at most acos(this)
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

/**
 * \brief The name of a stop reason, for logs and statistics.
 * @param[in] stop a stop reason
 * @return "reached-target", "fixed-point", "no-feasible-motion", "chattering", "new-contact",
 * "contact-lost", "finger-collision", "entered-goal", "left-workspace", "step-limit" or "terminated" (a
 * static string)
 */
const char* integrationStopName(IntegrationStop stop);

/// \brief One state of the dense path.
struct IntegrationState {
    Pose2 pose;                        ///< X_WO
    std::vector<Contact> contacts_W;   ///< environment contacts at this pose, world frame
    /// Mode of the motion from this state to the next, per contact of contacts_W, true of the exact
    /// motion: a contact not touching (gap > MechanicsModel::forceGap) separates and carries nothing,
    /// a fixed one slips at most half of eps_slip, a sliding one never backwards by more; for the
    /// last state, the mode it rests under (touching contacts fixed).
    ContactMode mode;
    /// Per finger, empty while it is off the object: the force that, with environmentForces,
    /// balances that motion under `mode`
    FingerForces fingerForces;
    std::vector<Vector2> environmentForces;  ///< [normal, tangential] [N], per environment contact
};

/// \brief The state one environment contact, identified by its features, takes during a motion.
struct FeatureMode {
    ContactFeature feature;                    ///< the touching features that identify the contact
    ContactState state{ContactState::kFixed};  ///< its state under the motion
};

/**
 * \brief Everything one integration step needs besides the current pose and fingers: the mode as
 * per-feature states (so it survives contacts appearing in a different order or separating
 * contacts vanishing) and the target, whose theta is *unwrapped*: the rotation direction is
 * chosen when the command is made. A step is a pure function of (pose, fingers, command) and
 * periodic in the pose's theta (a pose's theta is first unwrapped into the 2 pi window around
 * thetaCentre), which is what lets OMPL's step-wise StatePropagator, whose states keep theta in
 * [-pi, pi), replay an edge exactly.
 */
struct MoveCommand {
    std::vector<FeatureMode> mode;  ///< one entry per environment contact at the start pose
    /// X_WO to move toward; v_d uses target.theta - theta, theta unwrapped into
    /// (thetaCentre - pi, thetaCentre + pi]
    Pose2 target;
    double thetaCentre{0.0};  ///< [rad] the middle of the commanded turn, start theta + turn / 2
};

/// \brief Outcome of one integration step.
struct StepResult {
    /// True when the object moved; false when the step holds the pose (then `stop` says why:
    /// kFixedPoint, kNoFeasibleMotion, kNewContact, kContactLost, kFingerCollision, kReachedTarget).
    bool moved{false};
    IntegrationStop stop{IntegrationStop::kNoFeasibleMotion};  ///< why the step held (read when !moved)
    bool landedOnContact{false};  ///< the step ends on the boundary of a new contact (|d| <= backoffWindow)
    /// The current state with its contacts, the mode and the balancing forces of the step; when the
    /// step holds, only its pose (integrate() ends an edge at rest).
    IntegrationState from;
    /// The pose after the step (== from.pose when !moved), theta in [-pi, pi) (the range of OMPL's
    /// SO(2), so a state stores it unchanged)
    Pose2 next;
    Twist2 V_O{Twist2::Zero()};   ///< the body displacement taken
    Twist2 V_desired{Twist2::Zero()};  ///< the desired displacement of this step
};

/**
 * \brief Where an edge must end besides the integrator's own stops, as a test on the pose a step
 * reaches (may be empty). Steps are a pure function of (pose, fingers, command), so a replay of the
 * steps taken with this stop gives the same path without it.
 */
struct EdgeStops {
    /// The edge ends at the first pose where this holds, that pose included (kEnteredGoal).
    std::function<bool(const Pose2& X_WO)> goal;
};

/// \brief The dense path of one integration; path.front() is the start state.
struct IntegrationResult {
    IntegrationStop stop{IntegrationStop::kNoFeasibleMotion};  ///< why the integration ended
    MoveCommand command;  ///< the command that was integrated (replay it with step() / integrate())
    std::vector<IntegrationState> path;  ///< the start state, then one state per step taken
    /// \brief The number of steps taken.
    /// @return path.size() - 1, or 0 for an empty path
    std::size_t steps() const { return path.empty() ? 0 : path.size() - 1; }
};

/**
 * \brief Forward integration for one problem. Immutable once built (a ManipulationModel holds one
 * and shares it between threads): every call that solves a mode QP writes only the
 * ManipulationData it is given, so concurrent calls need one data each.
 */
class ForwardIntegrator {
public:
    /**
     * \brief Validates the tunables and copies what the steps need from the problem: the finger
     * radius and workspaces, the mechanics' length and force-gap scales and the slip the plan
     * rules allow (nothing refers back to the problem afterwards).
     * @param[in] problem the problem (model, finger radius and workspaces)
     * @param[in] detector contacts of the problem's object and environment; must outlive this
     * @param[in] parameters step bounds, stopping tolerances and contact tracking
     * @throws cmgp::Exception if stepLength is not positive and finite, maxStepL1 is outside
     * (0, 0.25], reachedTolerance or fingerTolerance is negative or not finite, fixedPointRatio is
     * outside [0, 1), contactMatchDistance is not positive, contactMatchNormalDot is outside
     * (-1, 1], or backoffWindow is outside (0, detector maxPenetration)
     */
    ForwardIntegrator(const Problem& problem, const ContactDetector& detector,
                      ForwardIntegratorParameters parameters = {});

    /// @return the parameters given at construction
    const ForwardIntegratorParameters& parameters() const { return parameters_; }

    /**
     * \brief The command for moving from `start` toward `target` under `mode` (one state per
     * contact at `start`, in detector order); theta turns the short way, or the long way when
     * `longWayRound`.
     * @param[in] start object pose X_WO at which the contacts are detected
     * @param[in] mode one state per contact at `start`
     * @param[in] target target pose X_WO; only its angle modulo 2 pi matters
     * @param[in] longWayRound turn by the complement of the short turn, in the other direction
     * @return the per-feature mode, the target with an unwrapped angle start.theta + turn [rad] and
     * thetaCentre = start.theta + turn / 2
     * @throws cmgp::Exception if mode.size() differs from the number of contacts at `start`
     */
    MoveCommand moveCommand(const Pose2& start, const ContactMode& mode, const Pose2& target,
                            bool longWayRound = false) const;

    /**
     * \brief One integration step from `pose` with fixed fingers: contacts at `pose` are detected and
     * matched to the command's features (an unmatched contact within the band means a new contact:
     * hold with kNewContact; a vanished contacting one: hold with kContactLost; vanished separating
     * ones are dropped); the mode QP toward the target; the exact exponential; a step that would
     * penetrate is bisected back onto the contact boundary; a step that would push a finger disk
     * into the environment holds with kFingerCollision, one that would take finger i out of
     * workspace i with kLeftWorkspace.
     *
     * Details: contacts outside the mode farther than backoffWindow are carried along with zero
     * force (labelled separate) until the motion reaches them; a step whose maintained contacts
     * vanish or drift is halved up to 8 times before holding with kContactLost. Drift is judged on
     * the exact motion, each contact of the mode followed as the same pair of features
     * (ContactDetector::followPair): a gap beyond MechanicsModel::forceGap (where it would carry
     * force across a gap), a penetration beyond backoffWindow, or a slip beyond half of eps_slip
     * that its state forbids (a fixed contact either way, a sliding one backwards; pairSlip()).
     * These are the plan rules' tests with margins, so a step always ends before a lift-off, a
     * sticking contact breaking loose or a vertex running off the end of its edge;
     * a projection shorter than h / 2 is asked again with v_d lengthened (at most to the full
     * displacement to the target), which keeps the convergence to a fixed point fast;
     * a step whose motion makes no progress toward the target (|V|_W <=
     * fixedPointRatio |V_d|_W, or V . W V_d <= fixedPointRatio |V|_W |V_d|_W) holds with
     * kFixedPoint.
     *
     * The recorded mode is the command's, which those tests make true of the motion taken, with
     * every contact that is not touching (or not tracked) separate and force-free. Every pose the
     * step evaluates and returns has theta in [-pi, pi), so the step is the same function of a pose
     * whether it comes from integrate() or from an OMPL state.
     * @param[in,out] data the calling thread's workspace (ManipulationModel::createData())
     * @param[in] pose current object pose X_WO
     * @param[in] fingers_O one entry per finger (none when off the object): p_OC on the outline [m],
     * inward n_O
     * @param[in] command the mode and target, from moveCommand()
     * @return whether the object moved, the step's start state, next pose and displacements
     * @throws cmgp::Exception if the pose, the target or a finger contact is not finite (ModeQp), or
     * there are more fingers than finger workspaces
     */
    StepResult step(ManipulationData& data, const Pose2& pose, const FingerContacts& fingers_O,
                    const MoveCommand& command) const;

    /**
     * \brief Integrates by repeated step() calls until a stopping criterion of docs/mechanics.md 7.3
     * holds (reached, fixed point, infeasible, chattering, new contact, contact lost, finger
     * collision, step budget, terminate). Replaying the same command from the same start for the
     * number of steps taken reproduces the path exactly.
     *
     * Every state but the last carries the mode and the forces of the motion from it. The last
     * state is at rest: static equilibrium with the fingers and the touching contacts fixed. The
     * path ends at the last pose where the object can rest (walking back from where the stop
     * occurred), so every edge ends where fingers may be relocated or a plan may end; only a start
     * that nothing holds ends an empty path unbalanced (zero forces).
     * @param[in,out] data the calling thread's workspace (ManipulationModel::createData())
     * @param[in] start object pose X_WO
     * @param[in] fingers_O one entry per finger (none when off the object): p_OC on the outline [m],
     * inward n_O
     * @param[in] command the mode and target, from moveCommand()
     * @param[in] maxSteps step budget; 0 = ceil(10 dist / h) + 10, dist the weighted distance to
     *            the target [m] and h = stepLength l
     * @param[in] terminate polled before every step; integration stops with kTerminated when it
     *            returns true
     * @param[in] stops the caller's own end of the edge: goal entry
     * @return the stop reason, the command and the dense path
     * @throws cmgp::Exception as step()
     */
    IntegrationResult integrate(ManipulationData& data, const Pose2& start, const FingerContacts& fingers_O,
                                const MoveCommand& command, std::size_t maxSteps = 0,
                                const std::function<bool()>& terminate = {}, const EdgeStops& stops = {}) const;

    /**
     * \brief Integrates from `start` toward `target` under `mode` with the fingers held fixed
     * (moveCommand() then integrate(); when the first step cannot move, retries once the long way
     * round in theta).
     * @param[in,out] data the calling thread's workspace (ManipulationModel::createData())
     * @param[in] start object pose; its contacts are recomputed with the detector and `mode` must
     *            have one state per contact, in detector order
     * @param[in] mode the environment contact mode at `start`
     * @param[in] fingers_O one entry per finger (none when off the object): p_OC on the outline [m],
     * inward n_O
     * @param[in] target target pose X_WO
     * @param[in] maxSteps step budget; 0 = ceil(10 dist / h) + 10
     * @param[in] terminate polled every step; integration stops with kTerminated when it returns true
     * @param[in] stops the caller's own end of the edge: goal entry
     * @return the stop reason, the command actually used and the dense path
     * @throws cmgp::Exception if mode.size() differs from the number of contacts at `start`, or as
     * step()
     */
    IntegrationResult integrate(ManipulationData& data, const Pose2& start, const ContactMode& mode,
                                const FingerContacts& fingers_O, const Pose2& target, std::size_t maxSteps = 0,
                                const std::function<bool()>& terminate = {}, const EdgeStops& stops = {}) const;

    /**
     * \brief A recorded edge, exactly: `steps` steps of `command` from `start` (an edge of any
     * planner's tree, which OMPL's step-wise propagation produced or integrate() returned), with no
     * stop of its own, ending with the rest state at the last pose, or unsupportedState() there
     * when nothing holds the object (a stock planner's edge may end anywhere).
     * @param[in,out] data the calling thread's workspace (ManipulationModel::createData())
     * @param[in] start object pose X_WO
     * @param[in] fingers_O one entry per finger (none when off the object): p_OC on the outline [m],
     * inward n_O
     * @param[in] command the mode and target of the edge
     * @param[in] steps the number of steps of the edge
     * @return the command and the path: one state per step taken (fewer only if a step holds)
     * @throws cmgp::Exception as step()
     */
    IntegrationResult replay(ManipulationData& data, const Pose2& start, const FingerContacts& fingers_O,
                             const MoveCommand& command, std::size_t steps) const;

    /**
     * \brief The object at rest at a pose: static equilibrium with the fingers and the touching
     * environment contacts sticking (ModeQp::staticEquilibrium()), as plan rules 4 and 5 require.
     * @param[in,out] data the calling thread's workspace (ManipulationModel::createData())
     * @param[in] X_WO object pose in the world
     * @param[in] fingers_O one entry per finger (none when off the object): p_OC on the outline [m],
     * inward n_O
     * @return the state with its contacts, the rest mode (touching contacts fixed, the others
     * separate) and the forces; empty when nothing holds the object there
     */
    std::optional<IntegrationState> restState(ManipulationData& data, const Pose2& X_WO,
                                              const FingerContacts& fingers_O) const;

    /**
     * \brief A state where nothing holds the object: the rest labels (touching contacts fixed, the
     * others separate) and zero forces, which a plan check reports as unbalanced.
     * @param[in] X_WO object pose in the world
     * @param[in] fingerCount the number of fingers on the object
     * @return the state with its contacts, those labels and zero forces
     */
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
