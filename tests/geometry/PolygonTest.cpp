#include "cmgp/geometry/Polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {


Polygon box(double xmin, double ymin, double xmax, double ymax) {
    return {{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}};
}

std::string describe(const Polygon& ring) {
    std::ostringstream out;
    for (const Vector2& v : ring) out << "(" << v.x() << ", " << v.y() << ") ";
    return out.str();
}

// Rings are equal as cyclic sequences with the same orientation.
::testing::AssertionResult sameRing(const Polygon& actual, const Polygon& expected, double tolerance) {
    if (actual.size() == expected.size()) {
        const std::size_t n = actual.size();
        for (std::size_t shift = 0; shift < n; ++shift) {
            bool all = true;
            for (std::size_t i = 0; i < n && all; ++i) all = (actual[(i + shift) % n] - expected[i]).norm() <= tolerance;
            if (all) return ::testing::AssertionSuccess();
        }
    }
    return ::testing::AssertionFailure() << "actual:   " << describe(actual) << "\nexpected: " << describe(expected);
}

bool insideAnyPiece(const Vector2& p, const std::vector<Polygon>& pieces) {
    for (const Polygon& piece : pieces) {
        if (signedDistanceToConvex(p, piece) < 0.0) return true;
    }
    return false;
}

// Every edge of every ring has material (some piece) on its left and none on its right, probed
// at an off-centre point of the edge (midpoints can sit on a seam between pieces).
void expectMaterialOnTheLeft(const std::vector<Polygon>& rings, const std::vector<Polygon>& pieces) {
    constexpr double kOffset = 1e-6;
    constexpr double kProbeFraction = 0.37;
    for (const Polygon& ring : rings) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const Vector2 a = ring[i];
            const Vector2 b = ring[(i + 1) % ring.size()];
            const Vector2 mid = a + kProbeFraction * (b - a);
            const Vector2 left = perpendicular(b - a).normalized();
            EXPECT_TRUE(insideAnyPiece(mid + kOffset * left, pieces)) << "edge " << i << " of " << describe(ring);
            EXPECT_FALSE(insideAnyPiece(mid - kOffset * left, pieces)) << "edge " << i << " of " << describe(ring);
        }
    }
}

TEST(Polygon, SignedAreaIsPositiveCounterClockwise) {
    EXPECT_DOUBLE_EQ(signedArea(box(0, 0, 2, 3)), 6.0);
    Polygon clockwise = box(0, 0, 2, 3);
    std::reverse(clockwise.begin(), clockwise.end());
    EXPECT_DOUBLE_EQ(signedArea(clockwise), -6.0);
    EXPECT_DOUBLE_EQ(signedArea({{0, 0}, {1, 0}}), 0.0);
    // Far from the origin the result keeps its digits.
    EXPECT_NEAR(signedArea(box(1e6, 1e6, 1e6 + 1, 1e6 + 1)), 1.0, 1e-9);
}

TEST(Polygon, AreaCentroidOfTriangleAndT) {
    // Triangle: the mean of the vertices. T of problem 6: bar area 0.5 at y = 0.25, stem area
    // 0.25 at y = -0.25, so y = (0.125 - 0.0625) / 0.75 = 1/12 (mechanics.md 1.2).
    EXPECT_TRUE(test::matricesNear(areaCentroid({{0, 0}, {3, 0}, {0, 3}}), Vector2(1, 1), 1e-15));
    const Polygon t = {{-0.25, -0.5}, {0.25, -0.5}, {0.25, 0}, {0.5, 0}, {0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0}, {-0.25, 0}};
    EXPECT_TRUE(test::matricesNear(areaCentroid(t), Vector2(0, 1.0 / 12.0), 1e-15));
    EXPECT_NEAR(signedArea(t), 0.75, 1e-15);
    CMGP_EXPECT_THROW_WITH(areaCentroid({{0, 0}, {1, 1}, {2, 2}}), "zero area");
    CMGP_EXPECT_THROW_WITH(areaCentroid({{0, 0}, {1, 1}}), "at least 3");
}

