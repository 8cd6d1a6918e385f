// Tests of the Goldfarb-Idnani solver following docs/mechanics.md 6.6: KKT residuals on
// known-solution problems (plain and degenerate), Farkas certificates on infeasible ones, a
// brute-force active-subset oracle, hand-made answers, the contact fixtures F1-F7 of 5.5 in the
// reference formulation of 5.2, metamorphic relations, warm starts and the allocation-free hot
// path. All random data comes from fixed-seed std::mt19937 generators.

#include "cmgp/qp/ActiveSetQpSolver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "cmgp/common/Exception.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using test::matricesNear;

// ---------------------------------------------------------------------------------------------
// Checks: KKT residuals (mechanics.md 6.6 table) and Farkas certificates.
// ---------------------------------------------------------------------------------------------

constexpr double kStationarityTolerance = 1e-8;
constexpr double kPrimalTolerance = 1e-9;
constexpr double kDualTolerance = 1e-12;
constexpr double kComplementarityTolerance = 1e-8;

// The KKT residuals of the 6.6 table. `Scale::kRelative` multiplies each tolerance by the size of
// the terms it sums (|H||x|, |A||multipliers|, |a_i||x|): nearly infeasible problems have far-away
// solutions and multipliers ~1e8 whose cancellation no double-precision method resolves to 1e-8.
enum class Scale { kAbsolute, kRelative };

::testing::AssertionResult satisfiesKkt(const QpProblem& qp, const QpResult& result,
                                        Scale scale = Scale::kAbsolute) {
    if (result.status != QpStatus::kOptimal) {
        return ::testing::AssertionFailure() << "status " << qpStatusName(result.status);
    }
    const bool relative = scale == Scale::kRelative;
    const VectorX& x = result.x;
    const double xNorm = relative ? x.lpNorm<Eigen::Infinity>() : 0.0;
    VectorX gradient = qp.H * x + qp.g;
    double terms = relative ? qp.H.lpNorm<Eigen::Infinity>() * xNorm : 0.0;
    if (qp.A_E.rows() > 0) {
        gradient -= qp.A_E.transpose() * result.y;
        if (relative) terms += (qp.A_E.cwiseAbs().transpose() * result.y.cwiseAbs()).lpNorm<Eigen::Infinity>();
    }
    if (qp.A_I.rows() > 0) {
        gradient -= qp.A_I.transpose() * result.lambda;
        if (relative) terms += (qp.A_I.cwiseAbs().transpose() * result.lambda.cwiseAbs()).lpNorm<Eigen::Infinity>();
    }
    const double stationarity = gradient.lpNorm<Eigen::Infinity>();
    if (stationarity > kStationarityTolerance * (1.0 + qp.g.lpNorm<Eigen::Infinity>() + terms)) {
        return ::testing::AssertionFailure() << "stationarity residual " << stationarity;
    }
    if (qp.A_E.rows() > 0) {
        const double rowTerms = relative ? qp.A_E.rowwise().norm().maxCoeff() * xNorm : 0.0;
        const double residual = (qp.A_E * x - qp.b_E).lpNorm<Eigen::Infinity>();
        if (residual > kPrimalTolerance * (1.0 + qp.b_E.lpNorm<Eigen::Infinity>() + rowTerms)) {
            return ::testing::AssertionFailure() << "equality residual " << residual;
        }
    }
    if (qp.A_I.rows() > 0) {
        const VectorX slack = qp.A_I * x - qp.b_I;
        const VectorX rowNorms = qp.A_I.rowwise().norm().cwiseMax(std::numeric_limits<double>::min());
        const VectorX rowTerms = VectorX::Ones(slack.size()) + (relative ? VectorX(rowNorms * xNorm)
                                                                         : VectorX::Zero(slack.size()));
        // The violation of the unit-norm row, as Parameters::feasibilityTolerance is defined
        // (the generators scale rows by up to 10).
        const double violation = slack.cwiseQuotient(rowNorms).cwiseQuotient(rowTerms).minCoeff();
        if (violation < -kPrimalTolerance) {
            return ::testing::AssertionFailure() << "inequality violation " << violation;
        }
        if (result.lambda.minCoeff() < -kDualTolerance) {
            return ::testing::AssertionFailure() << "negative multiplier " << result.lambda.minCoeff();
        }
        VectorX complementarity = result.lambda.cwiseProduct(slack).cwiseAbs();
        if (relative) {
            complementarity = complementarity.cwiseQuotient(
                rowTerms.cwiseProduct(VectorX::Ones(slack.size()) + result.lambda.cwiseAbs()));
        }
        if (complementarity.maxCoeff() > kComplementarityTolerance) {
            return ::testing::AssertionFailure() << "complementarity " << complementarity.maxCoeff();
        }
    }
    return ::testing::AssertionSuccess();
}

// y_E free, y_I >= 0, A_E' y_E + A_I' y_I = 0 (relative to |y| and the row norms), b' y > 0.
::testing::AssertionResult isFarkasCertificate(const QpProblem& qp, const QpResult& result) {
    if (result.status != QpStatus::kInfeasible) {
        return ::testing::AssertionFailure() << "status " << qpStatusName(result.status);
    }
    const VectorX& yE = result.certificateE;
    const VectorX& yI = result.certificateI;
    if (yE.size() != qp.A_E.rows() || yI.size() != qp.A_I.rows()) {
        return ::testing::AssertionFailure() << "certificate sizes " << yE.size() << ", " << yI.size();
    }
    const int n = static_cast<int>(qp.H.rows());
    VectorX combination = VectorX::Zero(n);
    double yNorm = 0.0;
    double rowNorm = 1.0;
    if (qp.A_E.rows() > 0) {
        combination += qp.A_E.transpose() * yE;
        yNorm = std::max(yNorm, yE.lpNorm<Eigen::Infinity>());
        rowNorm = std::max(rowNorm, qp.A_E.rowwise().norm().maxCoeff());
    }
    if (qp.A_I.rows() > 0) {
        combination += qp.A_I.transpose() * yI;
        yNorm = std::max(yNorm, yI.lpNorm<Eigen::Infinity>());
        rowNorm = std::max(rowNorm, qp.A_I.rowwise().norm().maxCoeff());
        if (yI.minCoeff() < -kDualTolerance) {
            return ::testing::AssertionFailure() << "negative y_I " << yI.minCoeff();
        }
    }
    if (yNorm == 0.0) return ::testing::AssertionFailure() << "zero certificate";
    const double residual = combination.lpNorm<Eigen::Infinity>();
    if (residual > 1e-8 * yNorm * rowNorm) {
        return ::testing::AssertionFailure() << "|A'y| = " << residual << " for |y| = " << yNorm;
    }
    const double gap = (qp.A_E.rows() > 0 ? qp.b_E.dot(yE) : 0.0) + (qp.A_I.rows() > 0 ? qp.b_I.dot(yI) : 0.0);
    if (!(gap > 1e-9 * yNorm)) return ::testing::AssertionFailure() << "b'y = " << gap << " for |y| = " << yNorm;
    return ::testing::AssertionSuccess();
}

double objectiveOf(const QpProblem& qp, const VectorX& x) { return 0.5 * x.dot(qp.H * x) + qp.g.dot(x); }

// ---------------------------------------------------------------------------------------------
// Problem builders and random generators (fixed-seed std::mt19937).
// ---------------------------------------------------------------------------------------------

QpProblem makeProblem(const MatrixX& H, const VectorX& g) {
    QpProblem qp;
    qp.H = H;
    qp.g = g;
    qp.A_E.resize(0, H.rows());
    qp.b_E.resize(0);
    qp.A_I.resize(0, H.rows());
    qp.b_I.resize(0);
    return qp;
}

