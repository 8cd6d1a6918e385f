// Query time of the contact detector on the seven reference problems: contacts(), signedDistance()
// and fingerClearance() at the start pose and at poses near contact (docs/contacts.md section 5
// budgets 2-6 us per contact-set query). Each benchmark cycles through the problem's query poses,
// so the reported time is the mean per query; the median over kRepetitions repetitions is reported.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/io/ProblemLoader.h"

namespace {

using cmgp::kPi;

constexpr int kRepetitions = 9;
constexpr int kProblemCount = 7;
constexpr int kPosesPerProblem = 64;
constexpr unsigned kSeed = 5;

// Perturbation of the query poses around the start pose (translation [m], rotation [rad]).
constexpr double kTranslationJitter = 2e-3;
constexpr double kRotationJitter = 0.05;
// Poses are moved along a random direction, at most this far [m], until their signed distance
// lies in [kTargetLow, kTargetHigh] [m] (near contact, within the default contact band).
constexpr double kSearchRange = 3.0;
constexpr double kSearchStep = 0.05;
constexpr double kTargetLow = -5e-4;
constexpr double kTargetHigh = 5e-3;
constexpr int kBisectionSteps = 60;
// signedDistance() is queried with this cap [m].
constexpr double kDistanceCap = 0.1;

struct Workload {
    std::string name;
    cmgp::Problem problem;
    std::unique_ptr<cmgp::ContactDetector> detector;
    std::vector<cmgp::Pose2> poses;       // start pose first
    std::vector<cmgp::Vector2> fingers;   // world-frame finger centres on the outline at those poses
    double averageContacts{0.0};
};

std::vector<std::string> problemPaths() {
    std::vector<std::string> paths;
    for (const auto& entry : std::filesystem::directory_iterator(CMGP_PROBLEMS_DIR)) {
        if (entry.path().extension() == ".yaml") paths.push_back(entry.path().string());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

// Moves X along u until its signed distance lands in the target window; X itself when no crossing
// is found within the search range.
cmgp::Pose2 nearContact(const cmgp::ContactDetector& detector, const cmgp::Pose2& X, const cmgp::Vector2& u,
                        double target) {
    const auto phi = [&](double s) { return detector.signedDistance(cmgp::Pose2(X.translation + s * u, X.theta), 1.0); };
    const bool startBelow = phi(0.0) < target;
    for (double s = kSearchStep; s <= kSearchRange; s += kSearchStep) {
        if ((phi(s) < target) == startBelow) continue;
        double lo = s - kSearchStep;
        double hi = s;
        for (int i = 0; i < kBisectionSteps; ++i) {
            const double mid = 0.5 * (lo + hi);
            (((phi(mid) < target) == startBelow) ? lo : hi) = mid;
        }
        return cmgp::Pose2(X.translation + hi * u, X.theta);
    }
    return X;
}

Workload makeWorkload(const std::string& path) {
    Workload w;
    w.problem = cmgp::loadProblem(path);
    w.name = w.problem.name;
    std::vector<cmgp::Polygon> environment;
    for (const cmgp::Obstacle& obstacle : w.problem.environment) environment.push_back(obstacle.polygon);
    w.detector = std::make_unique<cmgp::ContactDetector>(w.problem.objectPieces, environment);

    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::uniform_real_distribution<double> window(kTargetLow, kTargetHigh);
    std::uniform_real_distribution<double> arc(0.0, w.problem.objectOutline.perimeter());
    w.poses.push_back(w.problem.start);
    while (static_cast<int>(w.poses.size()) < kPosesPerProblem) {
        const cmgp::Pose2 jittered(w.problem.start.x() + kTranslationJitter * unit(rng),
                                   w.problem.start.y() + kTranslationJitter * unit(rng),
                                   w.problem.start.theta + kRotationJitter * unit(rng));
        const double direction = angle(rng);
        w.poses.push_back(nearContact(*w.detector, jittered, {std::cos(direction), std::sin(direction)}, window(rng)));
    }
    std::size_t total = 0;
    for (const cmgp::Pose2& X : w.poses) {
        total += w.detector->contacts(X).size();
        w.fingers.push_back(X.transformPoint(w.problem.objectOutline.at(arc(rng)).point));
    }
    w.averageContacts = static_cast<double>(total) / static_cast<double>(w.poses.size());
    return w;
}

const std::vector<Workload>& workloads() {
    static const std::vector<Workload> all = [] {
        std::vector<Workload> loaded;
        for (const std::string& path : problemPaths()) loaded.push_back(makeWorkload(path));
        return loaded;
    }();
    return all;
}

const Workload& workload(benchmark::State& state) {
    const Workload& w = workloads().at(static_cast<std::size_t>(state.range(0)));
    state.SetLabel(w.name);
    return w;
}

void BM_Contacts(benchmark::State& state) {
    const Workload& w = workload(state);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(w.detector->contacts(w.poses[i]));
        i = (i + 1) % w.poses.size();
    }
    state.counters["contacts_per_query"] = w.averageContacts;
}

void BM_ContactsAtStart(benchmark::State& state) {
    const Workload& w = workload(state);
    for (auto _ : state) benchmark::DoNotOptimize(w.detector->contacts(w.poses.front()));
}

void BM_SignedDistance(benchmark::State& state) {
    const Workload& w = workload(state);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(w.detector->signedDistance(w.poses[i], kDistanceCap));
        i = (i + 1) % w.poses.size();
    }
}

void BM_FingerClearance(benchmark::State& state) {
    const Workload& w = workload(state);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(w.detector->fingerClearance(w.fingers[i], w.problem.fingerRadius));
        i = (i + 1) % w.fingers.size();
    }
}

void BM_Overlaps(benchmark::State& state) {
    const Workload& w = workload(state);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(w.detector->overlaps(w.poses[i]));
        i = (i + 1) % w.poses.size();
    }
}

}  // namespace

BENCHMARK(BM_Contacts)->DenseRange(0, kProblemCount - 1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_ContactsAtStart)->DenseRange(0, kProblemCount - 1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_SignedDistance)->DenseRange(0, kProblemCount - 1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_FingerClearance)->DenseRange(0, kProblemCount - 1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_Overlaps)->DenseRange(0, kProblemCount - 1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
