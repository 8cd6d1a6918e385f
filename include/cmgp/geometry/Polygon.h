#pragma once

/**
 * \file
 * \brief Polygons, unions of convex pieces into outlines, and the perimeter parameterisation of an
 * object outline (where fingers live).
 */

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// A polygon as its vertex list, not closed (the last vertex is not repeated).
using Polygon = std::vector<Vector2>;

/// A directed segment [a, b] [m].
using Segment = std::pair<Vector2, Vector2>;

/// The signed area [m^2], positive for counter-clockwise vertex order.
double signedArea(const Polygon& polygon);

/// Area centroid of a simple polygon with non-zero area [m].
Vector2 areaCentroid(const Polygon& polygon);

/// True when the polygon is strictly convex or has collinear vertices, and counter-clockwise.
bool isConvexCounterClockwise(const Polygon& polygon);

/// X * polygon, vertex by vertex.
Polygon transformPolygon(const Polygon& polygon, const Pose2& X);

/// Distance from p to the segment [a, b] [m].
double distanceToSegment(const Vector2& p, const Vector2& a, const Vector2& b);

/**
 * \brief Signed distance from a point to a convex CCW polygon [m]: positive outside (Euclidean
 * distance), negative inside (minus the distance to the boundary).
 */
double signedDistanceToConvex(const Vector2& p, const Polygon& convexCcw);

/**
 * \brief The union of polygons (Boost.Geometry), as rings oriented with the material on their left:
 * outer boundaries counter-clockwise, holes clockwise; collinear and duplicate vertices removed.
 * The outward normal of every edge a -> b is the right-hand normal of (b - a).
 */
std::vector<Polygon> unionRings(const std::vector<Polygon>& pieces);

/**
 * \brief A simple counter-clockwise closed outline with an arc-length parameterisation s in
 * [0, L), walked counter-clockwise from vertex 0. At a vertex the edge that starts there wins.
 */
class Outline {
public:
    /// A point on the outline.
    struct Point {
        Vector2 point{Vector2::Zero()};         ///< position [m], outline frame
        Vector2 inwardNormal{Vector2::UnitY()}; ///< unit normal into the enclosed region
        std::size_t edge{0};                    ///< index of the edge [vertex edge, vertex edge + 1]
    };

    Outline() = default;
    /// @throws cmgp::Exception if the ring has fewer than 3 vertices or is not counter-clockwise.
    explicit Outline(Polygon ccwRing);

    const Polygon& vertices() const { return vertices_; }
    /// Total length L [m].
    double perimeter() const { return perimeter_; }
    /// Arc coordinate of vertex i [m].
    double vertexArc(std::size_t i) const { return cumulative_[i]; }
    /// Wraps s into [0, L).
    double wrap(double s) const;
    /// The point at arc coordinate s (wrapped).
    Point at(double s) const;
    /// Arc coordinate of the outline point closest to p.
    double project(const Vector2& p) const;
    /// Distance from p to the outline [m].
    double distance(const Vector2& p) const;
    /// Arc interval [s0, s1] covered by a segment lying on the outline (s1 may exceed L when the
    /// segment crosses vertex 0), or nothing when the segment is not on the outline within tol.
    std::optional<std::pair<double, double>> arcInterval(const Segment& segment, double tolerance) const;
    /// Enclosed area [m^2] and centroid [m].
    double area() const;
    Vector2 centroid() const;
    /// Mean distance of the enclosed area from point c [m] (for the uniform-pressure limit surface).
    double meanDistanceFrom(const Vector2& c) const;

private:
    Polygon vertices_;
    std::vector<double> cumulative_;  // arc coordinate of each vertex, cumulative_[0] = 0
    double perimeter_{0.0};
};

}  // namespace cmgp
