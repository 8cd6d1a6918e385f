#include "cmgp/planners/ContactModeRRT.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <limits>

#include "cmgp/common/Exception.h"
#include "cmgp/common/ScopedTimer.h"
#include "cmgp/planners/CheckedParam.h"
#include "cmgp/planners/PathStatistics.h"
#include "cmgp/spaces/ManipulationGoal.h"

namespace cmgp {

namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The most grasps a relocation integrates before choosing (each costs one integration).
constexpr unsigned int kMaxGraspCandidates = 1000;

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

}  // namespace

const std::vector<ContactModeRRT::ParameterRange>& ContactModeRRT::parameterRanges() {
    static const std::vector<ParameterRange> ranges = {
        {"goal_bias", {0.0, 1.0}, "0.:.05:1."},
        {"rotation_weight", {0.0, kInfinity, /*lowOpen=*/true}, "0.01:0.01:10."},
        {"relocation_attempts", {0.0, static_cast<double>(std::numeric_limits<unsigned int>::max())}, "0:1:100"},
        {"stability_margin_threshold", {-kInfinity, kInfinity}, "-1.:0.01:100."},
        {"duplicate_distance", {0.0, kInfinity}, "0.:0.0001:0.1"},
        {"grasp_candidates", {1.0, static_cast<double>(kMaxGraspCandidates)}, "1:1:16"},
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
    declareCheckedParam<unsigned int>(
        params(), "grasp_candidates", [this](unsigned int value) { setGraspCandidates(value); },
        [this] { return getGraspCandidates(); }, parameterRange("grasp_candidates").rangeSuggestion);
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("tree nodes INTEGER", [this] { return std::to_string(treeNodes_.load()); });
    addPlannerProgressProperty("relocations INTEGER", [this] { return std::to_string(relocations()); });
    addPlannerProgressProperty("integration steps INTEGER",
                               [this] { return std::to_string(integrationSteps()); });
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

void ContactModeRRT::setGraspCandidates(unsigned int candidates) {
    requireInRange("grasp_candidates", candidates);
    graspCandidates_ = candidates;
}

void ContactModeRRT::setup() {
    ompl::base::Planner::setup();
    space_ = dynamic_cast<const ManipulationStateSpace*>(si_->getStateSpace().get());
    CMGP_THROW_UNLESS(space_ != nullptr, getName() << ": the state space must be a ManipulationStateSpace");
    siC_ = dynamic_cast<const ompl::control::SpaceInformation*>(si_.get());
    CMGP_THROW_UNLESS(siC_ != nullptr &&
                          dynamic_cast<const ContactModeControlSpace*>(siC_->getControlSpace().get()) != nullptr,
                      getName() << ": needs a control::SpaceInformation with a ContactModeControlSpace");
    if (!extension_) extension_ = std::make_unique<ModeGuidedExtension>(si_.get());
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) {
        return weightedDistance(a->pose, b->pose, rotationWeight_);
    });
}

void ContactModeRRT::freeMemory() {
    for (const std::unique_ptr<Motion>& motion : motions_) {
        if (motion->state != nullptr) si_->freeState(motion->state);
        if (motion->control != nullptr) siC_->freeControl(motion->control);
    }
    motions_.clear();
}

void ContactModeRRT::clear() {
    ompl::base::Planner::clear();
    freeMemory();
    if (nn_) nn_->clear();
    if (extension_) extension_->resetStatistics();
    goalQueue_.clear();
    solution_ = nullptr;
    approximation_ = nullptr;
    approximationDistance_ = 0.0;
    treeNodes_ = 0;
    iterations_ = 0;
    modeEnumerations_ = 0;
    enumerationSeconds_ = 0.0;
    pathNodes_ = 0;
    pathContactModes_ = 0;
}

ContactModeRRT::Motion* ContactModeRRT::addMotion(Motion* parent, const ompl::base::State* state, Kind kind,
                                                  unsigned int steps) {
    auto motion = std::make_unique<Motion>();
    motion->state = si_->cloneState(state);
    if (parent != nullptr) {
        motion->control = siC_->allocControl();
        motion->control->as<ControlType>()->kind = kind;
    }
    motion->steps = steps;
    motion->parent = parent;
    motion->pose = ManipulationStateSpace::pose(motion->state);
    motions_.push_back(std::move(motion));
    return motions_.back().get();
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
        growNode(node, goalTargetFor(*node), Relocation::kWhenHeldFallsShort, ptc);
        return;
    }
    Motion query;
    query.pose = sampleTargetPose();
    growNode(nn_->nearest(&query), query.pose, Relocation::kWhenHeldCannotMove, ptc);
}

