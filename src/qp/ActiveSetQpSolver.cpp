#include "cmgp/qp/ActiveSetQpSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A row whose norm is at most this fraction of the largest row norm is a zero row (mechanics.md 6.3).
constexpr double kZeroRowTolerance = 1e-14;

// A Cholesky pivot at most this fraction of the largest diagonal entry of H means "not positive
// definite" (a condition number beyond ~1e14).
constexpr double kCholeskyPivotTolerance = 1e-14;

// A row with at most n / kSparseRowFactor non-zeros takes the sparse product J' a.
constexpr int kSparseRowFactor = 4;

// Default iteration cap 10 (n + m) + 20 (mechanics.md 6.2).
constexpr int kIterationsPerDimension = 10;
constexpr int kBaseIterations = 20;

// The 2 x 2 reflection [c s; s -c] used by Goldfarb and Idnani (and quadprog): it maps (a, b) to
// (h, 0) with h = +-|(a, b)|. xny = s / (1 + c) lets the second component be updated with one
// multiplication less.
struct Reflection {
    double c{1.0};
    double s{0.0};
    double xny{0.0};
};

// Builds the reflection zeroing `b` against `a`; writes the new `a` and returns false when b = 0.
bool makeReflection(double& a, double& b, Reflection& reflection) {
    if (b == 0.0) return false;
    const double h = std::sqrt(a * a + b * b);
    double c = a / h;
    double s = b / h;
    if (c < 0.0) {
        c = -c;
        s = -s;
        a = -h;
    } else {
        a = h;
    }
    b = 0.0;
    reflection.c = c;
    reflection.s = s;
    reflection.xny = s / (1.0 + c);
    return true;
}

// Applies the reflection to the pairs (first[k * stride], second[k * stride]), k < count.
void applyReflection(const Reflection& reflection, double* first, double* second, int count, int stride) {
    for (int k = 0; k < count; ++k) {
        const double t1 = first[k * stride];
        const double t2 = second[k * stride];
        const double rotated = t1 * reflection.c + t2 * reflection.s;
        first[k * stride] = rotated;
        second[k * stride] = reflection.xny * (t1 + rotated) - t2;
    }
}

void validate(const QpProblem& problem) {
    const Eigen::Index n = problem.H.rows();
    CMGP_THROW_UNLESS(n > 0, "ActiveSetQpSolver: H must have at least one row");
    CMGP_THROW_UNLESS(problem.H.cols() == n,
                      "ActiveSetQpSolver: H is " << n << " x " << problem.H.cols() << ", expected square");
    CMGP_THROW_UNLESS(problem.g.size() == n,
                      "ActiveSetQpSolver: g has " << problem.g.size() << " entries, expected " << n);
    CMGP_THROW_UNLESS(problem.A_E.rows() == 0 || problem.A_E.cols() == n,
                      "ActiveSetQpSolver: A_E has " << problem.A_E.cols() << " columns, expected " << n);
    CMGP_THROW_UNLESS(problem.b_E.size() == problem.A_E.rows(), "ActiveSetQpSolver: b_E has "
                                                                    << problem.b_E.size() << " entries, A_E has "
                                                                    << problem.A_E.rows() << " rows");
    CMGP_THROW_UNLESS(problem.A_I.rows() == 0 || problem.A_I.cols() == n,
                      "ActiveSetQpSolver: A_I has " << problem.A_I.cols() << " columns, expected " << n);
    CMGP_THROW_UNLESS(problem.b_I.size() == problem.A_I.rows(), "ActiveSetQpSolver: b_I has "
                                                                    << problem.b_I.size() << " entries, A_I has "
                                                                    << problem.A_I.rows() << " rows");
    CMGP_THROW_UNLESS(problem.H.allFinite() && problem.g.allFinite() && problem.A_E.allFinite() &&
                          problem.b_E.allFinite() && problem.A_I.allFinite() && problem.b_I.allFinite(),
                      "ActiveSetQpSolver: the problem has a non-finite entry");
}

}  // namespace

