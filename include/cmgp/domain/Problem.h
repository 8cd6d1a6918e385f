#pragma once

/// \file
/// \brief A manipulation problem (`cmgp-problem/1`, docs/problem-format.md), with the
/// quantities derived from it once at load time (object outline, centre of mass, support limits).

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
enum class WorldType {
    kVertical,  ///< `world: {type: vertical}`: gravity in the plane of motion
    kPlanar     ///< `world: {type: planar}`: pushing on a table, support friction, no gravity
};

/// An axis-aligned world-frame box [[xmin, ymin], [xmax, ymax]] [m].
struct Box2 {
    Vector2 min{Vector2::Zero()};  ///< lower corner (xmin, ymin) [m]
    Vector2 max{Vector2::Zero()};  ///< upper corner (xmax, ymax) [m]
    /// min - tolerance <= p_W <= max + tolerance componentwise [m] (boundary included).
    bool contains(const Vector2& p, double tolerance = 0.0) const {
        return p.x() >= min.x() - tolerance && p.y() >= min.y() - tolerance && p.x() <= max.x() + tolerance &&
               p.y() <= max.y() + tolerance;
    }
};

/// One static obstacle, a convex CCW polygon in the world frame.
struct Obstacle {
    std::string name;  ///< the obstacle's `name` (may be empty)
    Polygon polygon;   ///< convex counter-clockwise vertices [m], world frame (a `box` converted)
};

/// The goal region: an axis-aligned ellipsoid in (x, y, theta), theta difference wrapped.
struct GoalRegion {
    Pose2 pose;  ///< centre X_WO of the region
    std::array<std::optional<double>, 3> tolerance;  ///< radii r_x [m], r_y [m], r_theta [rad]; empty = ignored

    /// sum_i (d_i / r_i)^2 over the axes with a radius (d_theta wrapped to (-pi, pi]); <= 1 inside,
    /// 0 when no axis has a radius.
    double normalizedDistance(const Pose2& X_WO) const;
    /// normalizedDistance(X_WO) <= 1.
    bool contains(const Pose2& X_WO) const { return normalizedDistance(X_WO) <= 1.0; }
};

/// A problem as loaded and validated by loadProblem().
struct Problem {
    std::string name;         ///< `name`: identifies the problem in plans and logs
    std::string description;  ///< optional free text
    std::string sourcePath;  ///< the file it was loaded from (for messages)

    // world
    WorldType worldType{WorldType::kVertical};  ///< `world.type`
    Vector2 gravity{0.0, -9.81};  ///< [m/s^2], world frame (vertical world)
    double supportMaxForce{0.0};  ///< f_max [N] of the ellipsoidal limit surface (planar world)
    double supportMaxTorque{0.0}; ///< m_max [N m] about the centre of mass (planar world)

    // object
    std::vector<Polygon> objectPieces;  ///< convex CCW pieces, body frame
    Outline objectOutline;              ///< the union of the pieces (fingers live on it)
    double mass{1.0};                   ///< [kg]
    Vector2 centerOfMass{Vector2::Zero()};  ///< body frame [m]

    std::vector<Obstacle> environment;  ///< static obstacles, world frame; the environment is their union

    double muEnvironment{0.0};  ///< `friction.environment`: object-environment Coulomb coefficient
    double muManipulator{0.0};  ///< `friction.manipulator`: object-finger Coulomb coefficient

    // fingers
    int fingerCount{1};  ///< `fingers.count`: number of point fingers
    double fingerRadius{0.0};                 ///< [m]
    std::optional<double> fingerMaxNormalForce;  ///< [N]; empty = unlimited
    std::vector<Segment> forbiddenSegments;   ///< body frame
    std::vector<Box2> fingerWorkspaces;       ///< empty or one per finger, world frame
    std::vector<Vector2> initialFingers;      ///< empty or one per finger, body frame, on the outline

    Pose2 start;      ///< start pose X_WO
    GoalRegion goal;  ///< the region the object must reach
    std::array<std::pair<double, double>, 3> bounds{};  ///< x [m], y [m], theta [rad] sampling ranges

    /// Planner parameter overrides from the `planner:` block, in file order, as strings.
    std::vector<std::pair<std::string, std::string>> plannerParameters;

    double weight() const;  ///< the force scale: m |g| [N] (vertical) or m * 9.81 [N] (planar)
    /// Half the diagonal of the bounding box of objectPieces [m]; 0 without pieces.
    double characteristicLength() const;
};

}  // namespace cmgp