void appendRow(MatrixX& A, VectorX& b, const VectorX& row, double rhs) {
    const Eigen::Index m = A.rows();
    A.conservativeResize(m + 1, row.size());
    b.conservativeResize(m + 1);
    A.row(m) = row.transpose();
    b[m] = rhs;
}

class Random {
public:
    explicit Random(unsigned seed) : engine_(seed) {}
    double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(engine_); }
    double normal() { return normal_(engine_); }
    int integer(int low, int high) { return std::uniform_int_distribution<int>(low, high)(engine_); }
    bool chance(double probability) { return uniform(0.0, 1.0) < probability; }
    VectorX vector(int n) {
        VectorX v(n);
        for (int i = 0; i < n; ++i) v[i] = normal();
        return v;
    }
    MatrixX matrix(int rows, int cols) {
        MatrixX M(rows, cols);
        for (int j = 0; j < cols; ++j) {
            for (int i = 0; i < rows; ++i) M(i, j) = normal();
        }
        return M;
    }
    // Random rotation times diag(eigenvalues log-spaced in [1, condition]) times its transpose.
    MatrixX spd(int n, double condition) {
        const MatrixX Q = Eigen::HouseholderQR<MatrixX>(matrix(n, n)).householderQ();
        VectorX eigenvalues(n);
        for (int i = 0; i < n; ++i) {
            const double t = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
            eigenvalues[i] = std::pow(condition, t);
        }
        MatrixX H = Q * eigenvalues.asDiagonal() * Q.transpose();
        return 0.5 * (H + H.transpose());
    }
    std::mt19937& engine() { return engine_; }

private:
    std::mt19937 engine_;
    std::normal_distribution<double> normal_{0.0, 1.0};
};

// A row of scale in [0.1, 10] (exercises the row normalisation).
VectorX randomRow(Random& random, int n) { return random.vector(n) * std::pow(10.0, random.uniform(-1.0, 1.0)); }

struct KnownSolution {
    QpProblem qp;
    VectorX xStar;
};

struct DegeneracyOptions {
    bool weaklyActive{false};
    bool duplicates{false};
    bool combinations{false};
    bool dependentEqualities{false};
};

// The known-solution generator of mechanics.md 6.6: x* with a random active set S (|S| + m_E <= n),
// lambda_S > 0, y random, positive slacks elsewhere, g = -H x* + A_E' y + A_I' lambda.
KnownSolution knownSolution(Random& random, int n, int mE, int mI, double condition,
                            const DegeneracyOptions& options = {}) {
    KnownSolution problem;
    QpProblem& qp = problem.qp;
    problem.xStar = random.vector(n);
    const VectorX& x = problem.xStar;
    qp = makeProblem(random.spd(n, condition), VectorX::Zero(n));
    VectorX gradient = qp.H * x;
    for (int i = 0; i < mE; ++i) {
        const VectorX a = randomRow(random, n);
        appendRow(qp.A_E, qp.b_E, a, a.dot(x));
        gradient -= random.normal() * a;
    }
    const int maxActive = std::max(0, n - mE);
    int active = 0;
    int weak = 0;
    for (int i = 0; i < mI; ++i) {
        const VectorX a = randomRow(random, n);
        const bool strong = active < maxActive && random.chance(0.5);
        const bool weakRow = !strong && options.weaklyActive && active + weak < maxActive && random.chance(0.3);
        if (strong) {
            ++active;
            appendRow(qp.A_I, qp.b_I, a, a.dot(x));
            gradient -= random.uniform(0.1, 2.0) * a;
        } else if (weakRow) {
            ++weak;
            appendRow(qp.A_I, qp.b_I, a, a.dot(x));
        } else {
            appendRow(qp.A_I, qp.b_I, a, a.dot(x) - random.uniform(0.1, 1.0));
        }
    }
    const int baseRows = static_cast<int>(qp.A_I.rows());
    if (options.duplicates && baseRows > 0) {
        for (int k = 0; k < 3; ++k) {
            const int i = random.integer(0, baseRows - 1);
            const double factor = random.uniform(0.5, 2.0);
            appendRow(qp.A_I, qp.b_I, factor * qp.A_I.row(i).transpose(), factor * qp.b_I[i]);
        }
    }
    if (options.combinations && baseRows > 1) {
        for (int k = 0; k < 3; ++k) {
            VectorX row = VectorX::Zero(n);
            double rhs = 0.0;
            for (int j = 0; j < 3; ++j) {
                const int i = random.integer(0, baseRows - 1);
                const double c = random.uniform(0.1, 1.0);
                row += c * qp.A_I.row(i).transpose();
                rhs += c * qp.b_I[i];
            }
            appendRow(qp.A_I, qp.b_I, row, rhs);
        }
    }
    if (options.dependentEqualities && mE > 0) {
        for (int k = 0; k < 2; ++k) {
            VectorX row = VectorX::Zero(n);
            double rhs = 0.0;
            for (int j = 0; j < 2; ++j) {
                const int i = random.integer(0, mE - 1);
                const double c = random.normal();
                row += c * qp.A_E.row(i).transpose();
                rhs += c * qp.b_E[i];
            }
            appendRow(qp.A_E, qp.b_E, row, rhs);
        }
    }
    qp.g = -gradient;
    return problem;
}

// The infeasible generator of mechanics.md 6.6: rows a_1..a_k (some of them equalities), weights
// c (> 0 on inequalities), the row -sum c_i a_i with b such that sum c_i b_i + b_{k+1} > 0, plus
// random benign rows; rows shuffled.
QpProblem infeasibleProblem(Random& random, int n, double condition) {
    QpProblem qp = makeProblem(random.spd(n, condition), random.vector(n));
    const VectorX x0 = random.vector(n);
    const int k = random.integer(1, n + 2);
    std::vector<VectorX> rows;
    std::vector<double> rhs;
    std::vector<bool> equality;
    VectorX combination = VectorX::Zero(n);
    double combinedRhs = 0.0;
    for (int i = 0; i < k; ++i) {
        const VectorX a = randomRow(random, n);
        const double b = a.dot(x0) - random.uniform(0.0, 1.0);
        const bool isEquality = i < n - 1 && random.chance(0.2);
        const double c = isEquality ? random.normal() : random.uniform(0.1, 2.0);
        rows.push_back(a);
        rhs.push_back(isEquality ? a.dot(x0) : b);
        equality.push_back(isEquality);
        combination += c * a;
        combinedRhs += c * rhs.back();
    }
    rows.push_back(-combination);
    rhs.push_back(-combinedRhs + random.uniform(0.1, 1.0));
    equality.push_back(false);
    const int extra = random.integer(0, 5);
    for (int i = 0; i < extra; ++i) {
        const VectorX a = randomRow(random, n);
        rows.push_back(a);
        rhs.push_back(a.dot(x0) - random.uniform(0.0, 1.0));
        equality.push_back(false);
    }
    std::vector<int> order(rows.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), random.engine());
    for (const int i : order) {
        if (equality[i]) {
            appendRow(qp.A_E, qp.b_E, rows[i], rhs[i]);
        } else {
            appendRow(qp.A_I, qp.b_I, rows[i], rhs[i]);
        }
    }
    return qp;
}

// Brute-force oracle: the KKT system of every inequality subset S (with all equalities), solved by
// full-pivot LU; the best primal- and dual-feasible point is the optimum, none means infeasible.
struct OracleAnswer {
    bool feasible{false};
    double objective{std::numeric_limits<double>::infinity()};
    VectorX x;
};