const char* qpStatusName(QpStatus status) {
    switch (status) {
        case QpStatus::kOptimal:
            return "optimal";
        case QpStatus::kInfeasible:
            return "infeasible";
        case QpStatus::kNotConvex:
            return "not-convex";
        case QpStatus::kInconsistentEqualities:
            return "inconsistent-equalities";
        case QpStatus::kMaxIterations:
            return "max-iterations";
    }
    return "unknown";
}

const QpResult& ActiveSetQpSolver::solve(const QpProblem& problem, const std::vector<int>* warmStart) {
    validate(problem);
    n_ = static_cast<int>(problem.H.rows());
    mE_ = static_cast<int>(problem.A_E.rows());
    mI_ = static_cast<int>(problem.A_I.rows());
    reserveWorkspace();
    resetResult();
    if (normaliseRows(problem)) {
        if (!factorHessian(problem)) {
            result_.status = QpStatus::kNotConvex;
            x_.head(n_).setZero();
        } else if (reduceEqualities(problem)) {
            runDualActiveSet(problem, warmStart);
        }
    }
    finishResult(problem);
    return result_;
}

void ActiveSetQpSolver::reserveWorkspace() {
    const bool grow = n_ > capacityN_ || mE_ > capacityE_ || mI_ > capacityI_;
    if (!grow) return;
    capacityN_ = std::max(capacityN_, n_);
    capacityE_ = std::max(capacityE_, mE_);
    capacityI_ = std::max(capacityI_, mI_);
    const int n = capacityN_;
    NE_.resize(n, std::max(capacityE_, 1));
    QR_.resize(n, std::max(capacityE_, 1));
    NI_.resize(n, std::max(capacityI_, 1));
    U_.resize(n, n);
    J_.resize(n, n);
    R_.resize(n, n);
    bE_.resize(capacityE_);
    eqScale_.resize(capacityE_);
    columnNorms_.resize(capacityE_);
    referenceNorms_.resize(capacityE_);
    scaleE_.resize(capacityE_);
    bI_.resize(capacityI_);
    scaleI_.resize(capacityI_);
    x_.resize(n);
    d_.resize(n);
    z_.resize(n);
    r_.resize(n + 1);
    u_.resize(n + 1);
    w_.resize(n);
    eqRow_.resize(capacityE_);
    pivot_.resize(capacityE_);
    ineqRow_.resize(capacityI_);
    compactIneq_.resize(capacityI_);
    isActive_.resize(capacityI_);
    preferred_.resize(capacityI_);
    active_.resize(n + 1);
    nonZeros_.resize(n);
    householder_.resize(n);
    result_.activeSet.reserve(n);
}

void ActiveSetQpSolver::resetResult() {
    result_.status = QpStatus::kOptimal;
    result_.x.setZero(n_);
    result_.y.setZero(mE_);
    result_.lambda.setZero(mI_);
    result_.certificateE.setZero(mE_);
    result_.certificateI.setZero(mI_);
    result_.activeSet.clear();
    result_.iterations = 0;
    result_.objective = 0.0;
    x_.head(n_).setZero();
    q_ = 0;
    qE_ = 0;
    candidate_ = -1;
    rankE_ = 0;
    rNorm_ = 0.0;
}

