// Tests of CLOSEST-FEASIBLE-VEL (cmgp::ModeQp): the fixtures F1-F7 of docs/mechanics.md 5.5 where
// our formulation (5.3: cone generators, weighted norm, margins, decoupling, limit surface) must
// agree with the reference one, plus physical invariants of every returned force set and
// brute-force oracles on random contact sets.

#include "cmgp/mechanics/ModeQp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "support/TestUtilities.h"
#include "cmgp/common/Exception.h"
#include "cmgp/modes/ModeEnumeration.h"

namespace cmgp {
namespace {

using test::matricesNear;

const double kBlockLength = std::hypot(1.0, 0.5);  // characteristic length of the 2 x 1 fixture block
constexpr double kWeight = 10.0;

Contact makeContact(double px, double py, double nx, double ny, double distance = 0.0) {
    Contact c;
    c.point = Vector2(px, py);
    c.normal = Vector2(nx, ny).normalized();
    c.distance = distance;
    return c;
}

MechanicsModel verticalModel(double l = kBlockLength) {
    MechanicsModel model;
    model.worldType = WorldType::kVertical;
    model.gravityForce_W = Vector2(0.0, -kWeight);
    model.muEnvironment = 0.3;
    model.muManipulator = 0.8;
    model.characteristicLength = l;
    model.forceScale = kWeight;
    return model;
}

// The authors' table model diag(1, 1, 5): f_max = 1, m_max / f_max = sqrt(5).
MechanicsModel planarModel(double l = kBlockLength) {
    MechanicsModel model;
    model.worldType = WorldType::kPlanar;
    model.gravityForce_W = Vector2::Zero();
    model.muEnvironment = 0.3;
    model.muManipulator = 0.8;
    model.supportMaxForce = 1.0;
    model.supportMaxTorque = std::sqrt(5.0);
    model.characteristicLength = l;
    model.forceScale = 1.0;
    return model;
}

// The common fixture: block of half-size (1, 1/2), a finger on its left face, two floor corners.
const Contact kFinger = makeContact(-1.0, 0.0, 1.0, 0.0);
const Contact kFloorLeft = makeContact(-1.0, -0.5, 0.0, 1.0);
const Contact kFloorRight = makeContact(1.0, -0.5, 0.0, 1.0);

// ---- independent physics checks (rows and wrenches rebuilt here, not taken from the library) ----

Vector3 rowA(const Contact& c) { return Vector3(c.normal.x(), c.normal.y(), cross2(c.point, c.normal)); }
Vector3 rowB(const Contact& c) {
    const Vector2 t(c.normal.y(), -c.normal.x());
    return Vector3(t.x(), t.y(), cross2(c.point, t));
}
Vector3 scaledUnit(Vector3 row, double l) {
    row.z() /= l;
    return row / row.norm();
}
Vector3 scaledTwist(const Twist2& V, double l) { return Vector3(V.x(), V.y(), l * V.z()); }

Wrench2 wrenchOf(const Contact& c, const Vector2& force) {
    const Vector2 t(c.normal.y(), -c.normal.x());
    const Vector2 f = force.x() * c.normal + force.y() * t;
    return Wrench2(f.x(), f.y(), cross2(c.point, f));
}

// The exact limit-surface wrench on the object about its origin (docs/mechanics.md 5.4).
Wrench2 exactSupport(const MechanicsModel& model, const Twist2& V) {
    const Vector2 r = model.centerOfMass_O;
    const Vector3 xi_G(V.x() - V.z() * r.y(), V.y() + V.z() * r.x(), V.z());
    const double c = model.supportMaxTorque / model.supportMaxForce;
    const Vector3 D(1.0, 1.0, c * c);
    const double norm = std::sqrt(xi_G.dot(D.asDiagonal() * xi_G));
    if (norm == 0.0) return Wrench2::Zero();
    const Vector3 w_G = -model.supportMaxForce * D.asDiagonal() * xi_G / norm;
    return Wrench2(w_G.x(), w_G.y(), w_G.z() + r.x() * w_G.y() - r.y() * w_G.x());
}

// |sum of contact wrenches + external| (torque / l) relative to the force scale.
double equilibriumResidual(const MechanicsModel& model, const Pose2& X, const std::vector<Contact>& env,
                           const std::vector<Contact>& fingers, const ModeQpResult& result) {
    Wrench2 total = Wrench2::Zero();
    for (std::size_t i = 0; i < env.size(); ++i) total += wrenchOf(env[i], result.environmentForces[i]);
    for (std::size_t j = 0; j < fingers.size(); ++j) total += wrenchOf(fingers[j], result.fingerForces[j]);
    if (model.worldType == WorldType::kVertical) {
        const Vector2 f = X.rotation().transpose() * model.gravityForce_W;
        total += Wrench2(f.x(), f.y(), cross2(model.centerOfMass_O, f));
    } else {
        total += exactSupport(model, result.V_O);
    }
    total.z() /= model.characteristicLength;
    return total.norm() / model.forceScale;
}

// Every force is in its cone: fingers and fixed contacts inside (the friction margin allowed),
// sliding ones on the edge opposing the slip, separating ones zero; finger limits respected.
::testing::AssertionResult forcesInCones(const MechanicsModel& model, const ContactMode& mode,
                                         const ModeQpResult& result) {
    const double tol = 1e-9 * model.forceScale;
    for (std::size_t j = 0; j < result.fingerForces.size(); ++j) {
        const Vector2 f = result.fingerForces[j];
        if (f.x() < -tol || std::abs(f.y()) > model.muManipulator * f.x() + tol) {
            return ::testing::AssertionFailure() << "finger " << j << " force " << f.transpose() << " outside its cone";
        }
        if (model.fingerMaxNormalForce && f.x() > *model.fingerMaxNormalForce * (1.0 + 1e-9) + tol) {
            return ::testing::AssertionFailure() << "finger " << j << " exceeds its limit: " << f.x();
        }
    }
    for (std::size_t i = 0; i < mode.size(); ++i) {
        const Vector2 f = result.environmentForces[i];
        const double mu = model.muEnvironment;
        bool ok = f.x() >= -tol;
        switch (mode[i]) {
            case ContactState::kFixed:
                ok = ok && std::abs(f.y()) <= mu * f.x() + tol;
                break;
            case ContactState::kRightSlide:
                ok = ok && std::abs(f.y() + mu * f.x()) <= tol;
                break;
            case ContactState::kLeftSlide:
                ok = ok && std::abs(f.y() - mu * f.x()) <= tol;
                break;
            case ContactState::kSeparate:
                ok = f.norm() <= tol;
                break;
        }
        if (!ok) {
            return ::testing::AssertionFailure() << "contact " << i << " (" << contactStateLetter(mode[i])
                                                 << ") force " << f.transpose() << " violates its cone";
        }
    }
    return ::testing::AssertionSuccess();
}

// achieved is `requested` or a face of it: f stays f, a slide may stop, a separation may touch.
bool isFaceOf(const ContactMode& achieved, const ContactMode& requested) {
    if (achieved.size() != requested.size()) return false;
    for (std::size_t i = 0; i < requested.size(); ++i) {
        const ContactState a = achieved[i];
        switch (requested[i]) {
            case ContactState::kFixed:
                if (a != ContactState::kFixed) return false;
                break;
            case ContactState::kRightSlide:
            case ContactState::kLeftSlide:
                if (a != requested[i] && a != ContactState::kFixed) return false;
                break;
            case ContactState::kSeparate:
                break;
        }
    }
    return true;
}

// The twist satisfies the requested mode's velocity rows (closure, depth terms a.V = -beta d).
::testing::AssertionResult twistInModeClosure(const std::vector<Contact>& env, const ContactMode& mode,
                                              const Twist2& V, double l, double beta) {
    const Vector3 Vs = scaledTwist(V, l);
    const double tol = 1e-9 * std::max(1.0, Vs.norm());
    for (std::size_t i = 0; i < env.size(); ++i) {
        const Vector3 aS(rowA(env[i]).x(), rowA(env[i]).y(), rowA(env[i]).z() / l);
        const double vn = (aS.dot(Vs) + beta * env[i].distance) / aS.norm();
        const double vt = scaledUnit(rowB(env[i]), l).dot(Vs);
        bool ok = true;
        switch (mode[i]) {
            case ContactState::kFixed:
                ok = std::abs(vn) <= tol && std::abs(vt) <= tol;
                break;
            case ContactState::kRightSlide:
                ok = std::abs(vn) <= tol && vt >= -tol;
                break;
            case ContactState::kLeftSlide:
                ok = std::abs(vn) <= tol && vt <= tol;
                break;
            case ContactState::kSeparate:
                ok = vn >= -tol;
                break;
        }
        if (!ok) {
            return ::testing::AssertionFailure() << "contact " << i << " (" << contactStateLetter(mode[i])
                                                 << "): v_n = " << vn << ", v_t = " << vt;
        }
    }
    return ::testing::AssertionSuccess();
}

// ---- a brute-force oracle for small convex QPs: min 1/2 x'Hx + g'x, E x = e, I x >= i ----
// Every subset of inequalities is tried as the active set; the minimiser over the affine hull
// (null-space method, so dependent rows are fine) is kept if feasible. The optimum of a convex QP
// is the minimiser over the affine hull of the face containing it, so the best feasible candidate
// is the optimum; no candidate means the feasible set is empty.
struct SmallQp {
    MatrixX H;
    VectorX g;
    MatrixX E;
    VectorX e;
    MatrixX I;
    VectorX i;
};

std::optional<VectorX> bruteForce(const SmallQp& qp) {
    const Eigen::Index n = qp.H.rows();
    const Eigen::Index mE = qp.E.rows();
    const Eigen::Index mI = qp.I.rows();
    std::optional<VectorX> best;
    double bestValue = std::numeric_limits<double>::infinity();
    for (long mask = 0; mask < (1L << mI); ++mask) {
        Eigen::Index rows = mE;
        for (Eigen::Index k = 0; k < mI; ++k) rows += (mask >> k) & 1;
        MatrixX C(rows, n);
        VectorX r(rows);
        if (mE > 0) {
            C.topRows(mE) = qp.E;
            r.head(mE) = qp.e;
        }
        Eigen::Index row = mE;
        for (Eigen::Index k = 0; k < mI; ++k) {
            if (((mask >> k) & 1) == 0) continue;
            C.row(row) = qp.I.row(k);
            r(row++) = qp.i(k);
        }
        VectorX x0 = VectorX::Zero(n);
        MatrixX N = MatrixX::Identity(n, n);
        if (rows > 0) {
            Eigen::JacobiSVD<MatrixX> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
            svd.setThreshold(1e-10);
            x0 = svd.solve(r);
            if ((C * x0 - r).norm() > 1e-9 * (1.0 + r.norm())) continue;  // inconsistent active set
            const Eigen::Index rank = svd.rank();
            N = svd.matrixV().rightCols(n - rank);
        }
        VectorX x = x0;
        if (N.cols() > 0) {
            const MatrixX reduced = N.transpose() * qp.H * N;
            x = x0 - N * reduced.ldlt().solve(N.transpose() * (qp.H * x0 + qp.g));
        }
        if (mI > 0 && (qp.I * x - qp.i).minCoeff() < -1e-9) continue;
        const double value = 0.5 * x.dot(qp.H * x) + qp.g.dot(x);
        if (value < bestValue) {
            bestValue = value;
            best = x;
        }
    }
    return best;
}

constexpr double kFrictionMargin = 0.02;  // ModeQpParameters defaults, restated for the oracles
constexpr double kVelocityMargin = 1e-3;
constexpr double kRegularization = 1e-4;

// The velocity part of the mode QP on scaled twists (v_x, v_y, l omega): unit rows, depth terms,
// strict margins kappa |V_d|_W on slides and separations (docs/mechanics.md 5.3 b).
SmallQp velocityOracleQp(const std::vector<Contact>& env, const ContactMode& mode, const Twist2& V_d, double l,
                         double margin) {
    std::vector<Vector3> eqRows, inRows;
    std::vector<double> eqRhs, inRhs;
    for (std::size_t k = 0; k < env.size(); ++k) {
        Vector3 aS = rowA(env[k]);
        aS.z() /= l;
        const Vector3 a = aS / aS.norm();
        const Vector3 b = scaledUnit(rowB(env[k]), l);
        const double shift = env[k].distance / aS.norm();
        switch (mode[k]) {
            case ContactState::kFixed:
                eqRows.push_back(a);
                eqRhs.push_back(-shift);
                eqRows.push_back(b);
                eqRhs.push_back(0.0);
                break;
            case ContactState::kRightSlide:
            case ContactState::kLeftSlide:
                eqRows.push_back(a);
                eqRhs.push_back(-shift);
                inRows.push_back(mode[k] == ContactState::kRightSlide ? b : Vector3(-b));
                inRhs.push_back(margin);
                break;
            case ContactState::kSeparate:
                inRows.push_back(a);
                inRhs.push_back(-shift + margin);
                break;
        }
    }
    SmallQp qp;
    qp.H = MatrixX::Identity(3, 3);
    qp.g = -scaledTwist(V_d, l);
    qp.E.resize(static_cast<Eigen::Index>(eqRows.size()), 3);
    qp.e.resize(static_cast<Eigen::Index>(eqRows.size()));
    for (std::size_t k = 0; k < eqRows.size(); ++k) {
        qp.E.row(static_cast<Eigen::Index>(k)) = eqRows[k].transpose();
        qp.e(static_cast<Eigen::Index>(k)) = eqRhs[k];
    }
    qp.I.resize(static_cast<Eigen::Index>(inRows.size()), 3);
    qp.i.resize(static_cast<Eigen::Index>(inRows.size()));
    for (std::size_t k = 0; k < inRows.size(); ++k) {
        qp.I.row(static_cast<Eigen::Index>(k)) = inRows[k].transpose();
        qp.i(static_cast<Eigen::Index>(k)) = inRhs[k];
    }
    return qp;
}

// Scaled cone generators (f_x, f_y, tau / l) per unit normal force, fingers first.
MatrixX generatorsOf(const MechanicsModel& model, const std::vector<Contact>& env, const ContactMode& mode,
                     const std::vector<Contact>& fingers) {
    std::vector<Vector3> columns;
    const auto add = [&](const Contact& c, double mu, int kind) {
        Vector3 a = rowA(c), b = rowB(c);
        a.z() /= model.characteristicLength;
        b.z() /= model.characteristicLength;
        if (kind == 0) {
            columns.push_back(a + mu * b);
            columns.push_back(a - mu * b);
        } else {
            columns.push_back(a - kind * mu * b);
        }
    };
    for (const Contact& f : fingers) add(f, (1.0 - kFrictionMargin) * model.muManipulator, 0);
    for (std::size_t k = 0; k < env.size(); ++k) {
        switch (mode[k]) {
            case ContactState::kFixed:
                add(env[k], (1.0 - kFrictionMargin) * model.muEnvironment, 0);
                break;
            case ContactState::kRightSlide:
                add(env[k], model.muEnvironment, 1);
                break;
            case ContactState::kLeftSlide:
                add(env[k], model.muEnvironment, -1);
                break;
            case ContactState::kSeparate:
                break;
        }
    }
    MatrixX G(3, static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) G.col(static_cast<Eigen::Index>(k)) = columns[k];
    return G;
}

// Is `target` in the cone of the columns of G? Caratheodory: then it is in the cone of at most 3
// linearly independent columns.
bool inCone(const MatrixX& G, const Vector3& target) {
    if (target.norm() <= 1e-12) return true;
    const Eigen::Index m = G.cols();
    for (Eigen::Index a = 0; a < m; ++a) {
        for (Eigen::Index b = a; b < m; ++b) {
            for (Eigen::Index c = b; c < m; ++c) {
                Eigen::Matrix3d B;
                B << G.col(a), G.col(b), G.col(c);
                const Eigen::Vector3d x = B.completeOrthogonalDecomposition().solve(target);
                if ((B * x - target).norm() <= 1e-9 && x.minCoeff() >= -1e-12) return true;
            }
        }
    }
    return false;
}

// ---- fixtures F1-F7 ----

class ModeQpFixture : public ::testing::Test {
protected:
    Pose2 X_{0.0, 0.0, 0.0};
    std::vector<Contact> floor_{kFloorLeft, kFloorRight};
    std::vector<Contact> finger_{kFinger};
};

// F1: pushing the block right along the floor (mode rr) moves it exactly as desired; the floor
// friction is 0.3 f_n against the motion at both corners.
TEST_F(ModeQpFixture, F1PushRightSlidesExactly) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    const ContactMode mode = ContactMode::fromString("rr");
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, floor_, mode, finger_, Twist2(1.0, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2(1.0, 0.0, 0.0), 1e-9));
    EXPECT_EQ(r.achievedMode.toString(), "rr");
    EXPECT_LE(equilibriumResidual(model, X_, floor_, finger_, r), 1e-8);
    EXPECT_TRUE(forcesInCones(model, mode, r));
    for (const Vector2& f : r.environmentForces) EXPECT_NEAR(f.y(), -0.3 * f.x(), 1e-9);
    // The finger pushes (normal > 0) and, with the floor pushing up 10 + lift, carries part of the weight.
    EXPECT_GT(r.fingerForces[0].x(), 0.0);
    EXPECT_NEAR(r.environmentForces[0].x() + r.environmentForces[1].x() - r.fingerForces[0].y(), kWeight, 1e-8);
}

