// The only translation unit of cmgp that includes FCL (docs/contacts.md section 6: an FCL include
// costs ~3.5 s and ~325 MB to compile, and Debian's libfcl keeps its asserts).
//
// What FCL is used for, and what it never is:
// - DynamicAABBTreeCollisionManager over the environment pieces (AABBs inflated by the contact
//   band) as the broadphase of every query;
// - boolean fcl::collide (GST_LIBCCD, no contacts) per candidate pair in overlaps();
// - never signed distance (EPA), never GST_INDEP, never BVH meshes, never FCL contact points.
// Contact sets, depths and distances are exact 2D geometry (contacts.md section 3.3-3.5).
//
// Thread safety: every query builds its FCL query objects on the stack. fcl::CollisionObject's
// constructors call computeLocalAABB() on the geometry they are given, which would write to the
// geometry shared by concurrent queries; QueryObject sidesteps them (it is built around an empty
// geometry pointer and then given the shared, never-written geometry and a precomputed AABB).
// fcl::collide(geometry, transform, ...) and the manager's collide() only read.

#include "cmgp/geometry/ContactDetector.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "cmgp/common/Exception.h"
#include "internal/BoxIndex.h"

namespace cmgp {

namespace {

// Contacts at the same point (closer than this [m]) with the same normal (unit vectors closer than
// this) are one contact (contacts.md 3.3).
constexpr double kMergeTolerance = 1e-9;

// Relative tolerance deciding that a vertex is convex (cross product of its edges above this times
// the product of their lengths) and that a 4-gon has right angles (a rectangle becomes an fcl::Box).
constexpr double kRelativeAngleTolerance = 1e-12;

// z half-thickness of the object prisms as a fraction of the object's extent; the environment
// prisms are kEnvironmentThicknessFactor times thicker (equal thickness gives libccd MPR false
// positives, contacts.md 2.3).
constexpr double kObjectHalfThicknessFactor = 0.5;
constexpr double kEnvironmentThicknessFactor = 2.0;

// Environment rings with more edges than this get an edge index (a long outline, e.g. a floor with
// many pebbles merged into it): contacts() then examines only the edges near the object.
constexpr std::size_t kIndexedRingEdges = 32;

// The feature reach (Impl::featureReach()) is this multiple of the farthest a vertex can be from an
// edge segment and still make a contact, so that rounding never drops a candidate.
constexpr double kFeatureReachSafety = 2.0;

// The nearest-piece search of fingerClearance() grows its square by this factor per query; with at
// most kExhaustiveSearchPieces environment pieces, measuring all of them is cheaper than searching
// (~0.05 us per piece against ~2 us for the search, ContactScalingBenchmark).
constexpr double kSearchGrowth = 2.0;
constexpr std::size_t kExhaustiveSearchPieces = 24;

using Vector3d = fcl::Vector3d;

/// One convex piece in 2D with its FCL geometry and the transform from the piece geometry's frame
/// to the piece's own frame (body frame for the object, world frame for the environment).
struct Piece {
    Polygon vertices;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Pose2 X_FG;  // geometry frame G in the piece's frame F (a Box is centred and axis-aligned in G)
};

/// A ring with its per-edge data: edge i runs from vertex i to vertex i + 1.
struct Ring {
    Polygon vertices;
    std::vector<Vector2> outwardNormals;  // right-hand normals of the edges, unit
    std::vector<double> lengths;
    std::vector<char> convex;             // vertex i is a convex corner of the material
    Vector2 lo{Vector2::Zero()};          // bounding box of the vertices
    Vector2 hi{Vector2::Zero()};
    // Environment rings of more than kIndexedRingEdges edges: edge i as the segment (vertex i,
    // vertex i + 1), boxes grown by the feature reach (Impl::featureReach()).
    std::unique_ptr<internal::BoxIndex> edgeIndex;
};

Ring makeRing(Polygon vertices) {
    Ring ring;
    const std::size_t n = vertices.size();
    ring.outwardNormals.resize(n);
    ring.lengths.resize(n);
    ring.convex.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2 d = vertices[(i + 1) % n] - vertices[i];
        ring.lengths[i] = d.norm();
        ring.outwardNormals[i] = Vector2::Zero();
        if (ring.lengths[i] > 0.0) ring.outwardNormals[i] = Vector2(d.y(), -d.x()) / ring.lengths[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t prev = (i + n - 1) % n;
        const Vector2 e0 = vertices[i] - vertices[prev];
        const Vector2 e1 = vertices[(i + 1) % n] - vertices[i];
        ring.convex[i] = cross2(e0, e1) > kRelativeAngleTolerance * ring.lengths[prev] * ring.lengths[i];
    }
    ring.lo = ring.hi = vertices.empty() ? Vector2::Zero() : vertices[0];
    for (const Vector2& v : vertices) {
        ring.lo = ring.lo.cwiseMin(v);
        ring.hi = ring.hi.cwiseMax(v);
    }
    ring.vertices = std::move(vertices);
    return ring;
}

fcl::Transform3d toFcl(const Pose2& X) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    const double c = std::cos(X.theta);
    const double s = std::sin(X.theta);
    tf.linear() << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
    tf.translation() = Vector3d(X.x(), X.y(), 0.0);
    return tf;
}

// A rectangle (4 vertices, right angles) as a centred box: its pose in the polygon's frame and its
// side lengths; nothing for other polygons.
std::optional<std::pair<Pose2, Vector2>> asRectangle(const Polygon& p) {
    if (p.size() != 4) return std::nullopt;
    for (std::size_t i = 0; i < 4; ++i) {
        const Vector2 e0 = p[(i + 1) % 4] - p[i];
        const Vector2 e1 = p[(i + 2) % 4] - p[(i + 1) % 4];
        if (std::abs(e0.dot(e1)) > kRelativeAngleTolerance * e0.squaredNorm() + kRelativeAngleTolerance * e1.squaredNorm()) {
            return std::nullopt;
        }
    }
    const Vector2 e0 = p[1] - p[0];
    const Vector2 e1 = p[2] - p[1];
    const Vector2 center = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    return std::make_pair(Pose2(center, std::atan2(e0.y(), e0.x())), Vector2(e0.norm(), e1.norm()));
}

// A z-extruded prism z in [-h, h] of a CCW polygon, as fcl::Convex (contacts.md 2.2).
std::shared_ptr<fcl::CollisionGeometryd> makePrism(const Polygon& p, double h) {
    const int n = static_cast<int>(p.size());
    auto vertices = std::make_shared<std::vector<Vector3d>>();
    for (const Vector2& v : p) vertices->emplace_back(v.x(), v.y(), -h);
    for (const Vector2& v : p) vertices->emplace_back(v.x(), v.y(), h);
    auto faces = std::make_shared<std::vector<int>>();
    faces->push_back(n);  // top, counter-clockwise seen from +z
    for (int i = 0; i < n; ++i) faces->push_back(n + i);
    faces->push_back(n);  // bottom, reversed
    for (int i = n - 1; i >= 0; --i) faces->push_back(i);
    for (int i = 0; i < n; ++i) {  // sides
        const int j = (i + 1) % n;
        faces->insert(faces->end(), {4, i, j, n + j, n + i});
    }
    return std::make_shared<fcl::Convexd>(vertices, n + 2, faces, /*throw_if_invalid=*/true);
}

Piece makePiece(const Polygon& polygon, double h) {
    Piece piece;
    piece.vertices = polygon;
    if (const auto rectangle = asRectangle(polygon)) {
        piece.X_FG = rectangle->first;
        piece.geometry = std::make_shared<fcl::Boxd>(rectangle->second.x(), rectangle->second.y(), 2.0 * h);
    } else {
        piece.geometry = makePrism(polygon, h);
    }
    piece.geometry->computeLocalAABB();
    return piece;
}

fcl::AABBd aabbOf(const Polygon& vertices, double inflation, double h) {
    Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
    Vector2 hi = -lo;
    for (const Vector2& v : vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return fcl::AABBd(Vector3d(lo.x() - inflation, lo.y() - inflation, -h),
                      Vector3d(hi.x() + inflation, hi.y() + inflation, h));
}

/// A registered environment piece: its AABB is set once, tight in x-y and inflated by the band.
class EnvironmentObject final : public fcl::CollisionObjectd {
public:
    EnvironmentObject(const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const fcl::Transform3d& tf,
                      const fcl::AABBd& box, std::size_t index)
        : fcl::CollisionObjectd(geometry, tf), index_(index) {
        aabb = box;
    }
    std::size_t index() const { return index_; }

private:
    std::size_t index_{0};
};

/// A per-query object: only its AABB matters to the broadphase. Built without calling
/// computeLocalAABB() on the shared geometry (see the file comment).
class QueryObject final : public fcl::CollisionObjectd {
public:
    QueryObject(const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const fcl::AABBd& box)
        : fcl::CollisionObjectd(std::shared_ptr<fcl::CollisionGeometryd>()) {
        cgeom = geometry;
        cgeom_const = geometry;
        aabb = box;
        user_data = nullptr;
    }
};

bool collectCandidate(fcl::CollisionObjectd* treeObject, fcl::CollisionObjectd* /*query*/, void* data) {
    static_cast<std::vector<std::size_t>*>(data)->push_back(static_cast<EnvironmentObject*>(treeObject)->index());
    return false;  // keep going: every overlapping AABB is a candidate
}

// The square of half-size h centred at p, as the two corners of its box (enough for aabbOf()).
Polygon squareAround(const Vector2& p, double h) { return {p - Vector2::Constant(h), p + Vector2::Constant(h)}; }

// Signed separation of B from A along A's edge normals: the largest over A's edges of
// min_{w in B} (w - a) . n. Positive means separated by a face of A.
double faceSeparation(const Polygon& A, const Polygon& B) {
    double best = -std::numeric_limits<double>::infinity();
    const std::size_t n = A.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2 d = A[(i + 1) % n] - A[i];
        const double length = d.norm();
        if (length == 0.0) continue;
        const Vector2 normal(d.y() / length, -d.x() / length);
        double lowest = std::numeric_limits<double>::infinity();
        for (const Vector2& w : B) lowest = std::min(lowest, (w - A[i]).dot(normal));
        best = std::max(best, lowest);
    }
    return best;
}

// Exact signed distance of two convex CCW polygons: minus the SAT penetration depth (the minimum
// translation distance) when they overlap or touch, the Euclidean distance otherwise. A distance
// at or above `bound` is not needed: then the face separation, a lower bound of the distance that
// is also at or above `bound`, is returned instead.
double convexSignedDistance(const Polygon& A, const Polygon& B,
                            double bound = std::numeric_limits<double>::infinity()) {
    const double separation = std::max(faceSeparation(A, B), faceSeparation(B, A));
    if (separation <= 0.0 || separation >= bound) return separation;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < A.size(); ++i) {
        for (std::size_t j = 0; j < B.size(); ++j) {
            best = std::min(best, distanceToSegment(A[i], B[j], B[(j + 1) % B.size()]));
            best = std::min(best, distanceToSegment(B[j], A[i], A[(i + 1) % A.size()]));
        }
    }
    return best;
}

