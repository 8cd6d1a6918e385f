#include "cmgp/geometry/Polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// The 2 x 2 block of problem 1: arc coordinates of its vertices are 0, 2, 4, 6; L = 8.
Outline square() { return Outline({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}); }

// The T of problem 6 as unionRings returns it.
Outline tShape() {
    return Outline({{-0.25, -0.5}, {0.25, -0.5}, {0.25, 0}, {0.5, 0}, {0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0}, {-0.25, 0}});
}

// Closed form of the mean distance of the rectangle [-p, p] x [-q, q] from its centre, with
// d = sqrt(p^2 + q^2): (1/3) [d + p^2/(2q) ln((q + d)/p) + q^2/(2p) ln((p + d)/q)]. For p = q = 1/2
// it gives the classic (sqrt 2 + asinh 1) / 6 = 0.3825978.
double rectangleMeanDistance(double p, double q) {
    const double d = std::hypot(p, q);
    return (d + p * p / (2 * q) * std::log((q + d) / p) + q * q / (2 * p) * std::log((p + d) / q)) / 3.0;
}

// Midpoint-rule estimate of the mean distance from c over a polygon's bounding box, counting
// only points inside (slow, for an independent check).
double gridMeanDistance(const Outline& outline, const Vector2& c, int cells) {
    Vector2 lo = outline.vertices()[0];
    Vector2 hi = lo;
    for (const Vector2& v : outline.vertices()) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const Polygon& ring = outline.vertices();
    double sum = 0.0;
    long count = 0;
    for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
            const Vector2 p(lo.x() + (i + 0.5) * (hi.x() - lo.x()) / cells, lo.y() + (j + 0.5) * (hi.y() - lo.y()) / cells);
            // Even-odd point in polygon.
            bool inside = false;
            for (std::size_t k = 0, m = ring.size() - 1; k < ring.size(); m = k++) {
                if ((ring[k].y() > p.y()) != (ring[m].y() > p.y()) &&
                    p.x() < (ring[m].x() - ring[k].x()) * (p.y() - ring[k].y()) / (ring[m].y() - ring[k].y()) + ring[k].x()) {
                    inside = !inside;
                }
            }
            if (inside) {
                sum += (p - c).norm();
                ++count;
            }
        }
    }
    return sum / static_cast<double>(count);
}