OracleAnswer bruteForce(const QpProblem& qp) {
    const int n = static_cast<int>(qp.H.rows());
    const int mE = static_cast<int>(qp.A_E.rows());
    const int mI = static_cast<int>(qp.A_I.rows());
    OracleAnswer answer;
    for (unsigned mask = 0; mask < (1u << mI); ++mask) {
        std::vector<int> subset;
        for (int i = 0; i < mI; ++i) {
            if (mask & (1u << i)) subset.push_back(i);
        }
        const int k = mE + static_cast<int>(subset.size());
        if (k > n) continue;
        MatrixX A(k, n);
        VectorX b(k);
        if (mE > 0) {
            A.topRows(mE) = qp.A_E;
            b.head(mE) = qp.b_E;
        }
        for (int j = 0; j < static_cast<int>(subset.size()); ++j) {
            A.row(mE + j) = qp.A_I.row(subset[j]);
            b[mE + j] = qp.b_I[subset[j]];
        }
        MatrixX K = MatrixX::Zero(n + k, n + k);
        K.topLeftCorner(n, n) = qp.H;
        K.topRightCorner(n, k) = -A.transpose();
        K.bottomLeftCorner(k, n) = A;
        VectorX rhs(n + k);
        rhs.head(n) = -qp.g;
        rhs.tail(k) = b;
        const Eigen::FullPivLU<MatrixX> lu(K);
        if (!lu.isInvertible()) continue;
        const VectorX solution = lu.solve(rhs);
        const VectorX x = solution.head(n);
        // Tolerances relative to the candidate's scale: nearly infeasible problems have far-away
        // solutions with huge multipliers, which the LU solve resolves only to relative accuracy.
        const double primal = 1e-9 * (1.0 + x.lpNorm<Eigen::Infinity>() * K.lpNorm<Eigen::Infinity>());
        const double dual = 1e-9 * (1.0 + solution.tail(k).lpNorm<Eigen::Infinity>());
        if (mI > 0 && (qp.A_I * x - qp.b_I).minCoeff() < -primal) continue;
        if (mE > 0 && (qp.A_E * x - qp.b_E).lpNorm<Eigen::Infinity>() > primal) continue;
        if (k > mE && solution.tail(k - mE).minCoeff() < -dual) continue;
        const double f = objectiveOf(qp, x);
        if (f < answer.objective) {
            answer.feasible = true;
            answer.objective = f;
            answer.x = x;
        }
    }
    return answer;
}

// Distance of x from x* relative to |x*|. A row violated by less than the feasibility tolerance
// (1e-9 on unit rows) is accepted, so near-degenerate vertices (a strongly active row almost in the
// span of the others) move x by up to ~1e-9 / sin(angle): a few trials end 1e-8..1e-6 away while
// the KKT conditions hold; the bulk is at rounding level.
double relativeError(const VectorX& x, const VectorX& xStar) {
    return (x - xStar).lpNorm<Eigen::Infinity>() / (1.0 + xStar.lpNorm<Eigen::Infinity>());
}

constexpr double kLooseSolutionError = 1e-6;
constexpr double kTightSolutionError = 1e-10;
constexpr double kTightFraction = 0.99;

// ---------------------------------------------------------------------------------------------
// Hand-made problems with known answers.
// ---------------------------------------------------------------------------------------------

// Projection of x0 = (2, 2) onto the halfspace x + y <= 1: min 1/2|x - x0|^2 s.t. -x - y >= -1.
// Answer (0.5, 0.5) with multiplier 1.5 (x - x0 = -lambda (1, 1)).
TEST(ActiveSetQpSolver, ProjectsOntoHalfspace) {
    QpProblem qp = makeProblem(MatrixX::Identity(2, 2), -Vector2(2.0, 2.0));
    appendRow(qp.A_I, qp.b_I, -Vector2(1.0, 1.0), -1.0);
    ActiveSetQpSolver solver;
    const QpResult& result = solver.solve(qp);
    ASSERT_EQ(result.status, QpStatus::kOptimal);
    EXPECT_TRUE(matricesNear(result.x, Vector2(0.5, 0.5), 1e-14));
    EXPECT_NEAR(result.lambda[0], 1.5, 1e-14);
    EXPECT_EQ(result.activeSet, std::vector<int>({0}));
    EXPECT_NEAR(result.objective, 0.5 * (0.25 + 0.25) - 4.0 * 0.5 - 0.0, 1e-14);
    EXPECT_TRUE(satisfiesKkt(qp, result));
}

// Projection of (3, -2, 0.5) onto the box [-1, 1]^3 (rows x_i >= -1, -x_i >= -1): (1, -1, 0.5),
// multipliers 2 on -x_0 >= -1 and 1 on x_1 >= -1.
TEST(ActiveSetQpSolver, ProjectsOntoBox) {
    const Vector3 target(3.0, -2.0, 0.5);
    QpProblem qp = makeProblem(MatrixX::Identity(3, 3), -target);
    for (int i = 0; i < 3; ++i) {
        appendRow(qp.A_I, qp.b_I, VectorX::Unit(3, i), -1.0);
        appendRow(qp.A_I, qp.b_I, -VectorX::Unit(3, i), -1.0);
    }
    ActiveSetQpSolver solver;
    const QpResult& result = solver.solve(qp);
    ASSERT_EQ(result.status, QpStatus::kOptimal);
    EXPECT_TRUE(matricesNear(result.x, Vector3(1.0, -1.0, 0.5), 1e-14));
    VectorX expectedLambda = VectorX::Zero(6);
    expectedLambda[1] = 2.0;
    expectedLambda[2] = 1.0;
    EXPECT_TRUE(matricesNear(result.lambda, expectedLambda, 1e-14));
    EXPECT_EQ(result.activeSet, std::vector<int>({1, 2}));
    EXPECT_TRUE(satisfiesKkt(qp, result));
}

// Without constraints the answer is x = -H^-1 g and the solver takes no iterations.
TEST(ActiveSetQpSolver, UnconstrainedIsNewtonStep) {
    Random random(11);
    for (const int n : {1, 4, 17, 40}) {
        const QpProblem qp = makeProblem(random.spd(n, 1e3), random.vector(n));
        ActiveSetQpSolver solver;
        const QpResult& result = solver.solve(qp);
        ASSERT_EQ(result.status, QpStatus::kOptimal);
        const VectorX expected = -qp.H.ldlt().solve(qp.g);
        EXPECT_TRUE(matricesNear(result.x, expected, 1e-9 * (1.0 + expected.norm())));
        EXPECT_EQ(result.iterations, 0);
        EXPECT_NEAR(result.objective, 0.5 * qp.g.dot(expected), 1e-9 * (1.0 + std::abs(result.objective)));
    }
}

// Only equalities: the solution and the multipliers solve [H -A'; A 0] [x; y] = [-g; b].
TEST(ActiveSetQpSolver, EqualityOnlyMatchesKktSolution) {
    Random random(12);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = random.integer(1, 30);
        const int mE = random.integer(1, n);
        QpProblem qp = makeProblem(random.spd(n, std::pow(10.0, random.uniform(0.0, 4.0))), random.vector(n));
        for (int i = 0; i < mE; ++i) appendRow(qp.A_E, qp.b_E, randomRow(random, n), random.normal());
        MatrixX K = MatrixX::Zero(n + mE, n + mE);
        K.topLeftCorner(n, n) = qp.H;
        K.topRightCorner(n, mE) = -qp.A_E.transpose();
        K.bottomLeftCorner(mE, n) = qp.A_E;
        VectorX rhs(n + mE);
        rhs << -qp.g, qp.b_E;
        const VectorX solution = K.fullPivLu().solve(rhs);
        ActiveSetQpSolver solver;
        const QpResult& result = solver.solve(qp);
        ASSERT_EQ(result.status, QpStatus::kOptimal) << "trial " << trial;
        const double scale = 1.0 + solution.lpNorm<Eigen::Infinity>();
        EXPECT_TRUE(matricesNear(result.x, solution.head(n), 1e-8 * scale)) << "trial " << trial;
        EXPECT_TRUE(matricesNear(result.y, solution.tail(mE), 1e-7 * scale)) << "trial " << trial;
        EXPECT_TRUE(satisfiesKkt(qp, result)) << "trial " << trial;
    }
}