// Point inside a simple ring (even-odd rule).
bool insideRing(const Vector2& p, const Polygon& ring) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vector2& a = ring[i];
        const Vector2& b = ring[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
            inside = !inside;
        }
    }
    return inside;
}

/// A point against an edge segment: the closest point of the segment and the signed distance.
struct SegmentDistance {
    Vector2 closest{Vector2::Zero()};
    double distance{0.0};
};

// Signed distance of p to the segment a-b with unit outward normal `outward`: the perpendicular
// distance (negative behind the edge) while p projects onto the segment; past an end, the distance
// to that end, positive (p has left the edge). It is continuous along the edge's line, where a
// vertex sliding off the end of an edge moves.
SegmentDistance toSegment(const Vector2& p, const Vector2& a, const Vector2& b, const Vector2& outward) {
    const Vector2 d = b - a;
    const double lengthSquared = d.squaredNorm();
    const double s = lengthSquared > 0.0 ? (p - a).dot(d) / lengthSquared : 0.0;
    SegmentDistance result;
    result.closest = a + std::clamp(s, 0.0, 1.0) * d;
    result.distance = s >= 0.0 && s <= 1.0 ? (p - a).dot(outward) : (p - result.closest).norm();
    return result;
}

}  // namespace

struct ContactDetector::Impl {
    ContactDetectorParameters parameters;
    double objectHalfThickness{0.5};