TEST(Polygon, ConvexityAcceptsCollinearVerticesAndRejectsTheRest) {
    EXPECT_TRUE(isConvexCounterClockwise(box(0, 0, 1, 1)));
    EXPECT_TRUE(isConvexCounterClockwise({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}));  // collinear vertex
    Polygon clockwise = box(0, 0, 1, 1);
    std::reverse(clockwise.begin(), clockwise.end());
    EXPECT_FALSE(isConvexCounterClockwise(clockwise));
    const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    EXPECT_FALSE(isConvexCounterClockwise(l));
    EXPECT_FALSE(isConvexCounterClockwise({{0, 0}, {1, 0}}));
    EXPECT_FALSE(isConvexCounterClockwise({{0, 0}, {1, 0}, {2, 0}}));  // zero area
    // A pentagram turns left at every vertex and has positive signed area, but winds twice.
    Polygon pentagram;
    for (int k = 0; k < 5; ++k) pentagram.emplace_back(std::cos(4.0 * kPi * k / 5.0), std::sin(4.0 * kPi * k / 5.0));
    EXPECT_GT(signedArea(pentagram), 0.0);
    EXPECT_FALSE(isConvexCounterClockwise(pentagram));
    // A spike (the boundary doubling back on itself) is not convex.
    EXPECT_FALSE(isConvexCounterClockwise({{0, 0}, {2, 0}, {1, 0}, {1, 1}}));
}

TEST(Polygon, TransformPolygonMovesEveryVertex) {
    const Polygon moved = transformPolygon(box(0, 0, 1, 1), Pose2(1, 2, kPi / 2));
    EXPECT_TRUE(sameRing(moved, {{1, 2}, {1, 3}, {0, 3}, {0, 2}}, 1e-15));
    EXPECT_NEAR(signedArea(moved), 1.0, 1e-15);
}

TEST(Polygon, DistanceToSegment) {
    const Vector2 a(0, 0);
    const Vector2 b(2, 0);
    EXPECT_DOUBLE_EQ(distanceToSegment({1, 3}, a, b), 3.0);
    EXPECT_DOUBLE_EQ(distanceToSegment({-3, 4}, a, b), 5.0);
    EXPECT_DOUBLE_EQ(distanceToSegment({5, -4}, a, b), 5.0);
    EXPECT_DOUBLE_EQ(distanceToSegment({3, 4}, a, a), 5.0);
}

