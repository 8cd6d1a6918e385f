// Cost of the mechanics kernels on reference-problem situations: one CLOSEST-FEASIBLE-VEL call and
// one FORWARD-INTEGRATE call for problem 01 (push along the table), problem 07 (planar push) and
// problem 06 (the T pinched between two fingers). Run with --benchmark_repetitions=N for medians.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/mechanics/ModeQp.h"

namespace {

using namespace cmgp;

Contact fingerAt(double px, double py, double nx, double ny) {
    Contact c;
    c.point = Vector2(px, py);
    c.normal = Vector2(nx, ny);
    return c;
}

/// A loaded problem with its detector, a mode at the start, fingers, a desired step and a target.
struct Situation {
    Problem problem;
    ContactDetector detector;
    ContactMode mode;
    std::vector<Contact> fingers_O;
    Twist2 V_desired;
    Pose2 target;

    Situation(const std::string& stem, ContactState envState, std::vector<Contact> fingers, const Twist2& V,
              const Pose2& goal)
        : problem(loadProblem(std::string(CMGP_PROBLEMS_DIR) + "/" + stem + ".yaml")),
          detector(problem.objectPieces, environmentOf(problem)),
          fingers_O(std::move(fingers)),
          V_desired(V),
          target(goal) {
        mode = ContactMode(std::vector<ContactState>(detector.contacts(problem.start).size(), envState));
    }

    static std::vector<Polygon> environmentOf(const Problem& p) {
        std::vector<Polygon> pieces;
        for (const Obstacle& obstacle : p.environment) pieces.push_back(obstacle.polygon);
        return pieces;
    }
};

// Problem 01: the 2 x 2 block slides right on the table (mode rr), pushed on its left face.
Situation problem01() {
    return Situation("01_move_and_pivot_block", ContactState::kRightSlide, {fingerAt(-1.0, 0.0, 1.0, 0.0)},
                     Twist2(0.1, 0.0, 0.0), Pose2(3.0, 1.0, 0.0));
}

// Problem 07: one finger under the block pushes it up the left corridor (planar, no contacts).
Situation problem07() {
    return Situation("07_narrow_passage_pushing", ContactState::kSeparate, {fingerAt(0.0, -1.0, 0.0, 1.0)},
                     Twist2(0.0, 0.1, 0.0), Pose2(-2.0, -0.25, 0.0));
}

// Problem 06: the T pinched at its bar by the two initial fingers, turned in the hand.
Situation problem06() {
    return Situation("06_inhand_t_shape", ContactState::kSeparate,
                     {fingerAt(-0.5, 0.25, 1.0, 0.0), fingerAt(0.5, 0.25, -1.0, 0.0)}, Twist2(0.0, 0.02, 0.05),
                     Pose2(0.0, 0.1, 0.3));
}

void closestFeasibleVelocity(benchmark::State& state, Situation (*make)()) {
    Situation s = make();
    ModeQp qp(MechanicsModel::fromProblem(s.problem));
    const std::vector<Contact> environment_O = toObjectFrame(s.detector.contacts(s.problem.start), s.problem.start);
    for (auto _ : state) {
        ModeQpResult result =
            qp.closestFeasibleVelocity(s.problem.start, environment_O, s.mode, s.fingers_O, s.V_desired);
        benchmark::DoNotOptimize(result);
    }
}

void integrate(benchmark::State& state, Situation (*make)()) {
    Situation s = make();
    ForwardIntegrator integrator(s.problem, s.detector);
    ManipulationData data(MechanicsModel::fromProblem(s.problem));
    const FingerContacts fingers(s.fingers_O.begin(), s.fingers_O.end());
    std::size_t steps = 0;
    for (auto _ : state) {
        IntegrationResult result = integrator.integrate(data, s.problem.start, s.mode, fingers, s.target);
        steps = result.steps();
        benchmark::DoNotOptimize(result);
    }
    state.counters["steps"] = static_cast<double>(steps);
}

// One propagator step (QuasistaticPropagator), with the data it makes per call or with one data
// reused: the difference is what keeping the propagator reentrant without a lock costs.
void step(benchmark::State& state, Situation (*make)(), bool freshData) {
    Situation s = make();
    ForwardIntegrator integrator(s.problem, s.detector);
    const MechanicsModel mechanics = MechanicsModel::fromProblem(s.problem);
    ManipulationData reused(mechanics);
    const FingerContacts fingers(s.fingers_O.begin(), s.fingers_O.end());
    const MoveCommand command = integrator.moveCommand(s.problem.start, s.mode, s.target);
    for (auto _ : state) {
        if (freshData) {
            ManipulationData data(mechanics);
            benchmark::DoNotOptimize(integrator.step(data, s.problem.start, fingers, command));
        } else {
            benchmark::DoNotOptimize(integrator.step(reused, s.problem.start, fingers, command));
        }
    }
}

BENCHMARK_CAPTURE(closestFeasibleVelocity, problem01_push, &problem01);
BENCHMARK_CAPTURE(closestFeasibleVelocity, problem07_planar_push, &problem07);
BENCHMARK_CAPTURE(closestFeasibleVelocity, problem06_pinch, &problem06);
BENCHMARK_CAPTURE(integrate, problem01_push, &problem01)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(integrate, problem07_planar_push, &problem07)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(integrate, problem06_pinch, &problem06)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step, problem01_push_reused_data, &problem01, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step, problem01_push_fresh_data, &problem01, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step, problem06_pinch_reused_data, &problem06, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step, problem06_pinch_fresh_data, &problem06, true)->Unit(benchmark::kMicrosecond);

}  // namespace