    std::vector<Piece> objectPieces;       // body frame
    Ring objectRing;                        // body frame
    std::vector<Piece> environmentPieces;  // world frame
    std::vector<Ring> environmentRings;     // world frame, material on the left
    std::vector<std::vector<std::size_t>> ringsOfPiece;  // environment piece -> rings of its polygon

    Vector2 environmentLo{Vector2::Zero()};  // bounding box of every environment piece, world frame
    Vector2 environmentHi{Vector2::Zero()};

    std::vector<std::unique_ptr<EnvironmentObject>> environmentObjects;
    fcl::DynamicAABBTreeCollisionManagerd manager;
    std::shared_ptr<fcl::CollisionGeometryd> queryGeometry;  // never read; the broadphase needs one

    // The environment pieces whose inflated AABB meets the AABB of `vertices` inflated by
    // `inflation`, sorted and unique. If FCL throws, every piece (the exact computations that follow
    // then give the right answer, only slower).
    std::vector<std::size_t> candidates(const Polygon& vertices, double inflation) const {
        std::vector<std::size_t> found;
        try {
            QueryObject query(queryGeometry, aabbOf(vertices, inflation, objectHalfThickness));
            manager.collide(&query, &found, collectCandidate);
        } catch (const std::exception&) {
            found = allPieces();
        }
        std::sort(found.begin(), found.end());
        found.erase(std::unique(found.begin(), found.end()), found.end());
        return found;
    }

