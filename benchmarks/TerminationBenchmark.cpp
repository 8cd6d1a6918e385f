// Termination latency: how long solve() takes to return after its termination condition fires, for
// every planner ManipulationSetup offers (ContactModeRRT, ContactModeTree and OMPL's control RRT,
// KPIECE1, SST, EST and PDST) on every reference problem. The target is 50 ms.
//
// Two ways to fire, each at a pseudo-random moment 2-300 ms into the solve (log-uniform, fixed
// sequence: many early moments, since ContactModeRRT solves most problems in well under a second),
// when the planner is almost always inside an extension (mode enumeration, QPs, integration):
// - deadline: the condition's function starts returning true at the moment (polled by the planner);
// - terminate: another thread calls ptc.terminate() at the moment (as ParallelPlan and `cmgp plan`'s
//   callers do).
// The manual time of each iteration is the latency (return time - firing time). Counters:
// max_ms (the number to compare with 50 ms), mean_ms, samples (solves still running when the
// condition fired), early (solves that returned before it, solved; not latency samples).
//
// Run: build/benchmarks/TerminationBenchmark [--benchmark_filter=ContactModeTree] (about 3 minutes).

#include <benchmark/benchmark.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kIterations = 20;           // solves per (planner, problem, mode)
constexpr double kMinDelayMs = 2.0;       // firing moments are log-uniform in [min, max] ms
constexpr double kMaxDelayMs = 300.0;
constexpr std::uint_fast32_t kSeed = 20210530;
constexpr double kMillisecondsPerSecond = 1e3;

const std::vector<std::string> kPlanners{"ContactModeRRT", "ContactModeTree", "RRT", "KPIECE1", "SST", "EST", "PDST"};
const std::vector<std::string> kProblems{"01_move_and_pivot_block",  "02_pick_up_blade",  "03_unpacking",
                                         "04_block_up_cliff",        "05_obstacle_course", "06_inhand_t_shape",
                                         "07_narrow_passage_pushing"};

enum class Firing { kDeadline, kTerminate };

void terminationLatency(benchmark::State& state, const std::string& problemStem, const std::string& plannerName,
                        Firing firing) {
    cmgp::ManipulationSetup setup(cmgp::loadProblem(std::string(CMGP_PROBLEMS_DIR) + "/" + problemStem + ".yaml"), {},
                                  plannerName);
    setup.setup();
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> logDelayMs(std::log(kMinDelayMs), std::log(kMaxDelayMs));
    double maxLatency = 0.0, totalLatency = 0.0;
    int samples = 0, early = 0;
    for (auto _ : state) {
        setup.clear();
        const Clock::time_point start = Clock::now();
        const Clock::time_point deadline =
            start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double, std::milli>(std::exp(logDelayMs(rng))));
        Clock::time_point fired = deadline;
        Clock::time_point returned;
        if (firing == Firing::kDeadline) {
            const ompl::base::PlannerTerminationCondition ptc([deadline] { return Clock::now() >= deadline; });
            setup.solve(ptc);
            returned = Clock::now();
        } else {
            ompl::base::PlannerTerminationCondition ptc([] { return false; });
            std::thread stopper([&ptc, &fired, deadline] {
                std::this_thread::sleep_until(deadline);
                fired = Clock::now();
                ptc.terminate();
            });
            setup.solve(ptc);
            returned = Clock::now();
            stopper.join();
        }
        if (returned < fired) {
            ++early;
            state.SetIterationTime(0.0);
            continue;
        }
        const double latency = std::chrono::duration<double>(returned - fired).count();
        state.SetIterationTime(latency);
        maxLatency = std::max(maxLatency, latency);
        totalLatency += latency;
        ++samples;
    }
    state.counters["max_ms"] = maxLatency * kMillisecondsPerSecond;
    state.counters["mean_ms"] = samples > 0 ? totalLatency / samples * kMillisecondsPerSecond : 0.0;
    state.counters["samples"] = samples;
    state.counters["early"] = early;
}

// Seeds OMPL before any RNG exists and registers one benchmark per (planner, problem, firing).
const bool kRegistered = [] {
    ompl::RNG::setSeed(kSeed);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const std::string& planner : kPlanners) {
        for (const std::string& problem : kProblems) {
            for (const Firing firing : {Firing::kDeadline, Firing::kTerminate}) {
                const std::string name = planner + "/" + problem + "/" +
                                         (firing == Firing::kDeadline ? "deadline" : "terminate");
                benchmark::RegisterBenchmark(name.c_str(), terminationLatency, problem, planner, firing)
                    ->UseManualTime()
                    ->Iterations(kIterations)
                    ->Unit(benchmark::kMillisecond);
            }
        }
    }
    return true;
}();

}  // namespace