// F1b: the rr cone excludes -x: zero motion (the margin-free face), forces still balanced.
TEST_F(ModeQpFixture, F1bPushLeftGivesZeroMotion) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    const ContactMode mode = ContactMode::fromString("rr");
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, floor_, mode, finger_, Twist2(-1.0, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2::Zero(), 1e-12));
    EXPECT_TRUE(isFaceOf(r.achievedMode, mode)) << r.achievedMode.toString();
    EXPECT_LE(equilibriumResidual(model, X_, floor_, finger_, r), 1e-8);
    EXPECT_TRUE(forcesInCones(model, mode, r));
}

// F1c: (1, 1, 0.3) projects onto the +x ray of the rr cone.
TEST_F(ModeQpFixture, F1cProjectsOntoTheSlidingRay) {
    ModeQp qp(verticalModel());
    const ModeQpResult r =
        qp.closestFeasibleVelocity(X_, floor_, ContactMode::fromString("rr"), finger_, Twist2(1.0, 1.0, 0.3));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2(1.0, 0.0, 0.0), 1e-9));
    EXPECT_EQ(r.achievedMode.toString(), "rr");
}

// F2: a finger limited to 2 N cannot push (it needs f_n >= 3 / 1.24 ~ 2.42 even with its
// friction lifting at 0.8 f_n; with our 2 % friction margin 3 / 1.2352 ~ 2.43).
TEST_F(ModeQpFixture, F2WeakFingerIsInfeasible) {
    MechanicsModel model = verticalModel();
    model.fingerMaxNormalForce = 2.0;
    ModeQp qp(model);
    const ModeQpResult r =
        qp.closestFeasibleVelocity(X_, floor_, ContactMode::fromString("rr"), finger_, Twist2(1.0, 0.0, 0.0));
    EXPECT_FALSE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2::Zero(), 0.0));
    // 2.5 N suffices.
    model.fingerMaxNormalForce = 2.5;
    ModeQp stronger(model);
    EXPECT_TRUE(
        stronger.closestFeasibleVelocity(X_, floor_, ContactMode::fromString("rr"), finger_, Twist2(1.0, 0.0, 0.0))
            .feasible());
}

