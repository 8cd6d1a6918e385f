#include "cmgp/geometry/Polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

// Boost 1.74's Boost.Geometry includes a header it deprecated itself, and its rescale policy
// trips GCC 12's -Wmaybe-uninitialized (a known false positive); neither concerns cmgp's code.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry/algorithms/append.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/union.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop

#include "cmgp/common/Exception.h"
#include "cmgp/common/Types.h"
#include "internal/BoxIndex.h"

namespace cmgp {

namespace {

namespace bg = boost::geometry;

// Counter-clockwise, closed rings (Boost.Geometry's default is clockwise).
using BoostPoint = bg::model::d2::point_xy<double>;
using BoostPolygon = bg::model::polygon<BoostPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BoostMultiPolygon = bg::model::multi_polygon<BoostPolygon>;


// Relative tolerance of the convexity test: a turn whose cross product is above
// -kConvexityTolerance * (edge length product) counts as collinear, not as a right turn.
constexpr double kConvexityTolerance = 1e-12;

// The turning angles of a simple convex polygon sum to exactly 2 pi; a polygon winding twice
// (a pentagram) sums to 4 pi. Allowed deviation [rad].
constexpr double kTurningTolerance = 1e-6;

// Vertices of a union closer than this fraction of the scene extent are duplicates, and a vertex
// within this fraction of the extent from the line through its neighbours is collinear.
constexpr double kCleanupRelativeTolerance = 1e-9;

// Rings of a union whose |area| is below kCleanupRelativeTolerance * extent^2 are slivers.
constexpr double kSliverRelativeArea = 1e-9;

// Boost.Geometry 1.74 (without rescaling) computes intersection points in floating point; where
// rotated pieces overlap along nearly collinear edges its output vertices are off by up to ~1e-7
// of the extent, and it emits extra vertices along the shared edge. Output vertices within this
// fraction of the extent from the input geometry are rebuilt from it exactly.
constexpr double kSnapRelativeTolerance = 1e-6;

// Two input edges through an output vertex define it by their intersection only when the sine of
// their angle exceeds this; otherwise they are treated as parallel.
constexpr double kMinIntersectionSine = 1e-3;

double polygonExtent(const std::vector<Polygon>& pieces) {
    Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
    Vector2 hi = -lo;
    for (const Polygon& piece : pieces) {
        for (const Vector2& v : piece) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    return (hi - lo).norm();
}

// Distance from v to the infinite line through a and b (|a - b| when they coincide).
double distanceToLine(const Vector2& v, const Vector2& a, const Vector2& b) {
    const Vector2 d = b - a;
    const double length = d.norm();
    if (length == 0.0) return (v - a).norm();
    return std::abs(cross2(d, v - a)) / length;
}

// Removes duplicate and collinear vertices (within tolerance) until none is left.
Polygon cleanRing(Polygon ring, double tolerance) {
    bool changed = true;
    while (changed && ring.size() >= 3) {
        changed = false;
        for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
            const std::size_t n = ring.size();
            const Vector2& prev = ring[(i + n - 1) % n];
            const Vector2& next = ring[(i + 1) % n];
            const Vector2& v = ring[i];
            if ((v - prev).norm() <= tolerance || distanceToLine(v, prev, next) <= tolerance) {
                ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
                --i;  // re-examine the vertex that moved into slot i (wraps to the loop's ++i)
            }
        }
    }
    return ring;
}

// Rebuilds an output vertex of Boost's union from the input pieces: the nearest input vertex
// within `tolerance`; else the intersection of the two least parallel input edges passing within
// `tolerance`; else the projection onto the nearest input edge within `tolerance`; else unchanged.
// `index` holds the pieces' boxes grown by at least `tolerance`: a piece whose box misses `v` is
// farther than `tolerance` from it, so only the pieces whose box contains `v` are scanned.
Vector2 snapToInput(const Vector2& v, const std::vector<Polygon>& pieces, const internal::BoxIndex& index,
                    double tolerance) {
    double nearestVertex = tolerance;
    std::optional<Vector2> snapped;
    std::vector<Segment> nearEdges;
    for (const std::size_t p : index.containing(v)) {
        const Polygon& piece = pieces[p];
        for (std::size_t i = 0; i < piece.size(); ++i) {
            const Vector2& a = piece[i];
            const Vector2& b = piece[(i + 1) % piece.size()];
            const double vertexDistance = (v - a).norm();
            if (vertexDistance <= nearestVertex) {
                nearestVertex = vertexDistance;
                snapped = a;
            }
            if (a != b && distanceToSegment(v, a, b) <= tolerance) nearEdges.emplace_back(a, b);
        }
    }
    if (snapped) return *snapped;
    if (nearEdges.empty()) return v;
    // The least parallel pair defines the vertex.
    double bestSine = kMinIntersectionSine;
    std::optional<Vector2> intersection;
    for (std::size_t i = 0; i < nearEdges.size(); ++i) {
        const Vector2 di = (nearEdges[i].second - nearEdges[i].first).normalized();
        for (std::size_t j = i + 1; j < nearEdges.size(); ++j) {
            const Vector2 dj = (nearEdges[j].second - nearEdges[j].first).normalized();
            const double sine = std::abs(cross2(di, dj));
            if (sine <= bestSine) continue;
            // a_i + s d_i on the line of edge j: cross(a_i + s d_i - a_j, d_j) = 0.
            const double s = cross2(nearEdges[j].first - nearEdges[i].first, dj) / cross2(di, dj);
            const Vector2 candidate = nearEdges[i].first + s * di;
            if ((candidate - v).norm() <= tolerance) {
                bestSine = sine;
                intersection = candidate;
            }
        }
    }
    if (intersection) return *intersection;
    // On one edge (or on parallel, overlapping ones): project onto the nearest.
    const Segment* nearest = &nearEdges.front();
    for (const Segment& e : nearEdges) {
        if (distanceToSegment(v, e.first, e.second) < distanceToSegment(v, nearest->first, nearest->second)) nearest = &e;
    }
    const Vector2 d = nearest->second - nearest->first;
    const double t = std::clamp((v - nearest->first).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return nearest->first + t * d;
}

// Starts the ring at its lowest vertex (smallest y, then smallest x) so vertex 0, and with it the
// outline's arc origin, does not depend on Boost's internal ordering.
Polygon rotateToLowestVertex(Polygon ring) {
    const auto lowest = std::min_element(ring.begin(), ring.end(), [](const Vector2& a, const Vector2& b) {
        return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
    });
    std::rotate(ring.begin(), lowest, ring.end());
    return ring;
}

// Converts a Boost ring (closed, so the last point repeats the first) to an open ring.
template <typename BoostRing>
Polygon toPolygon(const BoostRing& boostRing) {
    Polygon ring;
    for (const BoostPoint& p : boostRing) ring.emplace_back(p.x(), p.y());
    if (ring.size() >= 2 && ring.front() == ring.back()) ring.pop_back();
    return ring;
}

// What turns Boost's output rings into cmgp's: the input pieces to snap to, with their boxes grown
// by snapTolerance, and the clean-up tolerances.
struct RingCleanup {
    const std::vector<Polygon>& pieces;
    const internal::BoxIndex& index;
    double snapTolerance;
    double tolerance;
    double minArea;
};

// Snaps a ring to the input, cleans it, orients it (CCW when outer, CW when a hole) and appends it
// unless degenerate.
void appendRing(Polygon ring, bool outer, const RingCleanup& cleanup, std::vector<Polygon>& rings) {
    for (Vector2& v : ring) v = snapToInput(v, cleanup.pieces, cleanup.index, cleanup.snapTolerance);
    ring = cleanRing(std::move(ring), cleanup.tolerance);
    if (ring.size() < 3 || std::abs(signedArea(ring)) <= cleanup.minArea) return;
    if ((signedArea(ring) > 0.0) != outer) std::reverse(ring.begin(), ring.end());
    rings.push_back(rotateToLowestVertex(std::move(ring)));
}

// The pieces in groups that may merge: pieces whose grown boxes meet, transitively (union-find).
// Pieces of different groups are apart, so each group is united on its own. Groups are ordered by
// their first piece, and list their pieces in ascending order.
std::vector<std::vector<std::size_t>> overlapGroups(const internal::BoxIndex& index, std::size_t count) {
    // Every set's root is its smallest piece: a merge links the larger root below the smaller one.
    std::vector<std::size_t> parent(count);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    const auto root = [&parent](std::size_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];  // path halving
        return i;
    };
    for (std::size_t i = 0; i < count; ++i) {
        for (const std::size_t j : index.overlapping(i)) {
            const std::size_t a = root(i);
            const std::size_t b = root(j);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    }
    std::vector<std::vector<std::size_t>> groups;
    std::vector<std::size_t> groupOfRoot(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t r = root(i);
        if (r == i) {
            groupOfRoot[i] = groups.size();
            groups.emplace_back();
        }
        groups[groupOfRoot[r]].push_back(i);
    }
    return groups;
}

// The union of the pieces members[first, last), by halves: each piece takes part in O(log n)
// unions, where a running union would carry the whole result through n of them.
BoostMultiPolygon unionOfRange(const std::vector<BoostPolygon>& pieces, const std::vector<std::size_t>& members,
                               std::size_t first, std::size_t last) {
    BoostMultiPolygon merged;
    if (last - first == 1) {
        bg::union_(BoostMultiPolygon{}, pieces[members[first]], merged);
        return merged;
    }
    const std::size_t middle = first + (last - first + 1) / 2;
    bg::union_(unionOfRange(pieces, members, first, middle), unionOfRange(pieces, members, middle, last), merged);
    return merged;
}

// Integral over the triangle (c, a, b) of |x - c| dA, signed by the triangle's orientation
// (exact closed form). With u the unit direction of a -> b, h = cross(a - c, u) the signed height
// of c below the line and t the coordinate along the line measured from the foot of c, polar
// integration gives (h / 3) * int sqrt(h^2 + t^2) dt = (h / 6) [t r + h^2 asinh(t / |h|)].
double triangleDistanceIntegral(const Vector2& c, const Vector2& a, const Vector2& b) {
    const Vector2 d = b - a;
    const double length = d.norm();
    if (length == 0.0) return 0.0;
    const Vector2 u = d / length;
    const double h = cross2(a - c, u);
    if (h == 0.0) return 0.0;
    const double t1 = (a - c).dot(u);
    const double t2 = (b - c).dot(u);
    const double habs = std::abs(h);
    const auto primitive = [h, habs](double t) {
        return t * std::sqrt(h * h + t * t) + h * h * std::asinh(t / habs);
    };
    return h / 6.0 * (primitive(t2) - primitive(t1));
}

}  // namespace

double signedArea(const Polygon& polygon) {
    if (polygon.size() < 3) return 0.0;
    // Relative to the first vertex, which keeps the sum accurate far from the origin.
    const Vector2& o = polygon.front();
    double twiceArea = 0.0;
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) twiceArea += cross2(polygon[i] - o, polygon[i + 1] - o);
    return 0.5 * twiceArea;
}

Vector2 areaCentroid(const Polygon& polygon) {
    CMGP_THROW_UNLESS(polygon.size() >= 3, "areaCentroid: a polygon needs at least 3 vertices");
    const Vector2& o = polygon.front();
    double twiceArea = 0.0;
    Vector2 weighted = Vector2::Zero();
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
        const Vector2 a = polygon[i] - o;
        const Vector2 b = polygon[i + 1] - o;
        const double w = cross2(a, b);
        twiceArea += w;
        weighted += w * (a + b);
    }
    CMGP_THROW_UNLESS(twiceArea != 0.0, "areaCentroid: the polygon has zero area");
    return o + weighted / (3.0 * twiceArea);
}