TEST(Outline, RejectsDegenerateAndClockwiseRings) {
    CMGP_EXPECT_THROW_WITH(Outline({{0, 0}, {1, 0}}), "at least 3");
    CMGP_EXPECT_THROW_WITH(Outline({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), "counter-clockwise");
}

TEST(Outline, PerimeterAndVertexArcs) {
    const Outline o = square();
    EXPECT_DOUBLE_EQ(o.perimeter(), 8.0);
    EXPECT_DOUBLE_EQ(o.vertexArc(0), 0.0);
    EXPECT_DOUBLE_EQ(o.vertexArc(1), 2.0);
    EXPECT_DOUBLE_EQ(o.vertexArc(3), 6.0);
    EXPECT_DOUBLE_EQ(tShape().perimeter(), 0.5 + 0.5 + 0.25 + 0.5 + 1.0 + 0.5 + 0.25 + 0.5);
}

TEST(Outline, WrapStaysInHalfOpenRange) {
    const Outline o = square();
    const double L = o.perimeter();
    // fmod(-1e-17, 8) + 8 rounds to exactly 8, which [0, L) excludes.
    const double belowZero = o.wrap(-1e-17);
    EXPECT_GE(belowZero, 0.0);
    EXPECT_LT(belowZero, L);
    EXPECT_EQ(belowZero, 0.0);
    const double belowL = o.wrap(std::nextafter(L, 0.0));
    EXPECT_LT(belowL, L);
    EXPECT_GT(belowL, L - 1e-14);
    EXPECT_EQ(o.wrap(L), 0.0);
    EXPECT_EQ(o.wrap(0.0), 0.0);
    EXPECT_DOUBLE_EQ(o.wrap(-2.0), 6.0);
    EXPECT_DOUBLE_EQ(o.wrap(5 * L + 1.0), 1.0);
    EXPECT_DOUBLE_EQ(o.wrap(-3 * L - 1.0), L - 1.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> tiny(-1e-15, 0.0);
    for (int i = 0; i < 1000; ++i) {
        const double w = o.wrap(tiny(rng) - L * (i % 4));
        EXPECT_GE(w, 0.0);
        EXPECT_LT(w, L);
    }
}

TEST(Outline, AtAndVertexOwnership) {
    const Outline o = square();
    // At a vertex the edge that starts there wins: s = 2 is vertex (1, -1) on edge 1, the right
    // face, with inward normal (-1, 0).
    const Outline::Point corner = o.at(2.0);
    EXPECT_EQ(corner.edge, 1u);
    EXPECT_TRUE(test::matricesNear(corner.point, Vector2(1, -1), 1e-15));
    EXPECT_TRUE(test::matricesNear(corner.inwardNormal, Vector2(-1, 0), 1e-15));
    const Outline::Point justBefore = o.at(std::nextafter(2.0, 0.0));
    EXPECT_EQ(justBefore.edge, 0u);
    EXPECT_TRUE(test::matricesNear(justBefore.inwardNormal, Vector2(0, 1), 1e-15));
    const Outline::Point start = o.at(0.0);
    EXPECT_EQ(start.edge, 0u);
    EXPECT_TRUE(test::matricesNear(start.point, Vector2(-1, -1), 1e-15));
    // Just below 0 wraps to 0 (edge 0); just below L is on the last edge.
    EXPECT_EQ(o.at(-1e-17).edge, 0u);
    const Outline::Point last = o.at(std::nextafter(8.0, 0.0));
    EXPECT_EQ(last.edge, 3u);
    EXPECT_TRUE(test::matricesNear(last.point, Vector2(-1, -1), 1e-14));
    EXPECT_TRUE(test::matricesNear(last.inwardNormal, Vector2(1, 0), 1e-15));
    // T vertex arcs are 0, 0.5, 1, 1.25, 1.75, ...: s = 1.5 is (0.5, 0.25) on the right side of
    // the bar (edge 3).
    const Outline::Point t = tShape().at(1.5);
    EXPECT_EQ(t.edge, 3u);
    EXPECT_TRUE(test::matricesNear(t.point, Vector2(0.5, 0.25), 1e-15));
    EXPECT_TRUE(test::matricesNear(t.inwardNormal, Vector2(-1, 0), 1e-15));
}

TEST(Outline, AtProjectRoundTrip) {
    std::mt19937 rng(11);
    for (const Outline& o : {square(), tShape()}) {
        std::uniform_real_distribution<double> arc(0.0, o.perimeter());
        for (int i = 0; i < 2000; ++i) {
            const double s = arc(rng);
            const double back = o.project(o.at(s).point);
            // Compare on the circle (s near L may come back near 0).
            double diff = std::abs(back - s);
            diff = std::min(diff, o.perimeter() - diff);
            EXPECT_LT(diff, 1e-12) << "s = " << s;
            EXPECT_LT(o.distance(o.at(s).point), 1e-15);
        }
        for (std::size_t i = 0; i < o.vertices().size(); ++i) {
            EXPECT_NEAR(o.project(o.vertices()[i]), o.vertexArc(i), 1e-15);
        }
    }
}

TEST(Outline, ProjectAndDistanceOfPointsOffTheOutline) {
    const Outline o = square();
    EXPECT_DOUBLE_EQ(o.project({3, 0}), 3.0);     // (1, 0) on the right face
    EXPECT_DOUBLE_EQ(o.distance({3, 0}), 2.0);
    EXPECT_DOUBLE_EQ(o.project({0, 0.5}), 5.0);   // nearest (0, 1) on the top face
    EXPECT_DOUBLE_EQ(o.distance({0, 0.5}), 0.5);
    EXPECT_DOUBLE_EQ(o.project({2, 2}), 4.0);     // corner (1, 1)
    EXPECT_DOUBLE_EQ(o.distance({2, 2}), std::sqrt(2.0));
}

TEST(Outline, ArcIntervalOnOneEdgeAndAtACorner) {
    const Outline o = square();
    // Problem-style forbidden segment on the right face x = 1: s from 2.8 to 3.2.
    const auto right = o.arcInterval({{1, -0.2}, {1, 0.2}}, 1e-9);
    ASSERT_TRUE(right.has_value());
    EXPECT_NEAR(right->first, 2.8, 1e-15);
    EXPECT_NEAR(right->second, 3.2, 1e-15);
    // The orientation of the segment does not matter.
    const auto reversed = o.arcInterval({{1, 0.2}, {1, -0.2}}, 1e-9);
    ASSERT_TRUE(reversed.has_value());
    EXPECT_NEAR(reversed->first, 2.8, 1e-15);
    EXPECT_NEAR(reversed->second, 3.2, 1e-15);
    // Ending exactly at a corner.
    const auto toCorner = o.arcInterval({{0.5, -1}, {1, -1}}, 1e-9);
    ASSERT_TRUE(toCorner.has_value());
    EXPECT_NEAR(toCorner->first, 1.5, 1e-15);
    EXPECT_NEAR(toCorner->second, 2.0, 1e-15);
    // The last edge, ending at vertex 0: [6.5, 8].
    const auto toZero = o.arcInterval({{-1, 0.5}, {-1, -1}}, 1e-9);
    ASSERT_TRUE(toZero.has_value());
    EXPECT_NEAR(toZero->first, 6.5, 1e-15);
    EXPECT_NEAR(toZero->second, 8.0, 1e-15);
}

TEST(Outline, ArcIntervalAcrossVertexZero) {
    // A square whose vertex 0 is the (collinear) midpoint of its bottom face: L = 8, vertex arcs
    // 0, 1, 3, 5, 7. The segment from (-0.5, -1) to (0.5, -1) crosses vertex 0: [7.5, 8.5].
    const Outline o({{0, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}});
    const auto interval = o.arcInterval({{-0.5, -1}, {0.5, -1}}, 1e-9);
    ASSERT_TRUE(interval.has_value());
    EXPECT_NEAR(interval->first, 7.5, 1e-15);
    EXPECT_NEAR(interval->second, 8.5, 1e-15);
    const auto reversed = o.arcInterval({{0.5, -1}, {-0.5, -1}}, 1e-9);
    ASSERT_TRUE(reversed.has_value());
    EXPECT_NEAR(reversed->first, 7.5, 1e-15);
    EXPECT_NEAR(reversed->second, 8.5, 1e-15);
}

TEST(Outline, ArcIntervalRejectsSegmentsOffTheOutline) {
    const Outline o = square();
    EXPECT_FALSE(o.arcInterval({{1.01, -0.2}, {1.01, 0.2}}, 1e-3).has_value());  // parallel, 1e-2 away
    EXPECT_TRUE(o.arcInterval({{1.0005, -0.2}, {1.0005, 0.2}}, 1e-3).has_value());  // within tolerance
    EXPECT_FALSE(o.arcInterval({{0.5, -1}, {1, -0.5}}, 1e-9).has_value());  // a chord across a corner
    EXPECT_FALSE(o.arcInterval({{-1, -1}, {1, 1}}, 1e-9).has_value());      // a diagonal
    // On the T: the seam y = 0 between bar and stem is interior except where it is the outline.
    const Outline t = tShape();
    EXPECT_FALSE(t.arcInterval({{-0.5, 0}, {0.5, 0}}, 1e-9).has_value());
    const auto ledge = t.arcInterval({{0.25, 0}, {0.5, 0}}, 1e-9);
    ASSERT_TRUE(ledge.has_value());
    EXPECT_NEAR(ledge->first, 1.0, 1e-15);
    EXPECT_NEAR(ledge->second, 1.25, 1e-15);
}

TEST(Outline, AreaAndCentroid) {
    EXPECT_DOUBLE_EQ(square().area(), 4.0);
    EXPECT_TRUE(test::matricesNear(square().centroid(), Vector2::Zero(), 1e-15));
    EXPECT_NEAR(tShape().area(), 0.75, 1e-15);
    EXPECT_TRUE(test::matricesNear(tShape().centroid(), Vector2(0, 1.0 / 12.0), 1e-15));
}

TEST(Outline, MeanDistanceOfRectanglesMatchesClosedForm) {
    // A 1 x 2 rectangle about its centre: 0.5932334 (closed form above; a 3000 x 6000 midpoint
    // grid gives the same to 7 digits). docs/mechanics.md 5.4 quotes it as c ~ 0.59.
    const Outline rectangle({{-0.5, -1}, {0.5, -1}, {0.5, 1}, {-0.5, 1}});
    EXPECT_NEAR(rectangleMeanDistance(0.5, 1.0), 0.5932334160689, 1e-12);
    EXPECT_NEAR(rectangle.meanDistanceFrom(Vector2::Zero()), rectangleMeanDistance(0.5, 1.0), 1e-14);
    const Outline unitSquare({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}});
    EXPECT_NEAR(unitSquare.meanDistanceFrom(Vector2::Zero()), (std::sqrt(2.0) + std::asinh(1.0)) / 6.0, 1e-15);
    // Invariant under a rigid motion of outline and centre together.
    const Pose2 X(3.0, -2.0, 0.7);
    const Outline moved(transformPolygon(rectangle.vertices(), X));
    EXPECT_NEAR(moved.meanDistanceFrom(X.transformPoint(Vector2::Zero())), rectangleMeanDistance(0.5, 1.0), 1e-13);
    // From a corner of the unit square: (sqrt 2 + asinh 1) / 3 (the square of side 1 seen from a
    // corner is a quarter of the square of side 2 seen from its centre, scaled).
    EXPECT_NEAR(unitSquare.meanDistanceFrom(Vector2(-0.5, -0.5)), (std::sqrt(2.0) + std::asinh(1.0)) / 3.0, 1e-14);
}

TEST(Outline, MeanDistanceOfNonConvexOutlineMatchesGrid) {
    // The T about its centroid, and from a point outside it, against a 1200 x 1200 midpoint grid
    // (grid error ~1e-6 from the boundary cells).
    const Outline t = tShape();
    EXPECT_NEAR(t.meanDistanceFrom(t.centroid()), gridMeanDistance(t, t.centroid(), 1200), 2e-5);
    EXPECT_NEAR(t.meanDistanceFrom(Vector2(2, 1)), gridMeanDistance(t, Vector2(2, 1), 1200), 2e-5);
}

}  // namespace
}  // namespace cmgp