// Scales every row and its right-hand side to unit norm and drops zero rows: 0 x = b with b != 0
// is inconsistent, 0 x >= b with b > tolerance is infeasible (each with its one-row certificate).
bool ActiveSetQpSolver::normaliseRows(const QpProblem& problem) {
    const double tolerance = parameters_.feasibilityTolerance;
    double largest = 0.0;
    for (int i = 0; i < mE_; ++i) {
        scaleE_[i] = problem.A_E.row(i).norm();
        largest = std::max(largest, scaleE_[i]);
    }
    for (int i = 0; i < mI_; ++i) {
        scaleI_[i] = problem.A_I.row(i).norm();
        largest = std::max(largest, scaleI_[i]);
    }
    const double zeroNorm = kZeroRowTolerance * largest;

    mEc_ = 0;
    for (int i = 0; i < mE_; ++i) {
        const double norm = scaleE_[i];
        if (norm <= zeroNorm) {
            if (std::abs(problem.b_E[i]) > tolerance) {
                result_.status = QpStatus::kInconsistentEqualities;
                result_.certificateE[i] = problem.b_E[i] > 0.0 ? 1.0 : -1.0;
                return false;
            }
            continue;
        }
        NE_.col(mEc_).head(n_) = problem.A_E.row(i).transpose() / norm;
        bE_[mEc_] = problem.b_E[i] / norm;
        eqRow_[mEc_] = i;
        ++mEc_;
    }

    mIc_ = 0;
    for (int i = 0; i < mI_; ++i) {
        const double norm = scaleI_[i];
        compactIneq_[i] = -1;
        if (norm <= zeroNorm) {
            if (problem.b_I[i] > tolerance) {
                result_.status = QpStatus::kInfeasible;
                result_.certificateI[i] = 1.0;
                return false;
            }
            continue;
        }
        NI_.col(mIc_).head(n_) = problem.A_I.row(i).transpose() / norm;
        bI_[mIc_] = problem.b_I[i] / norm;
        ineqRow_[mIc_] = i;
        compactIneq_[i] = mIc_;
        ++mIc_;
    }
    return true;
}

