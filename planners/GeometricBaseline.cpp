#include "cmgp/planners/GeometricBaseline.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/rrt/RRT.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cmgp/common/Exception.h"
#include "cmgp/geometry/Contact.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/spaces/ManipulationGoal.h"
#include "cmgp/spaces/ManipulationValidityChecker.h"

namespace cmgp {

namespace {

std::vector<std::optional<Vector2>> planFingers(const ManipulationStateSpace& space, const ompl::base::State* state) {
    std::vector<std::optional<Vector2>> fingers(space.fingerCount());
    for (unsigned int i = 0; i < space.fingerCount(); ++i) {
        const std::optional<double> s = ManipulationStateSpace::fingerCoordinate(state, i);
        if (s) fingers[i] = space.model().fingerContact(*s).point;
    }
    return fingers;
}

PlanStep planStep(const Pose2& pose, std::vector<std::optional<Vector2>> fingers, PlanEvent event) {
    PlanStep step;
    step.pose = pose;
    step.fingers = std::move(fingers);
    step.event = event;
    return step;
}

/// Appends segment (a, b) to `plan`: a relocation when the fingers differ, then the moves.
void appendSegment(const ManipulationStateSpace& space, const ompl::base::State* a, const ompl::base::State* b,
                   Plan& plan) {
    const Pose2 from = plan.steps.back().pose;  // theta continuous along the plan
    const Pose2 to = ManipulationStateSpace::pose(b);
    const std::vector<std::optional<Vector2>> fingersB = planFingers(space, b);
    if (planFingers(space, a) != fingersB) plan.steps.push_back(planStep(from, fingersB, PlanEvent::kRelocate));
    const Vector2 dp = to.translation - from.translation;
    const double dtheta = wrapAngle(to.theta - from.theta);
    const double length = std::abs(dp.x()) + std::abs(dp.y()) + std::abs(dtheta);
    const int subSteps = std::max(1, static_cast<int>(std::ceil(length / kGeometricSubStep)));
    if (length == 0.0) return;
    for (int k = 1; k <= subSteps; ++k) {
        const double t = static_cast<double>(k) / subSteps;
        plan.steps.push_back(
            planStep(Pose2(from.translation + t * dp, from.theta + t * dtheta), fingersB, PlanEvent::kMove));
    }
}

bool ignoredRule(const std::string& rule) { return rule == "start" || rule == "event" || rule == "goal"; }

}  // namespace

Plan geometricPlan(const ManipulationStateSpace& space, const std::vector<const ompl::base::State*>& states,
                   PlanPlannerInfo info) {
    Plan plan;
    plan.problemName = space.model().problem().name;
    plan.planner = std::move(info);
    if (states.empty()) return plan;
    plan.steps.push_back(planStep(ManipulationStateSpace::pose(states.front()), planFingers(space, states.front()),
                                  PlanEvent::kStart));
    for (std::size_t i = 1; i < states.size(); ++i) appendSegment(space, states[i - 1], states[i], plan);
    plan.solved = space.model().problem().goal.contains(plan.steps.back().pose);
    return plan;
}

PhysicsValidityChecker::PhysicsValidityChecker(const ompl::base::SpaceInformationPtr& si)
    : ompl::base::StateValidityChecker(si),
      space_(ManipulationStateSpace::of(*si, "the geometric baseline")),
      geometric_(std::make_shared<ManipulationValidityChecker>(si)) {}

bool PhysicsValidityChecker::isValid(const ompl::base::State* state) const {
    if (!geometric_->isValid(state)) return false;
    const ManipulationModel& model = space_->model();
    const Pose2 pose = ManipulationStateSpace::pose(state);
    // isValid() is const and shared by every planner of the SpaceInformation: the thread's own data.
    const std::vector<Contact> fingers_O = placedContacts(space_->fingerContacts(state));
    return model.threadData()
        .modeQp()
        .staticEquilibrium(pose, toObjectFrame(model.contacts(pose), pose), fingers_O)
        .feasible();
}

PhysicsMotionValidator::PhysicsMotionValidator(const ompl::base::SpaceInformationPtr& si)
    : ompl::base::MotionValidator(si), space_(ManipulationStateSpace::of(*si, "the geometric baseline")) {}

double PhysicsMotionValidator::validFraction(const ompl::base::State* s1, const ompl::base::State* s2) const {
    const Plan plan = geometricPlan(*space_, {s1, s2});
    const PlanCheckReport report = checkPlan(space_->model().problem(), plan);
    std::size_t firstBad = plan.steps.size();
    for (const PlanViolation& violation : report.violations) {
        if (!ignoredRule(violation.rule)) firstBad = std::min(firstBad, violation.step);
    }
    if (firstBad >= plan.steps.size()) return 1.0;
    // Steps after the start (and the relocation, if any) are the moves at t = k / moves.
    std::size_t moves = 0;
    for (const PlanStep& step : plan.steps) moves += step.event == PlanEvent::kMove ? 1 : 0;
    const std::size_t firstMove = plan.steps.size() - moves;
    if (firstBad < firstMove || moves == 0) return 0.0;
    return static_cast<double>(firstBad - firstMove) / static_cast<double>(moves);
}

bool PhysicsMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
    const bool valid = si_->isValid(s2) && validFraction(s1, s2) >= 1.0;
    (valid ? valid_ : invalid_)++;
    return valid;
}