// Only inequalities (known-solution generator without equalities): x = x*.
TEST(ActiveSetQpSolver, InequalityOnlyKnownSolutions) {
    Random random(13);
    ActiveSetQpSolver solver;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = random.integer(1, 25);
        const KnownSolution problem = knownSolution(random, n, 0, random.integer(1, 40), 1e2);
        const QpResult& result = solver.solve(problem.qp);
        ASSERT_TRUE(satisfiesKkt(problem.qp, result)) << "trial " << trial;
        EXPECT_LE(relativeError(result.x, problem.xStar), kLooseSolutionError) << "trial " << trial;
    }
}

// F3 structure: a duplicated equality and a combination of two others (7 rows of rank 5 here)
// with consistent right-hand sides is solved as the independent subset; the dropped rows get
// multiplier 0. With an inconsistent duplicate the status is kInconsistentEqualities and the
// certificate satisfies A_E' y = 0, b_E' y > 0.
TEST(ActiveSetQpSolver, DependentEqualities) {
    Random random(14);
    const int n = 8;
    QpProblem qp = makeProblem(random.spd(n, 10.0), random.vector(n));
    for (int i = 0; i < 5; ++i) appendRow(qp.A_E, qp.b_E, randomRow(random, n), random.normal());
    appendRow(qp.A_E, qp.b_E, 2.0 * qp.A_E.row(1).transpose(), 2.0 * qp.b_E[1]);
    appendRow(qp.A_E, qp.b_E, (qp.A_E.row(0) - 0.5 * qp.A_E.row(3)).transpose(), qp.b_E[0] - 0.5 * qp.b_E[3]);
    appendRow(qp.A_I, qp.b_I, randomRow(random, n), -1.0);

    QpProblem independent = qp;
    independent.A_E = qp.A_E.topRows(5);
    independent.b_E = qp.b_E.head(5);
    ActiveSetQpSolver solver;
    const VectorX reference = solver.solve(independent).x;

    const QpResult& result = solver.solve(qp);
    ASSERT_EQ(result.status, QpStatus::kOptimal);
    EXPECT_TRUE(satisfiesKkt(qp, result));
    EXPECT_TRUE(matricesNear(result.x, reference, 1e-10));
    const int zeros = static_cast<int>((result.y.array() == 0.0).count());
    EXPECT_EQ(zeros, 2) << "y = " << result.y.transpose();

    QpProblem inconsistent = qp;
    inconsistent.b_E[5] += 1e-3;
    const QpResult& bad = solver.solve(inconsistent);
    ASSERT_EQ(bad.status, QpStatus::kInconsistentEqualities);
    const VectorX& y = bad.certificateE;
    EXPECT_LE((inconsistent.A_E.transpose() * y).lpNorm<Eigen::Infinity>(), 1e-9 * y.lpNorm<Eigen::Infinity>());
    EXPECT_GT(inconsistent.b_E.dot(y), 0.0);
}

// Zero rows: 0 x >= -1 is dropped, 0 x >= 1 is infeasible, 0 x = 1 is inconsistent, 0 x = 0 dropped.
TEST(ActiveSetQpSolver, ZeroRows) {
    QpProblem qp = makeProblem(MatrixX::Identity(2, 2), -Vector2(1.0, 2.0));
    appendRow(qp.A_I, qp.b_I, Vector2::Zero(), -1.0);
    appendRow(qp.A_E, qp.b_E, Vector2::Zero(), 0.0);
    ActiveSetQpSolver solver;
    const QpResult& fine = solver.solve(qp);
    ASSERT_EQ(fine.status, QpStatus::kOptimal);
    EXPECT_TRUE(matricesNear(fine.x, Vector2(1.0, 2.0), 1e-15));
    EXPECT_TRUE(satisfiesKkt(qp, fine));

    QpProblem infeasible = qp;
    appendRow(infeasible.A_I, infeasible.b_I, Vector2::Zero(), 1.0);
    const QpResult& none = solver.solve(infeasible);
    EXPECT_TRUE(isFarkasCertificate(infeasible, none));

    QpProblem inconsistent = qp;
    appendRow(inconsistent.A_E, inconsistent.b_E, Vector2::Zero(), 1.0);
    const QpResult& bad = solver.solve(inconsistent);
    ASSERT_EQ(bad.status, QpStatus::kInconsistentEqualities);
    EXPECT_GT(inconsistent.b_E.dot(bad.certificateE), 0.0);
    EXPECT_EQ((inconsistent.A_E.transpose() * bad.certificateE).lpNorm<Eigen::Infinity>(), 0.0);
}

// An indefinite or singular Hessian is reported, never solved.
TEST(ActiveSetQpSolver, NotConvex) {
    ActiveSetQpSolver solver;
    Matrix2 indefinite;
    indefinite << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
    QpProblem qp = makeProblem(indefinite, Vector2(1.0, 0.0));
    appendRow(qp.A_I, qp.b_I, Vector2(1.0, 0.0), -1.0);
    EXPECT_EQ(solver.solve(qp).status, QpStatus::kNotConvex);
    EXPECT_EQ(solver.solve(makeProblem(Vector2(1.0, -1.0).asDiagonal(), Vector2::Zero())).status,
              QpStatus::kNotConvex);
    EXPECT_EQ(solver.solve(makeProblem(MatrixX::Zero(3, 3), VectorX::Zero(3))).status, QpStatus::kNotConvex);
    Matrix2 singular;
    singular << 1.0, 1.0, 1.0, 1.0;
    EXPECT_EQ(solver.solve(makeProblem(singular, Vector2::Zero())).status, QpStatus::kNotConvex);
    EXPECT_STREQ(qpStatusName(QpStatus::kNotConvex), "not-convex");
}

// The box projection needs two additions; with maxIterations = 1 the solver stops after one.
TEST(ActiveSetQpSolver, IterationLimit) {
    QpProblem qp = makeProblem(MatrixX::Identity(3, 3), -Vector3(3.0, -2.0, 0.5));
    for (int i = 0; i < 3; ++i) {
        appendRow(qp.A_I, qp.b_I, VectorX::Unit(3, i), -1.0);
        appendRow(qp.A_I, qp.b_I, -VectorX::Unit(3, i), -1.0);
    }
    ActiveSetQpSolver::Parameters parameters;
    parameters.maxIterations = 1;
    ActiveSetQpSolver limited(parameters);
    const QpResult& result = limited.solve(qp);
    EXPECT_EQ(result.status, QpStatus::kMaxIterations);
    EXPECT_EQ(result.iterations, 1);
    EXPECT_EQ(result.x.size(), 3);
    EXPECT_STREQ(qpStatusName(result.status), "max-iterations");
    ActiveSetQpSolver unlimited;
    EXPECT_EQ(unlimited.solve(qp).iterations, 2);
}