    // The exact 2D signed distance of p_W to the nearest of `pieces`; +infinity when there is none.
    double smallestDistance(const Vector2& p_W, const std::vector<std::size_t>& pieces) const {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t e : pieces) best = std::min(best, signedDistanceToConvex(p_W, environmentPieces[e].vertices));
        return best;
    }

    // A set of environment pieces that contains every piece nearest to p_W, for a point whose square
    // of half-size `reach` meets no inflated AABB. The square grows until it meets a piece at some
    // distance D; every piece at most D away has its AABB within the square of half-size D, which
    // the second query returns. All pieces in a small scene, or when the square never meets one
    // (p_W not finite).
    std::vector<std::size_t> nearestCandidates(const Vector2& p_W, double reach) const {
        if (environmentPieces.size() <= kExhaustiveSearchPieces) return allPieces();
        const double farthest =
            std::max((p_W - environmentLo).cwiseAbs().maxCoeff(), (p_W - environmentHi).cwiseAbs().maxCoeff());
        std::vector<std::size_t> found;
        for (double h = std::max(reach, parameters.contactBand); found.empty() && h <= kSearchGrowth * farthest;
             h *= kSearchGrowth) {
            found = candidates(squareAround(p_W, h), 0.0);
        }
        if (found.empty()) return allPieces();
        return candidates(squareAround(p_W, smallestDistance(p_W, found)), 0.0);
    }

    std::vector<std::size_t> allPieces() const {
        std::vector<std::size_t> all(environmentPieces.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
        return all;
    }

    // Environment pieces near any posed object piece.
    std::vector<std::size_t> candidatesNearObject(const std::vector<Polygon>& posedPieces, double inflation) const {
        std::vector<std::size_t> all;
        for (const Polygon& piece : posedPieces) {
            const std::vector<std::size_t> found = candidates(piece, inflation);
            all.insert(all.end(), found.begin(), found.end());
        }
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        return all;
    }

    // The environment ring of `feature`, after checking every index of the feature against the
    // outlines.
    const Ring& ringOf(const ContactFeature& feature) const {
        CMGP_THROW_UNLESS(feature.environmentRing >= 0 &&
                              static_cast<std::size_t>(feature.environmentRing) < environmentRings.size(),
                          "ContactDetector: feature ring " << feature.environmentRing << " out of range");
        const Ring& ring = environmentRings[static_cast<std::size_t>(feature.environmentRing)];
        CMGP_THROW_UNLESS(feature.environmentIndex >= 0 &&
                              static_cast<std::size_t>(feature.environmentIndex) < ring.vertices.size(),
                          "ContactDetector: feature environment index " << feature.environmentIndex << " out of range");
        CMGP_THROW_UNLESS(feature.objectIndex >= 0 &&
                              static_cast<std::size_t>(feature.objectIndex) < objectRing.vertices.size(),
                          "ContactDetector: feature object index " << feature.objectIndex << " out of range");
        return ring;
    }

    std::vector<Polygon> posedObjectPieces(const Pose2& X_WO) const {
        std::vector<Polygon> posed;
        posed.reserve(objectPieces.size());
        for (const Piece& piece : objectPieces) posed.push_back(transformPolygon(piece.vertices, X_WO));
        return posed;
    }

    // How far [m] (in x and in y) a vertex can be from the bounding box of an edge segment and still
    // make a contact with it, with a safety factor: the vertex lies at most contactBand beyond an
    // end along the edge and at most max(contactBand, maxPenetration) from its line (contacts.md 3.3).
    double featureReach() const {
        return kFeatureReachSafety * (2.0 * parameters.contactBand + parameters.maxPenetration);
    }

    // Vertex-edge contacts of the convex vertices of `vertices` against the edges of `edgeVertices`
    // (contacts.md 3.3), with environment ring `ring` on one side. The emitted normal is the edge's
    // outward normal when the edge belongs to the environment (`edgeIsEnvironment`), its opposite
    // when it belongs to the object. `vertexIds` / `edgeIds`, when given, are the only vertices /
    // edges examined (ascending; the others must be unable to make a contact), so the contacts come
    // in the order of a scan over all of them.
    void vertexEdgeContacts(const Polygon& vertices, const std::vector<char>& convex, const Polygon& edgeVertices,
                            const std::vector<Vector2>& normals, const std::vector<double>& lengths,
                            bool edgeIsEnvironment, int ring, const std::vector<std::size_t>* vertexIds,
                            const std::vector<std::size_t>* edgeIds, std::vector<Contact>& out) const {
        const double band = parameters.contactBand;
        const double maxPen = parameters.maxPenetration;
        const std::size_t n = vertices.size();
        const std::size_t m = edgeVertices.size();
        const std::size_t vertexCount = vertexIds != nullptr ? vertexIds->size() : n;
        const std::size_t edgeCount = edgeIds != nullptr ? edgeIds->size() : m;
        for (std::size_t vi = 0; vi < vertexCount; ++vi) {
            const std::size_t i = vertexIds != nullptr ? (*vertexIds)[vi] : vi;
            if (!convex[i]) continue;
            const Vector2& v = vertices[i];
            const Vector2& prev = vertices[(i + n - 1) % n];
            const Vector2& next = vertices[(i + 1) % n];
            for (std::size_t ej = 0; ej < edgeCount; ++ej) {
                const std::size_t j = edgeIds != nullptr ? (*edgeIds)[ej] : ej;
                if (lengths[j] == 0.0) continue;
                const Vector2& a = edgeVertices[j];
                const Vector2& normal = normals[j];
                const double d = (v - a).dot(normal);
                if (d < -maxPen || d > band) continue;
                // Projection onto the edge within the band at either end.
                const Vector2 direction(-normal.y(), normal.x());
                const double u = (v - a).dot(direction);
                if (u < -band || u > lengths[j] + band) continue;
                // Both neighbours must not lie deep behind the edge (thin plates, back faces).
                if ((prev - v).dot(normal) < -(band + maxPen) || (next - v).dot(normal) < -(band + maxPen)) continue;
                Contact contact;
                contact.point = v;
                contact.normal = edgeIsEnvironment ? normal : Vector2(-normal);
                // The gap is measured to the edge segment (plan rule 3), as toSegment() does: past an
                // end, the vertex has left this edge and is as far from it as from that end.
                const Vector2 end = u < 0.0 ? a : a + lengths[j] * direction;
                contact.distance = u < 0.0 || u > lengths[j] ? (v - end).norm() : d;
                contact.feature.environmentRing = ring;
                if (edgeIsEnvironment) {
                    contact.feature.kind = ContactFeature::Kind::kObjectVertex;
                    contact.feature.objectIndex = static_cast<int>(i);
                    contact.feature.environmentIndex = static_cast<int>(j);
                } else {
                    contact.feature.kind = ContactFeature::Kind::kEnvironmentVertex;
                    contact.feature.objectIndex = static_cast<int>(j);
                    contact.feature.environmentIndex = static_cast<int>(i);
                }
                out.push_back(contact);
            }
        }
    }
};

