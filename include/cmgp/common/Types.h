#pragma once

/// \file
/// \brief Eigen aliases and the notation used throughout cmgp.
///
/// Notation (Drake-style monograms; agrees with docs/mechanics.md):
/// - W world frame, O object (body) frame, C a contact frame.
/// - `X_WO` pose of O in W (cmgp::Pose2), `p_WC` / `p_OC` position of point C measured in W / O.
/// - `n_O` unit contact normal pointing *into the object*, expressed in O; tangent t = (n_y, -n_x).
/// - `V_O` body twist (v_x, v_y, omega) of the object: p_dot = R(theta) v, theta_dot = omega.
/// - `F_O` wrench (f_x, f_y, tau) about O's origin, expressed in O; power is F_O . V_O.
/// - `mu` Coulomb friction coefficient.
/// Units are SI: metres, kilograms, newtons, seconds, radians.

#include <Eigen/Core>

namespace cmgp {

/// A 2-vector of doubles: a point [m], a direction or a 2D force [N], in the frame its name states.
using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;  ///< a 3-vector of doubles, e.g. a pose (x [m], y [m], theta [rad])
using Matrix2 = Eigen::Matrix2d;  ///< e.g. a rotation R(theta)
using Matrix3 = Eigen::Matrix3d;  ///< e.g. a QP block
using VectorX = Eigen::VectorXd;  ///< QP variables and multipliers
using MatrixX = Eigen::MatrixXd;  ///< QP data

/// Body twist (v_x [m/s], v_y [m/s], omega [rad/s]), or a per-step displacement in the same units
/// times seconds.
using Twist2 = Eigen::Vector3d;

/// Planar wrench (f_x [N], f_y [N], tau [N m]) about the object origin, in the object frame.
using Wrench2 = Eigen::Vector3d;

/// pi [rad]. wrapAngle() (cmgp/math/Pose2.h) wraps to (-pi, pi]; states keep OMPL's SO(2) range [-pi, pi).
constexpr double kPi = 3.14159265358979323846;

/// a x b = a_x b_y - a_y b_x (a and b in one frame): positive when b is counter-clockwise from a.
inline double cross2(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// J r = (-r_y, r_x): `r` rotated by +90 degrees, in its frame.
inline Vector2 perpendicular(const Vector2& r) { return Vector2(-r.y(), r.x()); }

/// The contact tangent t = (n_y, -n_x) of a unit normal `n` pointing into the object, in the frame
/// of n (docs/mechanics.md 1.3): right-slide moves along +t.
inline Vector2 contactTangent(const Vector2& n) { return Vector2(n.y(), -n.x()); }

}  // namespace cmgp