bool PhysicsMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                         std::pair<ompl::base::State*, double>& lastValid) const {
    const double fraction = si_->isValid(s2) ? validFraction(s1, s2) : 0.0;
    const bool valid = fraction >= 1.0;
    if (!valid) {
        lastValid.second = fraction;
        if (lastValid.first != nullptr) {
            // Up to the first invalid sub-step the object moves with s2's fingers (after the relocation).
            si_->copyState(lastValid.first, fraction > 0.0 ? s2 : s1);
            const Pose2 a = ManipulationStateSpace::pose(s1);
            const Pose2 b = ManipulationStateSpace::pose(s2);
            ManipulationStateSpace::setPose(
                lastValid.first, Pose2(a.translation + fraction * (b.translation - a.translation),
                                       a.theta + fraction * wrapAngle(b.theta - a.theta)));
        }
    }
    (valid ? valid_ : invalid_)++;
    return valid;
}

std::unique_ptr<ompl::geometric::SimpleSetup> makeGeometricSetup(const ManipulationSetup& controlSetup) {
    // A state space of its own with the same model and weights: a second SpaceInformation's setup()
    // of a shared space would re-register its projections under the first one's parameters.
    const ManipulationStateSpace& controlSpace = *controlSetup.manipulationSpace();
    auto space = std::make_shared<ManipulationStateSpace>(controlSpace.modelPointer(), controlSpace.rotationWeight(),
                                                          controlSpace.getSubspaceWeight(1));
    auto setup = std::make_unique<ompl::geometric::SimpleSetup>(space);
    const ompl::base::SpaceInformationPtr& si = setup->getSpaceInformation();
    setup->setStateValidityChecker(std::make_shared<PhysicsValidityChecker>(si));
    si->setMotionValidator(std::make_shared<PhysicsMotionValidator>(si));
    ompl::base::ScopedState<> start(space);
    space->copyState(start.get(), controlSetup.getProblemDefinition()->getStartState(0));
    setup->setStartState(start);
    setup->setGoal(std::make_shared<ManipulationGoal>(si, controlSetup.model().problem().goal));
    return setup;
}

const std::vector<std::string>& geometricPlannerNames() {
    static const std::vector<std::string> names = {"GeometricRRT"};
    return names;
}

ompl::base::PlannerPtr allocateGeometricPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name) {
    if (name == "GeometricRRT") return std::make_shared<ompl::geometric::RRT>(si);
    std::string known;
    for (const std::string& k : geometricPlannerNames()) known += (known.empty() ? "" : ", ") + k;
    throw Exception("unknown geometric planner \"" + name + "\" (known: " + known + ")");
}

}  // namespace cmgp
