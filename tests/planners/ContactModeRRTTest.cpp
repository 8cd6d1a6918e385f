// ContactModeRRT and ContactModeTree as OMPL planners: the solve / clear / solve-again contract of
// OMPL's PlannerTest, planner data with modes on the edges, parameters and progress properties,
// termination from another thread, invalid starts, and solutions that OMPL's own re-propagation
// check and cmgp's plan checker both accept. Exact assertions use iteration limits (the test main
// seeds ompl::RNG once).

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

// Enough iterations for problem 01 with the default parameters: it typically needs under a hundred,
// but the distribution has a long tail (about one run in ten needs several hundred).
constexpr std::size_t kIterationBudget = 5000;

ompl::base::PlannerTerminationCondition iterationLimit(const ContactModeRRT& planner, std::size_t limit) {
    return ompl::base::PlannerTerminationCondition([&planner, limit] { return planner.iterations() >= limit; });
}

void expectValidSolution(ManipulationSetup& setup) {
    ASSERT_TRUE(setup.haveExactSolutionPath());
    auto& path = setup.getSolutionPath();
    EXPECT_TRUE(path.check()) << "OMPL's re-propagation of the solution disagrees with the tree";
    const Plan plan = buildPlan(*setup.manipulationSpace(), &path, PlanPlannerInfo{});
    EXPECT_TRUE(plan.solved);
    const PlanCheckReport report = checkPlan(setup.model().problem(), plan);
    for (const PlanViolation& v : report.violations) ADD_FAILURE() << v.step << " " << v.rule << ": " << v.message;
}

class ContactModePlannerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ContactModePlannerTest, SolvesProblem01WithAValidPlan) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")), {}, GetParam());
    setup.setup();
    const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
    EXPECT_EQ(setup.solve(iterationLimit(planner, kIterationBudget)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(setup);
}

TEST_P(ContactModePlannerTest, SolveClearSolveFollowsOmplsContract) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")), {}, GetParam());
    setup.setup();
    auto planner = setup.getPlanner();
    const auto& rrt = dynamic_cast<const ContactModeRRT&>(*planner);
    ompl::base::PlannerData before(setup.getSpaceInformation());
    planner->getPlannerData(before);
    EXPECT_EQ(before.numVertices(), 0u);

    EXPECT_EQ(setup.solve(iterationLimit(rrt, kIterationBudget)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const std::size_t nodes = rrt.treeNodes();
    planner->clear();
    EXPECT_EQ(rrt.treeNodes(), 0u);
    planner->clear();  // idempotent
    setup.getProblemDefinition()->clearSolutionPaths();
    EXPECT_EQ(setup.solve(iterationLimit(rrt, kIterationBudget)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(rrt.treeNodes(), 0u);
    EXPECT_GT(nodes, 0u);

    // A condition that is already true: no iteration runs; the root alone is an approximate answer.
    planner->clear();
    setup.getProblemDefinition()->clearSolutionPaths();
    const ompl::base::PlannerStatus immediate = planner->solve(ompl::base::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(immediate, ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(rrt.iterations(), 0u);
    // Short timed solves keep working after that.
    EXPECT_NE(planner->solve(0.001), ompl::base::PlannerStatus::CRASH);
    EXPECT_NE(planner->solve(0.01), ompl::base::PlannerStatus::CRASH);
}

TEST_P(ContactModePlannerTest, PlannerDataCarriesEveryEdgeWithItsControl) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")), {}, GetParam());
    setup.setup();
    const auto& rrt = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
    setup.solve(iterationLimit(rrt, kIterationBudget));
    ompl::control::PlannerData data(setup.getSpaceInformation());
    setup.getPlannerData(data);
    EXPECT_EQ(data.numEdges(), data.numVertices() - 1);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    EXPECT_EQ(data.properties.at("tree nodes INTEGER"), std::to_string(rrt.treeNodes()));
    EXPECT_GT(std::stoul(data.properties.at("path nodes INTEGER")), 1u);
    EXPECT_GT(std::stoul(data.properties.at("path contact modes INTEGER")), 0u);
    // A relocation is the first part of its node's edge: the relocated state (the parent's pose,
    // new fingers) is a vertex but not a tree node, and its only way on is its one move.
    std::size_t relocatedStates = 0;
    for (unsigned int v = 0; v < data.numVertices(); ++v) {
        std::map<unsigned int, const ompl::base::PlannerDataEdge*> edges;
        data.getEdges(v, edges);
        for (const auto& [to, edge] : edges) {
            const auto* controlEdge = dynamic_cast<const ompl::control::PlannerDataEdgeControl*>(edge);
            ASSERT_NE(controlEdge, nullptr);
            const auto* control = controlEdge->getControl()->as<ControlType>();
            EXPECT_TRUE(control->kind == Kind::kMove || control->kind == Kind::kRelocate);
            EXPECT_GE(controlEdge->getDuration(), 1.0);
            if (control->kind == Kind::kRelocate) {
                ++relocatedStates;
                const Pose2 from = ManipulationStateSpace::pose(data.getVertex(v).getState());
                const Pose2 to_pose = ManipulationStateSpace::pose(data.getVertex(to).getState());
                EXPECT_EQ(from.vector(), to_pose.vector());
                std::map<unsigned int, const ompl::base::PlannerDataEdge*> next;
                data.getEdges(to, next);
                ASSERT_EQ(next.size(), 1u);
                const auto* move = dynamic_cast<const ompl::control::PlannerDataEdgeControl*>(next.begin()->second);
                ASSERT_NE(move, nullptr);
                EXPECT_EQ(move->getControl()->as<ControlType>()->kind, Kind::kMove);
            }
            if (control->kind == Kind::kMove) {
                EXPECT_EQ(control->move.mode.size(),
                          setup.model().contacts(ManipulationStateSpace::pose(data.getVertex(v).getState())).size());
            }
        }
    }
    EXPECT_EQ(data.numVertices(), rrt.treeNodes() + relocatedStates);
}

TEST_P(ContactModePlannerTest, EdgesEndWhereTheyEnterTheGoalRegion) {
    // Every integration is cut at its first state inside the goal region, so the first solution's
    // dense plan touches the region only at its last step.
    for (const char* stem : {"02_pick_up_blade", "03_unpacking", "05_obstacle_course"}) {
        ManipulationSetup setup(loadProblem(test::problemPath(stem)), {}, GetParam());
        setup.setup();
        const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
        ASSERT_EQ(setup.solve(iterationLimit(planner, kIterationBudget)), ompl::base::PlannerStatus::EXACT_SOLUTION)
            << stem;
        const Plan plan = buildPlan(*setup.manipulationSpace(), &setup.getSolutionPath(), PlanPlannerInfo{});
        const GoalRegion& goal = setup.model().problem().goal;
        ASSERT_FALSE(plan.steps.empty());
        EXPECT_TRUE(goal.contains(plan.steps.back().pose)) << stem;
        for (std::size_t i = 0; i + 1 < plan.steps.size(); ++i) {
            EXPECT_FALSE(goal.contains(plan.steps[i].pose)) << stem << " step " << i << " of " << plan.steps.size();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Planners, ContactModePlannerTest, ::testing::Values("ContactModeRRT", "ContactModeTree"));

TEST(ContactModeRRT, ParametersAreSettableByNameWithinTheirRanges) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    auto planner = setup.getPlanner();
    auto& rrt = dynamic_cast<ContactModeRRT&>(*planner);
    EXPECT_TRUE(planner->params().setParam("goal_bias", "0.3"));
    EXPECT_DOUBLE_EQ(rrt.getGoalBias(), 0.3);
    EXPECT_TRUE(planner->params().setParam("relocation_attempts", "3"));
    EXPECT_EQ(rrt.getRelocationAttempts(), 3u);
    EXPECT_THROW(rrt.setGoalBias(1.5), std::runtime_error);
    EXPECT_THROW(rrt.setRotationWeight(0.0), std::runtime_error);
    EXPECT_TRUE(planner->params().setParam("grasp_candidates", "4"));
    EXPECT_EQ(rrt.getGraspCandidates(), 4u);
    EXPECT_THROW(rrt.setGraspCandidates(0), std::runtime_error);
    for (const char* name : {"goal_bias", "rotation_weight", "relocation_attempts", "stability_margin_threshold",
                             "duplicate_distance", "grasp_candidates"}) {
        EXPECT_TRUE(planner->params().hasParam(name)) << name;
        EXPECT_FALSE(planner->params()[name].getRangeSuggestion().empty()) << name;
    }
    for (const char* name : {"iterations INTEGER", "tree nodes INTEGER", "relocations INTEGER",
                             "integration steps INTEGER"}) {
        ASSERT_EQ(planner->getPlannerProgressProperties().count(name), 1u) << name;
        EXPECT_EQ(planner->getPlannerProgressProperties().at(name)(), "0") << name;
    }
}

TEST(ContactModeRRT, SetupParametersRouteToPlannerAndPhysics) {
    const Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    ManipulationSetup setup(problem, {{"goal_bias", "0.4", "--set goal_bias"}, {"step_size", "0.05", "--set step_size"}});
    EXPECT_DOUBLE_EQ(dynamic_cast<ContactModeRRT&>(*setup.getPlanner()).getGoalBias(), 0.4);
    EXPECT_DOUBLE_EQ(setup.model().parameters().integrator.stepLength, 0.05);
    CMGP_EXPECT_THROW_WITH(ManipulationSetup(problem, {{"goal_bais", "0.4", "--set goal_bais"}}),
                           "--set goal_bais: ContactModeRRT has no parameter \"goal_bais\"");
    CMGP_EXPECT_THROW_WITH(ManipulationSetup(problem, {{"contact_band", "0.5", "p.yaml: planner.contact_band"}}),
                           "p.yaml: planner.contact_band: must be in");
    CMGP_EXPECT_THROW_WITH(ManipulationSetup(problem, {}, "RRTStar"), "unknown planner \"RRTStar\" (known: ");
}

TEST(ContactModeRRT, HonoursATerminationFiredFromAnotherThread) {
    // Problem 06 is the hardest reference problem: the search is still running when another thread
    // terminates it; solve() must return (ctest's timeout catches one that ignores the request; the
    // 50 ms bound is measured in benchmarks/).
    ManipulationSetup setup(loadProblem(test::problemPath("06_inhand_t_shape")));
    setup.setup();
    ompl::base::PlannerTerminationCondition ptc(ompl::base::plannerNonTerminatingCondition());
    std::thread stopper([&ptc] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        ptc.terminate();
    });
    const ompl::base::PlannerStatus status = setup.getPlanner()->solve(ptc);
    stopper.join();
    EXPECT_NE(status, ompl::base::PlannerStatus::CRASH);
}

// One goal expansion of the start node and nothing else, under a chosen relocation policy.
class GoalExpansionProbe : public ContactModeRRT {
public:
    GoalExpansionProbe(const ompl::control::SpaceInformationPtr& si, Relocation relocation)
        : ContactModeRRT(si, "GoalExpansionProbe"), relocation_(relocation) {}

    // A child of the start node: whether its fingers were relocated first, the environment
    // contact states of its move, and whether it ended in the goal.
    struct Child {
        bool relocated;
        std::vector<ContactState> mode;
        bool inGoal;
    };
    std::vector<Child> children() const {
        std::vector<Child> children;
        const Motion* root = motions_.front().get();
        for (const std::unique_ptr<Motion>& motion : motions_) {
            if (motion->intermediate || motion->parent == nullptr) continue;
            Child child{motion->parent != root, {}, pdef_->getGoal()->isSatisfied(motion->state)};
            for (const FeatureMode& contact : motion->control->as<ControlType>()->move.mode) {
                child.mode.push_back(contact.state);
            }
            children.push_back(std::move(child));
        }
        return children;
    }

protected:
    // The first iteration grows the start node; the iteration limit stops the search after it.
    void iterate(const ompl::base::PlannerTerminationCondition& ptc) override {
        if (iterations_++ > 0) return;
        Motion* root = motions_.front().get();
        growNode(root, goalTargetFor(*root), relocation_, ptc);
    }

private:
    Relocation relocation_;
};

TEST(ContactModeRRT, AGoalExpansionRegraspsWhereTheHeldFingersStopShortOfTheGoal) {
    // Problem 01 with one finger high on the left face and one on the top face: they pivot the
    // block about its right corner toward the goal but cannot lower it past the balance point, so
    // the held motion stops short of the goal. Under kWhenHeldFallsShort (goal expansion) the same
    // mode is also tried with relocated grasps; under kWhenHeldCannotMove (growth toward a random
    // sample) a mode whose held motion moved the block is never relocated.
    Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    problem.initialFingers = {Vector2(-1.0, 0.8), Vector2(0.38, 1.0)};
    for (const bool fallsShort : {true, false}) {
        SCOPED_TRACE(fallsShort ? "kWhenHeldFallsShort" : "kWhenHeldCannotMove");
        ManipulationSetup setup(problem);
        const auto relocation = fallsShort ? ContactModeRRT::Relocation::kWhenHeldFallsShort
                                           : ContactModeRRT::Relocation::kWhenHeldCannotMove;
        auto probe = std::make_shared<GoalExpansionProbe>(setup.getSpaceInformation(), relocation);
        setup.setPlanner(probe);
        setup.setup();
        // The limit is tested inside the integrations: a limit of 2 lets the first iteration finish.
        setup.solve(iterationLimit(*probe, 2));
        const std::vector<GoalExpansionProbe::Child> children = probe->children();
        std::size_t heldShort = 0;
        std::size_t relocatedAfterHeld = 0;
        for (const GoalExpansionProbe::Child& held : children) {
            if (held.relocated) continue;
            EXPECT_FALSE(held.inGoal);
            ++heldShort;
            relocatedAfterHeld += std::count_if(children.begin(), children.end(), [&](const auto& other) {
                return other.relocated && other.mode == held.mode;
            });
        }
        EXPECT_GT(heldShort, 0u) << "the held fingers move the block";
        EXPECT_EQ(relocatedAfterHeld > 0, fallsShort);
    }
}

TEST(ContactModeRRT, ReportsAnInvalidStart) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    ompl::base::ScopedState<> start(setup.manipulationSpace());
    ManipulationStateSpace::setPose(start.get(), setup.model().problem().start);
    // A finger in the middle of the bottom face: its disk is inside the table.
    ManipulationStateSpace::setFinger(start.get(), 0,
                                      setup.model().problem().objectOutline.project(Vector2(0.0, -1.0)));
    setup.setStartState(start);
    setup.setup();
    EXPECT_EQ(setup.getPlanner()->solve(0.1), ompl::base::PlannerStatus::INVALID_START);
}

}  // namespace
}  // namespace cmgp
