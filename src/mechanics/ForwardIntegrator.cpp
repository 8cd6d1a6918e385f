#include "cmgp/mechanics/ForwardIntegrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cmgp/common/Exception.h"
#include "cmgp/common/PlanTolerances.h"
#include "cmgp/common/Types.h"

namespace cmgp {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The share of the plan rules' eps_slip a sticking contact may slip in one step (and a sliding one
// backwards): the rest is the margin that keeps its label honest when a plan is rounded.
constexpr double kSlipShare = 0.5;
// A step whose maintained contacts drift out of tolerance (or vanish) is halved up to this many
// times (2^-30 of a step: a contact event closer than that ends the edge) ...
constexpr int kMaxHalvings = 30;
// ... and a step halved at least kEventHalvings times has run into an event (the curvature drift
// shrinks with the square of the step, so it rarely needs more than one halving): the step is then
// lengthened toward the event by this many bisections, landing within 1/16 of it.
constexpr int kEventHalvings = 2;
constexpr int kEventBisections = 4;
// Bisection iterations of the back-off onto a new contact (the window needs about 10-15).
constexpr int kMaxBackoffIterations = 40;
// Round-off allowed on the drift bounds [m].
constexpr double kDriftSlack = 1e-12;
// Rescaling passes that bring a step's |dx| + |dy| + |dtheta| under the bound.
constexpr int kMaxL1Rescales = 4;
// A projection shorter than this fraction of h is re-solved with a longer desired displacement.
constexpr double kShortStepFraction = 0.5;
// The default step budget is ceil(kBudgetPerStep * dist / h) + kBudgetSlack (docs/mechanics.md 7.3).
constexpr double kBudgetPerStep = 10.0;
constexpr std::size_t kBudgetSlack = 10;

double l1Displacement(const Pose2& a, const Pose2& b) {
    return std::abs(b.x() - a.x()) + std::abs(b.y() - a.y()) + std::abs(b.theta - a.theta);
}

// The angle of every pose a step evaluates and returns: in [-pi, pi), the range of OMPL's SO(2) and
// so of the planner's states, which store it bit for bit. (wrapAngle's range is (-pi, pi].)
double stateAngle(double theta) {
    const double wrapped = wrapAngle(theta);
    return wrapped >= kPi ? wrapped - 2.0 * kPi : wrapped;
}

// How far an exact slip [m] of a contact goes beyond what its state allows: a sticking contact may
// slip `limit` either way, a sliding one `limit` against its direction (+t for right-slide).
double slipExcess(ContactState state, double slip, double limit) {
    switch (state) {
        case ContactState::kFixed:
            return std::abs(slip) - limit;
        case ContactState::kRightSlide:
            return -slip - limit;
        case ContactState::kLeftSlide:
            return slip - limit;
        case ContactState::kSeparate:
            break;
    }
    return -kInfinity;
}

// CommandMatch::entryOf marks a contact without a command entry, and the second description of a
// corner whose entry another contact holds.
constexpr int kUnmatched = -1;
constexpr int kSecondDescription = -2;
// Two descriptions of one corner lie within this many contact bands of each other.
constexpr double kCornerTwinBands = 2.0;
// Of two descriptions of one corner, the one whose gap is smaller by more than this [m] holds the
// entry (round-off in the distances must not make them trade places back and forth).
constexpr double kTwinGapTieBreak = 1e-9;

// The command entries matched to the contacts at a pose.
struct CommandMatch {
    std::vector<int> entryOf;  // per contact: its entry, kUnmatched or kSecondDescription
    std::vector<int> holder;   // per entry: the contact that holds it, -1 when none does
    std::vector<char> present; // per entry: held, or its contact is here as the other description
};

// The command entry of every detected contact: the one with the same features, or else the other
// description of the same corner. A contact sliding past a vertex hands over from "object vertex
// on environment edge" to "environment vertex on object edge", or back, and keeps its state: the
// description with the smaller gap holds the entry (the other has run off the end of its edge, so
// it no longer touches) and the other is that same contact seen twice. ContactDetector::sameCorner
// is topological, so for a face lying on an edge both of its ends qualify.
CommandMatch matchToCommand(const std::vector<Contact>& contacts_W, const MoveCommand& command,
                            const ContactDetector& detector) {
    CommandMatch match;
    match.entryOf.assign(contacts_W.size(), kUnmatched);
    match.holder.assign(command.mode.size(), -1);
    match.present.assign(command.mode.size(), 0);
    std::vector<int>& entryOf = match.entryOf;
    std::vector<int>& holder = match.holder;
    for (std::size_t i = 0; i < contacts_W.size(); ++i) {
        for (std::size_t j = 0; j < command.mode.size(); ++j) {
            if (holder[j] < 0 && command.mode[j].feature == contacts_W[i].feature) {
                entryOf[i] = static_cast<int>(j);
                holder[j] = static_cast<int>(i);
                break;
            }
        }
    }
    const double twinDistance = kCornerTwinBands * detector.parameters().contactBand;
    const auto twins = [&](std::size_t a, std::size_t b) {
        return detector.sameCorner(contacts_W[a].feature, contacts_W[b].feature) &&
               (contacts_W[a].point - contacts_W[b].point).norm() <= twinDistance;
    };
    // An entry held by the description with the larger gap passes to the closer one.
    for (std::size_t i = 0; i < contacts_W.size(); ++i) {
        if (entryOf[i] < 0) continue;
        for (std::size_t k = 0; k < contacts_W.size(); ++k) {
            if (k == i || entryOf[k] == kSecondDescription || !twins(i, k) ||
                contacts_W[k].distance >= contacts_W[i].distance - kTwinGapTieBreak) {
                continue;
            }
            const auto j = static_cast<std::size_t>(entryOf[i]);
            if (entryOf[k] == kUnmatched) {
                entryOf[k] = static_cast<int>(j);
                holder[j] = static_cast<int>(k);
            } else {
                match.present[j] = 1;  // both descriptions have entries: the closer one's holds
                holder[j] = -1;
            }
            entryOf[i] = kSecondDescription;
            break;
        }
    }
    for (std::size_t i = 0; i < contacts_W.size(); ++i) {
        if (entryOf[i] != kUnmatched) continue;
        int free = -1;
        bool twin = false;
        for (std::size_t j = 0; j < command.mode.size(); ++j) {
            if (!detector.sameCorner(command.mode[j].feature, contacts_W[i].feature)) continue;
            if (holder[j] >= 0) {
                twin = twin || twins(static_cast<std::size_t>(holder[j]), i);
            } else if (free < 0 && !match.present[j]) {
                free = static_cast<int>(j);
            }
        }
        if (twin) {
            entryOf[i] = kSecondDescription;
        } else if (free >= 0) {
            entryOf[i] = free;
            holder[static_cast<std::size_t>(free)] = static_cast<int>(i);
        }
    }
    for (std::size_t j = 0; j < command.mode.size(); ++j) match.present[j] = match.present[j] || holder[j] >= 0;
    return match;
}

}  // namespace

