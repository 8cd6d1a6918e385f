#include "cmgp/math/Pose2.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <random>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {


using Matrix3L = Eigen::Matrix<long double, 3, 3>;

// Homogeneous matrix of a pose, in long double.
Matrix3L homogeneous(const Pose2& X) {
    const long double c = std::cos(static_cast<long double>(X.theta));
    const long double s = std::sin(static_cast<long double>(X.theta));
    Matrix3L g;
    g << c, -s, X.x(), s, c, X.y(), 0, 0, 1;
    return g;
}

// exp of the twist matrix [[0, -w, vx], [w, 0, vy], [0, 0, 0]] by its Taylor series in long
// double; 60 terms reach the long-double floor for |xi| <= 6 (6^60 / 60! ~ 1e-35).
Matrix3L seriesExponential(const Twist2& xi) {
    Matrix3L A = Matrix3L::Zero();
    A(0, 1) = -xi.z();
    A(1, 0) = xi.z();
    A(0, 2) = xi.x();
    A(1, 2) = xi.y();
    Matrix3L term = Matrix3L::Identity();
    Matrix3L sum = Matrix3L::Identity();
    for (int k = 1; k <= 60; ++k) {
        term = (term * A) / static_cast<long double>(k);
        sum += term;
    }
    return sum;
}

// Pose as (x, y, cos theta, sin theta) so angles compare modulo 2 pi.
Eigen::Vector4d poseKey(const Pose2& X) { return {X.x(), X.y(), std::cos(X.theta), std::sin(X.theta)}; }

Eigen::Vector4d matrixKey(const Matrix3L& g) {
    return {static_cast<double>(g(0, 2)), static_cast<double>(g(1, 2)), static_cast<double>(g(0, 0)),
            static_cast<double>(g(1, 0))};
}

class Pose2Random : public ::testing::Test {
protected:
    Pose2 randomPose() { return Pose2(position_(rng_), position_(rng_), angle_(rng_)); }
    Twist2 randomTwist() { return Twist2(position_(rng_), position_(rng_), angle_(rng_)); }

    std::mt19937 rng_{20210530};
    std::uniform_real_distribution<double> position_{-3.0, 3.0};
    std::uniform_real_distribution<double> angle_{-kPi, kPi};
};

TEST_F(Pose2Random, ExponentialMatchesMatrixSeries) {
    for (int i = 0; i < 2000; ++i) {
        const Pose2 X = randomPose();
        const Twist2 xi = randomTwist();
        const Matrix3L expected = homogeneous(X) * seriesExponential(xi);
        const Pose2 actual = exponential(X, xi);
        EXPECT_TRUE(test::matricesNear(poseKey(actual), matrixKey(expected), 1e-12)) << "sample " << i;
        EXPECT_NEAR(actual.theta, X.theta + xi.z(), 1e-15);
    }
}

TEST_F(Pose2Random, LogarithmInvertsExponential) {
    for (int i = 0; i < 2000; ++i) {
        const Pose2 X1 = randomPose();
        const Pose2 X2 = randomPose();
        // X1 exp(log(X1, X2)) = X2 (angles modulo 2 pi).
        const Twist2 xi = logarithm(X1, X2);
        EXPECT_GT(xi.z(), -kPi);
        EXPECT_LE(xi.z(), kPi);
        EXPECT_TRUE(test::matricesNear(poseKey(exponential(X1, xi)), poseKey(X2), 1e-12)) << "sample " << i;
        // And the series agrees: X1^-1 X2 = exp(xi^).
        const Matrix3L relative = homogeneous(X1).inverse() * homogeneous(X2);
        EXPECT_TRUE(test::matricesNear(matrixKey(seriesExponential(xi)), matrixKey(relative), 1e-12)) << "sample " << i;
        // log(X, exp(X, xi)) = xi for |omega| < pi.
        const Twist2 twist = randomTwist();
        EXPECT_TRUE(test::matricesNear(logarithm(X1, exponential(X1, twist)), twist, 1e-12)) << "sample " << i;
    }
}

TEST(Pose2, MechanicsFixture) {
    // docs/mechanics.md section 2: q1 = (0, 0, 0), q2 = (1, 1, pi/2): log = (pi/2, 0, pi/2), a
    // quarter turn about (0, 1); exp of it returns q2; the pseudo-log is (1, 1, pi/2).
    const Pose2 q1(0, 0, 0);
    const Pose2 q2(1, 1, kPi / 2);
    const Twist2 xi = logarithm(q1, q2);
    EXPECT_TRUE(test::matricesNear(xi, Twist2(kPi / 2, 0, kPi / 2), 1e-15));
    const Pose2 back = exponential(q1, xi);
    EXPECT_TRUE(test::matricesNear(back.vector(), q2.vector(), 1e-15));
    EXPECT_TRUE(test::matricesNear(pseudoLogarithm(q1, q2), Twist2(1, 1, kPi / 2), 1e-15));
    // The centre of rotation (-v_y / w, v_x / w) = (0, 1).
    EXPECT_NEAR(-xi.y() / xi.z(), 0.0, 1e-15);
    EXPECT_NEAR(xi.x() / xi.z(), 1.0, 1e-15);
}

