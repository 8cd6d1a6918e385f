#pragma once

/**
 * \file
 * \brief A manipulation problem (`cmgp-problem/1`, see the README's problem format), with the
 * quantities derived from it once at load time (object outline, centre of mass, support limits).
 */

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// Standard gravity g [m/s^2] of the planar world's support friction (`support: {friction: mu}`) and weight.
inline constexpr double kStandardGravity = 9.81;

/// Gravity in the plane (a wall-side view) or a table top seen from above.
enum class WorldType { kVertical, kPlanar };

/// An axis-aligned world-frame box [[xmin, ymin], [xmax, ymax]] [m].
struct Box2 {
    Vector2 min{Vector2::Zero()};
    Vector2 max{Vector2::Zero()};
    bool contains(const Vector2& p, double tolerance = 0.0) const {
        return p.x() >= min.x() - tolerance && p.y() >= min.y() - tolerance && p.x() <= max.x() + tolerance &&
               p.y() <= max.y() + tolerance;
    }
};

/// One static obstacle: a convex CCW polygon in the world frame.
struct Obstacle {
    std::string name;
    Polygon polygon;
};

/// The goal region: an axis-aligned ellipsoid in (x, y, theta), theta difference wrapped.
struct GoalRegion {
    Pose2 pose;
    std::array<std::optional<double>, 3> tolerance;  ///< radii r_x [m], r_y [m], r_theta [rad]; empty = ignored

    /// sum_i (d_i / r_i)^2 over the axes with a radius; <= 1 inside.
    double normalizedDistance(const Pose2& X_WO) const;
    bool contains(const Pose2& X_WO) const { return normalizedDistance(X_WO) <= 1.0; }
};

/// A problem as loaded and validated by loadProblem().
struct Problem {
    std::string name;
    std::string description;
    std::string sourcePath;  ///< the file it was loaded from (for messages)

    // world
    WorldType worldType{WorldType::kVertical};
    Vector2 gravity{0.0, -9.81};  ///< [m/s^2], world frame (vertical world)
    double supportMaxForce{0.0};  ///< f_max [N] of the ellipsoidal limit surface (planar world)
    double supportMaxTorque{0.0}; ///< m_max [N m] about the centre of mass (planar world)

    // object
    std::vector<Polygon> objectPieces;  ///< convex CCW pieces, body frame
    Outline objectOutline;              ///< the union of the pieces (fingers live on it)
    double mass{1.0};                   ///< [kg]
    Vector2 centerOfMass{Vector2::Zero()};  ///< body frame [m]

    std::vector<Obstacle> environment;

    double muEnvironment{0.0};
    double muManipulator{0.0};

    // fingers
    int fingerCount{1};
    double fingerRadius{0.0};                 ///< [m]
    std::optional<double> fingerMaxNormalForce;  ///< [N]; empty = unlimited
    std::vector<Segment> forbiddenSegments;   ///< body frame
    std::vector<Box2> fingerWorkspaces;       ///< empty or one per finger, world frame
    std::vector<Vector2> initialFingers;      ///< empty or one per finger, body frame, on the outline

    Pose2 start;
    GoalRegion goal;
    std::array<std::pair<double, double>, 3> bounds{};  ///< x [m], y [m], theta [rad] sampling ranges

    /// Planner parameter overrides from the `planner:` block, in file order, as strings.
    std::vector<std::pair<std::string, std::string>> plannerParameters;

    /// The object's weight m |g| [N] (vertical) or m * 9.81 (planar): the force scale of the problem.
    double weight() const;
    /// A characteristic length of the object [m]: half the diagonal of its bounding box.
    double characteristicLength() const;
};

}  // namespace cmgp