ContactDetector::ContactDetector(const std::vector<Polygon>& objectPieces, const std::vector<Polygon>& environmentPieces,
                                 ContactDetectorParameters parameters)
    : impl_(std::make_unique<Impl>()) {
    Impl& impl = *impl_;
    CMGP_THROW_UNLESS(std::isfinite(parameters.contactBand) && parameters.contactBand > 0.0,
                      "ContactDetector: contactBand must be positive, got " << parameters.contactBand);
    CMGP_THROW_UNLESS(std::isfinite(parameters.maxPenetration) && parameters.maxPenetration >= 0.0,
                      "ContactDetector: maxPenetration must be >= 0, got " << parameters.maxPenetration);
    CMGP_THROW_UNLESS(!objectPieces.empty(), "ContactDetector: the object has no pieces");
    for (std::size_t i = 0; i < objectPieces.size(); ++i) {
        CMGP_THROW_UNLESS(isConvexCounterClockwise(objectPieces[i]),
                          "ContactDetector: object piece " << i << " is not a convex counter-clockwise polygon");
    }
    for (std::size_t i = 0; i < environmentPieces.size(); ++i) {
        CMGP_THROW_UNLESS(isConvexCounterClockwise(environmentPieces[i]),
                          "ContactDetector: environment piece " << i << " is not a convex counter-clockwise polygon");
    }
    impl.parameters = parameters;

    // The object outline: one ring without holes (it is also the finger perimeter).
    const std::vector<Polygon> objectRings = unionRings(objectPieces);
    CMGP_THROW_UNLESS(objectRings.size() == 1 && signedArea(objectRings[0]) > 0.0,
                      "ContactDetector: the object pieces must form one connected region without holes, got "
                          << objectRings.size() << " rings");
    impl.objectRing = makeRing(objectRings[0]);
    Vector2 lo = objectRings[0][0];
    Vector2 hi = lo;
    for (const Vector2& v : objectRings[0]) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    impl.objectHalfThickness = kObjectHalfThicknessFactor * (hi - lo).norm();
    const double environmentHalfThickness = kEnvironmentThicknessFactor * impl.objectHalfThickness;

    try {
        for (const Polygon& piece : objectPieces) impl.objectPieces.push_back(makePiece(piece, impl.objectHalfThickness));
        for (const Polygon& piece : environmentPieces) {
            impl.environmentPieces.push_back(makePiece(piece, environmentHalfThickness));
        }
        impl.queryGeometry = std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0);
        impl.queryGeometry->computeLocalAABB();
        std::vector<fcl::CollisionObjectd*> registered;
        for (std::size_t i = 0; i < impl.environmentPieces.size(); ++i) {
            const Piece& piece = impl.environmentPieces[i];
            impl.environmentObjects.push_back(std::make_unique<EnvironmentObject>(
                piece.geometry, toFcl(piece.X_FG),
                aabbOf(piece.vertices, parameters.contactBand, environmentHalfThickness), i));
            registered.push_back(impl.environmentObjects.back().get());
        }
        if (!environmentPieces.empty()) {
            impl.environmentLo = impl.environmentHi = environmentPieces[0][0];
            for (const Polygon& piece : environmentPieces) {
                for (const Vector2& v : piece) {
                    impl.environmentLo = impl.environmentLo.cwiseMin(v);
                    impl.environmentHi = impl.environmentHi.cwiseMax(v);
                }
            }
        }
        impl.manager.registerObjects(registered);
        impl.manager.setup();
    } catch (const std::exception& e) {
        throw Exception(std::string("ContactDetector: FCL rejected the geometry: ") + e.what());
    }

    // Environment rings, grouped per union polygon (unionRings lists each outer ring followed by
    // its holes); a piece belongs to the polygon whose region contains its centroid.
    impl.environmentRings.clear();
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // [first, last) ring indices
    if (!environmentPieces.empty()) {
        for (Polygon& ring : unionRings(environmentPieces)) {
            const bool outer = signedArea(ring) > 0.0;
            if (outer || groups.empty()) groups.emplace_back(impl.environmentRings.size(), impl.environmentRings.size());
            impl.environmentRings.push_back(makeRing(std::move(ring)));
            groups.back().second = impl.environmentRings.size();
            Ring& added = impl.environmentRings.back();
            const std::size_t n = added.vertices.size();
            if (n > kIndexedRingEdges) {
                std::vector<Polygon> edges;
                edges.reserve(n);
                for (std::size_t j = 0; j < n; ++j) edges.push_back({added.vertices[j], added.vertices[(j + 1) % n]});
                added.edgeIndex = std::make_unique<internal::BoxIndex>(edges, impl.featureReach());
            }
        }
    }
    // Only the polygons whose outer ring's box contains a centroid can contain it (the box index
    // keeps this linear in the number of pieces, and lists candidates in group order).
    std::vector<Polygon> groupOuterRings;
    for (const auto& group : groups) groupOuterRings.push_back(impl.environmentRings[group.first].vertices);
    const internal::BoxIndex groupIndex(groupOuterRings, /*margin=*/0.0);
    impl.ringsOfPiece.resize(environmentPieces.size());
    for (std::size_t i = 0; i < environmentPieces.size(); ++i) {
        const Vector2 c = areaCentroid(environmentPieces[i]);
        for (const std::size_t g : groupIndex.containing(c)) {
            const auto& [first, last] = groups[g];
            bool inside = insideRing(c, impl.environmentRings[first].vertices);
            for (std::size_t h = first + 1; h < last && inside; ++h) inside = !insideRing(c, impl.environmentRings[h].vertices);
            if (inside) {
                for (std::size_t r = first; r < last; ++r) impl.ringsOfPiece[i].push_back(r);
                break;
            }
        }
        // A piece the union lost (a sliver below its tolerance) has no rings and no contacts.
    }
}

