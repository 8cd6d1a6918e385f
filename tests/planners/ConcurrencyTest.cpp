// Thread safety of the planning layer, for ThreadSanitizer (scripts/sanitize.sh runs this test in a
// -fsanitize=thread build; it also runs in every normal build):
// - two ContactModeRRT planners solve concurrently on ONE SpaceInformation (shared state space,
//   propagator, validity checker and ManipulationModel; each planner solves its QPs in a
//   ManipulationData of its own), as OMPL's ParallelPlan runs them, while a third thread keeps
//   reading every progress property and the statistics; both solutions are valid plans;
// - the same through ompl::tools::ParallelPlan on one shared ProblemDefinition, and through
//   ManipulationSetup::solveInParallel (PlannerRace, `cmgp plan --threads`);
// - OMPL's control RRT and KPIECE1 on one SpaceInformation through ParallelPlan: both propagate
//   through its one propagator at once;
// - for every planner ManipulationSetup offers, a termination fired from another thread while
//   solve() is extending the tree ends the solve. Timing is not asserted here (the 50 ms latency
//   bound is measured by benchmarks/TerminationBenchmark.cpp); the test only guards against a hang
//   with a generous bound.

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/tools/multiplan/ParallelPlan.h>

#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// Problem 01 is solved within this many iterations with the default parameters, whatever the
// planners' seeds (ContactModeRRTTest uses 400 for one seed); the bound only keeps the test short.
constexpr std::size_t kIterationBudget = 3000;
// A solve that has not returned this long after its termination is hung (not a latency bound).
constexpr auto kHangBound = std::chrono::seconds(120);
// Pause between two polls of the progress properties by the reader thread.
constexpr auto kPollPeriod = std::chrono::microseconds(200);

ompl::base::PlannerTerminationCondition iterationLimit(const ContactModeRRT& planner, std::size_t limit) {
    return ompl::base::PlannerTerminationCondition([&planner, limit] { return planner.iterations() >= limit; });
}

