#pragma once

/// \file
/// \brief A dense Goldfarb-Idnani dual active-set QP solver on Eigen for small problems (up to ~60
/// variables and ~100 constraints): min 1/2 x'Hx + g'x s.t. A_E x = b_E, A_I x >= b_I, H symmetric
/// positive definite. Its departures from textbook GI (unit-norm rows, a rank-revealing pre-pass on
/// the equalities, relative tolerances, Farkas certificates, no allocation once the workspace has
/// grown) are in docs/mechanics.md section 6.

#include <vector>

#include "cmgp/common/Types.h"

namespace cmgp {

/// Outcome of a QP solve.
enum class QpStatus {
    kOptimal,                 ///< x is optimal to the tolerances
    kInfeasible,              ///< no x satisfies the constraints; see QpResult::certificate*
    kNotConvex,               ///< H is not positive definite (Cholesky failed)
    kInconsistentEqualities,  ///< dependent equality rows with inconsistent right-hand sides
    kMaxIterations,           ///< iteration limit reached; x is the last iterate
};

/// "optimal", "infeasible", "not-convex", "inconsistent-equalities" or "max-iterations" (a static
/// string, for logs and statistics).
const char* qpStatusName(QpStatus status);

/// Empty matrices (0 rows) mean no constraints of that kind.
struct QpProblem {
    MatrixX H;    ///< n x n, symmetric positive definite
    VectorX g;    ///< n
    MatrixX A_E;  ///< m_E x n
    VectorX b_E;  ///< m_E
    MatrixX A_I;  ///< m_I x n
    VectorX b_I;  ///< m_I
};

/// Multipliers satisfy H x + g = A_E' y + A_I' lambda, lambda >= 0.
struct QpResult {
    QpStatus status{QpStatus::kInfeasible};  ///< outcome; the other fields are read according to it
    VectorX x;                  ///< primal solution (n)
    VectorX y;                  ///< equality multipliers (m_E), 0 on dropped dependent rows
    VectorX lambda;             ///< inequality multipliers (m_I), >= 0
    std::vector<int> activeSet; ///< indices of active inequalities at the solution
    int iterations{0};          ///< steps (additions and drops) of the dual active-set loop
    double objective{0.0};      ///< 1/2 x'Hx + g'x
    /// For kInfeasible: y_E (m_E), y_I (m_I) >= 0 with A_E' y_E + A_I' y_I = 0 and
    /// b_E' y_E + b_I' y_I > 0 (a Farkas certificate). For kInconsistentEqualities certificateE
    /// alone has A_E' y_E = 0, b_E' y_E > 0. Zero otherwise.
    VectorX certificateE;
    VectorX certificateI;  ///< y_I (m_I) of the Farkas certificate; see certificateE

    bool optimal() const { return status == QpStatus::kOptimal; }  ///< status == QpStatus::kOptimal
};

/// Dense Goldfarb-Idnani solver with a reusable workspace. Not thread-safe: one per thread.
class ActiveSetQpSolver {
public:
    /// Tolerances, relative to unit-norm rows and O(1)-scaled variables.
    struct Parameters {
        double feasibilityTolerance{1e-9};  ///< allowed violation of a unit-norm row
        double rankTolerance{1e-10};        ///< equality pre-pass QR threshold (relative)
        double degeneracyTolerance{1e-12};  ///< |d2| <= this * max(|J|_F, |R|): row in the active span
        int maxIterations{0};               ///< 0 = 10 (n + m) + 20
    };

    /// The workspace grows on the first solve.
    ActiveSetQpSolver() = default;
    /// `parameters` are used as given, not validated.
    explicit ActiveSetQpSolver(Parameters parameters) : parameters_(parameters) {}

    const Parameters& parameters() const { return parameters_; }  ///< as given at construction

    /// \brief Solves a QP of n >= 1 variables, trying the inequalities in `warmStart` first (indices out
    /// of range ignored). The result is valid until the next call; x is the optimum, the last iterate
    /// (kMaxIterations, or kInfeasible from the active-set loop) or zero.
    /// @throws cmgp::Exception if H is empty or not square, the dimensions of g, A_E, b_E, A_I, b_I
    ///         disagree with H, or an entry is not finite
    const QpResult& solve(const QpProblem& problem, const std::vector<int>* warmStart = nullptr);

private:
    void reserveWorkspace();
    void resetResult();
    bool normaliseRows(const QpProblem& problem);
    bool factorHessian(const QpProblem& problem);
    bool reduceEqualities(const QpProblem& problem);
    void runDualActiveSet(const QpProblem& problem, const std::vector<int>* warmStart);
    void multiplyJTranspose(const double* a, double* out);
    void computeDirections(const double* normal, bool* dependent);
    void addToFactors();
    void removeFromFactors(int position);
    void polishActiveSet(const QpProblem& problem);
    void writeInfeasibilityCertificate(int violated);
    void finishResult(const QpProblem& problem);

    Parameters parameters_;
    QpResult result_;

    // Dimensions of the current problem: variables, equality and inequality rows, the non-zero
    // rows kept after pre-processing, the rank of the kept equalities, and the workspace capacity.
    int n_{0}, mE_{0}, mI_{0}, mEc_{0}, mIc_{0}, rankE_{0};
    int capacityN_{0}, capacityE_{0}, capacityI_{0};
    // Active set: q_ constraints (the first qE_ equalities), running max |R_kk|, Frobenius norm of
    // J (constant under the orthogonal updates), the candidate being added (-1 if none).
    int q_{0}, qE_{0}, candidate_{-1};
    double rNorm_{0.0}, jNorm_{0.0};
    bool diagonalJ_{false};  // J is still the diagonal U^-1 of a diagonal H

    // Preallocated workspace, reused across solves (grown on demand, never shrunk).
    MatrixX NE_, NI_;  // unit-norm equality / inequality rows stored as columns (n x m)
    MatrixX QR_;       // column-pivoted Householder QR of the equality rows in the H^-1 metric
    MatrixX U_;        // Cholesky factor H = U'U, upper triangular
    MatrixX J_, R_;    // Goldfarb-Idnani factors: J = U^-1 Q, upper-triangular R (q x q)
    VectorX bE_, bI_;          // right-hand sides of the scaled rows (compact indices)
    VectorX scaleE_, scaleI_;  // Euclidean norms of the user's rows (original indices)
    VectorX eqScale_;          // user's equality row = eqScale_ * metric-normalised row (compact)
    VectorX columnNorms_, referenceNorms_, householder_;  // pivoted-QR bookkeeping
    VectorX x_, d_, z_, r_, u_, w_;
    std::vector<int> eqRow_, ineqRow_, compactIneq_, pivot_, active_, nonZeros_;
    std::vector<char> isActive_, preferred_;
};

}  // namespace cmgp
