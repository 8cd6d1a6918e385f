// Cost of the path simplifier run to its end on one planner solution per reference problem (seed 1,
// the solution of ContactModeRRT within kPlannerIterations): the time of
// ContactModePathSimplifier::simplify() with no time limit, which is deterministic for the seed, so
// the work measured is the same in every repetition and on every machine. The counters give the
// plan's relocations, mode switches and length after simplification.
// Run with --benchmark_repetitions=N for medians.

#include <benchmark/benchmark.h>

#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModePathSimplifier.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"

namespace {

using namespace cmgp;

// The planner's iteration limit, as in `cmgp plan --max-iterations`: enough for seed 1 of every
// reference problem.
constexpr std::size_t kPlannerIterations = 3000;
// The seed of the planner and of the simplifier's relocation draws.
constexpr std::uint_fast32_t kSeed = 1;

void simplify(benchmark::State& state, const std::string& stem) {
    ompl::RNG::setSeed(kSeed);
    const Problem problem = loadProblem(std::string(CMGP_PROBLEMS_DIR) + "/" + stem + ".yaml");
    ManipulationSetup setup(problem);
    setup.setup();
    const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
    setup.solve(ompl::base::PlannerTerminationCondition(
        [&planner] { return planner.iterations() >= kPlannerIterations; }));
    if (!setup.haveExactSolutionPath()) {
        state.SkipWithError("the planner found no solution within its iterations");
        return;
    }
    const ompl::control::PathControl solution = setup.getSolutionPath();
    const ompl::base::PlannerTerminationCondition never([] { return false; });
    ContactModePathSimplifier::Report report;
    for (auto _ : state) {
        state.PauseTiming();
        ompl::control::PathControl path = solution;
        ContactModePathSimplifier simplifier(setup.getSpaceInformation(), setup.getGoal());
        simplifier.setSeed(kSeed);
        state.ResumeTiming();
        report = simplifier.simplify(path, never);
        benchmark::DoNotOptimize(path);
    }
    state.counters["relocations"] = static_cast<double>(report.after.relocations);
    state.counters["mode_switches"] = static_cast<double>(report.after.modeSwitches);
    state.counters["length"] = report.after.length;
}

BENCHMARK_CAPTURE(simplify, 01_move_and_pivot_block, std::string("01_move_and_pivot_block"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simplify, 03_unpacking, std::string("03_unpacking"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simplify, 05_obstacle_course, std::string("05_obstacle_course"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simplify, 07_narrow_passage_pushing, std::string("07_narrow_passage_pushing"))
    ->Unit(benchmark::kMillisecond);

}  // namespace
