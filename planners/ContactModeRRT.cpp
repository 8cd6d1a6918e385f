#include "cmgp/planners/ContactModeRRT.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "cmgp/common/Exception.h"
#include "cmgp/mechanics/StabilityMargin.h"
#include "cmgp/planners/CheckedParam.h"
#include "cmgp/planners/PathStatistics.h"
#include "cmgp/spaces/ManipulationGoal.h"

namespace cmgp {

namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

constexpr double kPi = 3.14159265358979323846;
// Draws of a collision-free outline point for one relocated finger before the attempt fails.
constexpr int kPlacementDraws = 20;
// Without a finger force limit the stability margin's generators get this many times the weight.
constexpr double kUnlimitedForceFactor = 10.0;

// Adds the wall time since construction to an atomic accumulator [s].
class ScopedTimer {
public:
    explicit ScopedTimer(std::atomic<double>& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
    ~ScopedTimer() {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        double current = total_.load();
        while (!total_.compare_exchange_weak(current, current + elapsed)) {
        }
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    std::atomic<double>& total_;
    std::chrono::steady_clock::time_point start_;
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The entry of ContactModeRRT::parameterRanges() named `name` (every setter's own).
const ContactModeRRT::ParameterRange& parameterRange(const std::string& name) {
    for (const ContactModeRRT::ParameterRange& parameter : ContactModeRRT::parameterRanges()) {
        if (name == parameter.name) return parameter;
    }
    throw Exception("ContactModeRRT has no parameter \"" + name + "\"");
}

// Throws "<name>: must be in <range>, got <value>" unless the parameter's range holds `value`.
void requireInRange(const std::string& name, double value) {
    const NumericRange& range = parameterRange(name).range;
    CMGP_THROW_UNLESS(range.contains(value), name << ": must be in " << range.text() << ", got " << value);
}

/// |V|_W with W = diag(1, 1, l^2) (the mode QP's and the integrator's metric).
double weightedNorm(const Twist2& V, double l) { return std::hypot(V.x(), V.y(), l * V.z()); }

double weightedDot(const Twist2& a, const Twist2& b, double l) {
    return a.x() * b.x() + a.y() * b.y() + l * l * a.z() * b.z();
}

}  // namespace

const std::vector<ContactModeRRT::ParameterRange>& ContactModeRRT::parameterRanges() {
    static const std::vector<ParameterRange> ranges = {
        {"goal_bias", {0.0, 1.0}, "0.:.05:1."},
        {"rotation_weight", {0.0, kInfinity, /*lowOpen=*/true}, "0.01:0.01:10."},
        {"relocation_attempts", {0.0, static_cast<double>(std::numeric_limits<unsigned int>::max())}, "0:1:100"},
        {"stability_margin_threshold", {-kInfinity, kInfinity}, "-1.:0.01:100."},
        {"duplicate_distance", {0.0, kInfinity}, "0.:0.0001:0.1"},
    };
    return ranges;
}

ContactModeRRT::ContactModeRRT(const ompl::control::SpaceInformationPtr& si, const std::string& name)
    : ompl::base::Planner(si, name) {
    specs_.approximateSolutions = true;
    specs_.directed = true;
    // Checked parameters: params().setParam() returns false with a warning for a rejected value.
    declareCheckedParam<double>(
        params(), "goal_bias", [this](double value) { setGoalBias(value); }, [this] { return getGoalBias(); },
        parameterRange("goal_bias").rangeSuggestion);
    declareCheckedParam<double>(
        params(), "rotation_weight", [this](double value) { setRotationWeight(value); },
        [this] { return getRotationWeight(); }, parameterRange("rotation_weight").rangeSuggestion);
    declareCheckedParam<unsigned int>(
        params(), "relocation_attempts", [this](unsigned int value) { setRelocationAttempts(value); },
        [this] { return getRelocationAttempts(); }, parameterRange("relocation_attempts").rangeSuggestion);
    declareCheckedParam<double>(
        params(), "stability_margin_threshold", [this](double value) { setStabilityMarginThreshold(value); },
        [this] { return getStabilityMarginThreshold(); }, parameterRange("stability_margin_threshold").rangeSuggestion);
    declareCheckedParam<double>(
        params(), "duplicate_distance", [this](double value) { setDuplicateDistance(value); },
        [this] { return getDuplicateDistance(); }, parameterRange("duplicate_distance").rangeSuggestion);
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("tree nodes INTEGER", [this] { return std::to_string(treeNodes_.load()); });
    addPlannerProgressProperty("relocations INTEGER", [this] { return std::to_string(relocations_.load()); });
    addPlannerProgressProperty("integration steps INTEGER",
                               [this] { return std::to_string(integrationSteps_.load()); });
}

ContactModeRRT::~ContactModeRRT() { freeMemory(); }

void ContactModeRRT::setGoalBias(double goalBias) {
    requireInRange("goal_bias", goalBias);
    goalBias_ = goalBias;
}

void ContactModeRRT::setRotationWeight(double rotationWeight) {
    requireInRange("rotation_weight", rotationWeight);
    rotationWeight_ = rotationWeight;
}

void ContactModeRRT::setRelocationAttempts(unsigned int attempts) {
    requireInRange("relocation_attempts", attempts);
    relocationAttempts_ = attempts;
}

void ContactModeRRT::setStabilityMarginThreshold(double threshold) {
    requireInRange("stability_margin_threshold", threshold);
    stabilityMarginThreshold_ = threshold;
}

void ContactModeRRT::setDuplicateDistance(double distance) {
    requireInRange("duplicate_distance", distance);
    duplicateDistance_ = distance;
}

void ContactModeRRT::setup() {
    ompl::base::Planner::setup();
    space_ = dynamic_cast<const ManipulationStateSpace*>(si_->getStateSpace().get());
    CMGP_THROW_UNLESS(space_ != nullptr, getName() << ": the state space must be a ManipulationStateSpace");
    const auto* siC = dynamic_cast<const ompl::control::SpaceInformation*>(si_.get());
    CMGP_THROW_UNLESS(siC != nullptr &&
                          dynamic_cast<const ContactModeControlSpace*>(siC->getControlSpace().get()) != nullptr,
                      getName() << ": needs a control::SpaceInformation with a ContactModeControlSpace");
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) {
        return weightedDistance(a->pose, b->pose, rotationWeight_);
    });
}

void ContactModeRRT::freeMemory() {
    const auto* siC = static_cast<const ompl::control::SpaceInformation*>(si_.get());
    for (Motion* motion : motions_) {
        if (motion->state != nullptr) si_->freeState(motion->state);
        if (motion->control != nullptr) siC->freeControl(motion->control);
        delete motion;
    }
    motions_.clear();
}

void ContactModeRRT::clear() {
    ompl::base::Planner::clear();
    freeMemory();
    if (nn_) nn_->clear();
    goalQueue_.clear();
    solution_ = nullptr;
    approximation_ = nullptr;
    approximationDistance_ = 0.0;
    treeNodes_ = 0;
    iterations_ = 0;
    relocations_ = 0;
    integrationSteps_ = 0;
    modeEnumerations_ = 0;
    integrations_ = 0;
    enumerationSeconds_ = 0.0;
    integrationSeconds_ = 0.0;
    relocationSeconds_ = 0.0;
    pathNodes_ = 0;
    pathContactModes_ = 0;
}

ContactModeRRT::Motion* ContactModeRRT::addMotion(Motion* parent, const ompl::base::State* state,
                                                  const ompl::control::Control* control, unsigned int steps) {
    const auto* siC = static_cast<const ompl::control::SpaceInformation*>(si_.get());
    auto* motion = new Motion();
    motion->state = si_->cloneState(state);
    if (control != nullptr) {
        motion->control = siC->allocControl();
        siC->copyControl(motion->control, control);
    }
    motion->steps = steps;
    motion->parent = parent;
    motion->pose = ManipulationStateSpace::pose(motion->state);
    motions_.push_back(motion);
    return motion;
}

bool ContactModeRRT::registerNode(Motion* motion) {
    nn_->add(motion);
    ++treeNodes_;
    double distance = 0.0;
    const bool satisfied = pdef_->getGoal()->isSatisfied(motion->state, &distance);
    if (approximation_ == nullptr || distance < approximationDistance_) {
        approximation_ = motion;
        approximationDistance_ = distance;
    }
    goalQueue_.emplace(distance, motion);
    if (satisfied) solution_ = motion;
    return satisfied;
}

const std::vector<EnumeratedMode>& ContactModeRRT::modesOf(Motion* node) {
    if (!node->modes) {
        ScopedTimer timer(enumerationSeconds_);
        ++modeEnumerations_;
        const ManipulationModel& model = space_->model();
        node->contacts_W = model.contacts(node->pose);
        node->modes = model.modes(*node->contacts_W, node->pose);
    }
    return *node->modes;
}

bool ContactModeRRT::isDuplicate(const Pose2& pose, const ompl::base::State* state) const {
    Motion query;
    query.pose = pose;
    std::vector<Motion*> neighbours;
    nn_->nearestR(&query, duplicateDistance_ * space_->model().mechanics().characteristicLength, neighbours);
    const ompl::base::StateSpace& fingers = space_->perimeterSpace();
    const auto* candidate = state->as<ManipulationStateSpace::StateType>()->fingers();
    return std::any_of(neighbours.begin(), neighbours.end(), [&](const Motion* m) {
        return fingers.equalStates(m->state->as<ManipulationStateSpace::StateType>()->fingers(), candidate);
    });
}

Pose2 ContactModeRRT::sampleTargetPose() {
    const auto& bounds = space_->model().problem().bounds;
    return Pose2(rng_.uniformReal(bounds[0].first, bounds[0].second),
                 rng_.uniformReal(bounds[1].first, bounds[1].second),
                 rng_.uniformReal(bounds[2].first, bounds[2].second));
}

Pose2 ContactModeRRT::goalTargetFor(const Motion& node) const {
    const auto* goal = dynamic_cast<const ManipulationGoal*>(pdef_->getGoal().get());
    if (goal == nullptr) {
        // Another sampleable goal: aim at one of its samples.
        const auto* sampleable = dynamic_cast<const ompl::base::GoalSampleableRegion*>(pdef_->getGoal().get());
        ompl::base::State* sample = si_->allocState();
        sampleable->sampleGoal(sample);
        const Pose2 target = ManipulationStateSpace::pose(sample);
        si_->freeState(sample);
        return target;
    }
    const GoalRegion& region = goal->region();
    Pose2 target = region.pose;
    if (!region.tolerance[0]) target.translation.x() = node.pose.x();
    if (!region.tolerance[1]) target.translation.y() = node.pose.y();
    if (!region.tolerance[2]) target.theta = node.pose.theta;
    return target;
}

void ContactModeRRT::iterate(const ompl::base::PlannerTerminationCondition& ptc) {
    ++iterations_;
    const auto* sampleable = dynamic_cast<const ompl::base::GoalSampleableRegion*>(pdef_->getGoal().get());
    const bool goalDraw = sampleable != nullptr && sampleable->canSample() && !goalQueue_.empty() &&
                          rng_.uniform01() < goalBias_;
    if (goalDraw) {
        // Greedy goal expansion (as in the authors' code): grow the node nearest the goal that has
        // not been grown toward it yet; each node at most once, so goal draws never repeat work.
        Motion* node = goalQueue_.begin()->second;
        goalQueue_.erase(goalQueue_.begin());
        node->goalExpanded = true;
        growNode(node, goalTargetFor(*node), false, ptc);
        return;
    }
    Motion query;
    query.pose = sampleTargetPose();
    growNode(nn_->nearest(&query), query.pose, false, ptc);
}

bool ContactModeRRT::passesStabilityFilter(const Motion& node, const ContactMode& mode,
                                           const std::vector<Contact>& fingers_O) {
    if (stabilityMarginThreshold_ < 0.0) return true;
    const ManipulationModel& model = space_->model();
    const MechanicsModel& mechanics = model.mechanics();
    StabilityMarginInput input;
    input.environment_O = toObjectFrame(*node.contacts_W, node.pose);
    input.environmentMode = mode;
    input.fingers_O = fingers_O;
    input.muEnvironment = mechanics.muEnvironment;
    input.muManipulator = mechanics.muManipulator;
    input.maxForce = mechanics.fingerMaxNormalForce.value_or(kUnlimitedForceFactor * mechanics.forceScale);
    if (mechanics.worldType == WorldType::kVertical) {
        const Vector2 f_O = node.pose.inverseRotateVector(mechanics.gravityForce_W);
        input.externalWrench_O << f_O, cross2(mechanics.centerOfMass_O, f_O);
    }
    input.characteristicLength = mechanics.characteristicLength;
    return geometricStabilityMargin(input) >= stabilityMarginThreshold_;
}

IntegrationResult ContactModeRRT::integrate(const Pose2& start, const ContactMode& mode,
                                            const ompl::base::State* fingers, const std::vector<Contact>& fingers_O,
                                            const Pose2& target, const ompl::base::PlannerTerminationCondition& ptc) {
    ScopedTimer timer(integrationSeconds_);
    ++integrations_;
    // An edge that passes through the goal region ends there (the authors' waypoint nodes get the
    // goal test along every edge too); one that would take a finger out of its workspace ends before.
    EdgeStops stops;
    stops.admissible = space_->fingersInWorkspaces(fingers);
    if (const auto* goal = dynamic_cast<const ManipulationGoal*>(pdef_->getGoal().get())) {
        stops.goal = [goal](const Pose2& X_WO) { return goal->region().contains(X_WO); };
    }
    IntegrationResult result = space_->model().leaseIntegrator()->integrate(
        start, mode, fingers_O, target, 0, [&ptc] { return ptc.eval(); }, stops);
    integrationSteps_ += result.steps();
    return result;
}

ContactModePlannerStatistics ContactModeRRT::statistics() const {
    ContactModePlannerStatistics stats;
    stats.modeEnumerations = modeEnumerations_.load();
    stats.integrations = integrations_.load();
    stats.integrationSteps = integrationSteps_.load();
    stats.relocations = relocations_.load();
    stats.enumerationSeconds = enumerationSeconds_.load();
    stats.integrationSeconds = integrationSeconds_.load();
    stats.relocationSeconds = relocationSeconds_.load();
    return stats;
}

ContactModeRRT::Motion* ContactModeRRT::tryMove(Motion* node, Motion* moveParent, const ContactMode& mode,
                                                const std::vector<Contact>& fingers_O, const Pose2& target,
                                                const ompl::base::PlannerTerminationCondition& ptc) {
    IntegrationResult result = integrate(node->pose, mode, moveParent->state, fingers_O, target, ptc);
    if (result.steps() == 0) return nullptr;
    ompl::base::State* state = si_->cloneState(moveParent->state);
    ManipulationStateSpace::setPose(state, result.path.back().pose);
    Motion* added = nullptr;
    if (!isDuplicate(ManipulationStateSpace::pose(state), state)) added = addMoveEdge(moveParent, state, result);
    si_->freeState(state);
    return added;
}

ContactModeRRT::Motion* ContactModeRRT::addMoveEdge(Motion* parent, const ompl::base::State* reached,
                                                    const IntegrationResult& result) {
    const auto* siC = static_cast<const ompl::control::SpaceInformation*>(si_.get());
    ompl::control::Control* control = siC->allocControl();
    auto* move = control->as<ControlType>();
    move->kind = Kind::kMove;
    move->move = result.command;
    const std::size_t steps = result.steps();
    Motion* added = addMotion(parent, reached, control, static_cast<unsigned int>(steps));
    registerNode(added);
    siC->freeControl(control);
    return added;
}

bool ContactModeRRT::relocateFingers(const Motion& node, int subset, const std::vector<Contact>& environment_O,
                                     const std::vector<Contact>& kept, ompl::base::State* relocated) {
    ScopedTimer timer(relocationSeconds_);
    const ManipulationModel& model = space_->model();
    if (subset != 0 && !model.leaseIntegrator()->modeQp().staticEquilibrium(node.pose, environment_O, kept).feasible()) {
        return false;
    }
    const PerimeterStateSpace& perimeter = space_->perimeterSpace();
    for (unsigned int i = 0; i < space_->fingerCount(); ++i) {
        if ((subset & (1 << i)) == 0) continue;
        bool placed = false;
        for (int draw = 0; draw < kPlacementDraws && !placed; ++draw) {
            const double s = perimeter.allowedArcCoordinate(rng_.uniformReal(0.0, perimeter.allowedLength()));
            if (model.fingerPlacementValid(i, s, node.pose)) {
                ManipulationStateSpace::setFinger(relocated, i, s);
                placed = true;
            }
        }
        if (!placed) return false;
    }
    return true;
}

bool ContactModeRRT::tryRelocations(Motion* node, const EnumeratedMode& mode, const Pose2& target,
                                    const std::vector<Contact>& environment_O, const std::vector<Twist2>& directions,
                                    bool allowKeepAll, const ompl::base::PlannerTerminationCondition& ptc) {
    const ManipulationModel& model = space_->model();
    const unsigned int n = space_->fingerCount();
    const int allSubsets = (1 << n) - 1;
    ompl::base::State* relocated = si_->allocState();
    bool grown = false;
    for (unsigned int attempt = 0; attempt < relocationAttempts_ && !grown && !ptc; ++attempt) {
        // A random subset of fingers to relocate (non-empty unless keeping all is allowed).
        const int subset = rng_.uniformInt(allowKeepAll ? 0 : 1, allSubsets);
        si_->copyState(relocated, node->state);
        std::vector<Contact> kept;
        for (unsigned int i = 0; i < n; ++i) {
            const double s = ManipulationStateSpace::finger(node->state, i);
            if ((subset & (1 << i)) == 0 && PerimeterStateSpace::isOnObject(s)) kept.push_back(model.fingerContact(s));
        }
        if (!relocateFingers(*node, subset, environment_O, kept, relocated)) continue;
        const std::vector<Contact> fingers_O = space_->fingerContacts(relocated);
        if (fingers_O.empty()) continue;
        // One mode QP (the integration's first step) rejects placements that cannot move the
        // object before anything is integrated: most random placements cannot.
        {
            ScopedTimer timer(relocationSeconds_);
            if (!fingersCanMove(*node, environment_O, mode.mode, relocated, fingers_O, directions)) continue;
        }
        if (!passesStabilityFilter(*node, mode.mode, fingers_O)) continue;
        if (subset == 0) {
            grown = tryMove(node, node, mode.mode, fingers_O, target, ptc) != nullptr;
            continue;
        }
        ++relocations_;
        IntegrationResult result = integrate(node->pose, mode.mode, relocated, fingers_O, target, ptc);
        if (result.steps() == 0) continue;
        ompl::base::State* reached = si_->cloneState(relocated);
        ManipulationStateSpace::setPose(reached, result.path.back().pose);
        if (!isDuplicate(ManipulationStateSpace::pose(reached), reached)) {
            const auto* siC = static_cast<const ompl::control::SpaceInformation*>(si_.get());
            ompl::control::Control* control = siC->allocControl();
            auto* edge = control->as<ControlType>();
            edge->kind = Kind::kRelocate;
            for (unsigned int i = 0; i < n; ++i) edge->fingers[i] = ManipulationStateSpace::finger(relocated, i);
            // The relocated state is the first half of the new node's edge, not a node itself.
            Motion* relocation = addMotion(node, relocated, control, 1);
            relocation->intermediate = true;
            siC->freeControl(control);
            addMoveEdge(relocation, reached, result);
            grown = true;
        }
        si_->freeState(reached);
    }
    si_->freeState(relocated);
    return grown;
}

std::vector<Twist2> ContactModeRRT::progressDirections(const Motion& node, const std::vector<Contact>& environment_O,
                                                       const ContactMode& mode, const Pose2& target) {
    // The desired displacement as the integrator commands it (turning the short way, or the long
    // way round when that is blocked), in scaled coordinates u = (v_x, v_y, l omega).
    const ManipulationModel& model = space_->model();
    const double l = model.mechanics().characteristicLength;
    const ForwardIntegratorParameters& integrator = model.parameters().integrator;
    const Vector2 d = node.pose.inverseRotateVector(target.translation - node.pose.translation);
    const double turn = wrapAngle(target.theta - node.pose.theta);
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
    // (a gap does not constrain the motion at first order). The projection P of u_d
    // onto a closed convex cone C satisfies u.u_d <= u.P for every u in C, so P = 0 means that no
    // twist of the mode, whatever forces the fingers add, makes progress toward the target.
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

bool ContactModeRRT::fingersCanMove(const Motion& node, const std::vector<Contact>& environment_O,
                                    const ContactMode& mode, const ompl::base::State* fingers,
                                    const std::vector<Contact>& fingers_O, const std::vector<Twist2>& directions) {
    const ManipulationModel& model = space_->model();
    const double l = model.mechanics().characteristicLength;
    const ForwardIntegratorParameters& integrator = model.parameters().integrator;
    const double h = integrator.stepLength * l;
    ManipulationModel::IntegratorLease lease = model.leaseIntegrator();
    for (const Twist2& direction : directions) {
        const double norm = weightedNorm(direction, l);
        const Twist2 V_d = norm > h ? Twist2(direction * (h / norm)) : direction;
        const ModeQpResult result =
            lease->modeQp().closestFeasibleVelocity(node.pose, environment_O, mode, fingers_O, V_d);
        if (!result.feasible()) continue;
        const double moved = weightedNorm(result.V_O, l);
        const double wanted = weightedNorm(V_d, l);
        if (moved <= integrator.fixedPointRatio * wanted ||
            weightedDot(result.V_O, V_d, l) <= integrator.fixedPointRatio * moved * wanted) {
            continue;
        }
        // The integrator holds a step that would push a finger disk into the environment.
        const Pose2 next = exponential(node.pose, result.V_O);
        bool clear = true;
        for (unsigned int i = 0; i < space_->fingerCount() && clear; ++i) {
            const double s = ManipulationStateSpace::finger(fingers, i);
            clear = !PerimeterStateSpace::isOnObject(s) || model.fingerPlacementValid(i, s, next);
        }
        if (clear) return true;
    }
    return false;
}

bool ContactModeRRT::growNode(Motion* node, const Pose2& target, bool alwaysRelocate,
                              const ompl::base::PlannerTerminationCondition& ptc) {
    const std::vector<EnumeratedMode>& modes = modesOf(node);
    const std::vector<Contact> fingers_O = space_->fingerContacts(node->state);
    const std::vector<Contact> environment_O = toObjectFrame(*node->contacts_W, node->pose);
    for (const EnumeratedMode& mode : modes) {
        if (ptc || solution_ != nullptr) break;
        // The kinematic pre-check of the authors' code: a mode that cannot move the object toward
        // the target with any forces is skipped before fingers are tried or relocated.
        const std::vector<Twist2> directions = progressDirections(*node, environment_O, mode.mode, target);
        if (directions.empty()) continue;
        if (alwaysRelocate) {
            tryRelocations(node, mode, target, environment_O, directions, true, ptc);
            continue;
        }
        if (!fingers_O.empty() && passesStabilityFilter(*node, mode.mode, fingers_O) &&
            tryMove(node, node, mode.mode, fingers_O, target, ptc) != nullptr) {
            continue;
        }
        // CHANGE-MANIP-CONTACT: the fingers cannot move the object in this mode.
        tryRelocations(node, mode, target, environment_O, directions, false, ptc);
    }
    return solution_ == nullptr;
}

void ContactModeRRT::buildSolution(Motion* goalMotion, bool approximate, double distance) {
    std::vector<Motion*> chain;
    for (Motion* m = goalMotion; m != nullptr; m = m->parent) chain.push_back(m);
    std::reverse(chain.begin(), chain.end());
    auto path = std::make_shared<ompl::control::PathControl>(si_);
    path->append(chain.front()->state);
    for (std::size_t i = 1; i < chain.size(); ++i) path->append(chain[i]->state, chain[i]->control, chain[i]->steps);
    const PathStatistics statistics = pathStatistics(*path);
    pathNodes_ = statistics.nodes;
    pathContactModes_ = statistics.contactModes;
    pdef_->addSolutionPath(path, approximate, distance, getName());
}

ompl::base::PlannerStatus ContactModeRRT::solve(const ompl::base::PlannerTerminationCondition& ptc) {
    try {
        checkValidity();
        while (const ompl::base::State* start = pis_.nextStart()) {
            Motion* root = addMotion(nullptr, start, nullptr, 0);
            registerNode(root);
        }
        if (motions_.empty()) {
            OMPL_ERROR("%s: there are no valid start states", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_START;
        }
        while (solution_ == nullptr && !ptc) iterate(ptc);
        if (solution_ != nullptr) {
            buildSolution(solution_, false, 0.0);
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        }
        if (approximation_ != nullptr) {
            buildSolution(approximation_, true, approximationDistance_);
            return ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }
        return ompl::base::PlannerStatus::TIMEOUT;
    } catch (const std::exception& error) {
        OMPL_ERROR("%s: %s", getName().c_str(), error.what());
        return ompl::base::PlannerStatus::CRASH;
    }
}

void ContactModeRRT::getPlannerData(ompl::base::PlannerData& data) const {
    ompl::base::Planner::getPlannerData(data);
    auto* controlData = dynamic_cast<ompl::control::PlannerData*>(&data);
    for (const Motion* motion : motions_) {
        if (motion->parent == nullptr) {
            data.addStartVertex(ompl::base::PlannerDataVertex(motion->state));
            continue;
        }
        if (controlData != nullptr) {
            controlData->addEdge(ompl::base::PlannerDataVertex(motion->parent->state),
                                 ompl::base::PlannerDataVertex(motion->state),
                                 ompl::control::PlannerDataEdgeControl(motion->control, motion->steps));
        } else {
            data.addEdge(ompl::base::PlannerDataVertex(motion->parent->state),
                         ompl::base::PlannerDataVertex(motion->state));
        }
    }
    if (solution_ != nullptr) data.addGoalVertex(ompl::base::PlannerDataVertex(solution_->state));
    data.properties["tree nodes INTEGER"] = std::to_string(treeNodes_.load());
    data.properties["path nodes INTEGER"] = std::to_string(pathNodes_.load());
    data.properties["path contact modes INTEGER"] = std::to_string(pathContactModes_.load());
    data.properties["relocations INTEGER"] = std::to_string(relocations_.load());
}

ContactModeTree::ContactModeTree(const ompl::control::SpaceInformationPtr& si) : ContactModeRRT(si, "ContactModeTree") {}

void ContactModeTree::iterate(const ompl::base::PlannerTerminationCondition& ptc) {
    // Algorithm 3: one target per iteration, every node grown under every mode, a relocation
    // (possibly keeping all fingers) before every integration; nodes added during the sweep wait
    // for the next iteration.
    ++iterations_;
    const bool goalDraw =
        dynamic_cast<const ompl::base::GoalSampleableRegion*>(pdef_->getGoal().get()) != nullptr &&
        rng_.uniform01() < getGoalBias();
    const Pose2 random = sampleTargetPose();
    const std::size_t nodes = motions_.size();
    for (std::size_t i = 0; i < nodes && !ptc; ++i) {
        if (motions_[i]->intermediate) continue;
        if (!growNode(motions_[i], goalDraw ? goalTargetFor(*motions_[i]) : random, true, ptc)) return;
    }
}

}  // namespace cmgp