// F3: ff has linearly dependent velocity rows (both corners share b); the result is zero motion
// with a balanced, in-cone force set.
TEST_F(ModeQpFixture, F3DependentRowsGiveZeroMotion) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    const ContactMode mode = ContactMode::fromString("ff");
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, floor_, mode, finger_, Twist2(1.0, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2::Zero(), 1e-12));
    EXPECT_EQ(r.achievedMode.toString(), "ff");
    EXPECT_LE(equilibriumResidual(model, X_, floor_, finger_, r), 1e-8);
    EXPECT_TRUE(forcesInCones(model, mode, r));
}

// F6: a push on the left face cannot hold the block on its left corner (fs): infeasible.
TEST_F(ModeQpFixture, F6PivotOnOneCornerIsInfeasible) {
    ModeQp qp(verticalModel());
    for (const double omega : {1.0, -1.0}) {
        const ModeQpResult r =
            qp.closestFeasibleVelocity(X_, floor_, ContactMode::fromString("fs"), finger_, Twist2(0.0, 0.0, omega));
        EXPECT_FALSE(r.feasible()) << "omega " << omega;
        EXPECT_TRUE(matricesNear(r.V_O, Twist2::Zero(), 0.0));
    }
}

// F7: two fingers, floor rr, left-wall contacts separating: still (1, 0, 0); the wall carries nothing.
TEST_F(ModeQpFixture, F7SeparatingWallCarriesNoForce) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    const std::vector<Contact> env{kFloorLeft, kFloorRight, makeContact(-1.0, -0.5, 1.0, 0.0),
                                   makeContact(-1.0, 0.5, 1.0, 0.0)};
    const std::vector<Contact> fingers{kFinger, makeContact(0.2, 0.5, 0.0, -1.0)};
    const ContactMode mode = ContactMode::fromString("rrss");
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, env, mode, fingers, Twist2(1.0, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2(1.0, 0.0, 0.0), 1e-9));
    EXPECT_EQ(r.achievedMode.toString(), "rrss");
    EXPECT_TRUE(matricesNear(r.environmentForces[2], Vector2::Zero(), 0.0));
    EXPECT_TRUE(matricesNear(r.environmentForces[3], Vector2::Zero(), 0.0));
    EXPECT_LE(equilibriumResidual(model, X_, env, fingers, r), 1e-8);
    EXPECT_TRUE(forcesInCones(model, mode, r));
}