TEST(ActiveSetQpSolver, DimensionMismatchThrows) {
    ActiveSetQpSolver solver;
    QpProblem qp = makeProblem(MatrixX::Identity(3, 3), VectorX::Zero(3));
    QpProblem badH = qp;
    badH.H = MatrixX::Identity(3, 2);
    CMGP_EXPECT_THROW_WITH(solver.solve(badH), "H is 3 x 2");
    QpProblem badG = qp;
    badG.g = VectorX::Zero(2);
    CMGP_EXPECT_THROW_WITH(solver.solve(badG), "g has 2 entries");
    QpProblem badAE = qp;
    badAE.A_E = MatrixX::Ones(1, 2);
    badAE.b_E = VectorX::Ones(1);
    CMGP_EXPECT_THROW_WITH(solver.solve(badAE), "A_E has 2 columns");
    QpProblem badBI = qp;
    badBI.A_I = MatrixX::Ones(2, 3);
    badBI.b_I = VectorX::Ones(1);
    CMGP_EXPECT_THROW_WITH(solver.solve(badBI), "b_I has 1 entries, A_I has 2 rows");
    QpProblem empty = makeProblem(MatrixX(0, 0), VectorX(0));
    CMGP_EXPECT_THROW_WITH(solver.solve(empty), "at least one row");
    QpProblem nan = qp;
    nan.g[1] = std::numeric_limits<double>::quiet_NaN();
    CMGP_EXPECT_THROW_WITH(solver.solve(nan), "non-finite");
    EXPECT_THROW(solver.solve(badH), Exception);
}

// ---------------------------------------------------------------------------------------------
// Contact fixtures F1-F7 in the reference formulation of mechanics.md 5.2 (expected values 5.5).
// ---------------------------------------------------------------------------------------------

enum class Role { kFinger, kSeparate, kFixed, kRightSlide, kLeftSlide };

struct FixtureContact {
    Vector2 point;   // object frame
    Vector2 normal;  // unit, into the object
    double mu{0.0};
    Role role{Role::kFinger};
    double maxNormalForce{std::numeric_limits<double>::infinity()};
};

constexpr double kWeight = 10.0;                     // m g of the fixtures
constexpr double kFingerMu = 0.8;                    // mu_m
constexpr double kFloorMu = 0.3;                     // mu_e
const Vector3 kPlanarFriction(1.0, 1.0, 5.0);        // K = diag(1, 1, 5)
const Vector3 kForceWeights(0.001, 0.001, 0.005);    // P entries of (f_n, f_t+, f_t-)

FixtureContact finger(double px, double py, double nx, double ny, double maxNormalForce =
                                                                         std::numeric_limits<double>::infinity()) {
    return {Vector2(px, py), Vector2(nx, ny), kFingerMu, Role::kFinger, maxNormalForce};
}

FixtureContact environment(double px, double py, double nx, double ny, Role role) {
    return {Vector2(px, py), Vector2(nx, ny), kFloorMu, role};
}

// Variables z = [xi (3); (f_n, f_t+, f_t-) per contact] in the given order (fingers first);
// objective 1/2 z'Pz - v_d' xi; equilibrium sum f_n a_i + (f_t+ - f_t-) b_i = (0, m g, 0)
// (vertical, theta = 0) or = K xi (planar); the mode rows of the 5.2 table with d = 0.
QpProblem referenceModeQp(const std::vector<FixtureContact>& contacts, const Vector3& vDesired, bool planar) {
    const int n = 3 + 3 * static_cast<int>(contacts.size());
    VectorX diagonal(n);
    diagonal.head(3).setOnes();
    for (std::size_t i = 0; i < contacts.size(); ++i) diagonal.segment(3 + 3 * i, 3) = kForceWeights;
    VectorX g = VectorX::Zero(n);
    g.head(3) = -vDesired;
    QpProblem qp = makeProblem(diagonal.asDiagonal(), g);

    MatrixX equilibrium = MatrixX::Zero(3, n);
    if (planar) equilibrium.leftCols(3) = -MatrixX(kPlanarFriction.asDiagonal());
    const Vector3 rhs = planar ? Vector3::Zero() : Vector3(0.0, kWeight, 0.0);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const FixtureContact& c = contacts[i];
        const Vector2 t = contactTangent(c.normal);
        const Vector3 a(c.normal.x(), c.normal.y(), cross2(c.point, c.normal));
        const Vector3 b(t.x(), t.y(), cross2(c.point, t));
        const int fn = 3 + 3 * static_cast<int>(i);
        const int ftPlus = fn + 1;
        const int ftMinus = fn + 2;
        equilibrium.col(fn) = a;
        equilibrium.col(ftPlus) = b;
        equilibrium.col(ftMinus) = -b;
        auto unit = [n](int j) { return VectorX::Unit(n, j); };
        auto twistRow = [n](const Vector3& row) {
            VectorX v = VectorX::Zero(n);
            v.head(3) = row;
            return v;
        };
        switch (c.role) {
            case Role::kSeparate:
                for (const int j : {fn, ftPlus, ftMinus}) appendRow(qp.A_E, qp.b_E, unit(j), 0.0);
                appendRow(qp.A_I, qp.b_I, twistRow(a), 0.0);
                break;
            case Role::kFinger:
            case Role::kFixed:
                for (const int j : {fn, ftPlus, ftMinus}) appendRow(qp.A_I, qp.b_I, unit(j), 0.0);
                appendRow(qp.A_I, qp.b_I, c.mu * unit(fn) - unit(ftPlus) - unit(ftMinus), 0.0);
                if (c.role == Role::kFinger) {
                    if (std::isfinite(c.maxNormalForce)) appendRow(qp.A_I, qp.b_I, -unit(fn), -c.maxNormalForce);
                } else {
                    appendRow(qp.A_E, qp.b_E, twistRow(a), 0.0);
                    appendRow(qp.A_E, qp.b_E, twistRow(b), 0.0);
                }
                break;
            case Role::kRightSlide:
            case Role::kLeftSlide: {
                const bool right = c.role == Role::kRightSlide;
                appendRow(qp.A_I, qp.b_I, unit(fn), 0.0);
                appendRow(qp.A_E, qp.b_E, (right ? unit(ftMinus) : unit(ftPlus)) - c.mu * unit(fn), 0.0);
                appendRow(qp.A_E, qp.b_E, right ? unit(ftPlus) : unit(ftMinus), 0.0);
                appendRow(qp.A_E, qp.b_E, twistRow(a), 0.0);
                appendRow(qp.A_I, qp.b_I, twistRow(right ? b : Vector3(-b)), 0.0);
                break;
            }
        }
    }
    for (int r = 0; r < 3; ++r) appendRow(qp.A_E, qp.b_E, equilibrium.row(r).transpose(), rhs[r]);
    return qp;
}

// The block of half-size (1, 1/2): finger on the left face, two floor corners (mechanics.md 5.5).
std::vector<FixtureContact> blockContacts(Role left, Role right, double fingerLimit =
                                                                      std::numeric_limits<double>::infinity()) {
    return {finger(-1.0, 0.0, 1.0, 0.0, fingerLimit), environment(-1.0, -0.5, 0.0, 1.0, left),
            environment(1.0, -0.5, 0.0, 1.0, right)};
}

constexpr double kFixtureTolerance = 1e-5;

VectorX stacked(std::initializer_list<double> values) {
    VectorX v(static_cast<Eigen::Index>(values.size()));
    std::copy(values.begin(), values.end(), v.data());
    return v;
}