/// The contacts at a pose, matched to a command by feature.
struct ForwardIntegrator::PoseContacts {
    Pose2 pose;                       ///< X_WO
    std::vector<Contact> contacts_W;  ///< detector order
    std::vector<Contact> contacts_O;
    std::vector<int> contactOf;       ///< per command entry: the contact that holds it here, -1 if none
    std::vector<Contact> tracked_O;   ///< contacts with a command state (the mode QP's contacts)
    ContactMode trackedMode;
    std::vector<std::size_t> trackedIndex;  ///< their indices in contacts_W
    bool lostContacting{false};       ///< a contacting command entry has no contact here
    double minUnmatchedDistance{kInfinity};  ///< smallest distance of a contact without a command state
};

/// The checks of a candidate end pose of a step.
struct ForwardIntegrator::Candidate {
    Pose2 pose;
    bool vanished{false};            ///< a contacting contact of the mode is gone (or is another contact)
    double driftExcess{0.0};         ///< how far maintained contacts end beyond their bounds [m]
    bool penetrating{false};         ///< a contact outside the mode (or anything) penetrates too deeply
    double minUnmatchedDistance{kInfinity};

    bool maintainedViolated() const { return vanished || driftExcess > kDriftSlack; }
};

const char* integrationStopName(IntegrationStop stop) {
    switch (stop) {
        case IntegrationStop::kReachedTarget:
            return "reached-target";
        case IntegrationStop::kFixedPoint:
            return "fixed-point";
        case IntegrationStop::kNoFeasibleMotion:
            return "no-feasible-motion";
        case IntegrationStop::kChattering:
            return "chattering";
        case IntegrationStop::kNewContact:
            return "new-contact";
        case IntegrationStop::kContactLost:
            return "contact-lost";
        case IntegrationStop::kFingerCollision:
            return "finger-collision";
        case IntegrationStop::kEnteredGoal:
            return "entered-goal";
        case IntegrationStop::kLeftWorkspace:
            return "left-workspace";
        case IntegrationStop::kStepLimit:
            return "step-limit";
        case IntegrationStop::kTerminated:
            return "terminated";
    }
    return "unknown";
}