// F4: planar, the finger alone pushing through the centre. The reference (K = diag(1, 1, 5), W = I,
// epsilon 0.001 on f_n) gives 1/1.001; ours minimises 1/2 (v - 1)^2 + 1/2 eps (v^2 / 2) (the push
// splits equally on the two cone generators): v = 1 / (1 + eps / 2), straight ahead. The physical
// finger force balances the exact limit surface: f_n = f_max = 1, no friction.
TEST_F(ModeQpFixture, F4PlanarCentralPushGoesStraight) {
    const MechanicsModel model = planarModel();
    ModeQp qp(model);
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, {}, ContactMode(), finger_, Twist2(1.0, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2(1.0 / (1.0 + 0.5 * kRegularization), 0.0, 0.0), 1e-9));
    EXPECT_TRUE(matricesNear(r.fingerForces[0], Vector2(1.0, 0.0), 1e-9));
    EXPECT_LE(equilibriumResidual(model, X_, {}, finger_, r), 1e-8);
}

// The coupled planar QP, solved by brute force with the linear support normalised to M (scaled
// twists): min 1/2 |xi - xi_d|^2 + 1/2 eps |f|^2, velocity rows, G f = M xi, f >= 0.
std::optional<Twist2> planarOracle(const MechanicsModel& model, const std::vector<Contact>& env,
                                   const ContactMode& mode, const std::vector<Contact>& fingers, const Twist2& V_d) {
    const double l = model.characteristicLength;
    const SmallQp velocity = velocityOracleQp(env, mode, V_d, l, kVelocityMargin * scaledTwist(V_d, l).norm());
    const MatrixX G = generatorsOf(model, env, mode, fingers);
    const Eigen::Index m = G.cols();
    const Vector2 r = model.centerOfMass_O;
    Matrix3 T = Matrix3::Identity();
    T(0, 2) = -r.y();
    T(1, 2) = r.x();
    const double c = model.supportMaxTorque / model.supportMaxForce;
    const Matrix3 S_inv = Vector3(1.0, 1.0, 1.0 / l).asDiagonal();
    const Matrix3 M = S_inv * T.transpose() * Vector3(1.0, 1.0, c * c).asDiagonal() * T * S_inv;
    SmallQp qp;
    qp.H = MatrixX::Identity(3 + m, 3 + m);
    qp.H.bottomRightCorner(m, m) *= kRegularization;
    qp.g = VectorX::Zero(3 + m);
    qp.g.head(3) = velocity.g;
    qp.E = MatrixX::Zero(velocity.E.rows() + 3, 3 + m);
    qp.e = VectorX::Zero(velocity.E.rows() + 3);
    qp.E.topLeftCorner(velocity.E.rows(), 3) = velocity.E;
    qp.e.head(velocity.E.rows()) = velocity.e;
    qp.E.bottomLeftCorner(3, 3) = -M;
    qp.E.bottomRightCorner(3, m) = G;
    qp.I = MatrixX::Zero(velocity.I.rows() + m, 3 + m);
    qp.i = VectorX::Zero(velocity.I.rows() + m);
    qp.I.topLeftCorner(velocity.I.rows(), 3) = velocity.I;
    qp.i.head(velocity.I.rows()) = velocity.i;
    qp.I.bottomRightCorner(m, m).setIdentity();
    const std::optional<VectorX> x = bruteForce(qp);
    if (!x) return std::nullopt;
    return Twist2((*x)(0), (*x)(1), (*x)(2) / l);
}