// Equality pre-pass and the equality part of the active set in one factorisation. The unit
// equality rows are mapped to the metric of H^-1 (columns of M = J0' N_E, J0 = U^-1, normalised);
// a column-pivoted Householder QR M P = Q [R11 R12; 0 ~0] (threshold rankTolerance) keeps an
// independent subset K. Every dropped row j is M_K c_j up to the tolerance, hence consistent iff
// b_j = c_j' b_K, checked at the minimum-norm particular solution x_p = J0 Q1 R11^-T b_K. The kept
// rows become the first active constraints of Goldfarb-Idnani with J = J0 Q and R = R11 (the
// invariant J = L^-T Q, L^-1 N_A = Q [R; 0]), and x, u follow from the factors.
bool ActiveSetQpSolver::reduceEqualities(const QpProblem& problem) {
    if (mEc_ == 0) return true;
    const int n = n_;
    const int m = mEc_;
    for (int j = 0; j < m; ++j) {
        auto column = QR_.col(j).head(n);
        multiplyJTranspose(NE_.col(j).data(), column.data());
        const double norm = column.norm();
        column /= norm;
        bE_[j] /= norm;
        eqScale_[j] = scaleE_[eqRow_[j]] * norm;
        pivot_[j] = j;
        columnNorms_[j] = 1.0;
        referenceNorms_[j] = 1.0;
    }

    // Partial column norms |QR(k:n, j)| are downdated after every step (LAPACK xGEQP3) and
    // recomputed when cancellation has eaten half the digits.
    const double recomputeThreshold = std::sqrt(std::numeric_limits<double>::epsilon());
    const int steps = std::min(n, m);
    int rank = 0;
    for (int k = 0; k < steps; ++k) {
        const int tail = n - k - 1;
        int best = k;
        for (int j = k + 1; j < m; ++j) {
            if (columnNorms_[j] > columnNorms_[best]) best = j;
        }
        const double bestNorm = QR_.col(best).segment(k, n - k).norm();
        if (bestNorm <= parameters_.rankTolerance) break;
        if (best != k) {
            for (int i = 0; i < n; ++i) std::swap(QR_(i, k), QR_(i, best));
            std::swap(pivot_[k], pivot_[best]);
            std::swap(columnNorms_[k], columnNorms_[best]);
            std::swap(referenceNorms_[k], referenceNorms_[best]);
        }
        // Householder reflector I - tau v v' with v = (1, QR(k+1:n, k)) mapping the column to (beta, 0).
        const double alpha = QR_(k, k);
        const double beta = alpha >= 0.0 ? -bestNorm : bestNorm;
        const double tau = (beta - alpha) / beta;
        QR_.col(k).segment(k + 1, tail) /= (alpha - beta);
        QR_(k, k) = beta;
        householder_[k] = tau;
        for (int j = k + 1; j < m; ++j) {
            const double projection =
                tau * (QR_(k, j) + QR_.col(k).segment(k + 1, tail).dot(QR_.col(j).segment(k + 1, tail)));
            QR_(k, j) -= projection;
            QR_.col(j).segment(k + 1, tail) -= projection * QR_.col(k).segment(k + 1, tail);
            if (columnNorms_[j] == 0.0) continue;
            const double ratio = std::abs(QR_(k, j)) / columnNorms_[j];
            const double remaining = std::max(0.0, 1.0 - ratio * ratio);
            const double relative = columnNorms_[j] / referenceNorms_[j];
            if (remaining * relative * relative <= recomputeThreshold) {
                columnNorms_[j] = QR_.col(j).segment(k + 1, tail).norm();
                referenceNorms_[j] = columnNorms_[j];
            } else {
                columnNorms_[j] *= std::sqrt(remaining);
            }
        }
        rank = k + 1;
    }
    rankE_ = rank;

    // J = J0 H_0 H_1 ... H_{rank-1}: each reflector acts on columns k..n-1 of J.
    diagonalJ_ = diagonalJ_ && rank == 0;
    for (int k = 0; k < rank; ++k) {
        const double beta = QR_(k, k);
        QR_(k, k) = 1.0;
        const auto v = QR_.col(k).segment(k, n - k);
        z_.head(n).noalias() = J_.block(0, k, n, n - k) * v;
        for (int c = 0; c < n - k; ++c) J_.col(k + c).head(n) -= (householder_[k] * v[c]) * z_.head(n);
        QR_(k, k) = beta;
    }
    for (int j = 0; j < rank; ++j) {
        R_.col(j).head(j + 1) = QR_.col(j).head(j + 1);
        rNorm_ = std::max(rNorm_, std::abs(R_(j, j)));
        active_[j] = pivot_[j];
    }
    q_ = rank;
    qE_ = rank;

    if (rank < m) {
        // w = R11^-T b_K (forward substitution) and x_p = J1 w.
        for (int i = 0; i < rank; ++i) {
            w_[i] = (bE_[pivot_[i]] - QR_.col(i).head(i).dot(w_.head(i))) / QR_(i, i);
        }
        x_.head(n).noalias() = J_.leftCols(rank).topRows(n) * w_.head(rank);
        const double consistency =
            parameters_.feasibilityTolerance * (1.0 + x_.head(n).lpNorm<Eigen::Infinity>());
        for (int j = rank; j < m; ++j) {
            const int dropped = pivot_[j];
            // The residual in units of the unit-norm row (the metric normalisation undone).
            const double residual = (bE_[dropped] - QR_.col(j).head(rank).dot(w_.head(rank))) * eqScale_[dropped] /
                                    scaleE_[eqRow_[dropped]];
            if (std::abs(residual) <= consistency) continue;
            // Certificate y = sign(residual) (e_j - c), c = R11^-1 W_j: A_E' y ~ 0, b_E' y > 0.
            r_.head(rank) = QR_.col(j).head(rank);
            for (int k = rank - 1; k >= 0; --k) {
                r_[k] /= QR_(k, k);
                r_.head(k) -= r_[k] * QR_.col(k).head(k);
            }
            const double sign = residual > 0.0 ? 1.0 : -1.0;
            result_.certificateE[eqRow_[dropped]] = sign / eqScale_[dropped];
            for (int k = 0; k < rank; ++k) {
                result_.certificateE[eqRow_[pivot_[k]]] = -sign * r_[k] / eqScale_[pivot_[k]];
            }
            result_.status = QpStatus::kInconsistentEqualities;
            return false;
        }
    }
    polishActiveSet(problem);
    return true;
}

