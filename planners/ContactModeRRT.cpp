#include "cmgp/planners/ContactModeRRT.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>

#include "cmgp/common/Exception.h"
#include "cmgp/mechanics/StabilityMargin.h"
#include "cmgp/planners/PathStatistics.h"
#include "cmgp/spaces/ManipulationGoal.h"

namespace cmgp {

namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

// Draws of a collision-free outline point for one relocated finger before the attempt fails.
constexpr int kPlacementDraws = 20;
// Relative threshold of the rank test on the contact rows of an all-fixed mode.
constexpr double kRankTolerance = 1e-9;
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

}  // namespace

ContactModeRRT::ContactModeRRT(const ompl::control::SpaceInformationPtr& si, const std::string& name)
    : ompl::base::Planner(si, name) {
    specs_.approximateSolutions = true;
    specs_.directed = true;
    declareParam<double>("goal_bias", this, &ContactModeRRT::setGoalBias, &ContactModeRRT::getGoalBias, "0.:.05:1.");
    declareParam<double>("rotation_weight", this, &ContactModeRRT::setRotationWeight,
                         &ContactModeRRT::getRotationWeight, "0.01:0.01:10.");
    declareParam<unsigned int>("relocation_attempts", this, &ContactModeRRT::setRelocationAttempts,
                               &ContactModeRRT::getRelocationAttempts, "0:1:100");
    declareParam<double>("stability_margin_threshold", this, &ContactModeRRT::setStabilityMarginThreshold,
                         &ContactModeRRT::getStabilityMarginThreshold, "-1.:0.01:100.");
    declareParam<double>("duplicate_distance", this, &ContactModeRRT::setDuplicateDistance,
                         &ContactModeRRT::getDuplicateDistance, "0.:0.0001:0.1");
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("tree nodes INTEGER", [this] { return std::to_string(treeNodes_.load()); });
    addPlannerProgressProperty("relocations INTEGER", [this] { return std::to_string(relocations_.load()); });
    addPlannerProgressProperty("integration steps INTEGER",
                               [this] { return std::to_string(integrationSteps_.load()); });
}

ContactModeRRT::~ContactModeRRT() { freeMemory(); }

void ContactModeRRT::setGoalBias(double goalBias) {
    CMGP_THROW_UNLESS(goalBias >= 0.0 && goalBias <= 1.0, "goal_bias: must be in [0, 1], got " << goalBias);
    goalBias_ = goalBias;
}

void ContactModeRRT::setRotationWeight(double rotationWeight) {
    CMGP_THROW_UNLESS(rotationWeight > 0.0, "rotation_weight: must be > 0, got " << rotationWeight);
    rotationWeight_ = rotationWeight;
}

void ContactModeRRT::setRelocationAttempts(unsigned int attempts) { relocationAttempts_ = attempts; }

void ContactModeRRT::setStabilityMarginThreshold(double threshold) { stabilityMarginThreshold_ = threshold; }