ContactModePlannerStatistics ContactModeRRT::statistics() const {
    ContactModePlannerStatistics stats;
    stats.modeEnumerations = modeEnumerations_.load();
    stats.enumerationSeconds = enumerationSeconds_.load();
    if (extension_) {
        const ExtensionStatistics& extension = extension_->statistics();
        stats.integrations = extension.integrations.load();
        stats.integrationSteps = extension.integrationSteps.load();
        stats.relocations = extension.relocations.load();
        stats.integrationSeconds = extension.integrationSeconds.load();
        stats.relocationSeconds = extension.relocationSeconds.load();
    }
    return stats;
}

std::size_t ContactModeRRT::relocations() const { return extension_ ? extension_->statistics().relocations.load() : 0; }

std::size_t ContactModeRRT::integrationSteps() const {
    return extension_ ? extension_->statistics().integrationSteps.load() : 0;
}

ContactModeRRT::Motion* ContactModeRRT::addEdge(Motion* node, const ExtensionEdge& edge) {
    ompl::base::ScopedState<> reached(si_->getStateSpace());
    reached = edge.fingers;
    ManipulationStateSpace::setPose(reached.get(), edge.motion.path.back().pose);
    if (isDuplicate(ManipulationStateSpace::pose(reached.get()), reached.get())) return nullptr;
    Motion* parent = node;
    if (edge.relocated) {
        // The relocated state is the first half of the new node's edge, not a node itself.
        parent = addMotion(node, edge.fingers, Kind::kRelocate, 1);
        parent->intermediate = true;
        parent->control->as<ControlType>()->fingers = space_->fingers(edge.fingers);
    }
    Motion* added = addMotion(parent, reached.get(), Kind::kMove, static_cast<unsigned int>(edge.motion.steps()));
    added->control->as<ControlType>()->move = edge.motion.command;
    registerNode(added);
    return added;
}

bool ContactModeRRT::growNode(Motion* node, const Pose2& target, Relocation relocation,
                              const ompl::base::PlannerTerminationCondition& ptc) {
    const std::vector<EnumeratedMode>& modes = modesOf(node);
    const ExtensionSource source = extension_->source(node->state, *node->contacts_W);
    const auto terminate = [&ptc] { return ptc.eval(); };
    const auto accept = [this, node](const ExtensionEdge& edge) { return addEdge(node, edge) != nullptr; };
    for (const EnumeratedMode& mode : modes) {
        if (ptc || solution_ != nullptr) break;
        // The kinematic pre-check of the authors' code: a mode that cannot move the object toward
        // the target with any forces is skipped before fingers are tried or relocated.
        const std::vector<Twist2> directions = extension_->progressDirections(source, mode.mode, target);
        if (directions.empty()) continue;
        if (relocation != Relocation::kAlways) {
            ExtensionEdge held;
            held.fingers = node->state;
            held.motion = extension_->extendHeld(source, mode.mode, target, terminate);
            const bool arrived = held.motion.stop == IntegrationStop::kReachedTarget ||
                                 held.motion.stop == IntegrationStop::kEnteredGoal;
            if (held.motion.steps() > 0 && accept(held) &&
                (arrived || relocation == Relocation::kWhenHeldCannotMove)) {
                continue;
            }
        }
        // CHANGE-MANIP-CONTACT: the fingers cannot move the object in this mode, or (goal
        // expansion) they stop short of the goal; Algorithm 3 relocates before every integration,
        // keeping all fingers allowed.
        extension_->extendRelocated(source, mode.mode, target, directions, relocation == Relocation::kAlways, rng_,
                                    accept, terminate);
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
        extension_->settings() = {relocationAttempts_, stabilityMarginThreshold_, graspCandidates_};
        // An edge that passes through the goal region ends there (the authors' waypoint nodes get
        // the goal test along every edge too).
        if (const auto* goal = dynamic_cast<const ManipulationGoal*>(pdef_->getGoal().get())) {
            extension_->setGoal([goal](const Pose2& X_WO) { return goal->region().contains(X_WO); });
        } else {
            extension_->setGoal({});
        }
        while (const ompl::base::State* start = pis_.nextStart()) {
            Motion* root = addMotion(nullptr, start, Kind::kHold, 0);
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
    for (const std::unique_ptr<Motion>& motion : motions_) {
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
    data.properties["relocations INTEGER"] = std::to_string(relocations());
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
        if (!growNode(motions_[i].get(), goalDraw ? goalTargetFor(*motions_[i]) : random, Relocation::kAlways, ptc)) return;
    }
}

}  // namespace cmgp