bool isConvexCounterClockwise(const Polygon& polygon) {
    const std::size_t n = polygon.size();
    if (n < 3 || !(signedArea(polygon) > 0.0)) return false;
    double turning = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2 e0 = polygon[i] - polygon[(i + n - 1) % n];
        const Vector2 e1 = polygon[(i + 1) % n] - polygon[i];
        const double c = cross2(e0, e1);
        if (c < -kConvexityTolerance * e0.norm() * e1.norm()) return false;
        turning += std::atan2(c, e0.dot(e1));
    }
    return std::abs(turning - 2.0 * kPi) <= kTurningTolerance;
}

Polygon transformPolygon(const Polygon& polygon, const Pose2& X) {
    // One rotation for all vertices: X.transformPoint() per vertex would evaluate cos and sin again
    // for each (a tenth of all planning time went there).
    const Matrix2 R = X.rotation();
    Polygon out;
    out.reserve(polygon.size());
    for (const Vector2& v : polygon) out.push_back(R * v + X.translation);
    return out;
}

double distanceToSegment(const Vector2& p, const Vector2& a, const Vector2& b) {
    const Vector2 d = b - a;
    const double lengthSquared = d.squaredNorm();
    if (lengthSquared == 0.0) return (p - a).norm();
    const double t = std::clamp((p - a).dot(d) / lengthSquared, 0.0, 1.0);
    return (p - (a + t * d)).norm();
}