// F5: planar, the finger pushes above the centre: the block turns clockwise (omega < 0) while
// moving +x. The reference's numbers (K = diag(1, 1, 5), W = I) differ from ours (W = diag(1, 1,
// l^2)); the twist must equal the brute-force optimum of our convex program, and the force
// balance the exact limit surface.
TEST_F(ModeQpFixture, F5PlanarOffCentrePushTurnsClockwise) {
    const MechanicsModel model = planarModel();
    ModeQp qp(model);
    const std::vector<Contact> finger{makeContact(-1.0, 0.5, 1.0, 0.0)};
    const Twist2 V_d(1.0, 0.0, 0.0);
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, {}, ContactMode(), finger, V_d);
    ASSERT_TRUE(r.feasible());
    EXPECT_GT(r.V_O.x(), 0.9);
    EXPECT_LT(r.V_O.z(), 0.0);
    const std::optional<Twist2> expected = planarOracle(model, {}, ContactMode(), finger, V_d);
    ASSERT_TRUE(expected.has_value());
    EXPECT_TRUE(matricesNear(r.V_O, *expected, 1e-8));
    EXPECT_LE(equilibriumResidual(model, X_, {}, finger, r), 1e-8);
    EXPECT_TRUE(forcesInCones(model, ContactMode(), r));
    EXPECT_TRUE(matricesNear(supportWrench(model, r.V_O), exactSupport(model, r.V_O), 1e-12));
}