// Cholesky H = U'U of the symmetric part of H (a fast path for diagonal H), J = U^-1 and the
// unconstrained minimiser x = -J J' g.
bool ActiveSetQpSolver::factorHessian(const QpProblem& problem) {
    const int n = n_;
    const MatrixX& H = problem.H;
    double largestDiagonal = 0.0;
    bool diagonal = true;
    for (int j = 0; j < n; ++j) {
        largestDiagonal = std::max(largestDiagonal, H(j, j));
        for (int i = 0; i < n; ++i) {
            if (i != j && H(i, j) != 0.0) diagonal = false;
        }
    }
    if (!(largestDiagonal > 0.0)) return false;
    const double minimumPivot = kCholeskyPivotTolerance * largestDiagonal;
    auto J = J_.topLeftCorner(n, n);
    J.setZero();
    diagonalJ_ = diagonal;
    if (diagonal) {
        for (int j = 0; j < n; ++j) {
            if (!(H(j, j) > minimumPivot)) return false;
            J(j, j) = 1.0 / std::sqrt(H(j, j));
            x_[j] = -problem.g[j] / H(j, j);
        }
    } else {
        auto U = U_.topLeftCorner(n, n);
        for (int j = 0; j < n; ++j) {
            for (int k = 0; k < j; ++k) {
                const double hkj = 0.5 * (H(k, j) + H(j, k));
                U(k, j) = (hkj - U.col(k).head(k).dot(U.col(j).head(k))) / U(k, k);
            }
            const double pivot = H(j, j) - U.col(j).head(j).squaredNorm();
            if (!(pivot > minimumPivot)) return false;
            U(j, j) = std::sqrt(pivot);
        }
        // J = U^-1, column by column: U J(:, j) = e_j by column-oriented back substitution.
        for (int j = 0; j < n; ++j) {
            J(j, j) = 1.0;
            for (int k = j; k >= 0; --k) {
                J(k, j) /= U(k, k);
                J.col(j).head(k) -= J(k, j) * U.col(k).head(k);
            }
        }
        w_.head(n).noalias() = J.transpose() * problem.g;
        x_.head(n).setZero();
        x_.head(n).noalias() -= J * w_.head(n);
    }
    jNorm_ = J.norm();
    return true;
}

// out = J' a for a unit row a. Contact rows are sparse (force bounds, twist rows): with few
// non-zeros out_j = sum over them of a_i J(i, j); a diagonal J (diagonal H, before any update)
// needs one product per entry.
void ActiveSetQpSolver::multiplyJTranspose(const double* a, double* out) {
    const int n = n_;
    if (diagonalJ_) {
        for (int i = 0; i < n; ++i) out[i] = J_(i, i) * a[i];
        return;
    }
    int nonZeros = 0;
    for (int i = 0; i < n && nonZeros * kSparseRowFactor <= n; ++i) {
        if (a[i] != 0.0) nonZeros_[nonZeros++] = i;
    }
    if (nonZeros * kSparseRowFactor <= n) {
        for (int j = 0; j < n; ++j) {
            const double* column = &J_(0, j);
            double sum = 0.0;
            for (int k = 0; k < nonZeros; ++k) sum += a[nonZeros_[k]] * column[nonZeros_[k]];
            out[j] = sum;
        }
    } else {
        Eigen::Map<VectorX>(out, n).noalias() = J_.topLeftCorner(n, n).transpose() * Eigen::Map<const VectorX>(a, n);
    }
}

// d = J' a, z = J2 d2 (primal direction), r = R^-1 d1 (dual direction). `dependent` tells that a
// lies in the span of the active normals, |d2| <= degeneracyTolerance max(|J|_F, |R|) (|J|_F is
// the scale of d for a unit row): then z = 0. The same |d2| becomes the new diagonal of R when
// the row is added, so an addition can never produce a degenerate R: the exclude-and-restore
// fallback of eiquadprog is unnecessary, and rows in the active span only take dual steps.
void ActiveSetQpSolver::computeDirections(const double* normal, bool* dependent) {
    const int n = n_;
    const int q = q_;
    multiplyJTranspose(normal, d_.data());
    const double d2 = d_.segment(q, n - q).norm();
    *dependent = d2 <= parameters_.degeneracyTolerance * std::max(jNorm_, rNorm_);
    if (*dependent) {
        z_.head(n).setZero();
    } else {
        z_.head(n).noalias() = J_.block(0, q, n, n - q) * d_.segment(q, n - q);
    }
    r_.head(q) = d_.head(q);
    for (int k = q - 1; k >= 0; --k) {
        r_[k] /= R_(k, k);
        r_.head(k) -= r_[k] * R_.col(k).head(k);
    }
}

