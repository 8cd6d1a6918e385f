#pragma once

/**
 * \file
 * \brief SE(2) poses with the exact exponential and logarithm (docs/mechanics.md section 2).
 */

#include "cmgp/common/Types.h"

namespace cmgp {

/**
 * \brief Wraps an angle to (-pi, pi].
 * @param[in] angle any finite angle [rad]
 * @return the angle minus a multiple of 2 pi, in (-pi, pi] [rad]
 */
double wrapAngle(double angle);

/**
 * \brief A rigid transform of the plane: X_AB maps coordinates in B to coordinates in A,
 * p_A = R(theta) p_B + translation.
 */
struct Pose2 {
    Vector2 translation{Vector2::Zero()};  ///< origin of B in A [m]
    double theta{0.0};                     ///< rotation of B relative to A [rad], not wrapped

    /// \brief The identity.
    Pose2() = default;
    /**
     * \brief The pose with origin (x, y) and rotation angle.
     * @param[in] x origin of B along A's x axis [m]
     * @param[in] y origin of B along A's y axis [m]
     * @param[in] angle rotation of B relative to A [rad], stored as given
     */
    Pose2(double x, double y, double angle) : translation(x, y), theta(angle) {}
    /**
     * \brief The pose with origin p and rotation angle.
     * @param[in] p origin of B in A [m]
     * @param[in] angle rotation of B relative to A [rad], stored as given
     */
    Pose2(const Vector2& p, double angle) : translation(p), theta(angle) {}

    /// \brief The x coordinate of B's origin in A [m].
    /// @return translation.x()
    double x() const { return translation.x(); }
    /// \brief The y coordinate of B's origin in A [m].
    /// @return translation.y()
    double y() const { return translation.y(); }

    /// \brief The rotation matrix.
    /// @return R(theta) = [[cos, -sin], [sin, cos]]
    Matrix2 rotation() const;
    /// \brief Maps a point of B into A.
    /// @param[in] p_B point measured in B [m]
    /// @return p_A = R(theta) p_B + translation [m]
    Vector2 transformPoint(const Vector2& p_B) const;
    /// \brief Maps a direction of B into A (rotation only).
    /// @param[in] v_B vector expressed in B (any unit)
    /// @return R(theta) v_B, expressed in A
    Vector2 rotateVector(const Vector2& v_B) const;
    /// \brief Maps a point of A into B.
    /// @param[in] p_A point measured in A [m]
    /// @return p_B = R(theta)^T (p_A - translation) [m]
    Vector2 inverseTransformPoint(const Vector2& p_A) const;
    /// \brief Maps a direction of A into B (rotation only).
    /// @param[in] v_A vector expressed in A (any unit)
    /// @return R(theta)^T v_A, expressed in B
    Vector2 inverseRotateVector(const Vector2& v_A) const;

    /// \brief Composes poses: X_AB * X_BC.
    /// @param[in] X_BC pose of C in B
    /// @return X_AC; its angle is theta + X_BC.theta, not wrapped
    Pose2 operator*(const Pose2& X_BC) const;
    /// \brief The inverse transform.
    /// @return X_BA, with angle -theta
    Pose2 inverse() const;

    /// \brief The pose as a vector.
    /// @return (x [m], y [m], theta [rad])
    Vector3 vector() const { return Vector3(translation.x(), translation.y(), theta); }
};

/**
 * \brief Right-multiplies the exponential of a body displacement: X exp(xi^), i.e.
 * theta' = theta + omega, p' = p + R(theta) V(omega) v (exact, with a small-angle series).
 * @param[in] X starting pose X_WO
 * @param[in] xi body displacement (v_x [m], v_y [m], omega [rad]) in O, applied for unit time
 * @return the displaced pose; its angle is X.theta + omega, not wrapped
 */
Pose2 exponential(const Pose2& X, const Twist2& xi);

/**
 * \brief The true SE(2) logarithm: the body displacement taking X1 to X2.
 * @param[in] X1 starting pose X_WO1
 * @param[in] X2 target pose X_WO2
 * @return xi = (v_x [m], v_y [m], omega [rad]) in the frame of X1 with X1 exp(xi^) = X2, omega
 * wrapped to (-pi, pi]
 */
Twist2 logarithm(const Pose2& X1, const Pose2& X2);

/**
 * \brief The pseudo-log: the negative gradient of half the squared R^2 x S^1 distance, in body
 * coordinates (docs/mechanics.md section 2).
 * @param[in] X1 starting pose X_WO1
 * @param[in] X2 target pose X_WO2
 * @return (R(theta1)^T (p2 - p1) [m], wrap(theta2 - theta1) [rad]), in the frame of X1
 */
Twist2 pseudoLogarithm(const Pose2& X1, const Pose2& X2);

/**
 * \brief The paper's eq. (8) metric between two poses.
 * @param[in] a first pose X_WO
 * @param[in] b second pose X_WO
 * @param[in] rotationWeight w_r [m/rad]
 * @return |p_b - p_a| + w_r min(|dtheta|, 2 pi - |dtheta|) [m]
 */
double weightedDistance(const Pose2& a, const Pose2& b, double rotationWeight);

}  // namespace cmgp