ForwardIntegrator::ForwardIntegrator(const Problem& problem, const ContactDetector& detector,
                                     ForwardIntegratorParameters parameters)
    : detector_(detector),
      parameters_(parameters),
      fingerRadius_(problem.fingerRadius),
      fingerWorkspaces_(problem.fingerWorkspaces) {
    const ForwardIntegratorParameters& p = parameters_;
    CMGP_THROW_UNLESS(p.stepLength > 0.0 && std::isfinite(p.stepLength), "ForwardIntegrator: stepLength must be positive");
    CMGP_THROW_UNLESS(p.maxStepL1 > 0.0 && p.maxStepL1 <= kPlanMaxStepLength,
                      "ForwardIntegrator: maxStepL1 must be in (0, " << kPlanMaxStepLength << "] (got " << p.maxStepL1
                                                                          << ")");
    CMGP_THROW_UNLESS(p.reachedTolerance >= 0.0 && std::isfinite(p.reachedTolerance),
                      "ForwardIntegrator: reachedTolerance must be non-negative");
    CMGP_THROW_UNLESS(p.fixedPointRatio >= 0.0 && p.fixedPointRatio < 1.0,
                      "ForwardIntegrator: fixedPointRatio must be in [0, 1)");
    CMGP_THROW_UNLESS(p.fingerTolerance >= 0.0 && std::isfinite(p.fingerTolerance),
                      "ForwardIntegrator: fingerTolerance must be non-negative");
    CMGP_THROW_UNLESS(p.contactMatchDistance > 0.0 && p.contactMatchNormalDot > -1.0 && p.contactMatchNormalDot <= 1.0,
                      "ForwardIntegrator: contactMatchDistance must be positive and contactMatchNormalDot in (-1, 1]");
    CMGP_THROW_UNLESS(p.backoffWindow > 0.0 && p.backoffWindow < detector_.parameters().maxPenetration,
                      "ForwardIntegrator: backoffWindow must be positive and below the detector's maxPenetration ("
                          << detector_.parameters().maxPenetration << ")");
    const MechanicsModel mechanics = MechanicsModel::fromProblem(problem);
    l_ = mechanics.characteristicLength;
    h_ = p.stepLength * l_;
    forceGap_ = mechanics.forceGap;
    slipLimit_ = kSlipShare * ObjectTolerances::forArea(problem.objectOutline.area()).slip;
}

double ForwardIntegrator::weightedDot(const Twist2& a, const Twist2& b) const {
    return a.x() * b.x() + a.y() * b.y() + l_ * l_ * a.z() * b.z();
}

