#include "cmgp/planners/ModeGuidedExtension.h"

#include <algorithm>
#include <cmath>

#include "cmgp/common/ScopedTimer.h"
#include "cmgp/common/Types.h"
#include "cmgp/mechanics/StabilityMargin.h"

namespace cmgp {

namespace {

// Without a finger force limit the stability margin's generators get this many times the weight.
constexpr double kUnlimitedForceFactor = 10.0;

/// |V|_W with W = diag(1, 1, l^2) (the mode QP's and the integrator's metric).
double weightedNorm(const Twist2& V, double l) { return std::hypot(V.x(), V.y(), l * V.z()); }

double weightedDot(const Twist2& a, const Twist2& b, double l) {
    return a.x() * b.x() + a.y() * b.y() + l * l * a.z() * b.z();
}

}  // namespace

void ExtensionStatistics::reset() {
    integrations = 0;
    integrationSteps = 0;
    relocations = 0;
    integrationSeconds = 0.0;
    relocationSeconds = 0.0;
}

ModeGuidedExtension::ModeGuidedExtension(const ompl::base::SpaceInformation* si)
    : si_(si), space_(ManipulationStateSpace::of(*si, "ModeGuidedExtension")), data_(space_->model().createData()) {
    candidate_ = si_->allocState();
}

ModeGuidedExtension::~ModeGuidedExtension() { si_->freeState(candidate_); }

ExtensionSource ModeGuidedExtension::source(const ompl::base::State* state,
                                            const std::vector<Contact>& contacts_W) const {
    ExtensionSource source;
    source.state = state;
    source.pose = ManipulationStateSpace::pose(state);
    source.environment_O = toObjectFrame(contacts_W, source.pose);
    return source;
}

std::vector<Twist2> ModeGuidedExtension::progressDirections(const ExtensionSource& source, const ContactMode& mode,
                                                            const Pose2& target) {
    // The desired displacement as the integrator commands it (turning the short way, or the long
    // way round when that is blocked), in scaled coordinates u = (v_x, v_y, l omega).
    const ManipulationModel& model = space_->model();
    const double l = model.mechanics().characteristicLength;
    const ForwardIntegratorParameters& integrator = model.parameters().integrator;
    const Pose2& X = source.pose;
    const Vector2 d = X.inverseRotateVector(target.translation - X.translation);
    const double turn = wrapAngle(target.theta - X.theta);
    std::vector<Twist2> candidates{Twist2(d.x(), d.y(), turn)};
    if (std::abs(turn) > integrator.reachedTolerance) {
        candidates.emplace_back(d.x(), d.y(), turn + (turn > 0.0 ? -2.0 * kPi : 2.0 * kPi));
    }
    std::vector<Twist2> directions;
    if (mode.empty()) {
        for (const Twist2& V : candidates) {
            if (weightedNorm(V, l) > 0.0) directions.push_back(V);
        }
        return directions;
    }
    // The mode's velocity cone: contacting rows a.u = 0, separating a.u >= 0, fixed b.u = 0,
    // sliding +-b.u >= 0 (closed: the QP's strict margins only shrink it), over the touching contacts
    // (a gap does not constrain the motion at first order). The projection P of u_d onto a closed
    // convex cone C satisfies u.u_d <= u.P for every u in C, so P = 0 means that no twist of the
    // mode, whatever forces the fingers add, makes progress toward the target.
    const std::vector<Contact>& environment_O = source.environment_O;
    const double forceGap = model.mechanics().forceGap;
    const auto touching = [&](std::size_t k) { return environment_O[k].distance <= forceGap; };
    int equalities = 0;
    int inequalities = 0;
    for (std::size_t k = 0; k < environment_O.size(); ++k) {
        if (!touching(k)) continue;
        const ContactState state = mode[k];
        if (state == ContactState::kSeparate) {
            ++inequalities;
        } else {
            ++equalities;
            ++(state == ContactState::kFixed ? equalities : inequalities);
        }
    }
    QpProblem& qp = kinematicQp_;
    qp.H = MatrixX::Identity(3, 3);
    qp.A_E.resize(equalities, 3);
    qp.b_E = VectorX::Zero(equalities);
    qp.A_I.resize(inequalities, 3);
    qp.b_I = VectorX::Zero(inequalities);
    int e = 0;
    int i = 0;
    for (std::size_t k = 0; k < environment_O.size(); ++k) {
        if (!touching(k)) continue;
        Vector3 a = normalRow(environment_O[k]);
        Vector3 b = tangentRow(environment_O[k]);
        a.z() /= l;
        b.z() /= l;
        switch (mode[k]) {
            case ContactState::kSeparate:
                qp.A_I.row(i++) = a.transpose();
                break;
            case ContactState::kFixed:
                qp.A_E.row(e++) = a.transpose();
                qp.A_E.row(e++) = b.transpose();
                break;
            case ContactState::kRightSlide:
                qp.A_E.row(e++) = a.transpose();
                qp.A_I.row(i++) = b.transpose();
                break;
            case ContactState::kLeftSlide:
                qp.A_E.row(e++) = a.transpose();
                qp.A_I.row(i++) = -b.transpose();
                break;
        }
    }
    for (const Twist2& V : candidates) {
        const Vector3 u_d(V.x(), V.y(), l * V.z());
        if (u_d.norm() == 0.0) continue;
        qp.g = -u_d;
        const QpResult& result = kinematicSolver_.solve(qp);
        if (result.optimal() && result.x.norm() > integrator.fixedPointRatio * u_d.norm()) directions.push_back(V);
    }
    return directions;
}

IntegrationResult ModeGuidedExtension::extendHeld(const ExtensionSource& source, const ContactMode& mode,
                                                  const Pose2& target, const std::function<bool()>& terminate) {
    const FingerContacts fingers = space_->fingerContacts(source.state);
    const std::vector<Contact> fingers_O = placedContacts(fingers);
    if (fingers_O.empty() || !passesStabilityFilter(source, mode, fingers_O)) return {};
    return integrateToward(source, mode, target, fingers, terminate);
}

bool ModeGuidedExtension::extendRelocated(const ExtensionSource& source, const ContactMode& mode,
                                          const Pose2& target, const std::vector<Twist2>& directions,
                                          bool allowKeepAll, ompl::RNG& rng,
                                          const std::function<bool(const ExtensionEdge&)>& accept,
                                          const std::function<bool()>& terminate) {
    // A grasp chosen among several is the one whose motion ends nearest the target (|dp| + l |dtheta|):
    // the motion still ahead of the object decides, not the first placement that works.
    struct Grasp {
        double distance;
        FingerCoordinates fingers;
        bool relocated;
        IntegrationResult motion;
    };
    const double l = space_->model().mechanics().characteristicLength;
    const unsigned int n = space_->fingerCount();
    const int allSubsets = (1 << n) - 1;
    const auto offer = [&](bool relocated, IntegrationResult motion) {
        ExtensionEdge edge;
        edge.relocated = relocated;
        edge.fingers = candidate_;
        edge.motion = std::move(motion);
        return accept(edge);
    };
    std::vector<Grasp> grasps;
    for (unsigned int attempt = 0; attempt < settings_.relocationAttempts && !terminate(); ++attempt) {
        // A random subset of fingers to relocate (non-empty unless keeping all is allowed).
        const int subset = rng.uniformInt(allowKeepAll ? 0 : 1, allSubsets);
        si_->copyState(candidate_, source.state);
        if (!relocateFingers(source.pose, source.environment_O, subset, candidate_, rng)) continue;
        const FingerContacts fingers = space_->fingerContacts(candidate_);
        const std::vector<Contact> fingers_O = placedContacts(fingers);
        if (fingers_O.empty()) continue;
        // One mode QP (the integration's first step) rejects placements that cannot move the
        // object before anything is integrated: most random placements cannot.
        {
            ScopedTimer timer(statistics_.relocationSeconds);
            if (!fingersCanMove(source, mode, candidate_, fingers_O, directions)) continue;
        }
        if (!passesStabilityFilter(source, mode, fingers_O)) continue;
        if (subset != 0) ++statistics_.relocations;
        IntegrationResult motion = integrateToward(source, mode, target, fingers, terminate);
        if (motion.steps() == 0) continue;
        if (settings_.graspCandidates <= 1) {
            if (offer(subset != 0, std::move(motion))) return true;
            continue;
        }
        const double distance = weightedDistance(motion.path.back().pose, target, l);
        grasps.push_back(Grasp{distance, space_->fingers(candidate_), subset != 0, std::move(motion)});
        if (grasps.size() >= settings_.graspCandidates) break;
    }
    std::stable_sort(grasps.begin(), grasps.end(),
                     [](const Grasp& a, const Grasp& b) { return a.distance < b.distance; });
    for (Grasp& grasp : grasps) {
        ManipulationStateSpace::setFingers(candidate_, grasp.fingers);
        if (offer(grasp.relocated, std::move(grasp.motion))) return true;
    }
    return false;
}

bool ModeGuidedExtension::relocateFingers(const Pose2& pose, const std::vector<Contact>& environment_O, int subset,
                                          ompl::base::State* fingers, ompl::RNG& rng) {
    ScopedTimer timer(statistics_.relocationSeconds);
    const ManipulationModel& model = space_->model();
    const unsigned int n = space_->fingerCount();
    if (subset != 0) {
        std::vector<Contact> kept;
        for (unsigned int i = 0; i < n; ++i) {
            const std::optional<double> s = ManipulationStateSpace::fingerCoordinate(fingers, i);
            if ((subset & (1 << i)) == 0 && s) kept.push_back(model.fingerContact(*s));
        }
        if (!data_.modeQp().staticEquilibrium(pose, environment_O, kept).feasible()) return false;
    }
    const PerimeterStateSpace& perimeter = space_->perimeterSpace();
    for (unsigned int i = 0; i < n; ++i) {
        if ((subset & (1 << i)) == 0) continue;
        bool placed = false;
        for (int draw = 0; draw < kPlacementDraws && !placed; ++draw) {
            const double s = perimeter.allowedArcCoordinate(rng.uniformReal(0.0, perimeter.allowedLength()));
            if (model.fingerPlacementValid(i, s, pose)) {
                ManipulationStateSpace::setFinger(fingers, i, s);
                placed = true;
            }
        }
        if (!placed) return false;
    }
    return true;
}

IntegrationResult ModeGuidedExtension::integrate(const Pose2& pose, const MoveCommand& command,
                                                 const ompl::base::State* fingers, std::size_t maxSteps,
                                                 const std::function<bool()>& terminate) {
    ScopedTimer timer(statistics_.integrationSeconds);
    ++statistics_.integrations;
    IntegrationResult result = space_->model().integrator().integrate(
        data_, pose, space_->fingerContacts(fingers), command, maxSteps, terminate, EdgeStops{goal_});
    statistics_.integrationSteps += result.steps();
    return result;
}

IntegrationResult ModeGuidedExtension::integrateToward(const ExtensionSource& source, const ContactMode& mode,
                                                       const Pose2& target, const FingerContacts& fingers,
                                                       const std::function<bool()>& terminate) {
    ScopedTimer timer(statistics_.integrationSeconds);
    ++statistics_.integrations;
    // An edge that passes through the goal region ends there (the authors' waypoint nodes get the
    // goal test along every edge too); one that would take finger i out of workspace i ends before
    // (the integrator's own stop).
    IntegrationResult result = space_->model().integrator().integrate(data_, source.pose, mode, fingers, target, 0,
                                                                      terminate, EdgeStops{goal_});
    statistics_.integrationSteps += result.steps();
    return result;
}

bool ModeGuidedExtension::fingersCanMove(const ExtensionSource& source, const ContactMode& mode,
                                         const ompl::base::State* fingers, const std::vector<Contact>& fingers_O,
                                         const std::vector<Twist2>& directions) {
    const ManipulationModel& model = space_->model();
    const double l = model.mechanics().characteristicLength;
    const ForwardIntegratorParameters& integrator = model.parameters().integrator;
    const double h = integrator.stepLength * l;
    for (const Twist2& direction : directions) {
        const double norm = weightedNorm(direction, l);
        const Twist2 V_d = norm > h ? Twist2(direction * (h / norm)) : direction;
        const ModeQpResult result =
            data_.modeQp().closestFeasibleVelocity(source.pose, source.environment_O, mode, fingers_O, V_d);
        if (!result.feasible()) continue;
        const double moved = weightedNorm(result.V_O, l);
        const double wanted = weightedNorm(V_d, l);
        if (moved <= integrator.fixedPointRatio * wanted ||
            weightedDot(result.V_O, V_d, l) <= integrator.fixedPointRatio * moved * wanted) {
            continue;
        }
        // The integrator holds a step that would push a finger disk into the environment.
        const Pose2 next = exponential(source.pose, result.V_O);
        bool clear = true;
        for (unsigned int i = 0; i < space_->fingerCount() && clear; ++i) {
            const std::optional<double> s = ManipulationStateSpace::fingerCoordinate(fingers, i);
            clear = !s || model.fingerPlacementValid(i, *s, next);
        }
        if (clear) return true;
    }
    return false;
}

bool ModeGuidedExtension::passesStabilityFilter(const ExtensionSource& source, const ContactMode& mode,
                                                const std::vector<Contact>& fingers_O) const {
    if (settings_.stabilityMarginThreshold < 0.0) return true;
    const MechanicsModel& mechanics = space_->model().mechanics();
    StabilityMarginInput input;
    input.environment_O = source.environment_O;
    input.environmentMode = mode;
    input.fingers_O = fingers_O;
    input.muEnvironment = mechanics.muEnvironment;
    input.muManipulator = mechanics.muManipulator;
    input.maxForce = mechanics.fingerMaxNormalForce.value_or(kUnlimitedForceFactor * mechanics.forceScale);
    if (mechanics.worldType == WorldType::kVertical) {
        const Vector2 f_O = source.pose.inverseRotateVector(mechanics.gravityForce_W);
        input.externalWrench_O << f_O, cross2(mechanics.centerOfMass_O, f_O);
    }
    input.characteristicLength = mechanics.characteristicLength;
    return geometricStabilityMargin(input) >= settings_.stabilityMarginThreshold;
}

}  // namespace cmgp