// Pulling is impossible: the planar projection of -x onto the push cone is the zero twist, which
// is static (no support friction, zero forces).
TEST_F(ModeQpFixture, PlanarPullIsStatic) {
    const MechanicsModel model = planarModel();
    ModeQp qp(model);
    const ModeQpResult r = qp.closestFeasibleVelocity(X_, {}, ContactMode(), finger_, Twist2(-1.0, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(matricesNear(r.V_O, Twist2::Zero(), 1e-12));
    EXPECT_TRUE(matricesNear(r.fingerForces[0], Vector2::Zero(), 0.0));
}

// A planar finger limit is checked on the physical (limit-surface) force: a central push needs
// f_n = f_max = 1, so a 0.5 N finger cannot move the block at all, and a 1.5 N one can.
TEST_F(ModeQpFixture, PlanarFingerLimitAppliesAfterRescaling) {
    MechanicsModel model = planarModel();
    model.fingerMaxNormalForce = 0.5;
    ModeQp weak(model);
    EXPECT_FALSE(weak.closestFeasibleVelocity(X_, {}, ContactMode(), finger_, Twist2(0.1, 0.0, 0.0)).feasible());
    model.fingerMaxNormalForce = 1.5;
    ModeQp strong(model);
    const ModeQpResult r = strong.closestFeasibleVelocity(X_, {}, ContactMode(), finger_, Twist2(0.1, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_NEAR(r.fingerForces[0].x(), 1.0, 1e-9);
}

// The support wrench: magnitude f_max whatever the speed, opposing the COM velocity, torque moved
// to the origin (an offset COM under pure translation gives tau = r_G x f).
TEST(ModeQpSupport, LimitSurfaceWrench) {
    MechanicsModel model = planarModel();
    model.centerOfMass_O = Vector2(0.0, 0.5);
    const Wrench2 w = supportWrench(model, Twist2(0.3, 0.0, 0.0));
    EXPECT_TRUE(matricesNear(w, Wrench2(-1.0, 0.0, 0.5), 1e-12));
    EXPECT_TRUE(matricesNear(supportWrench(model, Twist2(3.0, 0.0, 0.0)), w, 1e-12));
    EXPECT_TRUE(matricesNear(supportWrench(model, Twist2::Zero()), Wrench2::Zero(), 0.0));
    // A pure rotation about the COM meets the torque limit m_max.
    const Wrench2 spin = supportWrench(model, Twist2(0.5 * 0.2, 0.0, 0.2));  // v = -omega J r_G
    EXPECT_NEAR(spin.z(), -model.supportMaxTorque, 1e-12);
    EXPECT_NEAR(spin.head<2>().norm(), 0.0, 1e-12);
    EXPECT_TRUE(matricesNear(supportWrench(verticalModel(), Twist2(1.0, 0.0, 0.0)), Wrench2::Zero(), 0.0));
    EXPECT_TRUE(matricesNear(gravityWrench(planarModel(), Pose2()), Wrench2::Zero(), 0.0));
}

// Gravity acts at the centre of mass: rotated into the object frame, with torque r_G x f.
TEST(ModeQpSupport, GravityWrenchAtTheCentreOfMass) {
    MechanicsModel model = verticalModel();
    model.centerOfMass_O = Vector2(0.0, 1.0 / 12.0);
    const double pi = std::acos(-1.0);
    const Wrench2 w = gravityWrench(model, Pose2(0.0, 0.0, pi / 2.0));
    // Rotated by +90 deg, world -y is object -x; r_G x (-10, 0) = -(1/12)(-10) = 10/12.
    EXPECT_TRUE(matricesNear(w, Wrench2(-10.0, 0.0, 10.0 / 12.0), 1e-12));
    EXPECT_TRUE(matricesNear(contactWrench(kFinger, Vector2(2.0, 1.0)), Wrench2(2.0, -1.0, 1.0), 1e-15));
}

// The decoupled vertical QP equals the joint QP of docs/mechanics.md 5.3 (twist and generators in
// one problem, objective 1/2 |xi - xi_d|_W^2 + 1/2 eps |alpha / mg|^2) whenever the mode makes
// progress. The joint QP is built here and solved with the same active-set solver.
TEST(ModeQpDecoupling, VerticalJointQpHasTheSameTwist) {
    const MechanicsModel model = verticalModel();
    ModeQp modeQp(model);
    ActiveSetQpSolver solver;
    const double l = model.characteristicLength;
    struct Case {
        std::vector<Contact> env;
        std::string mode;
        std::vector<Contact> fingers;
        Twist2 V_d;
    };
    const std::vector<Case> cases{
        {{kFloorLeft, kFloorRight}, "rr", {kFinger}, Twist2(1.0, 0.0, 0.0)},
        {{kFloorLeft, kFloorRight}, "rr", {kFinger}, Twist2(1.0, 1.0, 0.3)},
        {{kFloorLeft, kFloorRight}, "sf", {kFinger, makeContact(0.2, 0.5, 0.0, -1.0)}, Twist2(0.2, 0.5, -0.4)},
        {{kFloorLeft, kFloorRight, makeContact(-1.0, -0.5, 1.0, 0.0)}, "rrs", {kFinger}, Twist2(0.7, -0.2, 0.1)},
        {{kFloorLeft, kFloorRight}, "ss", {kFinger, makeContact(1.0, 0.0, -1.0, 0.0)}, Twist2(0.1, 0.4, 0.2)},
    };
    for (const Case& c : cases) {
        const ContactMode mode = ContactMode::fromString(c.mode);
        const ModeQpResult r = modeQp.closestFeasibleVelocity(Pose2(), c.env, mode, c.fingers, c.V_d);
        ASSERT_TRUE(r.feasible()) << c.mode;
        const SmallQp velocity =
            velocityOracleQp(c.env, mode, c.V_d, l, kVelocityMargin * scaledTwist(c.V_d, l).norm());
        const MatrixX G = generatorsOf(model, c.env, mode, c.fingers);
        const Eigen::Index m = G.cols();
        QpProblem joint;
        joint.H = MatrixX::Identity(3 + m, 3 + m);
        joint.H.bottomRightCorner(m, m) *= kRegularization;
        joint.g = VectorX::Zero(3 + m);
        joint.g.head(3) = velocity.g;
        joint.A_E = MatrixX::Zero(velocity.E.rows() + 3, 3 + m);
        joint.A_E.topLeftCorner(velocity.E.rows(), 3) = velocity.E;
        joint.A_E.bottomRightCorner(3, m) = G;
        joint.b_E = VectorX::Zero(velocity.E.rows() + 3);
        joint.b_E.head(velocity.E.rows()) = velocity.e;
        joint.b_E.tail(3) = Vector3(0.0, 1.0, 0.0);  // -gravity / mg at the origin
        joint.A_I = MatrixX::Zero(velocity.I.rows() + m, 3 + m);
        joint.A_I.topLeftCorner(velocity.I.rows(), 3) = velocity.I;
        joint.A_I.bottomRightCorner(m, m).setIdentity();
        joint.b_I = VectorX::Zero(velocity.I.rows() + m);
        joint.b_I.head(velocity.I.rows()) = velocity.i;
        const QpResult& jointResult = solver.solve(joint);
        ASSERT_TRUE(jointResult.optimal()) << c.mode;
        const Twist2 V_joint(jointResult.x(0), jointResult.x(1), jointResult.x(2) / l);
        EXPECT_TRUE(matricesNear(r.V_O, V_joint, 1e-8)) << c.mode;
    }
}

// Zero distances: the relabelled mode is classifyTwist's (tolerance ~1e-6 |V|).
TEST(ModeQpRelabel, AgreesWithClassifyTwist) {
    ModeQp qp(verticalModel());
    const std::vector<Contact> env{kFloorLeft, kFloorRight};
    const std::vector<Contact> fingers{kFinger, makeContact(1.0, 0.0, -1.0, 0.0)};
    for (const char* letters : {"rr", "ll", "sf", "fs", "ss", "rs", "sl"}) {
        const ContactMode mode = ContactMode::fromString(letters);
        for (const Twist2& V_d : {Twist2(1.0, 0.2, 0.1), Twist2(-1.0, 0.3, -0.2), Twist2(0.0, 1.0, 0.5)}) {
            const ModeQpResult r = qp.closestFeasibleVelocity(Pose2(), env, mode, fingers, V_d);
            if (!r.feasible() || r.V_O.isZero()) continue;
            ModeEnumerationParameters parameters;
            parameters.characteristicLength = kBlockLength;
            parameters.tolerance = 1e-6;
            EXPECT_EQ(r.achievedMode, classifyTwist(env, r.V_O, parameters)) << letters;
        }
    }
}

// Depth terms: a fixed floor contact with a 5 mm gap (and the other 1 mm into the floor) closes
// them in the step: a.V = -d; the relabelled mode stays "ff".
TEST(ModeQpDepth, ContactingRowsCloseTheGap) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    const std::vector<Contact> env{makeContact(-1.0, -0.5, 0.0, 1.0, 5e-3), makeContact(1.0, -0.5, 0.0, 1.0, -1e-3)};
    const ContactMode mode = ContactMode::fromString("ff");
    const ModeQpResult r = qp.closestFeasibleVelocity(Pose2(), env, mode, {kFinger}, Twist2(0.1, 0.0, 0.0));
    ASSERT_TRUE(r.feasible());
    EXPECT_TRUE(twistInModeClosure(env, mode, r.V_O, model.characteristicLength, 1.0));
    EXPECT_NEAR(rowA(env[0]).dot(r.V_O), -5e-3, 1e-12);
    EXPECT_NEAR(rowA(env[1]).dot(r.V_O), 1e-3, 1e-12);
    EXPECT_EQ(r.achievedMode.toString(), "ff");
    EXPECT_LE(equilibriumResidual(model, Pose2(), env, {kFinger}, r), 1e-8);
}

TEST(ModeQpStatic, EquilibriumOfARestingBlock) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    // On the floor alone: the symmetric minimum-norm split, 5 N per corner.
    const ModeQpResult resting = qp.staticEquilibrium(Pose2(), {kFloorLeft, kFloorRight}, {});
    ASSERT_TRUE(resting.feasible());
    EXPECT_EQ(resting.achievedMode.toString(), "ff");
    EXPECT_TRUE(matricesNear(resting.environmentForces[0], Vector2(5.0, 0.0), 1e-9));
    EXPECT_TRUE(matricesNear(resting.environmentForces[1], Vector2(5.0, 0.0), 1e-9));
    // In mid-air with one push: infeasible; squeezed by two fingers of 0.8 friction: feasible
    // (2 * 0.8 * (1 - 0.02) f_n >= 10 needs f_n >= 6.38), not with a 6 N limit (problem 1).
    EXPECT_FALSE(qp.staticEquilibrium(Pose2(), {}, {kFinger}).feasible());
    const std::vector<Contact> squeeze{kFinger, makeContact(1.0, 0.0, -1.0, 0.0)};
    const ModeQpResult held = qp.staticEquilibrium(Pose2(), {}, squeeze);
    ASSERT_TRUE(held.feasible());
    EXPECT_LE(equilibriumResidual(model, Pose2(), {}, squeeze, held), 1e-8);
    EXPECT_TRUE(forcesInCones(model, ContactMode(), held));
    MechanicsModel weak = model;
    weak.fingerMaxNormalForce = 6.0;
    ModeQp weakQp(weak);
    EXPECT_FALSE(weakQp.staticEquilibrium(Pose2(), {}, squeeze).feasible());
    // Planar: at rest nothing needs balancing.
    ModeQp planar(planarModel());
    const ModeQpResult table = planar.staticEquilibrium(Pose2(), {}, {});
    EXPECT_TRUE(table.feasible());
}

// The forces of a chosen motion under a chosen mode. A finger on the left face at the height of
// the centre of mass, (-1, 0), pushes the block whose only floor contact is the middle of its bottom
// face, (0, -1/2), n = (0, 1) (a = (0, 1, 0), b = (1, 0, 1/2)). Sliding right (mode "r"), the floor
// force is (f, -0.3 f) and the finger's (N, T) (world (N, -T)): x: N - 0.3 f = 0, y: f - T = 10,
// moments about O: T - 0.15 f = 0, so f = 10 / 0.85 = 200/17, T = 30/17, N = 60/17 (T / N = 0.5,
// inside the finger's cone). Sliding left the finger would have to pull: no forces. Sticking, the
// balance holds with the minimum-norm split inside both cones.
TEST(ModeQpBalancingForces, ChosenMotionAndModeWorkedExample) {
    const MechanicsModel model = verticalModel();
    ModeQp qp(model);
    const std::vector<Contact> floor{makeContact(0.0, -0.5, 0.0, 1.0)};
    const ModeQpResult right =
        qp.balancingForces(Pose2(), floor, ContactMode::fromString("r"), {kFinger}, Twist2(0.1, 0.0, 0.0));
    ASSERT_TRUE(right.feasible());
    EXPECT_TRUE(matricesNear(right.environmentForces[0], Vector2(200.0 / 17.0, -60.0 / 17.0), 1e-9));
    EXPECT_TRUE(matricesNear(right.fingerForces[0], Vector2(60.0 / 17.0, 30.0 / 17.0), 1e-9));
    EXPECT_TRUE(matricesNear(right.V_O, Twist2(0.1, 0.0, 0.0), 0.0));
    EXPECT_EQ(right.achievedMode.toString(), "r");
    EXPECT_FALSE(
        qp.balancingForces(Pose2(), floor, ContactMode::fromString("l"), {kFinger}, Twist2(-0.1, 0.0, 0.0)).feasible());
    const ContactMode stick = ContactMode::fromString("f");
    const ModeQpResult fixed = qp.balancingForces(Pose2(), floor, stick, {kFinger}, Twist2::Zero());
    ASSERT_TRUE(fixed.feasible());
    EXPECT_LE(equilibriumResidual(model, Pose2(), floor, {kFinger}, fixed), 1e-8);
    EXPECT_TRUE(forcesInCones(model, stick, fixed));
    // The block on both floor corners at rest: 5 N each, as staticEquilibrium().
    const ModeQpResult resting =
        qp.balancingForces(Pose2(), {kFloorLeft, kFloorRight}, ContactMode::fromString("ff"), {}, Twist2::Zero());
    ASSERT_TRUE(resting.feasible());
    EXPECT_TRUE(matricesNear(resting.environmentForces[0], Vector2(5.0, 0.0), 1e-9));
    EXPECT_TRUE(matricesNear(resting.environmentForces[1], Vector2(5.0, 0.0), 1e-9));
    // Planar (F4's finger alone): pushing through the centre needs f_max = 1 straight ahead, at any
    // speed; at rest nothing.
    ModeQp planar(planarModel());
    for (const double speed : {1.0, 1e-7}) {
        const ModeQpResult push =
            planar.balancingForces(Pose2(), {}, ContactMode(), {kFinger}, Twist2(speed, 0.0, 0.0));
        ASSERT_TRUE(push.feasible());
        EXPECT_TRUE(matricesNear(push.fingerForces[0], Vector2(1.0, 0.0), 1e-9)) << speed;
    }
    const ModeQpResult still = planar.balancingForces(Pose2(), {}, ContactMode(), {kFinger}, Twist2::Zero());
    ASSERT_TRUE(still.feasible());
    EXPECT_TRUE(matricesNear(still.fingerForces[0], Vector2::Zero(), 1e-12));
    CMGP_EXPECT_THROW_WITH(qp.balancingForces(Pose2(), floor, ContactMode::fromString("ff"), {}, Twist2::Zero()),
                           "2 states for 1");
}

TEST(ModeQpInput, RejectsBadInput) {
    CMGP_EXPECT_THROW_WITH(ModeQp(verticalModel(0.0)), "characteristicLength");
    MechanicsModel planar = planarModel();
    planar.supportMaxForce = 0.0;
    CMGP_EXPECT_THROW_WITH(ModeQp{planar}, "support");
    ModeQpParameters parameters;
    parameters.frictionMargin = 1.0;
    CMGP_EXPECT_THROW_WITH(ModeQp(verticalModel(), parameters), "frictionMargin");
    ModeQp qp(verticalModel());
    CMGP_EXPECT_THROW_WITH(
        qp.closestFeasibleVelocity(Pose2(), {kFloorLeft}, ContactMode::fromString("ff"), {}, Twist2::Zero()),
        "states for 1");
}

// ---- randomized properties ----

// A random box (half-sizes in [0.3, 1.5]) with contacts at random boundary points, inward normals.
Contact randomBoundaryContact(std::mt19937& rng, const Vector2& half) {
    std::uniform_int_distribution<int> side(0, 3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    switch (side(rng)) {
        case 0:
            return makeContact(half.x() * unit(rng), -half.y(), 0.0, 1.0);
        case 1:
            return makeContact(half.x(), half.y() * unit(rng), -1.0, 0.0);
        case 2:
            return makeContact(half.x() * unit(rng), half.y(), 0.0, -1.0);
        default:
            return makeContact(-half.x(), half.y() * unit(rng), 1.0, 0.0);
    }
}

// Over random contact sets, every enumerated mode and random desired twists (vertical world):
// feasible results satisfy the mode (closure), relabel to the mode or a face, balance gravity with
// in-cone forces, and are never worse than the brute-force optimum of the margin problem (equal
// to it unless the no-progress fallback was taken); infeasible results are confirmed by the
// oracles (gravity outside the generator cone, or no mode-consistent twist).
TEST(ModeQpRandom, VerticalResultsAreOptimalAndPhysical) {
    std::mt19937 rng(20210530);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> halfSize(0.3, 1.5);
    std::uniform_int_distribution<int> envCount(0, 3), fingerCount(0, 2);
    int feasible = 0, infeasible = 0, checked = 0;
    for (int trial = 0; trial < 150; ++trial) {
        const Vector2 half(halfSize(rng), halfSize(rng));
        MechanicsModel model = verticalModel(half.norm());
        model.centerOfMass_O = Vector2(0.2 * unit(rng) * half.x(), 0.2 * unit(rng) * half.y());
        ModeQp qp(model);
        std::vector<Contact> env, fingers;
        const int ne = envCount(rng), nf = fingerCount(rng);
        for (int i = 0; i < ne; ++i) env.push_back(randomBoundaryContact(rng, half));
        for (int j = 0; j < nf; ++j) fingers.push_back(randomBoundaryContact(rng, half));
        const bool withDepth = trial % 3 == 0;
        if (withDepth) {
            for (Contact& c : env) c.distance = 2e-3 * unit(rng);
        }
        const Pose2 X(0.0, 0.0, 3.14159 * unit(rng));
        ModeEnumerationParameters enumeration;
        enumeration.characteristicLength = model.characteristicLength;
        for (const EnumeratedMode& candidate : enumerateContactModes(env, enumeration)) {
            const ContactMode& mode = candidate.mode;
            for (int draw = 0; draw < 3; ++draw) {
                Twist2 V_d(unit(rng), unit(rng), unit(rng) / model.characteristicLength);
                if (draw == 0 && !candidate.witness.isZero()) V_d = candidate.witness + 0.1 * V_d;
                V_d *= 0.2;
                const ModeQpResult r = qp.closestFeasibleVelocity(X, env, mode, fingers, V_d);
                const double l = model.characteristicLength;
                const SmallQp velocity =
                    velocityOracleQp(env, mode, V_d, l, kVelocityMargin * scaledTwist(V_d, l).norm());
                const std::optional<VectorX> best = bruteForce(velocity);
                const Vector2 f = X.rotation().transpose() * model.gravityForce_W;
                const Vector3 external(f.x(), f.y(), cross2(model.centerOfMass_O, f) / l);
                const bool forcesExist = inCone(generatorsOf(model, env, mode, fingers), -external);
                ++checked;
                if (!r.feasible()) {
                    ++infeasible;
                    EXPECT_TRUE(!forcesExist || !best.has_value()) << "mode " << mode.toString() << " trial " << trial;
                    EXPECT_TRUE(r.V_O.isZero());
                    continue;
                }
                ++feasible;
                EXPECT_TRUE(forcesExist) << "mode " << mode.toString() << " trial " << trial;
                ASSERT_TRUE(best.has_value()) << "mode " << mode.toString() << " trial " << trial;
                EXPECT_TRUE(twistInModeClosure(env, mode, r.V_O, l, 1.0)) << mode.toString();
                EXPECT_TRUE(isFaceOf(r.achievedMode, mode)) << r.achievedMode.toString() << " of " << mode.toString();
                EXPECT_LE(equilibriumResidual(model, X, env, fingers, r), 1e-8) << mode.toString();
                EXPECT_TRUE(forcesInCones(model, mode, r)) << mode.toString();
                const Vector3 mine = scaledTwist(r.V_O, l);
                const double myValue = 0.5 * (mine + velocity.g).squaredNorm();
                const double bestValue = 0.5 * (*best + velocity.g).squaredNorm();
                EXPECT_LE(myValue, bestValue + 1e-10 * (1.0 + bestValue)) << mode.toString();
                // Inside the margin set the minimiser is unique: it must be the oracle's.
                const bool inMarginSet =
                    velocity.I.rows() == 0 || (velocity.I * mine - velocity.i).minCoeff() >= -1e-9;
                if (inMarginSet) {
                    EXPECT_LE((mine - *best).norm(), 1e-7 * (1.0 + best->norm())) << mode.toString();
                }
            }
        }
    }
    EXPECT_GT(feasible, 100);
    EXPECT_GT(infeasible, 20);
    EXPECT_GT(checked, 400);
}

// Planar: the same invariants with the exact limit-surface balance, and the twist equals the
// brute-force optimum of the coupled program (or the static fallback when no progress is possible).
TEST(ModeQpRandom, PlanarResultsAreOptimalAndPhysical) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> halfSize(0.3, 1.2);
    std::uniform_int_distribution<int> envCount(0, 2);
    int moving = 0, checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const Vector2 half(halfSize(rng), halfSize(rng));
        MechanicsModel model = planarModel(half.norm());
        model.centerOfMass_O = Vector2(0.2 * unit(rng) * half.x(), 0.2 * unit(rng) * half.y());
        ModeQp qp(model);
        std::vector<Contact> env;
        const int ne = envCount(rng);
        for (int i = 0; i < ne; ++i) env.push_back(randomBoundaryContact(rng, half));
        const std::vector<Contact> fingers{randomBoundaryContact(rng, half)};
        ModeEnumerationParameters enumeration;
        enumeration.characteristicLength = model.characteristicLength;
        for (const EnumeratedMode& candidate : enumerateContactModes(env, enumeration)) {
            const ContactMode& mode = candidate.mode;
            for (int draw = 0; draw < 2; ++draw) {
                const Twist2 V_d = 0.3 * Twist2(unit(rng), unit(rng), unit(rng) / model.characteristicLength);
                const ModeQpResult r = qp.closestFeasibleVelocity(Pose2(), env, mode, fingers, V_d);
                const std::optional<Twist2> expected = planarOracle(model, env, mode, fingers, V_d);
                ++checked;
                ASSERT_EQ(r.feasible(), expected.has_value()) << mode.toString() << " trial " << trial;
                if (!r.feasible()) continue;
                EXPECT_TRUE(twistInModeClosure(env, mode, r.V_O, model.characteristicLength, 1.0));
                EXPECT_TRUE(isFaceOf(r.achievedMode, mode)) << r.achievedMode.toString() << " of " << mode.toString();
                EXPECT_LE(equilibriumResidual(model, Pose2(), env, fingers, r), 1e-8) << mode.toString();
                EXPECT_TRUE(forcesInCones(model, mode, r)) << mode.toString();
                if (r.V_O.isZero()) {
                    // Static fallback: only when the optimum makes (next to) no progress.
                    const double l = model.characteristicLength;
                    const Vector3 best = scaledTwist(*expected, l);
                    const Vector3 desired = scaledTwist(V_d, l);
                    EXPECT_LE(0.5 * desired.squaredNorm(), 0.5 * (best - desired).squaredNorm() + 1e-6 * desired.squaredNorm())
                        << mode.toString();
                } else {
                    ++moving;
                    EXPECT_TRUE(matricesNear(r.V_O, *expected, 1e-7)) << mode.toString() << " trial " << trial;
                }
            }
        }
    }
    EXPECT_GT(moving, 40);
    EXPECT_GT(checked, 150);
}

}  // namespace
}  // namespace cmgp
