#pragma once

/// \file
/// \brief SE(2) poses with the exact exponential and logarithm (docs/mechanics.md section 2).

#include "cmgp/common/Types.h"

namespace cmgp {

double wrapAngle(double angle);  ///< `angle` minus a multiple of 2 pi, in (-pi, pi] [rad]; `angle` must be finite

/// \brief A rigid transform of the plane: X_AB maps coordinates in B to coordinates in A,
/// p_A = R(theta) p_B + translation.
struct Pose2 {
    Vector2 translation{Vector2::Zero()};  ///< origin of B in A [m]
    double theta{0.0};                     ///< rotation of B relative to A [rad], not wrapped

    /// The identity.
    Pose2() = default;
    /// Origin (x, y) [m] of B in A; `angle` [rad] is stored as given.
    Pose2(double x, double y, double angle) : translation(x, y), theta(angle) {}
    Pose2(const Vector2& p, double angle) : translation(p), theta(angle) {}  ///< origin p [m] of B in A

    double x() const { return translation.x(); }  ///< [m]
    double y() const { return translation.y(); }  ///< [m]

    Matrix2 rotation() const;  ///< R(theta) = [[cos, -sin], [sin, cos]]
    Vector2 transformPoint(const Vector2& p_B) const;  ///< p_A = R(theta) p_B + translation [m]
    Vector2 rotateVector(const Vector2& v_B) const;  ///< R(theta) v_B, expressed in A (any unit)
    Vector2 inverseTransformPoint(const Vector2& p_A) const;  ///< p_B = R(theta)^T (p_A - translation) [m]
    Vector2 inverseRotateVector(const Vector2& v_A) const;  ///< R(theta)^T v_A, expressed in B (any unit)

    Pose2 operator*(const Pose2& X_BC) const;  ///< X_AB * X_BC = X_AC; its angle is theta + X_BC.theta, not wrapped
    Pose2 inverse() const;  ///< X_BA, with angle -theta

    /// (x [m], y [m], theta [rad]).
    Vector3 vector() const { return Vector3(translation.x(), translation.y(), theta); }
};

/// \brief X exp(xi^) for the body displacement xi = (v_x [m], v_y [m], omega [rad]) in O over unit
/// time: theta' = theta + omega, not wrapped, p' = p + R(theta) V(omega) v (exact, small-angle series).
Pose2 exponential(const Pose2& X, const Twist2& xi);

/// The true SE(2) logarithm: xi = (v_x [m], v_y [m], omega [rad]) in the frame of X1 = X_WO1 with
/// X1 exp(xi^) = X2, omega wrapped to (-pi, pi].
Twist2 logarithm(const Pose2& X1, const Pose2& X2);

/// The pseudo-log, the negative gradient of half the squared R^2 x S^1 distance in body coordinates
/// (docs/mechanics.md section 2): (R(theta1)^T (p2 - p1) [m], wrap(theta2 - theta1) [rad]).
Twist2 pseudoLogarithm(const Pose2& X1, const Pose2& X2);

/// The paper's eq. (8) metric between poses X_WO: |p_b - p_a| + w_r min(|dtheta|, 2 pi - |dtheta|)
/// [m], with `rotationWeight` w_r [m/rad].
double weightedDistance(const Pose2& a, const Pose2& b, double rotationWeight);

}  // namespace cmgp
