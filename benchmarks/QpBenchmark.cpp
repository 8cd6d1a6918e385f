// Micro-benchmark of ActiveSetQpSolver (docs/mechanics.md 6.7): (a) the mode QPs of fixtures F1,
// F3, F4 and F7 in the reference formulation of mechanics.md 5.2, (b) random dense known-solution
// problems of the sizes of the 6.7 table. Run with
//   QpBenchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <limits>
#include <random>
#include <vector>

#include <Eigen/QR>

#include "cmgp/qp/ActiveSetQpSolver.h"

namespace {

using cmgp::MatrixX;
using cmgp::QpProblem;
using cmgp::Vector2;
using cmgp::Vector3;
using cmgp::VectorX;

enum class Role { kFinger, kSeparate, kFixed, kRightSlide };

struct FixtureContact {
    Vector2 point;   // object frame
    Vector2 normal;  // unit, into the object
    double mu{0.0};
    Role role{Role::kFinger};
};

constexpr double kWeight = 10.0;    // m g of the fixtures
constexpr double kFingerMu = 0.8;   // mu_m
constexpr double kFloorMu = 0.3;    // mu_e

void appendRow(MatrixX& A, VectorX& b, const VectorX& row, double rhs) {
    const Eigen::Index m = A.rows();
    A.conservativeResize(m + 1, row.size());
    b.conservativeResize(m + 1);
    A.row(m) = row.transpose();
    b[m] = rhs;
}

// The reference formulation of mechanics.md 5.2 (d = 0, theta = 0, fingers first): variables
// [xi; (f_n, f_t+, f_t-) per contact], P = diag(1, 1, 1, {0.001, 0.001, 0.005} per contact).
QpProblem referenceModeQp(const std::vector<FixtureContact>& contacts, const Vector3& vDesired, bool planar) {
    const int n = 3 + 3 * static_cast<int>(contacts.size());
    VectorX diagonal(n);
    diagonal.head(3).setOnes();
    for (std::size_t i = 0; i < contacts.size(); ++i) diagonal.segment(3 + 3 * i, 3) = Vector3(0.001, 0.001, 0.005);
    QpProblem qp;
    qp.H = diagonal.asDiagonal();
    qp.g = VectorX::Zero(n);
    qp.g.head(3) = -vDesired;
    qp.A_E.resize(0, n);
    qp.A_I.resize(0, n);
    MatrixX equilibrium = MatrixX::Zero(3, n);
    if (planar) equilibrium.leftCols(3) = -MatrixX(Vector3(1.0, 1.0, 5.0).asDiagonal());
    const Vector3 rhs = planar ? Vector3::Zero() : Vector3(0.0, kWeight, 0.0);
    auto unit = [n](int j) { return VectorX::Unit(n, j); };
    auto twistRow = [n](const Vector3& row) {
        VectorX v = VectorX::Zero(n);
        v.head(3) = row;
        return v;
    };
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const FixtureContact& c = contacts[i];
        const Vector2 t = cmgp::contactTangent(c.normal);
        const Vector3 a(c.normal.x(), c.normal.y(), cmgp::cross2(c.point, c.normal));
        const Vector3 b(t.x(), t.y(), cmgp::cross2(c.point, t));
        const int fn = 3 + 3 * static_cast<int>(i);
        equilibrium.col(fn) = a;
        equilibrium.col(fn + 1) = b;
        equilibrium.col(fn + 2) = -b;
        switch (c.role) {
            case Role::kSeparate:
                for (int j = fn; j < fn + 3; ++j) appendRow(qp.A_E, qp.b_E, unit(j), 0.0);
                appendRow(qp.A_I, qp.b_I, twistRow(a), 0.0);
                break;
            case Role::kFinger:
            case Role::kFixed:
                for (int j = fn; j < fn + 3; ++j) appendRow(qp.A_I, qp.b_I, unit(j), 0.0);
                appendRow(qp.A_I, qp.b_I, c.mu * unit(fn) - unit(fn + 1) - unit(fn + 2), 0.0);
                if (c.role == Role::kFixed) {
                    appendRow(qp.A_E, qp.b_E, twistRow(a), 0.0);
                    appendRow(qp.A_E, qp.b_E, twistRow(b), 0.0);
                }
                break;
            case Role::kRightSlide:
                appendRow(qp.A_I, qp.b_I, unit(fn), 0.0);
                appendRow(qp.A_E, qp.b_E, unit(fn + 2) - c.mu * unit(fn), 0.0);
                appendRow(qp.A_E, qp.b_E, unit(fn + 1), 0.0);
                appendRow(qp.A_E, qp.b_E, twistRow(a), 0.0);
                appendRow(qp.A_I, qp.b_I, twistRow(b), 0.0);
                break;
        }
    }
    for (int r = 0; r < 3; ++r) appendRow(qp.A_E, qp.b_E, equilibrium.row(r).transpose(), rhs[r]);
    return qp;
}

