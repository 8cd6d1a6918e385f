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

/**
 * \brief The signed area of a polygon (shoelace formula).
 * @param[in] polygon vertices [m], any frame
 * @return the area [m^2], positive for counter-clockwise order; 0 for fewer than 3 vertices
 */
double signedArea(const Polygon& polygon);

/**
 * \brief The area centroid of a simple polygon.
 * @param[in] polygon vertices [m], either orientation
 * @return the centroid [m], in the polygon's frame
 * @throws cmgp::Exception if the polygon has fewer than 3 vertices or zero area
 */
Vector2 areaCentroid(const Polygon& polygon);

/**
 * \brief Whether a polygon is convex and counter-clockwise (collinear vertices allowed).
 * @param[in] polygon vertices [m]
 * @return true for at least 3 vertices, positive area, no right turn (beyond a relative tolerance
 * of 1e-12) and total turning 2 pi (within 1e-6 rad)
 */
bool isConvexCounterClockwise(const Polygon& polygon);

/**
 * \brief Maps a polygon through a pose, vertex by vertex.
 * @param[in] polygon vertices in frame B [m]
 * @param[in] X pose X_AB
 * @return the vertices in frame A [m], in the same order
 */
Polygon transformPolygon(const Polygon& polygon, const Pose2& X);

/**
 * \brief The Euclidean distance from a point to a segment.
 * @param[in] p the point [m]
 * @param[in] a first end of the segment [m], same frame as p
 * @param[in] b second end [m]; a == b is allowed (a point)
 * @return the distance [m], >= 0
 */
double distanceToSegment(const Vector2& p, const Vector2& a, const Vector2& b);

/**
 * \brief Signed distance from a point to a convex CCW polygon.
 * @param[in] p the point [m]
 * @param[in] convexCcw convex counter-clockwise polygon [m], same frame as p
 * @return the Euclidean distance to the polygon when p is outside (> 0), minus the distance to the
 * boundary when inside (<= 0) [m]
 */
double signedDistanceToConvex(const Vector2& p, const Polygon& convexCcw);

/**
 * \brief The union of polygons (Boost.Geometry), as rings oriented with the material on their left:
 * outer boundaries counter-clockwise, holes clockwise; collinear and duplicate vertices removed.
 * The outward normal of every edge a -> b is the right-hand normal of (b - a).
 * @param[in] pieces polygons [m], one frame, either orientation
 * @return the rings of the union [m]: for each connected region its outer ring, then its holes;
 * each starts at its lowest vertex (smallest y, then x), and degenerate sliver rings are dropped
 * @throws cmgp::Exception if a piece has fewer than 3 vertices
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

    /// \brief An empty outline (no vertices, L = 0); only assignment is meaningful on it.
    Outline() = default;
    /**
     * \brief An outline over a ring.
     * @param[in] ccwRing simple counter-clockwise ring [m], not closed
     * @throws cmgp::Exception if the ring has fewer than 3 vertices or no positive area
     */
    explicit Outline(Polygon ccwRing);

    /// \brief The ring's vertices.
    /// @return the vertices [m], counter-clockwise, vertex 0 at s = 0
    const Polygon& vertices() const { return vertices_; }
    /// \brief The total length.
    /// @return L [m]
    double perimeter() const { return perimeter_; }
    /// \brief The arc coordinate of a vertex.
    /// @param[in] i vertex index, < vertices().size() (not checked)
    /// @return s of vertex i [m], in [0, L)
    double vertexArc(std::size_t i) const { return cumulative_[i]; }
    /// \brief Wraps an arc coordinate onto the outline.
    /// @param[in] s any arc coordinate [m]
    /// @return s modulo L, in [0, L) [m]
    double wrap(double s) const;
    /// \brief The point at an arc coordinate.
    /// @param[in] s arc coordinate [m], wrapped first
    /// @return its position, inward normal and edge; at a vertex, the edge starting there
    Point at(double s) const;
    /// \brief The arc coordinate of the outline point closest to p.
    /// @param[in] p a point in the outline's frame [m]
    /// @return s in [0, L) [m]; the lowest-index edge wins a tie
    double project(const Vector2& p) const;
    /// \brief The distance from a point to the outline.
    /// @param[in] p a point in the outline's frame [m]
    /// @return the distance to the nearest edge [m], >= 0, inside or outside
    double distance(const Vector2& p) const;
    /**
     * \brief The arc interval covered by a segment lying on the outline.
     * @param[in] segment the segment [m], in the outline's frame
     * @param[in] tolerance how far its ends and the outline vertices it passes may be off it [m]
     * @return [s0, s1] with s0 in [0, L) and s1 >= s0 (s1 may exceed L when the segment crosses
     * vertex 0), or nothing when the segment is not on the outline within tolerance
     */
    std::optional<std::pair<double, double>> arcInterval(const Segment& segment, double tolerance) const;
    /// \brief The enclosed area.
    /// @return the area [m^2], > 0
    double area() const;
    /// \brief The area centroid of the enclosed region.
    /// @return the centroid [m], in the outline's frame
    Vector2 centroid() const;
    /**
     * \brief The mean distance of the enclosed area from a point (for the uniform-pressure limit
     * surface), integrated exactly.
     * @param[in] c the point [m], in the outline's frame, inside or outside
     * @return (1 / area) * integral of |x - c| over the enclosed region [m]
     */
    double meanDistanceFrom(const Vector2& c) const;

private:
    Polygon vertices_;
    std::vector<double> cumulative_;  // arc coordinate of each vertex, cumulative_[0] = 0
    double perimeter_{0.0};
};

}  // namespace cmgp