TEST(Pose2, SmallAngleBranchIsContinuous) {
    // Across the switch between the closed forms of V, V^-1 and their series (somewhere between
    // 1e-8 and 1e-2 rad), exp and log stay within 1e-14 of the long-double matrix series.
    const Pose2 X(0.3, -0.2, 0.4);
    const Vector2 v(0.7, -1.3);
    for (double omega = 1e-9; omega < 1e-2; omega *= 1.07) {
        for (const double w : {omega, -omega}) {
            const Twist2 xi(v.x(), v.y(), w);
            const Matrix3L expected = homogeneous(X) * seriesExponential(xi);
            const Pose2 actual = exponential(X, xi);
            EXPECT_TRUE(test::matricesNear(poseKey(actual), matrixKey(expected), 1e-14)) << "omega " << w;
            EXPECT_TRUE(test::matricesNear(logarithm(X, actual), xi, 1e-13)) << "omega " << w;
        }
    }
    // Exactly zero: a pure translation.
    const Pose2 translated = exponential(X, Twist2(v.x(), v.y(), 0.0));
    EXPECT_TRUE(test::matricesNear(translated.translation, X.translation + X.rotation() * v, 1e-15));
    EXPECT_TRUE(test::matricesNear(logarithm(X, translated), Twist2(v.x(), v.y(), 0.0), 1e-15));
}

TEST(Pose2, LogarithmWrapsTheAngle) {
    // theta2 - theta1 = 3 pi / 2 is the same rotation as -pi / 2.
    const Twist2 xi = logarithm(Pose2(0, 0, 0), Pose2(0, 0, 1.5 * kPi));
    EXPECT_NEAR(xi.z(), -kPi / 2, 1e-15);
    const Twist2 half = logarithm(Pose2(0, 0, 0), Pose2(1, 0, kPi));
    EXPECT_NEAR(half.z(), kPi, 1e-15);
    EXPECT_TRUE(test::matricesNear(poseKey(exponential(Pose2(), half)), poseKey(Pose2(1, 0, kPi)), 1e-15));
}

TEST(Pose2, WrapAngleRange) {
    EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
    EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);  // -pi is excluded, it maps to +pi
    EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
    EXPECT_DOUBLE_EQ(wrapAngle(2 * kPi), 0.0);
    EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
    EXPECT_NEAR(wrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-15);
    EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * kPi, 1e-15);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-100.0, 100.0);
    for (int i = 0; i < 10000; ++i) {
        const double a = angle(rng);
        const double w = wrapAngle(a);
        EXPECT_GT(w, -kPi);
        EXPECT_LE(w, kPi);
        const double turns = (a - w) / (2 * kPi);
        EXPECT_NEAR(turns, std::round(turns), 1e-12);
    }
}

TEST_F(Pose2Random, ComposeAndInverse) {
    for (int i = 0; i < 500; ++i) {
        const Pose2 A = randomPose();
        const Pose2 B = randomPose();
        const Pose2 C = randomPose();
        const Vector2 p(position_(rng_), position_(rng_));
        // X X^-1 = X^-1 X = identity.
        EXPECT_TRUE(test::matricesNear(poseKey(A * A.inverse()), poseKey(Pose2()), 1e-14));
        EXPECT_TRUE(test::matricesNear(poseKey(A.inverse() * A), poseKey(Pose2()), 1e-14));
        // Associativity, and composition agrees with the homogeneous product.
        EXPECT_TRUE(test::matricesNear(poseKey((A * B) * C), poseKey(A * (B * C)), 1e-13));
        EXPECT_TRUE(test::matricesNear(poseKey(A * B), matrixKey(homogeneous(A) * homogeneous(B)), 1e-14));
        // (A B) p = A (B p); the inverse maps back.
        EXPECT_TRUE(test::matricesNear((A * B).transformPoint(p), A.transformPoint(B.transformPoint(p)), 1e-13));
        EXPECT_TRUE(test::matricesNear(A.inverseTransformPoint(A.transformPoint(p)), p, 1e-14));
        EXPECT_TRUE(test::matricesNear(A.inverse().transformPoint(p), A.inverseTransformPoint(p), 1e-14));
        EXPECT_TRUE(test::matricesNear(A.inverseRotateVector(A.rotateVector(p)), p, 1e-14));
        // R(theta) is a rotation.
        EXPECT_TRUE(test::matricesNear(A.rotation() * A.rotation().transpose(), Matrix2::Identity(), 1e-15));
        EXPECT_NEAR(A.rotation().determinant(), 1.0, 1e-15);
    }
}

TEST(Pose2, PseudoLogarithmAndWeightedDistance) {
    // From (1, 2, pi/2) to (1, 3, -pi + 0.1): body-frame offset R(pi/2)^T (0, 1) = (1, 0); the
    // angle difference -3 pi/2 + 0.1 wraps to pi/2 + 0.1.
    const Pose2 a(1, 2, kPi / 2);
    const Pose2 b(1, 3, -kPi + 0.1);
    EXPECT_TRUE(test::matricesNear(pseudoLogarithm(a, b), Twist2(1, 0, kPi / 2 + 0.1), 1e-15));
    // Eq. (8): |dp| + w_r min(|dtheta|, 2 pi - |dtheta|).
    EXPECT_NEAR(weightedDistance(a, b, 2.0), 1.0 + 2.0 * (kPi / 2 + 0.1), 1e-15);
    EXPECT_NEAR(weightedDistance(Pose2(0, 0, 3.0), Pose2(3, 4, -3.0), 1.0), 5.0 + (2 * kPi - 6.0), 1e-14);
    EXPECT_DOUBLE_EQ(weightedDistance(b, b, 1.0), 0.0);
}

}  // namespace
}  // namespace cmgp