double signedDistanceToConvex(const Vector2& p, const Polygon& convexCcw) {
    const std::size_t n = convexCcw.size();
    bool outside = false;
    double insideDepth = std::numeric_limits<double>::infinity();
    double outsideDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& a = convexCcw[i];
        const Vector2& b = convexCcw[(i + 1) % n];
        const Vector2 d = b - a;
        const double length = d.norm();
        outsideDistance = std::min(outsideDistance, distanceToSegment(p, a, b));
        if (length == 0.0) continue;
        // Outward normal of a CCW edge: the right-hand normal (d_y, -d_x) / |d|.
        const double separation = (d.y() * (p.x() - a.x()) - d.x() * (p.y() - a.y())) / length;
        if (separation > 0.0) outside = true;
        insideDepth = std::min(insideDepth, -separation);
    }
    return outside ? outsideDistance : -insideDepth;
}

std::vector<Polygon> unionRings(const std::vector<Polygon>& pieces) {
    const double extent = polygonExtent(pieces);
    const double snapTolerance = kSnapRelativeTolerance * extent;
    std::vector<BoostPolygon> boostPieces;
    boostPieces.reserve(pieces.size());
    for (const Polygon& piece : pieces) {
        CMGP_THROW_UNLESS(piece.size() >= 3, "unionRings: a polygon needs at least 3 vertices");
        BoostPolygon boostPiece;
        for (const Vector2& v : piece) bg::append(boostPiece.outer(), BoostPoint(v.x(), v.y()));
        bg::correct(boostPiece);
        boostPieces.push_back(std::move(boostPiece));
    }

    // One box index serves both broad phases: grouping (boxes that meet) and snapping (boxes
    // grown by the snap tolerance). Near-linear in the number of pieces, where uniting every piece
    // with the running union and snapping every vertex against every piece was quadratic.
    const internal::BoxIndex index(pieces, snapTolerance);
    const RingCleanup cleanup{pieces, index, snapTolerance, kCleanupRelativeTolerance * extent,
                              kSliverRelativeArea * extent * extent};
    std::vector<Polygon> rings;
    for (const std::vector<std::size_t>& group : overlapGroups(index, pieces.size())) {
        for (const BoostPolygon& polygon : unionOfRange(boostPieces, group, 0, group.size())) {
            appendRing(toPolygon(polygon.outer()), /*outer=*/true, cleanup, rings);
            for (const auto& hole : polygon.inners()) appendRing(toPolygon(hole), /*outer=*/false, cleanup, rings);
        }
    }
    return rings;
}