void ContactModeRRT::setDuplicateDistance(double distance) {
    CMGP_THROW_UNLESS(distance >= 0.0, "duplicate_distance: must be >= 0, got " << distance);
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
    nn_->nearestR(&query, duplicateDistance_, neighbours);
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
                                            const std::vector<Contact>& fingers_O, const Pose2& target,
                                            const ompl::base::PlannerTerminationCondition& ptc) {
    ScopedTimer timer(integrationSeconds_);
    ++integrations_;
    IntegrationResult result = space_->model().leaseIntegrator()->integrate(start, mode, fingers_O, target, 0,
                                                                            [&ptc] { return ptc.eval(); });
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
    IntegrationResult result = integrate(node->pose, mode, fingers_O, target, ptc);
    if (result.steps() == 0) return nullptr;
    ompl::base::State* state = si_->cloneState(moveParent->state);
    ManipulationStateSpace::setPose(state, result.path.back().pose);
    Motion* added = nullptr;
    if (!isDuplicate(ManipulationStateSpace::pose(state), state)) {
        const auto* siC = static_cast<const ompl::control::SpaceInformation*>(si_.get());
        ompl::control::Control* control = siC->allocControl();
        auto* move = control->as<ControlType>();
        move->kind = Kind::kMove;
        move->move = std::move(result.command);
        added = addMotion(moveParent, state, control, static_cast<unsigned int>(result.steps()));
        siC->freeControl(control);
        registerNode(added);
    }
    si_->freeState(state);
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
                                    bool allowKeepAll, const ompl::base::PlannerTerminationCondition& ptc) {
    const ManipulationModel& model = space_->model();
    const unsigned int n = space_->fingerCount();
    const int allSubsets = (1 << n) - 1;
    const std::vector<Contact> environment_O = toObjectFrame(*node->contacts_W, node->pose);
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
        if (fingers_O.empty() || !passesStabilityFilter(*node, mode.mode, fingers_O)) continue;
        if (subset == 0) {
            grown = tryMove(node, node, mode.mode, fingers_O, target, ptc) != nullptr;
            continue;
        }
        ++relocations_;
        IntegrationResult result = integrate(node->pose, mode.mode, fingers_O, target, ptc);
        if (result.steps() == 0) continue;
        ompl::base::State* reached = si_->cloneState(relocated);
        ManipulationStateSpace::setPose(reached, result.path.back().pose);
        if (!isDuplicate(ManipulationStateSpace::pose(reached), reached)) {
            const auto* siC = static_cast<const ompl::control::SpaceInformation*>(si_.get());
            ompl::control::Control* control = siC->allocControl();
            auto* edge = control->as<ControlType>();
            edge->kind = Kind::kRelocate;
            for (unsigned int i = 0; i < n; ++i) edge->fingers[i] = ManipulationStateSpace::finger(relocated, i);
            Motion* relocation = addMotion(node, relocated, control, 1);
            registerNode(relocation);
            edge->kind = Kind::kMove;
            edge->move = std::move(result.command);
            Motion* moved = addMotion(relocation, reached, control, static_cast<unsigned int>(result.steps()));
            siC->freeControl(control);
            registerNode(moved);
            grown = true;
        }
        si_->freeState(reached);
    }
    si_->freeState(relocated);
    return grown;
}

bool ContactModeRRT::immobile(const Motion& node, const ContactMode& mode) const {
    // Every mode with a sliding or separating contact has a strictly non-zero witness; all-fixed
    // moves the object only when the fixed rows a_i, b_i leave a null space (e.g. a pivot about a
    // single contact point).
    if (mode.empty() || std::any_of(mode.states().begin(), mode.states().end(),
                                    [](ContactState s) { return s != ContactState::kFixed; })) {
        return false;
    }
    Eigen::MatrixXd rows(2 * mode.size(), 3);
    for (std::size_t i = 0; i < mode.size(); ++i) {
        const Contact c_O = toObjectFrame((*node.contacts_W)[i], node.pose);
        rows.row(2 * i) = normalRow(c_O).transpose();
        rows.row(2 * i + 1) = tangentRow(c_O).transpose();
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(rows);
    lu.setThreshold(kRankTolerance);
    return lu.rank() == 3;
}

bool ContactModeRRT::growNode(Motion* node, const Pose2& target, bool alwaysRelocate,
                              const ompl::base::PlannerTerminationCondition& ptc) {
    const std::vector<EnumeratedMode>& modes = modesOf(node);
    const std::vector<Contact> fingers_O = space_->fingerContacts(node->state);
    for (const EnumeratedMode& mode : modes) {
        if (ptc || solution_ != nullptr) break;
        if (immobile(*node, mode.mode)) continue;
        if (alwaysRelocate) {
            tryRelocations(node, mode, target, true, ptc);
            continue;
        }
        if (!fingers_O.empty() && passesStabilityFilter(*node, mode.mode, fingers_O) &&
            tryMove(node, node, mode.mode, fingers_O, target, ptc) != nullptr) {
            continue;
        }
        // CHANGE-MANIP-CONTACT: the fingers cannot move the object in this mode.
        tryRelocations(node, mode, target, false, ptc);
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
        if (!growNode(motions_[i], goalDraw ? goalTargetFor(*motions_[i]) : random, true, ptc)) return;
    }
}

}  // namespace cmgp