Twist2 ForwardIntegrator::desired(const Pose2& X_WO, const MoveCommand& command) const {
    const Vector2 d = X_WO.inverseRotateVector(command.target.translation - X_WO.translation);
    const double theta = command.thetaCentre + wrapAngle(X_WO.theta - command.thetaCentre);
    return Twist2(d.x(), d.y(), command.target.theta - theta);
}

Pose2 ForwardIntegrator::advance(const Pose2& X_WO, const Twist2& V) const {
    Pose2 next = exponential(X_WO, V);
    next.theta = stateAngle(next.theta);
    return next;
}

Twist2 ForwardIntegrator::limitL1(const Pose2& X_WO, Twist2 V) const {
    for (int pass = 0; pass < kMaxL1Rescales; ++pass) {
        const double l1 = l1Displacement(X_WO, exponential(X_WO, V));
        if (l1 <= parameters_.maxStepL1) break;
        V *= parameters_.maxStepL1 / l1;
    }
    return V;
}

MoveCommand ForwardIntegrator::moveCommand(const Pose2& start, const ContactMode& mode, const Pose2& target,
                                           bool longWayRound) const {
    const std::vector<Contact> contacts_W = detector_.contacts(start);
    CMGP_THROW_UNLESS(mode.size() == contacts_W.size(), "ForwardIntegrator: the mode has "
                                                            << mode.size() << " states but the start pose has "
                                                            << contacts_W.size() << " contacts");
    MoveCommand command;
    command.mode.reserve(contacts_W.size());
    for (std::size_t i = 0; i < contacts_W.size(); ++i) command.mode.push_back({contacts_W[i].feature, mode[i]});
    double turn = wrapAngle(target.theta - start.theta);
    if (longWayRound) turn += turn > 0.0 ? -2.0 * kPi : 2.0 * kPi;
    command.target = Pose2(target.translation, start.theta + turn);
    command.thetaCentre = start.theta + 0.5 * turn;
    return command;
}

ForwardIntegrator::PoseContacts ForwardIntegrator::analyse(const Pose2& X_WO, const MoveCommand& command) const {
    PoseContacts here;
    here.pose = X_WO;
    here.contacts_W = detector_.contacts(X_WO);
    here.contacts_O = toObjectFrame(here.contacts_W, X_WO);
    here.contactOf.assign(command.mode.size(), -1);
    std::vector<ContactState> states;
    const CommandMatch match = matchToCommand(here.contacts_W, command, detector_);
    for (std::size_t i = 0; i < here.contacts_W.size(); ++i) {
        const int j = match.entryOf[i];
        if (j == kSecondDescription) continue;
        if (j == kUnmatched) {
            here.minUnmatchedDistance = std::min(here.minUnmatchedDistance, here.contacts_W[i].distance);
            continue;
        }
        here.contactOf[static_cast<std::size_t>(j)] = static_cast<int>(i);
        here.tracked_O.push_back(here.contacts_O[i]);
        here.trackedIndex.push_back(i);
        states.push_back(command.mode[static_cast<std::size_t>(j)].state);
    }
    for (std::size_t j = 0; j < command.mode.size(); ++j) {
        if (!match.present[j] && isContacting(command.mode[j].state)) here.lostContacting = true;
    }
    here.trackedMode = ContactMode(std::move(states));
    return here;
}