FixtureContact finger(double px, double py, double nx, double ny) {
    return {Vector2(px, py), Vector2(nx, ny), kFingerMu, Role::kFinger};
}

FixtureContact floorContact(double px, double py, double nx, double ny, Role role) {
    return {Vector2(px, py), Vector2(nx, ny), kFloorMu, role};
}

QpProblem fixture(int id) {
    const Vector3 push(1.0, 0.0, 0.0);
    switch (id) {
        case 1:  // F1: mode rr, n = 12
            return referenceModeQp({finger(-1, 0, 1, 0), floorContact(-1, -0.5, 0, 1, Role::kRightSlide),
                                    floorContact(1, -0.5, 0, 1, Role::kRightSlide)},
                                   push, false);
        case 3:  // F3: mode ff, 7 equality rows of rank 6, n = 12
            return referenceModeQp({finger(-1, 0, 1, 0), floorContact(-1, -0.5, 0, 1, Role::kFixed),
                                    floorContact(1, -0.5, 0, 1, Role::kFixed)},
                                   push, false);
        case 4:  // F4: planar, the finger alone, n = 6
            return referenceModeQp({finger(-1, 0, 1, 0)}, push, true);
        default:  // F7: two fingers, floor in rr, two separating wall contacts, n = 21
            return referenceModeQp({finger(-1, 0, 1, 0), finger(0.2, 0.5, 0, -1),
                                    floorContact(-1, -0.5, 0, 1, Role::kRightSlide),
                                    floorContact(1, -0.5, 0, 1, Role::kRightSlide),
                                    floorContact(-1, -0.5, 1, 0, Role::kSeparate),
                                    floorContact(-1, 0.5, 1, 0, Role::kSeparate)},
                                   push, false);
    }
}

void BM_FixtureModeQp(benchmark::State& state) {
    const QpProblem qp = fixture(static_cast<int>(state.range(0)));
    cmgp::ActiveSetQpSolver solver;
    for (auto _ : state) benchmark::DoNotOptimize(solver.solve(qp).x.data());
    state.counters["n"] = static_cast<double>(qp.H.rows());
}
BENCHMARK(BM_FixtureModeQp)->ArgName("F")->Arg(1)->Arg(3)->Arg(4)->Arg(7);

// Random dense known-solution problems: H with condition number 1e2 (random rotation), m unit-scale
// inequality rows, about half of the first n active at the solution, positive slacks elsewhere.
std::vector<QpProblem> randomProblems(int n, int m, int count) {
    std::mt19937 engine(20210530u);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform(0.1, 1.0);
    auto gaussian = [&](int rows, int cols) {
        MatrixX M(rows, cols);
        for (int j = 0; j < cols; ++j) {
            for (int i = 0; i < rows; ++i) M(i, j) = normal(engine);
        }
        return M;
    };
    constexpr double kCondition = 1e2;
    std::vector<QpProblem> problems;
    for (int k = 0; k < count; ++k) {
        const MatrixX Q = Eigen::HouseholderQR<MatrixX>(gaussian(n, n)).householderQ();
        VectorX eigenvalues(n);
        for (int i = 0; i < n; ++i) eigenvalues[i] = std::pow(kCondition, static_cast<double>(i) / (n - 1));
        QpProblem qp;
        qp.H = Q * eigenvalues.asDiagonal() * Q.transpose();
        qp.A_E.resize(0, n);
        qp.b_E.resize(0);
        qp.A_I = gaussian(m, n);
        const VectorX x = gaussian(n, 1);
        qp.b_I = qp.A_I * x;
        VectorX lambda = VectorX::Zero(m);
        for (int i = 0; i < m; ++i) {
            if (i < n && uniform(engine) < 0.55) {
                lambda[i] = uniform(engine);
            } else {
                qp.b_I[i] -= uniform(engine);
            }
        }
        qp.g = -qp.H * x + qp.A_I.transpose() * lambda;
        problems.push_back(qp);
    }
    return problems;
}

void BM_RandomDenseQp(benchmark::State& state) {
    constexpr int kProblems = 64;
    const std::vector<QpProblem> problems =
        randomProblems(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), kProblems);
    cmgp::ActiveSetQpSolver solver;
    std::size_t next = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(solver.solve(problems[next]).x.data());
        next = (next + 1) % problems.size();
    }
}
BENCHMARK(BM_RandomDenseQp)->ArgNames({"n", "m"})->Args({9, 15})->Args({21, 31})->Args({33, 47});

}  // namespace