TEST(Polygon, SignedDistanceToConvexInsideOutsideAndCorner) {
    const Polygon square = box(-1, -1, 1, 1);
    EXPECT_DOUBLE_EQ(signedDistanceToConvex({0, 0}, square), -1.0);
    EXPECT_DOUBLE_EQ(signedDistanceToConvex({0.75, 0.5}, square), -0.25);
    EXPECT_DOUBLE_EQ(signedDistanceToConvex({3, 0}, square), 2.0);
    EXPECT_DOUBLE_EQ(signedDistanceToConvex({4, 5}, square), 5.0);  // to the corner (1, 1)
    EXPECT_DOUBLE_EQ(signedDistanceToConvex({1, 0.3}, square), 0.0);
    // Rotated: a diamond with half-diagonal 1 has faces at distance 1/sqrt(2) from its centre.
    const Polygon diamond = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    EXPECT_NEAR(signedDistanceToConvex({0, 0}, diamond), -std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(signedDistanceToConvex({1, 1}, diamond), std::sqrt(0.5), 1e-15);
}

TEST(UnionRings, SingleConvexPieceKeepsItsVerticesAndDropsCollinearOnes) {
    const auto rings = unionRings({{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}});
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_TRUE(sameRing(rings[0], box(0, 0, 2, 1), 1e-12));
}

TEST(UnionRings, SeamBetweenTwoFloorBoxesMerges) {
    // A floor made of two boxes meeting at x = 0: one 4-vertex ring, no vertex at the seam.
    const std::vector<Polygon> pieces = {box(-2, -1, 0, 0), box(0, -1, 2, 0)};
    const auto rings = unionRings(pieces);
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_TRUE(sameRing(rings[0], box(-2, -1, 2, 0), 1e-12));
    expectMaterialOnTheLeft(rings, pieces);
}

TEST(UnionRings, OverlappingBoxesMerge) {
    const auto rings = unionRings({box(0, 0, 2, 1), box(1, 0, 3, 1)});
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_TRUE(sameRing(rings[0], box(0, 0, 3, 1), 1e-12));
}

TEST(UnionRings, TOfProblemSixHasEightVertices) {
    // bar [-0.5, 0.5] x [0, 0.5] and stem [-0.25, 0.25] x [-0.5, 0] share the segment y = 0,
    // |x| <= 0.25; the union starts at its lowest vertex (smallest y, then x).
    const std::vector<Polygon> pieces = {{{-0.5, 0}, {0.5, 0}, {0.5, 0.5}, {-0.5, 0.5}},
                                         {{-0.25, -0.5}, {0.25, -0.5}, {0.25, 0}, {-0.25, 0}}};
    const auto rings = unionRings(pieces);
    ASSERT_EQ(rings.size(), 1u);
    const Polygon expected = {{-0.25, -0.5}, {0.25, -0.5}, {0.25, 0}, {0.5, 0},
                              {0.5, 0.5},    {-0.5, 0.5},  {-0.5, 0}, {-0.25, 0}};
    ASSERT_EQ(rings[0].size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_TRUE(test::matricesNear(rings[0][i], expected[i], 1e-12)) << i;
    EXPECT_NEAR(signedArea(rings[0]), 0.75, 1e-12);
    expectMaterialOnTheLeft(rings, pieces);
}

TEST(UnionRings, LShapeOfFloorAndWall) {
    const std::vector<Polygon> pieces = {box(-2, -1, 2, 0), box(0.5, -1, 1.5, 2)};
    const auto rings = unionRings(pieces);
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_TRUE(sameRing(rings[0], {{-2, -1}, {2, -1}, {2, 0}, {1.5, 0}, {1.5, 2}, {0.5, 2}, {0.5, 0}, {-2, 0}}, 1e-12));
    expectMaterialOnTheLeft(rings, pieces);
}

TEST(UnionRings, RotatedOverlappingPiecesGiveExactVertices) {
    // Floor [-2, 2] x [-1, 0] and wall [0.5, 1.5] x [-1, 2] overlap and share the bottom line. Rotated,
    // Boost.Geometry's own intersection points are off by ~1e-7 and it adds vertices along the
    // shared bottom edge; after snapping to the input the union is the exact L (8 vertices).
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::uniform_real_distribution<double> offset(-20.0, 20.0);
    const Polygon l = {{-2, -1}, {2, -1}, {2, 0}, {1.5, 0}, {1.5, 2}, {0.5, 2}, {0.5, 0}, {-2, 0}};
    for (int trial = 0; trial < 50; ++trial) {
        const Pose2 X(offset(rng), offset(rng), angle(rng));
        const auto rings = unionRings({transformPolygon(box(-2, -1, 2, 0), X), transformPolygon(box(0.5, -1, 1.5, 2), X)});
        ASSERT_EQ(rings.size(), 1u);
        EXPECT_TRUE(sameRing(rings[0], transformPolygon(l, X), 1e-13)) << "trial " << trial;
    }
}

TEST(UnionRings, FrameHasClockwiseHole) {
    // Four boxes around [1, 2]^2: outer ring [0, 3]^2 (CCW, area 9) and a hole [1, 2]^2 (CW,
    // area -1) whose right-hand edge normals point into the hole, away from the material.
    const std::vector<Polygon> pieces = {box(0, 0, 3, 1), box(0, 2, 3, 3), box(0, 1, 1, 2), box(2, 1, 3, 2)};
    const auto rings = unionRings(pieces);
    ASSERT_EQ(rings.size(), 2u);
    EXPECT_NEAR(signedArea(rings[0]), 9.0, 1e-12);
    EXPECT_NEAR(signedArea(rings[1]), -1.0, 1e-12);
    EXPECT_TRUE(sameRing(rings[0], box(0, 0, 3, 3), 1e-12));
    EXPECT_TRUE(sameRing(rings[1], {{1, 1}, {1, 2}, {2, 2}, {2, 1}}, 1e-12));
    expectMaterialOnTheLeft(rings, pieces);
}

TEST(UnionRings, DisjointPiecesStaySeparate) {
    const auto rings = unionRings({box(0, 0, 1, 1), box(3, 0, 4, 1)});
    ASSERT_EQ(rings.size(), 2u);
    EXPECT_NEAR(signedArea(rings[0]) + signedArea(rings[1]), 2.0, 1e-12);
}

TEST(UnionRings, CrossOfTwoBarsHasTwelveVertices) {
    const std::vector<Polygon> pieces = {box(0, 0, 2, 1), box(0.5, -1, 1.5, 2)};
    const auto rings = unionRings(pieces);
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_EQ(rings[0].size(), 12u);
    EXPECT_NEAR(signedArea(rings[0]), 2.0 + 3.0 - 1.0, 1e-12);
    expectMaterialOnTheLeft(rings, pieces);
}

TEST(UnionRings, RandomRotatedSeamMergesAtAnyScale) {
    // Two boxes sharing an edge, rotated and translated: the seam always disappears.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::uniform_real_distribution<double> offset(-50.0, 50.0);
    for (int trial = 0; trial < 50; ++trial) {
        const Pose2 X(offset(rng), offset(rng), angle(rng));
        const std::vector<Polygon> pieces = {transformPolygon(box(-2, -1, 0, 0), X),
                                             transformPolygon(box(0, -1, 2, 0), X)};
        const auto rings = unionRings(pieces);
        ASSERT_EQ(rings.size(), 1u);
        EXPECT_TRUE(sameRing(rings[0], transformPolygon(box(-2, -1, 2, 0), X), 1e-9)) << "trial " << trial;
    }
}

}  // namespace
}  // namespace cmgp