ForwardIntegrator::Candidate ForwardIntegrator::evaluate(const Pose2& X_WO, const PoseContacts& from,
                                                         const MoveCommand& command) const {
    const double window = parameters_.backoffWindow;
    const double matchDistance = parameters_.contactMatchDistance * l_;
    Candidate candidate;
    candidate.pose = X_WO;
    const std::vector<Contact> contacts_W = detector_.contacts(X_WO);
    const CommandMatch match = matchToCommand(contacts_W, command, detector_);
    for (std::size_t i = 0; i < contacts_W.size(); ++i) {
        const Contact& contact_W = contacts_W[i];
        const int j = match.entryOf[i];
        if (j == kSecondDescription) continue;
        if (j == kUnmatched) {
            candidate.minUnmatchedDistance = std::min(candidate.minUnmatchedDistance, contact_W.distance);
            continue;
        }
        const auto entry = static_cast<std::size_t>(j);
        const ContactState state = command.mode[entry].state;
        const int previous = from.contactOf[entry];
        double lower = -window;
        double upper = kInfinity;
        if (previous >= 0) {
            const auto k = static_cast<std::size_t>(previous);
            // The same features must describe the same contact: its point is fixed in the object
            // frame (object vertex) or in the world (environment vertex), its normal in the other.
            const Contact contact_O = toObjectFrame(contact_W, X_WO);
            const bool sameInObject =
                (contact_O.point - from.contacts_O[k].point).norm() <= matchDistance &&
                contact_W.normal.dot(from.contacts_W[k].normal) >= parameters_.contactMatchNormalDot;
            const bool sameInWorld =
                (contact_W.point - from.contacts_W[k].point).norm() <= matchDistance &&
                contact_O.normal.dot(from.contacts_O[k].normal) >= parameters_.contactMatchNormalDot;
            if (!sameInObject && !sameInWorld) {
                candidate.vanished = candidate.vanished || isContacting(state);
                continue;
            }
            lower = std::min(lower, from.contacts_W[k].distance);
            if (isContacting(state)) upper = forceGap_;
        }
        candidate.driftExcess =
            std::max({candidate.driftExcess, lower - contact_W.distance, contact_W.distance - upper});
    }
    for (std::size_t j = 0; j < command.mode.size(); ++j) {
        if (!match.present[j] && isContacting(command.mode[j].state)) candidate.vanished = true;
    }
    // A contact that carries force in this step stays touching and slides only as its state says,
    // along the exact motion: the pair that holds its entry at the first pose, followed to this one
    // (whichever description holds the entry here).
    for (std::size_t j = 0; j < command.mode.size(); ++j) {
        const ContactState state = command.mode[j].state;
        if (from.contactOf[j] < 0 || !isContacting(state)) continue;
        const Contact& held = from.contacts_W[static_cast<std::size_t>(from.contactOf[j])];
        if (held.distance > forceGap_) continue;  // not touching: it carries nothing
        candidate.driftExcess =
            std::max({candidate.driftExcess, detector_.followPair(held.feature, X_WO).distance - forceGap_,
                      slipExcess(state, detector_.pairSlip(held.feature, from.pose, X_WO), slipLimit_)});
    }
    candidate.penetrating = candidate.minUnmatchedDistance < -window ||
                            detector_.penetrationDepth(X_WO) > detector_.parameters().maxPenetration;
    return candidate;
}

std::optional<IntegrationStop> ForwardIntegrator::fingerStop(const Pose2& X_WO, const FingerContacts& fingers_O) const {
    for (std::size_t i = 0; i < fingers_O.size(); ++i) {
        if (!fingers_O[i]) continue;
        const Vector2 p_W = X_WO.transformPoint(fingers_O[i]->point);
        if (detector_.fingerClearance(p_W, fingerRadius_) < -parameters_.fingerTolerance) {
            return IntegrationStop::kFingerCollision;
        }
        if (!fingerWorkspaces_.empty() && !fingerWorkspaces_[i].contains(p_W)) return IntegrationStop::kLeftWorkspace;
    }
    return std::nullopt;
}

IntegrationState ForwardIntegrator::moveState(const PoseContacts& here, const FingerContacts& fingers_O,
                                              const ModeQpResult& qp) const {
    // A tracked contact is labelled with its commanded state, which evaluate() has held it to along
    // the exact motion, unless it is not touching: then it carries nothing and separates. Contacts
    // the command does not track carry nothing either.
    IntegrationState state;
    state.pose = here.pose;
    state.contacts_W = here.contacts_W;
    std::vector<ContactState> labels(here.contacts_W.size(), ContactState::kSeparate);
    state.environmentForces.assign(here.contacts_W.size(), Vector2::Zero());
    for (std::size_t t = 0; t < here.trackedIndex.size(); ++t) {
        const std::size_t i = here.trackedIndex[t];
        if (here.contacts_W[i].distance <= forceGap_) labels[i] = here.trackedMode[t];
        state.environmentForces[i] = qp.environmentForces[t];
    }
    state.mode = ContactMode(std::move(labels));
    state.fingerForces = perFinger(fingers_O, qp.fingerForces);
    return state;
}

