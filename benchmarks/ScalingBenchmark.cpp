// How planning cost grows with the scene: ContactModeRRT for a fixed number of iterations on
// generated scenes with 10, 100 and 1000 environment obstacles (a floor plus a grid of small boxes
// above the object, some of them inside the reachable region) and a regular-polygon object with 4,
// 8 or 16 vertices resting on the floor. Reported per planner iteration and per kernel call:
// ms_per_iteration (wall time / iterations), us_per_integration (FORWARD-INTEGRATE seconds /
// integrations) and us_per_integration_step (the same per integration step: one mode QP, exponential
// and contact query), us_per_enumeration (contact detection + mode enumeration seconds / enumerations),
// plus tree nodes. The goal is unreachable (a 1 mm region inside the floor) and never drawn as a
// target, so every solve runs all its iterations on uniformly random targets.
// Run: build/benchmarks/ScalingBenchmark (add --benchmark_format=csv for a table).

#include <benchmark/benchmark.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"

namespace {

using namespace cmgp;

constexpr std::uint_fast32_t kSeed = 20210530;
constexpr std::size_t kPlannerIterations = 20;
constexpr double kObjectRadius = 0.5;     // circumradius of the object [m]
constexpr double kObstacleSize = 0.1;     // side of a grid box [m]
constexpr double kGridSpacing = 0.5;      // between grid boxes [m]
constexpr double kGridBottom = 2.5;       // lowest grid row [m], above the object's reach at the start
constexpr int kGridColumns = 40;          // grid boxes per row
constexpr double kPi = 3.14159265358979323846;

// Seeds OMPL before any RNG exists (benchmark_main provides main()).
const bool kSeeded = [] {
    ompl::RNG::setSeed(kSeed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    return true;
}();

/// A vertical-world scene: `obstacles` convex obstacles (a floor and obstacles - 1 grid boxes) and a
/// regular `vertices`-gon with a flat bottom edge resting on the floor, two fingers.
std::string sceneYaml(int obstacles, int vertices) {
    std::ostringstream yaml;
    yaml.precision(17);
    yaml << "format: cmgp-problem/1\nname: scaling_" << obstacles << "_" << vertices << "\n"
         << "world: {type: vertical, gravity: [0.0, -9.81]}\nobject:\n  pieces:\n    - [";
    for (int k = 0; k < vertices; ++k) {
        const double angle = -kPi / 2.0 + kPi / vertices + 2.0 * kPi * k / vertices;
        yaml << (k == 0 ? "" : ", ") << "[" << kObjectRadius * std::cos(angle) << ", " << kObjectRadius * std::sin(angle)
             << "]";
    }
    yaml << "]\n  mass: 1.0\nenvironment:\n"
         << "  - {name: floor, box: {center: [0.0, -0.5], size: [40.0, 1.0], angle: 0.0}}\n";
    for (int i = 0; i + 1 < obstacles; ++i) {
        const double x = (i % kGridColumns - kGridColumns / 2) * kGridSpacing;
        const double y = kGridBottom + (i / kGridColumns) * kGridSpacing;
        yaml << "  - {name: box" << i << ", box: {center: [" << x << ", " << y << "], size: [" << kObstacleSize << ", "
             << kObstacleSize << "], angle: 0.0}}\n";
    }
    const double apothem = kObjectRadius * std::cos(kPi / vertices);
    yaml << "friction: {environment: 0.3, manipulator: 0.8}\n"
         << "fingers: {count: 2, radius: 0.1}\n"
         << "start: [0.0, " << apothem << ", 0.0]\n"
         << "goal: {pose: [0.0, -2.0, 0.0], tolerance: [0.001, 0.001, null]}\n"
         << "bounds: [[-5.0, 5.0], [0.0, 5.0], [-3.14159, 3.14159]]\n";
    return yaml.str();
}

void BM_ContactModeRRTScaling(benchmark::State& state) {
    const int obstacles = static_cast<int>(state.range(0));
    const int vertices = static_cast<int>(state.range(1));
    // No goal draws: every target is uniform in the bounds (the goal, inside the floor, is unreachable).
    ManipulationSetup setup(parseProblem(sceneYaml(obstacles, vertices), "scaling.yaml"),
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
    ->ArgsProduct({{10, 100, 1000}, {4, 8, 16}})
    ->ArgNames({"obstacles", "vertices"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
