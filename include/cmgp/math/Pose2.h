#pragma once

/**
 * \file
 * \brief SE(2) poses with the exact exponential and logarithm (docs/mechanics.md section 2).
 */

#include "cmgp/common/Types.h"

namespace cmgp {

/// Wraps an angle [rad] to (-pi, pi].
double wrapAngle(double angle);

/**
 * \brief A rigid transform of the plane: X_AB maps coordinates in B to coordinates in A,
 * p_A = R(theta) p_B + translation.
 */
struct Pose2 {
    Vector2 translation{Vector2::Zero()};  ///< origin of B in A [m]
    double theta{0.0};                     ///< rotation of B relative to A [rad], not wrapped

    Pose2() = default;
    Pose2(double x, double y, double angle) : translation(x, y), theta(angle) {}
    Pose2(const Vector2& p, double angle) : translation(p), theta(angle) {}

    double x() const { return translation.x(); }
    double y() const { return translation.y(); }

    /// R(theta).
    Matrix2 rotation() const;
    /// X_AB * p_B: a point of B in A.
    Vector2 transformPoint(const Vector2& p_B) const;
    /// R(theta) v_B: a direction of B in A.
    Vector2 rotateVector(const Vector2& v_B) const;
    /// X_AB^-1 * p_A: a point of A in B.
    Vector2 inverseTransformPoint(const Vector2& p_A) const;
    /// R(theta)^T v_A.
    Vector2 inverseRotateVector(const Vector2& v_A) const;

    /// X_AB * X_BC = X_AC.
    Pose2 operator*(const Pose2& X_BC) const;
    /// X_BA.
    Pose2 inverse() const;

    /// (x, y, theta) as a vector.
    Vector3 vector() const { return Vector3(translation.x(), translation.y(), theta); }
};

/**
 * \brief Right-multiplies the exponential of a body displacement: X exp(xi^), i.e.
 * theta' = theta + omega, p' = p + R(theta) V(omega) v (exact, with a small-angle series).
 * @param[in] X starting pose
 * @param[in] xi body displacement (v_x [m], v_y [m], omega [rad]) applied for unit time
 */
Pose2 exponential(const Pose2& X, const Twist2& xi);

/**
 * \brief The body displacement xi with X1 exp(xi^) = X2 (true SE(2) log, angle wrapped to
 * (-pi, pi]).
 */
Twist2 logarithm(const Pose2& X1, const Pose2& X2);

/**
 * \brief The pseudo-log (R(theta1)^T (p2 - p1), wrap(theta2 - theta1)): the negative gradient of
 * half the squared R^2 x S^1 distance, in body coordinates (docs/mechanics.md section 2).
 */
Twist2 pseudoLogarithm(const Pose2& X1, const Pose2& X2);

/// The paper's eq. (8) metric: |dp| + w_r * min(|dtheta|, 2 pi - |dtheta|).
double weightedDistance(const Pose2& a, const Pose2& b, double rotationWeight);

}  // namespace cmgp