std::optional<IntegrationState> ForwardIntegrator::restState(ManipulationData& data, const Pose2& X_WO,
                                                             const FingerContacts& fingers_O) const {
    IntegrationState state;
    state.pose = X_WO;
    state.contacts_W = detector_.contacts(X_WO);
    ModeQpResult forces =
        data.modeQp().staticEquilibrium(X_WO, toObjectFrame(state.contacts_W, X_WO), placedContacts(fingers_O));
    if (!forces.feasible()) return std::nullopt;
    state.mode = std::move(forces.achievedMode);
    state.fingerForces = perFinger(fingers_O, forces.fingerForces);
    state.environmentForces = std::move(forces.environmentForces);
    return state;
}

IntegrationState ForwardIntegrator::unsupportedState(const Pose2& X_WO, const FingerContacts& fingers_O) const {
    // Nothing holds the object here (only possible at a start that is not at rest): the labels of
    // rest, and no forces.
    IntegrationState state;
    state.pose = X_WO;
    state.contacts_W = detector_.contacts(X_WO);
    std::vector<ContactState> labels;
    labels.reserve(state.contacts_W.size());
    for (const Contact& contact : state.contacts_W) {
        labels.push_back(contact.distance <= forceGap_ ? ContactState::kFixed : ContactState::kSeparate);
    }
    state.mode = ContactMode(std::move(labels));
    state.fingerForces = perFinger(fingers_O, std::vector<Vector2>(placedContacts(fingers_O).size(), Vector2::Zero()));
    state.environmentForces.assign(state.contacts_W.size(), Vector2::Zero());
    return state;
}

void ForwardIntegrator::endAtRest(ManipulationData& data, IntegrationResult& result, Pose2 X_WO,
                                  const FingerContacts& fingers_O) const {
    // An edge ends where the object rests: a node of the tree is where fingers may be relocated and
    // where a plan may end (plan rules 4 and 5). Walk back along the path to the last such pose.
    for (;;) {
        std::optional<IntegrationState> rest = restState(data, X_WO, fingers_O);
        if (rest || result.path.empty()) {
            result.path.push_back(rest ? std::move(*rest) : unsupportedState(X_WO, fingers_O));
            return;
        }
        X_WO = result.path.back().pose;
        result.path.pop_back();
    }
}

