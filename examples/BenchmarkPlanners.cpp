// Benchmarks ContactModeRRT against OMPL's stock control RRT (random contact modes, no mode
// guidance) on one problem with ompl::tools::Benchmark, and writes an OMPL benchmark log.
//
//   example_BenchmarkPlanners PROBLEM.yaml LOG [RUNS] [TIME_LIMIT_S]
//
// Both planners run on the same SpaceInformation (state space, propagator, validity checker).
// addPlanColumns() gives every run the plan columns `cmgp bench` records (does the plan pass
// `cmgp check`?). The log loads into a database with `ompl_benchmark_statistics LOG -d bench.db`.

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <exception>
#include <iostream>
#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanColumns.h"

namespace {

constexpr unsigned long kSeed = 1;
constexpr unsigned int kDefaultRuns = 2;
constexpr double kDefaultTimeLimitSeconds = 1.0;
constexpr double kMemoryLimitMegabytes = 4096.0;
constexpr double kProgressPeriodSeconds = 0.1;

}  // namespace

int main(int argc, char** argv) {
    ompl::RNG::setSeed(kSeed);  // before any random number generator exists; Benchmark logs it
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    if (argc < 3 || argc > 5) {
        std::cerr << "usage: " << argv[0] << " PROBLEM.yaml LOG [RUNS] [TIME_LIMIT_S]\n";
        return 1;
    }
    try {
        const unsigned int runs = argc > 3 ? std::stoul(argv[3]) : kDefaultRuns;
        const double timeLimit = argc > 4 ? std::stod(argv[4]) : kDefaultTimeLimitSeconds;  // per run
        const cmgp::Problem problem = cmgp::loadProblem(argv[1]);
        cmgp::ManipulationSetup setup(problem);

        ompl::tools::Benchmark benchmark(setup, problem.name);
        benchmark.addExperimentParameter("problem", "VARCHAR", problem.name);
        cmgp::addPlanColumns(benchmark, setup);
        // allocatePlanner() builds any of ManipulationSetup::plannerNames() on the setup's SpaceInformation.
        for (const char* name : {"ContactModeRRT", "RRT"}) benchmark.addPlanner(setup.allocatePlanner(name));

        // Control paths are never simplified (simplify = false); OMPL's own console output stays off.
        const ompl::tools::Benchmark::Request request(timeLimit, kMemoryLimitMegabytes, runs, kProgressPeriodSeconds,
                                                      /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                                      /*simplify=*/false);
        benchmark.benchmark(request);
        benchmark.saveResultsToFile(argv[2]);

        // The recorded runs, as they appear in the log: one property map per run.
        for (const auto& planner : benchmark.getRecordedExperimentData().planners) {
            unsigned int solved = 0;
            unsigned int valid = 0;
            double totalTime = 0.0;
            for (const auto& run : planner.runs) {
                const bool solvedRun = run.at("solved BOOLEAN") == "1";
                solved += solvedRun ? 1 : 0;
                valid += solvedRun && run.count("plan valid BOOLEAN") && run.at("plan valid BOOLEAN") == "1" ? 1 : 0;
                totalTime += std::stod(run.at("time REAL"));
            }
            std::cout << planner.name << ": " << solved << "/" << planner.runs.size() << " solved, " << valid
                      << " valid, mean time " << totalTime / planner.runs.size() << " s\n";
        }
        std::cout << "log written to " << argv[2] << "\n";
        return 0;
    } catch (const std::exception& error) {
        std::cerr << argv[0] << ": error: " << error.what() << "\n";
        return 1;
    }
}