ContactDetector::~ContactDetector() = default;
ContactDetector::ContactDetector(ContactDetector&&) noexcept = default;
ContactDetector& ContactDetector::operator=(ContactDetector&&) noexcept = default;

const ContactDetectorParameters& ContactDetector::parameters() const { return impl_->parameters; }

std::vector<Contact> ContactDetector::contacts(const Pose2& X_WO) const {
    const Impl& impl = *impl_;
    const std::vector<std::size_t> pieces = impl.candidatesNearObject(impl.posedObjectPieces(X_WO), impl.parameters.contactBand);
    if (pieces.empty()) return {};

    std::vector<std::size_t> rings;
    for (std::size_t piece : pieces) rings.insert(rings.end(), impl.ringsOfPiece[piece].begin(), impl.ringsOfPiece[piece].end());
    std::sort(rings.begin(), rings.end());
    rings.erase(std::unique(rings.begin(), rings.end()), rings.end());

    // The object outline in the world frame.
    const Ring& body = impl.objectRing;
    Polygon objectVertices = transformPolygon(body.vertices, X_WO);
    std::vector<Vector2> objectNormals(body.outwardNormals.size());
    const Matrix2 R_WO = X_WO.rotation();
    for (std::size_t i = 0; i < objectNormals.size(); ++i) objectNormals[i] = R_WO * body.outwardNormals[i];

    // Only rings and edges whose boxes, grown by the feature reach, meet the object's box can make a
    // contact; vertex k of a ring is in the box of its edge k.
    Vector2 lo = objectVertices[0];
    Vector2 hi = lo;
    for (const Vector2& v : objectVertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const double reach = impl.featureReach();
    std::vector<Contact> found;
    for (std::size_t r : rings) {
        const Ring& ring = impl.environmentRings[r];
        if ((ring.lo.array() - reach > hi.array()).any() || (ring.hi.array() + reach < lo.array()).any()) continue;
        std::optional<std::vector<std::size_t>> near;
        if (ring.edgeIndex) near = ring.edgeIndex->meeting(lo, hi);
        const std::vector<std::size_t>* ids = near ? &*near : nullptr;
        impl.vertexEdgeContacts(objectVertices, body.convex, ring.vertices, ring.outwardNormals, ring.lengths,
                                /*edgeIsEnvironment=*/true, static_cast<int>(r), nullptr, ids, found);
        impl.vertexEdgeContacts(ring.vertices, ring.convex, objectVertices, objectNormals, body.lengths,
                                /*edgeIsEnvironment=*/false, static_cast<int>(r), ids, nullptr, found);
    }

    std::vector<Contact> merged;
    merged.reserve(found.size());
    for (const Contact& c : found) {
        const bool duplicate = std::any_of(merged.begin(), merged.end(), [&c](const Contact& k) {
            return (k.point - c.point).norm() < kMergeTolerance && (k.normal - c.normal).norm() < kMergeTolerance;
        });
        if (!duplicate) merged.push_back(c);
    }
    return merged;
}

Contact ContactDetector::followPair(const ContactFeature& feature, const Pose2& X_WO) const {
    const Impl& impl = *impl_;
    const Ring& ring = impl.ringOf(feature);
    const Ring& body = impl.objectRing;
    const auto object = static_cast<std::size_t>(feature.objectIndex);
    const auto environment = static_cast<std::size_t>(feature.environmentIndex);
    Contact contact;
    contact.feature = feature;
    if (feature.kind == ContactFeature::Kind::kObjectVertex) {
        // Object vertex (world) against environment edge (world).
        const Vector2 v_W = X_WO.transformPoint(body.vertices[object]);
        const Vector2& a_W = ring.vertices[environment];
        const Vector2& b_W = ring.vertices[(environment + 1) % ring.vertices.size()];
        const SegmentDistance segment = toSegment(v_W, a_W, b_W, ring.outwardNormals[environment]);
        contact.point = segment.closest;
        contact.normal = ring.outwardNormals[environment];
        contact.distance = segment.distance;
        return contact;
    }
    // Environment vertex against object edge, measured in the object frame.
    const Vector2 v_O = X_WO.inverseTransformPoint(ring.vertices[environment]);
    const Vector2& a_O = body.vertices[object];
    const Vector2& b_O = body.vertices[(object + 1) % body.vertices.size()];
    const SegmentDistance segment = toSegment(v_O, a_O, b_O, body.outwardNormals[object]);
    contact.point = X_WO.transformPoint(segment.closest);
    contact.normal = -X_WO.rotateVector(body.outwardNormals[object]);
    contact.distance = segment.distance;
    return contact;
}

double ContactDetector::pairSlip(const ContactFeature& feature, const Pose2& X1, const Pose2& X2) const {
    const Impl& impl = *impl_;
    const Ring& ring = impl.ringOf(feature);
    const Ring& body = impl.objectRing;
    const auto object = static_cast<std::size_t>(feature.objectIndex);
    const auto environment = static_cast<std::size_t>(feature.environmentIndex);
    if (feature.kind == ContactFeature::Kind::kObjectVertex) {
        // The material point is the object vertex; the environment edge's t_W is fixed in the world.
        const Vector2& v_O = body.vertices[object];
        const Vector2 t_W = contactTangent(ring.outwardNormals[environment]);
        return (X2.transformPoint(v_O) - X1.transformPoint(v_O)).dot(t_W);
    }
    // The environment vertex moves along the object edge by X2^-1 v - X1^-1 v; the object's
    // material point moves the other way relative to the environment.
    const Vector2& v_W = ring.vertices[environment];
    const Vector2 t_O = contactTangent(Vector2(-body.outwardNormals[object]));
    return -(X2.inverseTransformPoint(v_W) - X1.inverseTransformPoint(v_W)).dot(t_O);
}

bool ContactDetector::sameCorner(const ContactFeature& a, const ContactFeature& b) const {
    if (a.kind == b.kind || a.environmentRing != b.environmentRing || a.environmentRing < 0 ||
        static_cast<std::size_t>(a.environmentRing) >= impl_->environmentRings.size()) {
        return false;
    }
    const ContactFeature& vertexOnEdge = a.kind == ContactFeature::Kind::kObjectVertex ? a : b;
    const ContactFeature& edgeOnVertex = a.kind == ContactFeature::Kind::kObjectVertex ? b : a;
    const auto objectCount = static_cast<int>(impl_->objectRing.vertices.size());
    const auto ringCount = static_cast<int>(impl_->environmentRings[a.environmentRing].vertices.size());
    // Object vertex i is an end of object edge e = (e, e + 1), environment vertex k an end of
    // environment edge j = (j, j + 1).
    const int i = vertexOnEdge.objectIndex;
    const int e = edgeOnVertex.objectIndex;
    const int j = vertexOnEdge.environmentIndex;
    const int k = edgeOnVertex.environmentIndex;
    const bool objectEnds = i == e || i == (e + 1) % objectCount;
    const bool environmentEnds = k == j || k == (j + 1) % ringCount;
    return objectEnds && environmentEnds;
}

double ContactDetector::signedDistance(const Pose2& X_WO, double cap) const {
    const Impl& impl = *impl_;
    const std::vector<Polygon> posed = impl.posedObjectPieces(X_WO);
    double best = cap;
    for (const Polygon& objectPiece : posed) {
        for (std::size_t e : impl.candidates(objectPiece, std::max(cap, 0.0))) {
            best = std::min(best, convexSignedDistance(objectPiece, impl.environmentPieces[e].vertices, best));
        }
    }
    return best;
}

double ContactDetector::penetrationDepth(const Pose2& X_WO) const { return std::max(0.0, -signedDistance(X_WO, 0.0)); }

bool ContactDetector::overlaps(const Pose2& X_WO) const {
    const Impl& impl = *impl_;
    const std::vector<Polygon> posed = impl.posedObjectPieces(X_WO);
    // Boolean query only: no contacts, libccd (never GST_INDEP).
    const fcl::CollisionRequestd request(1, /*enable_contact=*/false, 1, false, true, fcl::GST_LIBCCD);
    for (std::size_t p = 0; p < posed.size(); ++p) {
        const Piece& objectPiece = impl.objectPieces[p];
        const fcl::Transform3d tfObject = toFcl(X_WO * objectPiece.X_FG);
        for (std::size_t e : impl.candidates(posed[p], 0.0)) {
            const Piece& environmentPiece = impl.environmentPieces[e];
            bool hit = false;
            try {
                fcl::CollisionResultd result;
                hit = fcl::collide(objectPiece.geometry.get(), tfObject, environmentPiece.geometry.get(),
                                   toFcl(environmentPiece.X_FG), request, result) > 0;
            } catch (const std::exception&) {
                // Fall back to the exact 2D test, counting touching as overlap as Box-Box does.
                hit = convexSignedDistance(posed[p], environmentPiece.vertices) <= 0.0;
            }
            if (hit) return true;
        }
    }
    return false;
}

double ContactDetector::fingerClearance(const Vector2& p_W, double radius) const {
    const Impl& impl = *impl_;
    if (impl.environmentPieces.empty()) return std::numeric_limits<double>::infinity();
    std::vector<std::size_t> near = impl.candidates(squareAround(p_W, radius), 0.0);
    // Nothing within the disk's box: the clearance is positive; measure it exactly anyway, on the
    // pieces that can be nearest (the minimum over them is the minimum over every piece).
    if (near.empty()) near = impl.nearestCandidates(p_W, radius);
    return impl.smallestDistance(p_W, near) - radius;
}

}  // namespace cmgp