StepResult ForwardIntegrator::step(ManipulationData& data, const Pose2& pose, const FingerContacts& fingers_O,
                                   const MoveCommand& command) const {
    CMGP_THROW_UNLESS(fingerWorkspaces_.empty() || fingers_O.size() <= fingerWorkspaces_.size(),
                      "ForwardIntegrator: " << fingers_O.size() << " fingers but " << fingerWorkspaces_.size()
                                            << " finger workspaces");
    ModeQp& modeQp = data.modeQp();
    const std::vector<Contact> placed = placedContacts(fingers_O);
    StepResult out;
    out.next = pose;
    const PoseContacts here = analyse(pose, command);
    out.from.pose = pose;
    const auto hold = [&](IntegrationStop stop) {
        out.moved = false;
        out.stop = stop;
        return out;
    };
    const double window = parameters_.backoffWindow;
    if (here.lostContacting) return hold(IntegrationStop::kContactLost);
    // A contact outside the mode within the back-off window: the motion has made a new contact.
    if (here.minUnmatchedDistance <= window) return hold(IntegrationStop::kNewContact);

    const Twist2 V_full = desired(pose, command);
    const double distance = weightedNorm(V_full);
    if (distance <= parameters_.reachedTolerance * l_) return hold(IntegrationStop::kReachedTarget);
    const Twist2 V_desired = limitL1(pose, V_full * std::min(1.0, h_ / distance));

    ModeQpResult qp = modeQp.closestFeasibleVelocity(pose, here.tracked_O, here.trackedMode, placed, V_desired);
    if (!qp.feasible()) return hold(IntegrationStop::kNoFeasibleMotion);
    // The projection's fixed point: no motion, or none toward the target (depth terms only).
    const double speed = weightedNorm(qp.V_O);
    const double desiredSpeed = weightedNorm(V_desired);
    if (speed <= parameters_.fixedPointRatio * desiredSpeed ||
        weightedDot(qp.V_O, V_desired) <= parameters_.fixedPointRatio * speed * desiredSpeed) {
        return hold(IntegrationStop::kFixedPoint);
    }
    // Near a fixed point (or for a target far off the manifold) the projection of the clipped v_d is
    // much shorter than h and the iteration would creep. The projection is positively homogeneous
    // in v_d (up to the depth terms), so ask again with v_d lengthened until its projection is
    // about h long, never beyond the full displacement to the target (the linearised optimum).
    Twist2 V_query = V_desired;
    if (speed < kShortStepFraction * h_) {
        const double factor = std::min(distance / desiredSpeed, h_ / speed);
        if (factor > 1.0 / kShortStepFraction) {
            ModeQpResult longer =
                modeQp.closestFeasibleVelocity(pose, here.tracked_O, here.trackedMode, placed, factor * V_desired);
            if (longer.feasible() && weightedDot(longer.V_O, V_desired) > 0.0) {
                qp = std::move(longer);
                V_query = factor * V_desired;
            }
        }
    }
    out.V_desired = V_query;
    const Twist2 xi = limitL1(pose, qp.V_O);
    Candidate candidate = evaluate(advance(pose, xi), here, command);

    // Shorten to the longest step along which the maintained contacts keep their mode: the step
    // ends at the event (a vertex running off the end of its edge, a sticking contact about to
    // slip), or before the curvature drift of a long step grows too large (a contact sliding about
    // a centre of rotation below the surface dips into it by ~s^2 h^2 / 2R). Folding that residual
    // into the depth terms would end the step on the surface but give the contact a first-order
    // separating velocity: the motion would no longer be the mode's.
    double s = 1.0;
    int halvings = 0;
    for (; candidate.maintainedViolated() && halvings < kMaxHalvings; ++halvings) {
        s *= 0.5;
        candidate = evaluate(advance(pose, s * xi), here, command);
    }
    if (candidate.maintainedViolated()) return hold(IntegrationStop::kContactLost);
    if (halvings >= kEventHalvings) {
        double hi = 2.0 * s;
        for (int iteration = 0; iteration < kEventBisections; ++iteration) {
            const double mid = 0.5 * (s + hi);
            Candidate trial = evaluate(advance(pose, mid * xi), here, command);
            if (trial.maintainedViolated()) {
                hi = mid;
            } else {
                s = mid;
                candidate = std::move(trial);
            }
        }
    }

    // Back off onto the boundary of a new contact: bisection on s until its distance is in [-window, 0].
    if (candidate.penetrating) {
        double lo = 0.0;
        double hi = s;
        bool landed = false;
        Candidate atLo;
        for (int iteration = 0; iteration < kMaxBackoffIterations && !landed; ++iteration) {
            const double mid = 0.5 * (lo + hi);
            Candidate trial = evaluate(advance(pose, mid * xi), here, command);
            if (trial.maintainedViolated() || trial.penetrating) {
                hi = mid;
            } else if (trial.minUnmatchedDistance <= 0.0) {
                s = mid;
                candidate = std::move(trial);
                landed = true;
            } else {
                lo = mid;
                atLo = std::move(trial);
            }
        }
        if (!landed) {
            // Within 2^-40 of the boundary from outside: touching to round-off.
            if (lo == 0.0) return hold(IntegrationStop::kNewContact);
            s = lo;
            candidate = std::move(atLo);
        }
    }
    if (const std::optional<IntegrationStop> stop = fingerStop(candidate.pose, fingers_O)) return hold(*stop);

    out.moved = true;
    out.landedOnContact = candidate.minUnmatchedDistance <= window;
    out.next = candidate.pose;
    out.V_O = s * xi;
    out.from = moveState(here, fingers_O, qp);
    return out;
}

