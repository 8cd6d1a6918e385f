#include "cmgp/math/Pose2.h"

#include <cmath>

#include "cmgp/common/Types.h"

namespace cmgp {

namespace {

// Below this |phi| [rad] the closed forms of V and V^-1 lose digits; use their Taylor series
// (error O(phi^4), far below double precision at this threshold).
constexpr double kSmallAngle = 1e-5;


// V(phi) = (1/phi) [[sin phi, -(1 - cos phi)], [1 - cos phi, sin phi]].
Matrix2 leftJacobian(double phi) {
    Matrix2 V;
    if (std::abs(phi) < kSmallAngle) {
        const double a = 1.0 - phi * phi / 6.0;
        const double b = phi / 2.0;
        V << a, -b, b, a;
    } else {
        // 1 - cos(phi) = 2 sin^2(phi / 2) keeps full relative precision for small phi (the
        // direct difference loses about 1e-11 absolute just above kSmallAngle).
        const double halfSine = std::sin(0.5 * phi);
        const double s = std::sin(phi) / phi;
        const double c = 2.0 * halfSine * halfSine / phi;
        V << s, -c, c, s;
    }
    return V;
}

// V(phi)^-1 = (phi/2) [[cot(phi/2), 1], [-1, cot(phi/2)]].
Matrix2 inverseLeftJacobian(double phi) {
    Matrix2 Vinv;
    if (std::abs(phi) < kSmallAngle) {
        const double a = 1.0 - phi * phi / 12.0;
        const double b = phi / 2.0;
        Vinv << a, b, -b, a;
    } else {
        const double half = phi / 2.0;
        const double a = half / std::tan(half);
        Vinv << a, half, -half, a;
    }
    return Vinv;
}

}  // namespace

double wrapAngle(double angle) {
    double wrapped = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
    if (wrapped <= -kPi) wrapped += 2.0 * kPi;
    return wrapped;
}

Matrix2 Pose2::rotation() const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    Matrix2 R;
    R << c, -s, s, c;
    return R;
}

Vector2 Pose2::transformPoint(const Vector2& p_B) const { return rotation() * p_B + translation; }

Vector2 Pose2::rotateVector(const Vector2& v_B) const { return rotation() * v_B; }

Vector2 Pose2::inverseTransformPoint(const Vector2& p_A) const {
    return rotation().transpose() * (p_A - translation);
}

Vector2 Pose2::inverseRotateVector(const Vector2& v_A) const { return rotation().transpose() * v_A; }

Pose2 Pose2::operator*(const Pose2& X_BC) const {
    return Pose2(transformPoint(X_BC.translation), theta + X_BC.theta);
}

Pose2 Pose2::inverse() const { return Pose2(-(rotation().transpose() * translation), -theta); }

Pose2 exponential(const Pose2& X, const Twist2& xi) {
    const double omega = xi.z();
    const Vector2 step = X.rotation() * (leftJacobian(omega) * xi.head<2>());
    return Pose2(X.translation + step, X.theta + omega);
}

Twist2 logarithm(const Pose2& X1, const Pose2& X2) {
    const Vector2 d = X1.inverseRotateVector(X2.translation - X1.translation);
    const double phi = wrapAngle(X2.theta - X1.theta);
    Twist2 xi;
    xi.head<2>() = inverseLeftJacobian(phi) * d;
    xi.z() = phi;
    return xi;
}

Twist2 pseudoLogarithm(const Pose2& X1, const Pose2& X2) {
    Twist2 xi;
    xi.head<2>() = X1.inverseRotateVector(X2.translation - X1.translation);
    xi.z() = wrapAngle(X2.theta - X1.theta);
    return xi;
}

double weightedDistance(const Pose2& a, const Pose2& b, double rotationWeight) {
    const double dtheta = std::abs(wrapAngle(b.theta - a.theta));
    return (b.translation - a.translation).norm() + rotationWeight * dtheta;
}

}  // namespace cmgp