Outline::Outline(Polygon ccwRing) : vertices_(std::move(ccwRing)) {
    CMGP_THROW_UNLESS(vertices_.size() >= 3, "Outline: a ring needs at least 3 vertices, got " << vertices_.size());
    CMGP_THROW_UNLESS(signedArea(vertices_) > 0.0, "Outline: the ring must be counter-clockwise with non-zero area");
    const std::size_t n = vertices_.size();
    cumulative_.resize(n);
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        cumulative_[i] = s;
        s += (vertices_[(i + 1) % n] - vertices_[i]).norm();
    }
    perimeter_ = s;
}

double Outline::wrap(double s) const {
    double r = std::fmod(s, perimeter_);
    if (r < 0.0) r += perimeter_;
    // fmod(-1e-17, L) + L rounds to exactly L; [0, L) excludes it.
    if (r >= perimeter_) r = 0.0;
    return r;
}

Outline::Point Outline::at(double s) const {
    const double w = wrap(s);
    // The last vertex whose arc coordinate is <= w: at a vertex the edge starting there wins, and
    // zero-length edges are skipped.
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), w);
    const std::size_t i = static_cast<std::size_t>(std::distance(cumulative_.begin(), it)) - 1;
    const std::size_t n = vertices_.size();
    const Vector2& a = vertices_[i];
    const Vector2& b = vertices_[(i + 1) % n];
    const Vector2 d = b - a;
    const double length = d.norm();
    Point point;
    point.edge = i;
    if (length == 0.0) {
        point.point = a;
    } else {
        const double t = std::min((w - cumulative_[i]) / length, 1.0);
        point.point = a + t * d;
        point.inwardNormal = perpendicular(d) / length;
    }
    return point;
}