IntegrationResult ForwardIntegrator::integrate(ManipulationData& data, const Pose2& start,
                                               const FingerContacts& fingers_O, const MoveCommand& command,
                                               std::size_t maxSteps, const std::function<bool()>& terminate,
                                               const EdgeStops& stops) const {
    IntegrationResult result;
    result.command = command;
    const double distance = weightedNorm(desired(start, command));
    const std::size_t budget =
        maxSteps > 0 ? maxSteps : static_cast<std::size_t>(std::ceil(kBudgetPerStep * distance / h_)) + kBudgetSlack;
    Pose2 X = start;
    Twist2 previous = Twist2::Zero();
    bool havePrevious = false;
    for (;;) {
        if (terminate && terminate()) {
            result.stop = IntegrationStop::kTerminated;
            break;
        }
        if (result.path.size() >= budget) {
            result.stop = IntegrationStop::kStepLimit;
            break;
        }
        StepResult next = step(data, X, fingers_O, command);
        if (!next.moved) {
            result.stop = next.stop;
            if (next.stop == IntegrationStop::kNoFeasibleMotion && !result.path.empty()) {
                // Equilibrium is lost here: end at the last pose that could still be held instead.
                X = result.path.back().pose;
                result.path.pop_back();
            }
            break;
        }
        // Successive steps that oppose each other straddle the optimum: stop before this one.
        if (havePrevious && weightedDot(next.V_O, previous) < 0.0) {
            result.stop = IntegrationStop::kChattering;
            break;
        }
        result.path.push_back(std::move(next.from));
        X = next.next;
        previous = next.V_O;
        havePrevious = true;
        if (stops.goal && stops.goal(X)) {
            result.stop = IntegrationStop::kEnteredGoal;
            break;
        }
    }
    endAtRest(data, result, X, fingers_O);
    return result;
}

IntegrationResult ForwardIntegrator::replay(ManipulationData& data, const Pose2& start,
                                            const FingerContacts& fingers_O, const MoveCommand& command,
                                            std::size_t steps) const {
    IntegrationResult result;
    result.command = command;
    result.stop = IntegrationStop::kStepLimit;
    Pose2 X = start;
    while (result.path.size() < steps) {
        StepResult next = step(data, X, fingers_O, command);
        if (!next.moved) {
            result.stop = next.stop;
            break;
        }
        result.path.push_back(std::move(next.from));
        X = next.next;
    }
    std::optional<IntegrationState> rest = restState(data, X, fingers_O);
    result.path.push_back(rest ? std::move(*rest) : unsupportedState(X, fingers_O));
    return result;
}

IntegrationResult ForwardIntegrator::integrate(ManipulationData& data, const Pose2& start, const ContactMode& mode,
                                               const FingerContacts& fingers_O, const Pose2& target,
                                               std::size_t maxSteps, const std::function<bool()>& terminate,
                                               const EdgeStops& stops) const {
    IntegrationResult result =
        integrate(data, start, fingers_O, moveCommand(start, mode, target), maxSteps, terminate, stops);
    const bool stuck = result.steps() == 0 &&
                       (result.stop == IntegrationStop::kFixedPoint || result.stop == IntegrationStop::kNoFeasibleMotion);
    // Blocked the short way round: try turning the other way (skipped for a negligible turn).
    if (stuck && std::abs(wrapAngle(target.theta - start.theta)) > parameters_.reachedTolerance) {
        IntegrationResult other =
            integrate(data, start, fingers_O, moveCommand(start, mode, target, true), maxSteps, terminate, stops);
        if (other.steps() > 0) return other;
    }
    return result;
}

}  // namespace cmgp
