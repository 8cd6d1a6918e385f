// How planning cost grows with the scene: ContactModeRRT for a fixed number of iterations on
// generated scenes with 10, 100, 1000 and 10000 environment obstacles (ScalingScene.h: the same
// neighbourhood, a floor and nine boxes within reach, plus far boxes the object never reaches) and a
// regular-polygon object with 4, 8 or 16 vertices resting on the floor. BM_ContactModeRRTScaling reports per planner
// iteration and per kernel call:
// ms_per_iteration (wall time / iterations), us_per_integration (FORWARD-INTEGRATE seconds /
// integrations) and us_per_integration_step (the same per integration step: one mode QP, exponential
// and contact query), us_per_enumeration (contact detection + mode enumeration seconds / enumerations),
// plus tree nodes. The goal is unreachable (a 1 mm region inside the floor) and never drawn as a
// target, so every solve runs all its iterations on uniformly random targets. The contact queries
// alone: ContactScalingBenchmark.
// Run: build/benchmarks/ScalingBenchmark (add --benchmark_format=csv for a table).

#include <benchmark/benchmark.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "ScalingScene.h"

namespace {

using namespace cmgp;

constexpr std::size_t kPlannerIterations = 20;

// Seeds OMPL before any RNG exists (benchmark_main provides main()).
const bool kSeeded = [] {
    ompl::RNG::setSeed(benchmarks::kSeed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    return true;
}();

void BM_ContactModeRRTScaling(benchmark::State& state) {
    const int obstacles = static_cast<int>(state.range(0));
    const int vertices = static_cast<int>(state.range(1));
    // No goal draws: every target is uniform in the bounds (the goal, inside the floor, is unreachable).
    ManipulationSetup setup(parseProblem(benchmarks::sceneYaml(obstacles, vertices), "scaling.yaml"),
                            {{"goal_bias", "0", "ScalingBenchmark"}});
    setup.setup();
    auto planner = setup.getPlanner();
    const auto& rrt = dynamic_cast<const ContactModeRRT&>(*planner);
    ContactModePlannerStatistics total;
    std::size_t iterations = 0;
    std::size_t nodes = 0;
    double solveSeconds = 0.0;
    for (auto _ : state) {
        planner->clear();
        setup.getProblemDefinition()->clearSolutionPaths();
        const auto start = std::chrono::steady_clock::now();
        planner->solve(ompl::base::PlannerTerminationCondition(
            [&rrt] { return rrt.iterations() >= kPlannerIterations; }));
        solveSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const ContactModePlannerStatistics s = rrt.statistics();
        total.integrations += s.integrations;
        total.integrationSteps += s.integrationSteps;
        total.integrationSeconds += s.integrationSeconds;
        total.modeEnumerations += s.modeEnumerations;
        total.enumerationSeconds += s.enumerationSeconds;
        iterations += rrt.iterations();
        nodes += rrt.treeNodes();
    }
    const double runs = static_cast<double>(state.iterations());
    state.counters["planner_iterations"] = static_cast<double>(iterations) / runs;
    state.counters["tree_nodes"] = static_cast<double>(nodes) / runs;
    state.counters["us_per_integration"] =
        total.integrations > 0 ? 1e6 * total.integrationSeconds / static_cast<double>(total.integrations) : 0.0;
    state.counters["us_per_integration_step"] =
        total.integrationSteps > 0 ? 1e6 * total.integrationSeconds / static_cast<double>(total.integrationSteps)
                                   : 0.0;
    state.counters["us_per_enumeration"] =
        total.modeEnumerations > 0 ? 1e6 * total.enumerationSeconds / static_cast<double>(total.modeEnumerations)
                                   : 0.0;
    state.counters["ms_per_iteration"] = iterations > 0 ? 1e3 * solveSeconds / static_cast<double>(iterations) : 0.0;
}

BENCHMARK(BM_ContactModeRRTScaling)
    ->ArgsProduct({{10, 100, 1000, 10000}, {4, 8, 16}})
    ->ArgNames({"obstacles", "vertices"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