// F1 (rr, v_d = (1, 0, 0)), F1b (v_d = (-1, 0, 0)) and F1c (v_d = (1, 1, 0.3)): xi = (1, 0, 0),
// 0, (1, 0, 0); the forces of F1 in all three (the force part decouples in the vertical world).
TEST(ActiveSetQpSolverFixtures, F1PushSlidingBlock) {
    const VectorX forces = stacked({2.658029, 0, 1.139902, 3.195591, 0, 0.958677, 5.664507, 0, 1.699352});
    const std::vector<std::pair<Vector3, Vector3>> cases = {{Vector3(1, 0, 0), Vector3(1, 0, 0)},
                                                            {Vector3(-1, 0, 0), Vector3(0, 0, 0)},
                                                            {Vector3(1, 1, 0.3), Vector3(1, 0, 0)}};
    ActiveSetQpSolver solver;
    for (const auto& [desired, expected] : cases) {
        const QpProblem qp = referenceModeQp(blockContacts(Role::kRightSlide, Role::kRightSlide), desired, false);
        const QpResult& result = solver.solve(qp);
        ASSERT_TRUE(satisfiesKkt(qp, result)) << desired.transpose();
        EXPECT_TRUE(matricesNear(result.x.head(3), expected, kFixtureTolerance)) << desired.transpose();
        EXPECT_TRUE(matricesNear(result.x.tail(9), forces, kFixtureTolerance)) << desired.transpose();
    }
}

// F2: F1 with the finger limited to f_n <= 2 is infeasible (pushing needs f_n >= 3 / 1.24).
TEST(ActiveSetQpSolverFixtures, F2FingerForceLimitInfeasible) {
    const QpProblem qp =
        referenceModeQp(blockContacts(Role::kRightSlide, Role::kRightSlide, 2.0), Vector3(1, 0, 0), false);
    ActiveSetQpSolver solver;
    EXPECT_TRUE(isFarkasCertificate(qp, solver.solve(qp)));
}

// F3: mode ff has 7 equality rows of rank 6 (both floor contacts share b); after the pre-pass the
// answer is xi = 0 with the weighted min-norm load share.
TEST(ActiveSetQpSolverFixtures, F3DependentEqualitiesStick) {
    const QpProblem qp = referenceModeQp(blockContacts(Role::kFixed, Role::kFixed), Vector3(1, 0, 0), false);
    ASSERT_EQ(qp.A_E.rows(), 7);
    EXPECT_EQ(qp.A_E.fullPivLu().rank(), 6);
    ActiveSetQpSolver solver;
    const QpResult& result = solver.solve(qp);
    ASSERT_TRUE(satisfiesKkt(qp, result));
    EXPECT_TRUE(matricesNear(result.x.head(3), Vector3::Zero(), kFixtureTolerance));
    const VectorX forces = stacked({0.508582, 0, 0.406866, 4.465989, 0, 0.254291, 5.127146, 0, 0.254291});
    EXPECT_TRUE(matricesNear(result.x.tail(9), forces, kFixtureTolerance));
    EXPECT_EQ((result.y.array() == 0.0).count(), 1) << "one dependent row gets multiplier 0";
}

// F6: mode fs (pivot about the left corner) is infeasible for v_d = (0, 0, +-1).
TEST(ActiveSetQpSolverFixtures, F6PivotInfeasible) {
    ActiveSetQpSolver solver;
    for (const double omega : {1.0, -1.0}) {
        const QpProblem qp = referenceModeQp(blockContacts(Role::kFixed, Role::kSeparate), Vector3(0, 0, omega), false);
        EXPECT_TRUE(isFarkasCertificate(qp, solver.solve(qp))) << omega;
    }
}

// F4: planar world, the finger alone: min 1/2 (v - 1)^2 + 1/2 0.001 v^2 gives v = f_n = 1 / 1.001.
// F5: the finger at (-1, 0.5): xi = (0.989495756, -0.019010485, -0.095147479).
TEST(ActiveSetQpSolverFixtures, F4F5PlanarPushing) {
    ActiveSetQpSolver solver;
    const QpProblem f4 = referenceModeQp({finger(-1.0, 0.0, 1.0, 0.0)}, Vector3(1, 0, 0), true);
    const QpResult& r4 = solver.solve(f4);
    ASSERT_TRUE(satisfiesKkt(f4, r4));
    EXPECT_TRUE(matricesNear(r4.x, stacked({1 / 1.001, 0, 0, 1 / 1.001, 0, 0}), kFixtureTolerance));

    const QpProblem f5 = referenceModeQp({finger(-1.0, 0.5, 1.0, 0.0)}, Vector3(1, 0, 0), true);
    const QpResult& r5 = solver.solve(f5);
    ASSERT_TRUE(satisfiesKkt(f5, r5));
    EXPECT_TRUE(matricesNear(
        r5.x, stacked({0.989495756, -0.019010485, -0.095147479, 0.989495756, 0.019010485, 0}), kFixtureTolerance));
}

// F7: two fingers, floor contacts in r, left-wall contacts in s: xi = (1, 0, 0), first finger and
// floor forces as F1, second finger and wall forces 0.
TEST(ActiveSetQpSolverFixtures, F7TwoFingersAndWalls) {
    const std::vector<FixtureContact> contacts = {finger(-1.0, 0.0, 1.0, 0.0), finger(0.2, 0.5, 0.0, -1.0),
                                                  environment(-1.0, -0.5, 0.0, 1.0, Role::kRightSlide),
                                                  environment(1.0, -0.5, 0.0, 1.0, Role::kRightSlide),
                                                  environment(-1.0, -0.5, 1.0, 0.0, Role::kSeparate),
                                                  environment(-1.0, 0.5, 1.0, 0.0, Role::kSeparate)};
    const QpProblem qp = referenceModeQp(contacts, Vector3(1, 0, 0), false);
    ASSERT_EQ(qp.H.rows(), 21);
    ActiveSetQpSolver solver;
    const QpResult& result = solver.solve(qp);
    ASSERT_TRUE(satisfiesKkt(qp, result));
    const VectorX expected = stacked({1, 0, 0, 2.658029, 0, 1.139902, 0, 0, 0, 3.195591, 0, 0.958677, 5.664507, 0,
                                      1.699352, 0, 0, 0, 0, 0, 0});
    EXPECT_TRUE(matricesNear(result.x, expected, kFixtureTolerance));
}

