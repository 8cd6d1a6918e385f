// How the cost of one contact query grows with the scene: the detector's queries one by one at 1000
// fixed random poses (the same for every scene) on ScalingBenchmark's scenes with 10, 100, 1000 and
// 10000 obstacles. Reported per call: us_per_contacts (contacts()), us_per_penetration
// (penetrationDepth()) and us_per_finger_clearance (fingerClearance() of a finger disk centred at
// the pose's position, usually in free space, where the nearest obstacle is far).
// Run: build/benchmarks/ContactScalingBenchmark (add --benchmark_format=csv for a table).

#include <benchmark/benchmark.h>

#include <ompl/util/Console.h>

#include <chrono>
#include <random>
#include <vector>

#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "ScalingScene.h"

namespace {

using namespace cmgp;
using namespace cmgp::benchmarks;

constexpr std::size_t kQueryPoses = 1000;
// Query poses: x within the bounds, the object's centre between this height and the bounds' top
// (from resting on the floor, where contacts are, to among the lowest grid rows) [m].
constexpr double kQueryLowestCentre = 0.3;

const bool kQuiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    return true;
}();

/// Seconds per call of `query` over `poses`; adds its results to `checksum` so that no call is dropped.
template <typename Query>
double secondsPerCall(const std::vector<Pose2>& poses, const Query& query, double& checksum) {
    const auto start = std::chrono::steady_clock::now();
    for (const Pose2& X_WO : poses) checksum += query(X_WO);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
           static_cast<double>(poses.size());
}

void BM_ContactQueryScaling(benchmark::State& state) {
    const int obstacles = static_cast<int>(state.range(0));
    const int vertices = static_cast<int>(state.range(1));
    const ManipulationSetup setup(parseProblem(sceneYaml(obstacles, vertices), "scaling.yaml"));
    const ContactDetector& detector = setup.model().detector();
    std::mt19937_64 random(kSeed);
    std::uniform_real_distribution<double> x(-kBoundsHalfWidth, kBoundsHalfWidth);
    std::uniform_real_distribution<double> y(kQueryLowestCentre, kBoundsTop);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::vector<Pose2> poses;
    for (std::size_t i = 0; i < kQueryPoses; ++i) {
        const double px = x(random);
        const double py = y(random);
        poses.emplace_back(px, py, angle(random));
    }
    double contactsSeconds = 0.0;
    double penetrationSeconds = 0.0;
    double clearanceSeconds = 0.0;
    double checksum = 0.0;
    for (auto _ : state) {
        contactsSeconds += secondsPerCall(
            poses, [&](const Pose2& X) { return static_cast<double>(detector.contacts(X).size()); }, checksum);
        penetrationSeconds +=
            secondsPerCall(poses, [&](const Pose2& X) { return detector.penetrationDepth(X); }, checksum);
        clearanceSeconds += secondsPerCall(
            poses, [&](const Pose2& X) { return detector.fingerClearance(X.translation, kFingerRadius); }, checksum);
    }
    benchmark::DoNotOptimize(checksum);
    const double runs = static_cast<double>(state.iterations());
    state.counters["us_per_contacts"] = 1e6 * contactsSeconds / runs;
    state.counters["us_per_penetration"] = 1e6 * penetrationSeconds / runs;
    state.counters["us_per_finger_clearance"] = 1e6 * clearanceSeconds / runs;
}

BENCHMARK(BM_ContactQueryScaling)
    ->ArgsProduct({{10, 100, 1000, 10000}, {4, 8, 16}})
    ->ArgNames({"obstacles", "vertices"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