bool isNumber(const std::string& text) {
    if (text.empty()) return false;
    std::size_t used = 0;
    try {
        (void)std::stod(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == text.size();
}

// Reads every progress property and the statistics of `planners` until stopped; counts the reads
// and the values that are not numbers (checked by the main thread; no gtest calls off it).
class ProgressReader {
public:
    explicit ProgressReader(std::vector<const ContactModeRRT*> planners) : planners_(std::move(planners)) {
        thread_ = std::thread([this] { run(); });
    }
    ~ProgressReader() { stop(); }

    void stop() {
        done_ = true;
        if (thread_.joinable()) thread_.join();
    }
    std::size_t reads() const { return reads_.load(); }
    std::size_t badValues() const { return badValues_.load(); }

private:
    void run() {
        while (!done_) {
            for (const ContactModeRRT* planner : planners_) {
                for (const auto& [name, property] : planner->getPlannerProgressProperties()) {
                    if (!isNumber(property())) ++badValues_;
                    ++reads_;
                }
                const ContactModePlannerStatistics stats = planner->statistics();
                if (stats.enumerationSeconds < 0.0 || stats.integrationSeconds < 0.0) ++badValues_;
                if (planner->pathNodes() > planner->treeNodes() + 1) ++badValues_;
            }
            std::this_thread::sleep_for(kPollPeriod);
        }
    }

    std::vector<const ContactModeRRT*> planners_;
    std::atomic<bool> done_{false};
    std::atomic<std::size_t> reads_{0};
    std::atomic<std::size_t> badValues_{0};
    std::thread thread_;
};

// The solution stored in `pdef`, as a plan, passes the plan checker.
void expectValidPlan(const ManipulationSetup& setup, const ompl::base::ProblemDefinitionPtr& pdef) {
    ASSERT_TRUE(pdef->hasExactSolution());
    const auto* path = pdef->getSolutionPath()->as<ompl::control::PathControl>();
    ASSERT_NE(path, nullptr);
    const Plan plan = buildPlan(*setup.manipulationSpace(), path, PlanPlannerInfo{});
    EXPECT_TRUE(plan.solved);
    const PlanCheckReport report = checkPlan(setup.model().problem(), plan);
    for (const PlanViolation& v : report.violations) ADD_FAILURE() << v.step << " " << v.rule << ": " << v.message;
}

TEST(Concurrency, TwoPlannersShareOneSpaceInformationWhileProgressIsRead) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const ompl::control::SpaceInformationPtr& si = setup.getSpaceInformation();
    std::vector<ompl::base::PlannerPtr> planners;
    std::vector<ompl::base::ProblemDefinitionPtr> pdefs;
    for (int i = 0; i < 2; ++i) {
        planners.push_back(setup.allocatePlanner("ContactModeRRT"));
        ASSERT_EQ(planners.back()->getSpaceInformation(), si);
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        pdef->addStartState(setup.getProblemDefinition()->getStartState(0));
        pdef->setGoal(setup.getProblemDefinition()->getGoal());
        planners.back()->setProblemDefinition(pdef);
        planners.back()->setup();
        pdefs.push_back(pdef);
    }
    const auto& a = dynamic_cast<const ContactModeRRT&>(*planners[0]);
    const auto& b = dynamic_cast<const ContactModeRRT&>(*planners[1]);

    ProgressReader reader({&a, &b});
    ompl::base::PlannerStatus statusB;
    std::thread other([&] { statusB = planners[1]->solve(iterationLimit(b, kIterationBudget)); });
    const ompl::base::PlannerStatus statusA = planners[0]->solve(iterationLimit(a, kIterationBudget));
    other.join();
    reader.stop();

    EXPECT_EQ(statusA, ompl::base::PlannerStatus::EXACT_SOLUTION) << a.iterations() << " iterations";
    EXPECT_EQ(statusB, ompl::base::PlannerStatus::EXACT_SOLUTION) << b.iterations() << " iterations";
    EXPECT_GT(reader.reads(), 0u);
    EXPECT_EQ(reader.badValues(), 0u);
    for (const auto& pdef : pdefs) expectValidPlan(setup, pdef);
    // Both trees are still readable after the threads are gone.
    for (const auto& planner : planners) {
        ompl::base::PlannerData data(si);
        planner->getPlannerData(data);
        EXPECT_GT(data.numVertices(), 1u);
    }
}

TEST(Concurrency, ParallelPlanRunsTwoPlannersOnOneProblemDefinition) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const ompl::base::ProblemDefinitionPtr& pdef = setup.getProblemDefinition();
    ompl::tools::ParallelPlan parallel(pdef);
    std::vector<ompl::base::PlannerPtr> planners;
    for (const char* name : {"ContactModeRRT", "ContactModeTree"}) {
        planners.push_back(setup.allocatePlanner(name));
        planners.back()->setProblemDefinition(pdef);
        planners.back()->setup();
        parallel.addPlanner(planners.back());
    }
    const auto& a = dynamic_cast<const ContactModeRRT&>(*planners[0]);
    const auto& b = dynamic_cast<const ContactModeRRT&>(*planners[1]);
    ProgressReader reader({&a, &b});
    // Both stop at the budget, or as soon as one has a solution (no hybridisation: control paths).
    const ompl::base::PlannerTerminationCondition ptc(
        [&a, &b] { return a.iterations() >= kIterationBudget && b.iterations() >= kIterationBudget; });
    const ompl::base::PlannerStatus status = parallel.solve(ptc, 1, 2, false);
    reader.stop();
    EXPECT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(reader.badValues(), 0u);
    expectValidPlan(setup, pdef);
}