// Appends the constraint whose d = J'a is in d_: reflections on columns (j-1, j) of J zero d_j for
// j = n-1 .. q+1, and d_1..d_{q+1} becomes the new column of R.
void ActiveSetQpSolver::addToFactors() {
    const int n = n_;
    diagonalJ_ = false;
    Reflection reflection;
    for (int j = n - 1; j > q_; --j) {
        if (!makeReflection(d_[j - 1], d_[j], reflection)) continue;
        applyReflection(reflection, &J_(0, j - 1), &J_(0, j), n, 1);
    }
    R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
    rNorm_ = std::max(rNorm_, std::abs(d_[q_]));
    ++q_;
}

// Removes the active constraint at `position` (an inequality): shifts the later columns of R, the
// multipliers (including the candidate's slot q_) and the active list left, then restores the
// triangularity of R with reflections on its rows (j, j+1), applied to columns (j, j+1) of J.
void ActiveSetQpSolver::removeFromFactors(int position) {
    const int n = n_;
    isActive_[active_[position]] = 0;
    for (int i = position; i < q_ - 1; ++i) {
        active_[i] = active_[i + 1];
        u_[i] = u_[i + 1];
        R_.col(i).head(i + 2) = R_.col(i + 1).head(i + 2);
    }
    u_[q_ - 1] = u_[q_];
    u_[q_] = 0.0;
    R_.col(q_ - 1).head(q_).setZero();
    --q_;
    const int stride = static_cast<int>(R_.outerStride());
    Reflection reflection;
    for (int j = position; j < q_; ++j) {
        if (!makeReflection(R_(j, j), R_(j + 1, j), reflection)) continue;
        if (j + 1 < q_) applyReflection(reflection, &R_(j, j + 1), &R_(j + 1, j + 1), q_ - j - 1, stride);
        applyReflection(reflection, &J_(0, j), &J_(0, j + 1), n, 1);
    }
}

// The Goldfarb-Idnani dual active-set loop (mechanics.md 6.2) on the unit-norm rows.
void ActiveSetQpSolver::runDualActiveSet(const QpProblem& problem, const std::vector<int>* warmStart) {
    const int n = n_;

    std::fill(isActive_.begin(), isActive_.begin() + mIc_, 0);
    std::fill(preferred_.begin(), preferred_.begin() + mIc_, 0);
    if (warmStart != nullptr) {
        for (const int index : *warmStart) {
            if (index >= 0 && index < mI_ && compactIneq_[index] >= 0) preferred_[compactIneq_[index]] = 1;
        }
    }
    const int maxIterations = parameters_.maxIterations > 0
                                  ? parameters_.maxIterations
                                  : kIterationsPerDimension * (n_ + mE_ + mI_) + kBaseIterations;
    const double tolerance = parameters_.feasibilityTolerance;
    const auto x = x_.head(n);
    int iterations = 0;

    for (;;) {
        // Step 1: the most violated inactive inequality (preferring the warm-start rows).
        int p = -1;
        double slack = -tolerance;
        bool pPreferred = false;
        for (int i = 0; i < mIc_; ++i) {
            if (isActive_[i]) continue;
            const double s = NI_.col(i).head(n).dot(x) - bI_[i];
            if (s >= -tolerance) continue;
            const bool preferred = preferred_[i] != 0;
            if ((preferred && !pPreferred) || (preferred == pPreferred && s < slack)) {
                p = i;
                slack = s;
                pPreferred = preferred;
            }
        }
        if (p < 0) {
            result_.status = QpStatus::kOptimal;
            result_.iterations = iterations;
            if (iterations > 0) polishActiveSet(problem);
            return;
        }

        // Steps 2-3: move towards satisfying p, dropping active rows whose multiplier reaches 0.
        const auto a = NI_.col(p).head(n);
        u_[q_] = 0.0;
        for (;;) {
            if (iterations >= maxIterations) {
                result_.status = QpStatus::kMaxIterations;
                result_.iterations = iterations;
                candidate_ = p;
                return;
            }
            ++iterations;
            bool dependent = false;
            computeDirections(a.data(), &dependent);
            double partialStep = kInfinity;
            int blocking = -1;
            for (int k = qE_; k < q_; ++k) {
                if (r_[k] > 0.0 && u_[k] / r_[k] < partialStep) {
                    partialStep = u_[k] / r_[k];
                    blocking = k;
                }
            }
            const double fullStep =
                dependent ? kInfinity : std::max(0.0, -slack / d_.segment(q_, n - q_).squaredNorm());
            if (blocking < 0 && dependent) {
                result_.status = QpStatus::kInfeasible;
                result_.iterations = iterations;
                writeInfeasibilityCertificate(p);
                return;
            }
            const double step = std::min(partialStep, fullStep);
            if (!dependent) x_.head(n) += step * z_.head(n);
            u_.head(q_) -= step * r_.head(q_);
            u_[q_] += step;
            if (fullStep <= partialStep) {
                active_[q_] = p;
                isActive_[p] = 1;
                addToFactors();
                break;
            }
            removeFromFactors(blocking);
            slack = a.dot(x) - bI_[p];
        }
    }
}