// Decoupled equivalence (mechanics.md 5.5): in the vertical world the joint QP's xi equals the
// projection of v_d onto the velocity rows alone (min 1/2 |xi - v_d|^2 under the rows that do not
// involve forces), whenever the force part is feasible.
TEST(ActiveSetQpSolverFixtures, VerticalWorldDecouples) {
    const std::vector<FixtureContact> f7 = {finger(-1.0, 0.0, 1.0, 0.0), finger(0.2, 0.5, 0.0, -1.0),
                                            environment(-1.0, -0.5, 0.0, 1.0, Role::kRightSlide),
                                            environment(1.0, -0.5, 0.0, 1.0, Role::kRightSlide),
                                            environment(-1.0, -0.5, 1.0, 0.0, Role::kSeparate),
                                            environment(-1.0, 0.5, 1.0, 0.0, Role::kSeparate)};
    const std::vector<std::vector<FixtureContact>> scenes = {blockContacts(Role::kRightSlide, Role::kRightSlide),
                                                             blockContacts(Role::kFixed, Role::kFixed), f7};
    const std::vector<Vector3> desired = {Vector3(1, 0, 0), Vector3(-1, 0, 0), Vector3(1, 1, 0.3),
                                          Vector3(-0.2, 0.5, -1.0)};
    ActiveSetQpSolver solver;
    for (const auto& contacts : scenes) {
        for (const Vector3& v : desired) {
            const QpProblem joint = referenceModeQp(contacts, v, false);
            const QpResult& result = solver.solve(joint);
            ASSERT_TRUE(satisfiesKkt(joint, result)) << v.transpose();
            const Vector3 xi = result.x.head(3);
            QpProblem projection = makeProblem(MatrixX::Identity(3, 3), -v);
            for (int i = 0; i < joint.A_E.rows(); ++i) {
                if (joint.A_E.row(i).tail(joint.H.rows() - 3).isZero()) {
                    appendRow(projection.A_E, projection.b_E, joint.A_E.row(i).head(3).transpose(), joint.b_E[i]);
                }
            }
            for (int i = 0; i < joint.A_I.rows(); ++i) {
                if (joint.A_I.row(i).tail(joint.H.rows() - 3).isZero()) {
                    appendRow(projection.A_I, projection.b_I, joint.A_I.row(i).head(3).transpose(), joint.b_I[i]);
                }
            }
            const QpResult& projected = solver.solve(projection);
            ASSERT_TRUE(satisfiesKkt(projection, projected));
            EXPECT_TRUE(matricesNear(projected.x, xi, 1e-12)) << v.transpose();
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Random problems.
// ---------------------------------------------------------------------------------------------

// Thousands of known-solution problems, n in [1, 40], m up to ~60, cond(H) up to 1e6: the KKT
// conditions hold on every one and x = x*.
TEST(ActiveSetQpSolver, RandomKnownSolutions) {
    Random random(21);
    ActiveSetQpSolver solver;
    const int trials = 2000;
    int tight = 0;
    for (int trial = 0; trial < trials; ++trial) {
        const int n = random.integer(1, 40);
        const int mE = random.integer(0, n / 2);
        const int mI = random.integer(0, 60 - mE);
        const double condition = std::pow(10.0, random.uniform(0.0, 6.0));
        const KnownSolution problem = knownSolution(random, n, mE, mI, condition);
        const QpResult& result = solver.solve(problem.qp);
        ASSERT_TRUE(satisfiesKkt(problem.qp, result))
            << "trial " << trial << " n " << n << " mE " << mE << " mI " << mI << " cond " << condition;
        const double error = relativeError(result.x, problem.xStar);
        ASSERT_LE(error, kLooseSolutionError) << "trial " << trial;
        if (error <= kTightSolutionError) ++tight;
    }
    EXPECT_GE(tight, kTightFraction * trials);
}

// Degenerate variants: weakly active rows, duplicated rows, non-negative combinations, dependent
// (consistent) equalities; x is still x* and the KKT conditions hold.
TEST(ActiveSetQpSolver, RandomDegenerateKnownSolutions) {
    Random random(22);
    ActiveSetQpSolver solver;
    const int trials = 1500;
    int tight = 0;
    for (int trial = 0; trial < trials; ++trial) {
        const int n = random.integer(2, 30);
        const int mE = random.integer(0, n / 2);
        const int mI = random.integer(1, 40);
        DegeneracyOptions options;
        options.weaklyActive = random.chance(0.5);
        options.duplicates = random.chance(0.5);
        options.combinations = random.chance(0.5);
        options.dependentEqualities = random.chance(0.5);
        const double condition = std::pow(10.0, random.uniform(0.0, 4.0));
        const KnownSolution problem = knownSolution(random, n, mE, mI, condition, options);
        const QpResult& result = solver.solve(problem.qp);
        ASSERT_TRUE(satisfiesKkt(problem.qp, result)) << "trial " << trial;
        const double error = relativeError(result.x, problem.xStar);
        ASSERT_LE(error, kLooseSolutionError) << "trial " << trial;
        if (error <= kTightSolutionError) ++tight;
    }
    EXPECT_GE(tight, kTightFraction * trials);
}

// The infeasible generator: kInfeasible with a valid Farkas certificate on the user's rows.
TEST(ActiveSetQpSolver, RandomInfeasibleProblemsHaveFarkasCertificates) {
    Random random(23);
    ActiveSetQpSolver solver;
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = random.integer(1, 30);
        const QpProblem qp = infeasibleProblem(random, n, std::pow(10.0, random.uniform(0.0, 4.0)));
        const QpResult& result = solver.solve(qp);
        ASSERT_TRUE(isFarkasCertificate(qp, result)) << "trial " << trial << " n " << n;
    }
}

// Brute-force oracle on small problems (m <= 12), feasible and infeasible.
TEST(ActiveSetQpSolver, MatchesBruteForceOracle) {
    Random random(24);
    ActiveSetQpSolver solver;
    int infeasible = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = random.integer(1, 6);
        const int mE = random.integer(0, std::min(2, n));
        const int mI = random.integer(0, 12 - mE);
        QpProblem qp = makeProblem(random.spd(n, std::pow(10.0, random.uniform(0.0, 3.0))), random.vector(n));
        const VectorX x0 = random.vector(n);
        for (int i = 0; i < mE; ++i) {
            const VectorX a = randomRow(random, n);
            appendRow(qp.A_E, qp.b_E, a, a.dot(x0));
        }
        for (int i = 0; i < mI; ++i) {
            const VectorX a = randomRow(random, n);
            appendRow(qp.A_I, qp.b_I, a, a.dot(x0) + a.norm() * random.normal());
        }
        const OracleAnswer oracle = bruteForce(qp);
        const QpResult& result = solver.solve(qp);
        if (!oracle.feasible) {
            ++infeasible;
            ASSERT_TRUE(isFarkasCertificate(qp, result)) << "trial " << trial;
            continue;
        }
        ASSERT_TRUE(satisfiesKkt(qp, result, Scale::kRelative)) << "trial " << trial;
        EXPECT_NEAR(result.objective, oracle.objective, 1e-8 * (1.0 + std::abs(oracle.objective)))
            << "trial " << trial;
        EXPECT_TRUE(matricesNear(result.x, oracle.x, 1e-7 * (1.0 + oracle.x.norm()))) << "trial " << trial;
    }
    // The generator must exercise both outcomes.
    EXPECT_GT(infeasible, 100);
    EXPECT_LT(infeasible, 900);
}

// ---------------------------------------------------------------------------------------------
// Metamorphic tests and warm start.
// ---------------------------------------------------------------------------------------------

// Scaling a row and its rhs by a positive factor (any non-zero factor for equalities), permuting
// rows and adding redundant rows a'x >= b - 1 leave x unchanged; translating the problem translates
// x and reflecting it reflects x. (A constant added to the objective has no place in QpProblem;
// the translation is its closest expressible counterpart: it changes g and adds a constant.)
TEST(ActiveSetQpSolver, MetamorphicInvariances) {
    Random random(31);
    ActiveSetQpSolver solver;
    for (int trial = 0; trial < 200; ++trial) {
        const int n = random.integer(2, 20);
        const KnownSolution problem = knownSolution(random, n, random.integer(0, n / 3), random.integer(1, 30), 1e3);
        const QpProblem& qp = problem.qp;
        const VectorX x = solver.solve(qp).x;
        const double tolerance = 1e-8 * (1.0 + x.norm());
        const int mI = static_cast<int>(qp.A_I.rows());

        QpProblem scaled = qp;
        for (int i = 0; i < mI; ++i) {
            const double factor = std::pow(10.0, random.uniform(-3.0, 3.0));
            scaled.A_I.row(i) *= factor;
            scaled.b_I[i] *= factor;
        }
        for (int i = 0; i < scaled.A_E.rows(); ++i) {
            const double factor = random.uniform(-100.0, 100.0);
            scaled.A_E.row(i) *= factor;
            scaled.b_E[i] *= factor;
        }
        EXPECT_TRUE(matricesNear(solver.solve(scaled).x, x, tolerance)) << "scaled, trial " << trial;

        Eigen::PermutationMatrix<Eigen::Dynamic> permutation(mI);
        permutation.setIdentity();
        std::shuffle(permutation.indices().data(), permutation.indices().data() + mI, random.engine());
        QpProblem permuted = qp;
        permuted.A_I = permutation * qp.A_I;
        permuted.b_I = permutation * qp.b_I;
        EXPECT_TRUE(matricesNear(solver.solve(permuted).x, x, tolerance)) << "permuted, trial " << trial;

        QpProblem redundant = qp;
        for (int i = 0; i < mI; ++i) appendRow(redundant.A_I, redundant.b_I, qp.A_I.row(i).transpose(), qp.b_I[i] - 1.0);
        EXPECT_TRUE(matricesNear(solver.solve(redundant).x, x, tolerance)) << "redundant, trial " << trial;

        // A constant c in the objective, 1/2 x'Hx + g'x + c, cannot be expressed in QpProblem; the
        // equivalent shift is to re-centre: x = x' + t gives the same minimiser shifted by t.
        const VectorX shift = random.vector(n);
        QpProblem shifted = qp;
        shifted.g = qp.g + qp.H * shift;
        if (qp.A_E.rows() > 0) shifted.b_E = qp.b_E - qp.A_E * shift;
        shifted.b_I = qp.b_I - qp.A_I * shift;
        EXPECT_TRUE(matricesNear(solver.solve(shifted).x + shift, x, tolerance)) << "shifted, trial " << trial;

        // Reflection x -> -x: g, A_E and A_I change sign.
        QpProblem reflected = qp;
        reflected.g = -qp.g;
        reflected.A_E = -qp.A_E;
        reflected.A_I = -qp.A_I;
        EXPECT_TRUE(matricesNear(solver.solve(reflected).x, -x, tolerance)) << "reflected, trial " << trial;
    }
}

// A warm start with the optimal active set (or junk indices) gives the cold solution; over all
// trials the optimal set saves iterations.
TEST(ActiveSetQpSolver, WarmStartGivesColdSolution) {
    Random random(32);
    ActiveSetQpSolver solver;
    int coldTotal = 0;
    int warmTotal = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = random.integer(2, 30);
        const KnownSolution problem = knownSolution(random, n, random.integer(0, n / 3), random.integer(1, 40), 1e3);
        const QpResult& cold = solver.solve(problem.qp);
        ASSERT_TRUE(satisfiesKkt(problem.qp, cold));
        const VectorX x = cold.x;
        const int coldIterations = cold.iterations;
        const std::vector<int> activeSet = cold.activeSet;
        const QpResult& warm = solver.solve(problem.qp, &activeSet);
        EXPECT_TRUE(satisfiesKkt(problem.qp, warm));
        EXPECT_TRUE(matricesNear(warm.x, x, 1e-9 * (1.0 + x.norm()))) << "trial " << trial;
        coldTotal += coldIterations;
        warmTotal += warm.iterations;
        std::vector<int> junk = {-3, 1000, 0, 2, 2};
        const QpResult& other = solver.solve(problem.qp, &junk);
        EXPECT_TRUE(satisfiesKkt(problem.qp, other));
        EXPECT_TRUE(matricesNear(other.x, x, 1e-9 * (1.0 + x.norm()))) << "trial " << trial;
    }
    EXPECT_LT(warmTotal, coldTotal);
}