double Outline::project(const Vector2& p) const {
    const std::size_t n = vertices_.size();
    double best = std::numeric_limits<double>::infinity();
    double bestArc = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& a = vertices_[i];
        const Vector2 d = vertices_[(i + 1) % n] - a;
        const double lengthSquared = d.squaredNorm();
        const double t = lengthSquared == 0.0 ? 0.0 : std::clamp((p - a).dot(d) / lengthSquared, 0.0, 1.0);
        const double dist = (p - (a + t * d)).norm();
        if (dist < best) {
            best = dist;
            bestArc = cumulative_[i] + t * std::sqrt(lengthSquared);
        }
    }
    return wrap(bestArc);
}

double Outline::distance(const Vector2& p) const {
    const std::size_t n = vertices_.size();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) best = std::min(best, distanceToSegment(p, vertices_[i], vertices_[(i + 1) % n]));
    return best;
}

std::optional<std::pair<double, double>> Outline::arcInterval(const Segment& segment, double tolerance) const {
    const Vector2& a = segment.first;
    const Vector2& b = segment.second;
    if (distance(a) > tolerance || distance(b) > tolerance) return std::nullopt;
    const double sa = project(a);
    const double sb = project(b);
    // Walk forward from one end to the other; the walk is the segment when every outline vertex
    // passed on the way lies on the segment (the complementary walk turns around the object).
    const auto walkOnSegment = [&](double from, double to) -> std::optional<std::pair<double, double>> {
        const double length = to >= from ? to - from : to - from + perimeter_;
        for (std::size_t i = 0; i < vertices_.size(); ++i) {
            double offset = cumulative_[i] - from;
            if (offset < 0.0) offset += perimeter_;
            if (offset > 0.0 && offset < length && distanceToSegment(vertices_[i], a, b) > tolerance) {
                return std::nullopt;
            }
        }
        return std::make_pair(from, from + length);
    };
    if (auto forward = walkOnSegment(sa, sb)) return forward;
    return walkOnSegment(sb, sa);
}

double Outline::area() const { return signedArea(vertices_); }

Vector2 Outline::centroid() const { return areaCentroid(vertices_); }

double Outline::meanDistanceFrom(const Vector2& c) const {
    // Fan of signed triangles (c, v_i, v_i+1), each integrated in closed form: exact up to
    // rounding (relative error ~1e-15), for c inside or outside the outline.
    const std::size_t n = vertices_.size();
    double integral = 0.0;
    for (std::size_t i = 0; i < n; ++i) integral += triangleDistanceIntegral(c, vertices_[i], vertices_[(i + 1) % n]);
    return integral / area();
}

}  // namespace cmgp