TEST(Concurrency, StockPlannersShareOnePropagatorAndValidityChecker) {
    // OMPL's control RRT and KPIECE1 propagate step by step through the one QuasistaticPropagator
    // of the SpaceInformation they share, each thread solving in its own ManipulationData
    // (ManipulationModel::threadData()); both stop at the first solution (problem 01 takes them a
    // fraction of a second), the time limit only guards against a hang. Run under ThreadSanitizer,
    // this is the test of threadData().
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const ompl::base::ProblemDefinitionPtr& pdef = setup.getProblemDefinition();
    ompl::tools::ParallelPlan parallel(pdef);
    for (const char* name : {"RRT", "KPIECE1"}) {
        const ompl::base::PlannerPtr planner = setup.allocatePlanner(name);
        planner->setProblemDefinition(pdef);
        planner->setup();
        parallel.addPlanner(planner);
    }
    const ompl::base::PlannerTerminationCondition hang = ompl::base::timedPlannerTerminationCondition(
        static_cast<double>(std::chrono::duration_cast<std::chrono::seconds>(kHangBound).count()));
    ASSERT_EQ(parallel.solve(hang, 1, 1, false), ompl::base::PlannerStatus::EXACT_SOLUTION);
    // Random contact modes give no physically valid plan; what the threads share must still have
    // propagated every edge as a replay does (OMPL's check() propagates the controls again).
    const auto* path = pdef->getSolutionPath()->as<ompl::control::PathControl>();
    ASSERT_NE(path, nullptr);
    EXPECT_GT(path->getControlCount(), 0u);
    EXPECT_TRUE(path->check());
}

TEST(Concurrency, SolveInParallelKeepsTheSolutionOfOneOfItsPlanners) {
    // `cmgp plan --threads 3`: three planners on the setup's SpaceInformation, each with its own
    // problem definition and goal; afterwards the setup holds the winner's planner and solution.
    for (const PlannerRace::Rule rule : {PlannerRace::Rule::kFewestIterations, PlannerRace::Rule::kFirstInTime}) {
        ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
        setup.setup();
        const ompl::base::PlannerStatus status = setup.solveInParallel(
            3, [](const ContactModeRRT& planner) { return iterationLimit(planner, kIterationBudget); }, rule);
        EXPECT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
        ASSERT_TRUE(setup.haveSolutionPath());
        EXPECT_EQ(setup.getPlanner()->getProblemDefinition(), setup.getProblemDefinition());
        expectValidPlan(setup, setup.getProblemDefinition());
    }
}

class TerminationTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TerminationTest, TerminationFromAnotherThreadEndsASolveInProgress) {
    // Problem 06 (in-hand T) is not solved in the first moments by any planner, so the solve is
    // extending its tree when the other thread terminates it.
    ManipulationSetup setup(loadProblem(test::problemPath("06_inhand_t_shape")), {}, GetParam());
    setup.setup();
    const auto* modePlanner = dynamic_cast<const ContactModeRRT*>(setup.getPlanner().get());
    ompl::base::PlannerTerminationCondition ptc([] { return false; });
    std::future<ompl::base::PlannerStatus> solve =
        std::async(std::launch::async, [&setup, &ptc] { return setup.solve(ptc); });
    // Wait for the first completed iteration (mode planners) or a moment of work (OMPL's).
    const auto started = std::chrono::steady_clock::now();
    if (modePlanner != nullptr) {
        while (modePlanner->iterations() == 0 && std::chrono::steady_clock::now() - started < kHangBound) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        EXPECT_GT(modePlanner->iterations(), 0u);
    } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ptc.terminate();
    ASSERT_EQ(solve.wait_for(kHangBound), std::future_status::ready) << GetParam() << " did not stop";
    const ompl::base::PlannerStatus status = solve.get();
    EXPECT_NE(status, ompl::base::PlannerStatus::CRASH);
}

INSTANTIATE_TEST_SUITE_P(Planners, TerminationTest,
                         ::testing::Values("ContactModeRRT", "ContactModeTree", "RRT", "KPIECE1", "SST"));

}  // namespace
}  // namespace cmgp