// Inputs are never modified and results do not depend on earlier solves of other sizes.
TEST(ActiveSetQpSolver, InputsUntouchedAndWorkspaceReusable) {
    Random random(33);
    ActiveSetQpSolver shared;
    for (int trial = 0; trial < 100; ++trial) {
        const int n = random.integer(1, 35);
        const KnownSolution problem = knownSolution(random, n, random.integer(0, n / 2), random.integer(0, 50), 1e2);
        const QpProblem copy = problem.qp;
        const QpResult reused = shared.solve(problem.qp);
        ActiveSetQpSolver fresh;
        const QpResult& reference = fresh.solve(problem.qp);
        EXPECT_EQ(reused.status, reference.status);
        EXPECT_TRUE(matricesNear(reused.x, reference.x, 0.0));
        EXPECT_TRUE(matricesNear(reused.lambda, reference.lambda, 0.0));
        EXPECT_TRUE(matricesNear(problem.qp.H, copy.H, 0.0));
        EXPECT_TRUE(matricesNear(problem.qp.g, copy.g, 0.0));
        EXPECT_TRUE(matricesNear(problem.qp.A_E, copy.A_E, 0.0));
        EXPECT_TRUE(matricesNear(problem.qp.b_E, copy.b_E, 0.0));
        EXPECT_TRUE(matricesNear(problem.qp.A_I, copy.A_I, 0.0));
        EXPECT_TRUE(matricesNear(problem.qp.b_I, copy.b_I, 0.0));
    }
}

// ---------------------------------------------------------------------------------------------
// Allocation-free hot path: the test binary interposes malloc (glibc) and counts calls.
// ---------------------------------------------------------------------------------------------

}  // namespace
}  // namespace cmgp

// ASan and TSan bring their own malloc, which must not be replaced. GCC announces them with
// __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__; clang (before 18) only through __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CMGP_SANITIZER_MALLOC 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define CMGP_SANITIZER_MALLOC 1
#endif
#endif

#if defined(__GLIBC__) && !defined(CMGP_SANITIZER_MALLOC)
#define CMGP_COUNT_ALLOCATIONS 1
#include <atomic>
#include <cstddef>
namespace {
std::atomic<long> gAllocations{0};
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* malloc(std::size_t size) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_realloc(pointer, size);
}
}
#endif

namespace cmgp {
namespace {

long allocationCount() {
#ifdef CMGP_COUNT_ALLOCATIONS
    return gAllocations.load();
#else
    return 0;
#endif
}

// After a first solve has sized the workspace, solving problems of the same dimensions performs
// no heap allocation at all; smaller problems allocate at most the five result vectors whose
// length changes (x, y, lambda, certificateE, certificateI: Eigen vectors have no capacity).
TEST(ActiveSetQpSolver, HotPathDoesNotAllocate) {
#ifndef CMGP_COUNT_ALLOCATIONS
    GTEST_SKIP() << "malloc cannot be interposed in this build";
#endif
    Random random(41);
    std::vector<KnownSolution> sameSize;
    for (int k = 0; k < 20; ++k) {
        DegeneracyOptions options;
        options.dependentEqualities = true;
        sameSize.push_back(knownSolution(random, 20, 4, 30, 1e3, options));
    }
    const QpProblem infeasible = infeasibleProblem(random, 20, 10.0);
    ActiveSetQpSolver solver;
    solver.solve(infeasible);
    solver.solve(sameSize.front().qp);
    const long probeStart = allocationCount();
    const std::vector<double> probe(100, 1.0);
    ASSERT_GT(allocationCount(), probeStart) << "the malloc counter does not see allocations";
    const long before = allocationCount();
    int optimal = 0;
    for (const KnownSolution& problem : sameSize) optimal += solver.solve(problem.qp).optimal() ? 1 : 0;
    EXPECT_EQ(allocationCount() - before, 0);
    EXPECT_EQ(optimal, 20);

    const std::vector<int> warm = solver.solve(sameSize.back().qp).activeSet;
    const long beforeWarm = allocationCount();
    EXPECT_TRUE(solver.solve(sameSize.back().qp, &warm).optimal());
    EXPECT_EQ(allocationCount() - beforeWarm, 0);

    for (int k = 0; k < 20; ++k) {
        const int n = random.integer(1, 20);
        const KnownSolution smaller = knownSolution(random, n, random.integer(0, std::min(4, n)), random.integer(0, 30), 1e3);
        const long start = allocationCount();
        EXPECT_TRUE(solver.solve(smaller.qp).optimal());
        EXPECT_LE(allocationCount() - start, 5);
    }
    const long startInfeasible = allocationCount();
    const QpResult& none = solver.solve(infeasible);
    EXPECT_LE(allocationCount() - startInfeasible, 5);
    EXPECT_TRUE(isFarkasCertificate(infeasible, none));
}

}  // namespace
}  // namespace cmgp
