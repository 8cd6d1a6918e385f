#pragma once

/// \file
/// \brief Polygons, unions of convex pieces into outlines, and the perimeter parameterisation of an
/// object outline (where fingers live).

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

using Polygon = std::vector<Vector2>;  ///< a polygon as its vertex list, not closed (the last vertex is not repeated)

using Segment = std::pair<Vector2, Vector2>;  ///< a directed segment [a, b] [m]

/// Shoelace area [m^2], positive for counter-clockwise order; 0 for fewer than 3 vertices.
double signedArea(const Polygon& polygon);

/// \brief The area centroid [m] of a simple polygon of either orientation, in its frame.
/// @throws cmgp::Exception if the polygon has fewer than 3 vertices or zero area
Vector2 areaCentroid(const Polygon& polygon);

/// At least 3 vertices, positive area, no right turn (beyond a relative tolerance of 1e-12) and
/// total turning 2 pi (within 1e-6 rad); collinear vertices are allowed.
bool isConvexCounterClockwise(const Polygon& polygon);

/// The vertices of a polygon given in frame B mapped into frame A by X = X_AB, in the same order.
Polygon transformPolygon(const Polygon& polygon, const Pose2& X);

/// Euclidean distance [m]; a == b is allowed (a point).
double distanceToSegment(const Vector2& p, const Vector2& a, const Vector2& b);

/// Signed distance [m] from `p` to a convex CCW polygon of its frame: > 0 outside, <= 0 inside.
double signedDistanceToConvex(const Vector2& p, const Polygon& convexCcw);

/// \brief The union of polygons of one frame and either orientation (Boost.Geometry): per connected
/// region its outer ring (CCW), then its holes (CW), material on the left, each from its lowest
/// vertex (smallest y, then x), without collinear or duplicate vertices or sliver rings.
/// @throws cmgp::Exception if a piece has fewer than 3 vertices
std::vector<Polygon> unionRings(const std::vector<Polygon>& pieces);

/// \brief A simple counter-clockwise outline, in its own frame, with the arc-length coordinate s in
/// [0, L) [m] from vertex 0; at a vertex the edge that starts there wins.
class Outline {
public:
    /// A point on the outline with its normal and edge.
    struct Point {
        Vector2 point{Vector2::Zero()};         ///< position [m], outline frame
        Vector2 inwardNormal{Vector2::UnitY()}; ///< unit normal into the enclosed region
        std::size_t edge{0};                    ///< index of the edge [vertex edge, vertex edge + 1]
    };

    /// No vertices, L = 0; only assignment is meaningful on it.
    Outline() = default;
    /// @throws cmgp::Exception if `ccwRing` (not closed) has fewer than 3 vertices or no positive area
    explicit Outline(Polygon ccwRing);

    const Polygon& vertices() const { return vertices_; }  ///< counter-clockwise, vertex 0 at s = 0
    double perimeter() const { return perimeter_; }  ///< L [m]
    double vertexArc(std::size_t i) const { return cumulative_[i]; }  ///< s of vertex i, in [0, L); `i` is not checked
    double wrap(double s) const;  ///< s modulo L, in [0, L)
    Point at(double s) const;  ///< `s` is wrapped first; at a vertex, the edge starting there
    /// s in [0, L) of the outline point closest to p; the lowest-index edge wins a tie.
    double project(const Vector2& p) const;
    double distance(const Vector2& p) const;  ///< distance [m] to the nearest edge, inside or outside
    /// \brief The arc interval [s0, s1], s0 in [0, L), s1 >= s0 (beyond L across vertex 0), of a segment
    /// on the outline within `tolerance` [m]; nothing when it is not on the outline.
    std::optional<std::pair<double, double>> arcInterval(const Segment& segment, double tolerance) const;
    double area() const;  ///< [m^2], > 0
    Vector2 centroid() const;  ///< the area centroid of the enclosed region [m]
    /// The exact mean distance [m] of the enclosed area from c (for the uniform-pressure limit surface).
    double meanDistanceFrom(const Vector2& c) const;

private:
    Polygon vertices_;
    std::vector<double> cumulative_;  // arc coordinate of each vertex, cumulative_[0] = 0
    double perimeter_{0.0};
};

}  // namespace cmgp