// At the t = infinity exit a_p = N_A r with r_k <= 0 on every active inequality: y_p = 1, y_k = -r_k
// (mechanics.md 6.2), unscaled to the user's rows (y_original = y_unit / |row|).
void ActiveSetQpSolver::writeInfeasibilityCertificate(int violated) {
    const int row = ineqRow_[violated];
    result_.certificateI[row] = 1.0 / scaleI_[row];
    for (int k = 0; k < q_; ++k) {
        if (k < qE_) {
            result_.certificateE[eqRow_[active_[k]]] = -r_[k] / eqScale_[active_[k]];
        } else {
            const int original = ineqRow_[active_[k]];
            result_.certificateI[original] = std::max(0.0, -r_[k]) / scaleI_[original];
        }
    }
}

// Recomputes x and the multipliers of the final active set from the factors, removing the drift
// accumulated by the incremental updates: with L^-1 N_A = Q1 R and J = [J1 J2],
// x = J1 R^-T b_A - J2 J2' g and u = R^-1 (R^-T b_A + J1' g).
void ActiveSetQpSolver::polishActiveSet(const QpProblem& problem) {
    const int n = n_;
    const int q = q_;
    auto v = r_.head(q);
    for (int i = 0; i < q; ++i) {
        const double b = i < qE_ ? bE_[active_[i]] : bI_[active_[i]];
        v[i] = (b - R_.col(i).head(i).dot(v.head(i))) / R_(i, i);
    }
    const auto J = J_.topLeftCorner(n, n);
    w_.head(n).noalias() = J.transpose() * problem.g;
    u_.head(q) = v + w_.head(q);
    w_.head(q) = v;
    w_.segment(q, n - q) = -w_.segment(q, n - q);
    x_.head(n).noalias() = J * w_.head(n);
    for (int k = q - 1; k >= 0; --k) {
        u_[k] /= R_(k, k);
        u_.head(k) -= u_[k] * R_.col(k).head(k);
    }
}

void ActiveSetQpSolver::finishResult(const QpProblem& problem) {
    const int n = n_;
    result_.x = x_.head(n);
    const bool withMultipliers =
        result_.status == QpStatus::kOptimal || result_.status == QpStatus::kMaxIterations;
    if (withMultipliers) {
        for (int k = 0; k < q_; ++k) {
            if (k < qE_) {
                result_.y[eqRow_[active_[k]]] = u_[k] / eqScale_[active_[k]];
            } else {
                const int row = ineqRow_[active_[k]];
                result_.lambda[row] = std::max(0.0, u_[k]) / scaleI_[row];
                result_.activeSet.push_back(row);
            }
        }
        if (candidate_ >= 0) {
            const int row = ineqRow_[candidate_];
            result_.lambda[row] = std::max(0.0, u_[q_]) / scaleI_[row];
        }
        std::sort(result_.activeSet.begin(), result_.activeSet.end());
    }
    w_.head(n).noalias() = problem.H * result_.x;
    result_.objective = 0.5 * result_.x.dot(w_.head(n)) + problem.g.dot(result_.x);
}

}  // namespace cmgp
