#include "cmgp/geometry/ContactDetector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include "cmgp/io/ProblemLoader.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {


// The tolerances of the contacts.md section 4 table.
constexpr double kBand = 1e-4;
constexpr double kMaxPen = 1e-3;
const ContactDetectorParameters kTableParameters{kBand, kMaxPen};

// Position tolerance of expected contacts built from exact inputs [m].
constexpr double kTight = 1e-12;

Polygon box(double xmin, double ymin, double xmax, double ymax) {
    return {{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}};
}

const std::vector<Polygon> kUnitSquare = {box(-0.5, -0.5, 0.5, 0.5)};
const Polygon kTable = box(-2, -1, 2, 0);

// The T of table rows 12-14: stem [-0.5, 0.5] x [0, 2], bar [-1.5, 1.5] x [2, 3].
const std::vector<Polygon> kTallT = {box(-0.5, 0, 0.5, 2), box(-1.5, 2, 1.5, 3)};

struct Expected {
    Vector2 point;
    Vector2 normal;
    double distance;
};

std::string describe(const std::vector<Contact>& contacts) {
    std::ostringstream out;
    out.precision(12);
    for (const Contact& c : contacts) {
        out << "  p = (" << c.point.x() << ", " << c.point.y() << "), n = (" << c.normal.x() << ", " << c.normal.y()
            << "), d = " << c.distance << "\n";
    }
    return out.str();
}

bool matches(const Contact& c, const Expected& e, double tolerance) {
    return (c.point - e.point).norm() <= tolerance && (c.normal - e.normal).norm() <= tolerance &&
           std::abs(c.distance - e.distance) <= tolerance;
}

// The contact set equals the expected one, in the given order.
::testing::AssertionResult contactsAre(const std::vector<Contact>& actual, const std::vector<Expected>& expected,
                                       double tolerance = kTight) {
    bool ok = actual.size() == expected.size();
    for (std::size_t i = 0; ok && i < actual.size(); ++i) ok = matches(actual[i], expected[i], tolerance);
    if (ok) return ::testing::AssertionSuccess();
    std::vector<Contact> wanted;
    for (const Expected& e : expected) wanted.push_back(Contact{e.point, e.normal, e.distance, {}});
    return ::testing::AssertionFailure() << "actual:\n" << describe(actual) << "expected:\n" << describe(wanted);
}

// The same as sets (each expected contact matched by exactly one actual contact).
::testing::AssertionResult contactSetIs(const std::vector<Contact>& actual, const std::vector<Expected>& expected,
                                        double tolerance = kTight) {
    std::vector<bool> used(actual.size(), false);
    bool ok = actual.size() == expected.size();
    for (const Expected& e : expected) {
        bool found = false;
        for (std::size_t i = 0; ok && !found && i < actual.size(); ++i) {
            if (!used[i] && matches(actual[i], e, tolerance)) used[i] = found = true;
        }
        ok = ok && found;
    }
    if (ok) return ::testing::AssertionSuccess();
    std::vector<Contact> wanted;
    for (const Expected& e : expected) wanted.push_back(Contact{e.point, e.normal, e.distance, {}});
    return ::testing::AssertionFailure() << "actual:\n" << describe(actual) << "expected (any order):\n"
                                         << describe(wanted);
}

// The pose of the unit square rotated by theta with its lowest corner at height `gap` and its
// centre at x.
Pose2 squareResting(double x, double theta, double gap) {
    const Pose2 rotated(0, 0, theta);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vector2& v : kUnitSquare[0]) lowest = std::min(lowest, rotated.transformPoint(v).y());
    return Pose2(x, gap - lowest, theta);
}

// Contacts of the pieces one at a time, concatenated, duplicates (same point and normal) dropped:
// what a pipeline without the union of the environment reports.
std::vector<Contact> perPieceContacts(const std::vector<Polygon>& object, const std::vector<Polygon>& environment,
                                      const Pose2& X) {
    std::vector<Contact> all;
    for (const Polygon& piece : environment) {
        for (const Contact& c : ContactDetector(object, {piece}, kTableParameters).contacts(X)) {
            const bool duplicate = std::any_of(all.begin(), all.end(), [&c](const Contact& k) {
                return (k.point - c.point).norm() < 1e-9 && (k.normal - c.normal).norm() < 1e-9;
            });
            if (!duplicate) all.push_back(c);
        }
    }
    return all;
}

const Vector2 kUp(0, 1);

// ---- contacts.md section 4, rows 1-17 (eps = 1e-4, maxPen = 1e-3) ----

TEST(ContactDetectorTable, Row01FlatGapZeroGivesExactlyTwoCorners) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(0, 0.5, 0)), {{{-0.5, 0}, kUp, 0.0}, {{0.5, 0}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row02GapHalfBand) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(0, 0.5 + 5e-5, 0)),
                            {{{-0.5, 5e-5}, kUp, 5e-5}, {{0.5, 5e-5}, kUp, 5e-5}}));
}

TEST(ContactDetectorTable, Row03GapTwiceBandGivesNone) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_TRUE(detector.contacts(Pose2(0, 0.5 + 2e-4, 0)).empty());
}

TEST(ContactDetectorTable, Row04PenetrationHalfBand) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(0, 0.5 - 5e-5, 0)),
                            {{{-0.5, -5e-5}, kUp, -5e-5}, {{0.5, -5e-5}, kUp, -5e-5}}));
}

TEST(ContactDetectorTable, Row05TiltedHalfBandKeepsBothCorners) {
    // Tilt 5e-5 rad: the left corner touches at (-0.499975, 0), the right one is 5e-5 higher at
    // (0.500025, 5e-5).
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    const Pose2 X = squareResting(0, 5e-5, 0.0);
    const Vector2 left = X.transformPoint({-0.5, -0.5});
    const Vector2 right = X.transformPoint({0.5, -0.5});
    EXPECT_NEAR(left.x(), -0.499975, 1e-9);
    EXPECT_NEAR(right.y(), 5e-5, 1e-12);
    EXPECT_TRUE(contactsAre(detector.contacts(X), {{left, kUp, 0.0}, {right, kUp, right.y()}}));
}

TEST(ContactDetectorTable, Row06TiltedTwiceBandKeepsOneCorner) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    const Pose2 X = squareResting(0, 2e-4, 0.0);
    const Vector2 left = X.transformPoint({-0.5, -0.5});
    EXPECT_NEAR(left.x(), -0.4999, 1e-7);
    EXPECT_TRUE(contactsAre(detector.contacts(X), {{left, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row07ThirtyDegreesOnOneCorner) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    const auto contacts = detector.contacts(squareResting(0, kPi / 6, 0.0));
    // Corner R(30 deg) (-0.5, -0.5) has x = -0.5 cos 30 + 0.5 sin 30 = -0.1830127.
    EXPECT_TRUE(contactsAre(contacts, {{{-0.5 * std::cos(kPi / 6) + 0.5 * std::sin(kPi / 6), 0}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row08OverhangReportsTheTableCorner) {
    // Centre at x = 1.8: the object vertex (1.3, 0) on the table top, and the table vertex (2, 0)
    // on the object's bottom edge; (2.3, 0) hangs beyond the table and is not a contact.
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    const auto contacts = detector.contacts(Pose2(1.8, 0.5, 0));
    ASSERT_TRUE(contactsAre(contacts, {{{1.3, 0}, kUp, 0.0}, {{2, 0}, kUp, 0.0}}));
    EXPECT_EQ(contacts[0].feature.kind, ContactFeature::Kind::kObjectVertex);
    EXPECT_EQ(contacts[0].feature.objectIndex, 0);  // the square's vertex 0 is its bottom-left corner
    EXPECT_EQ(contacts[1].feature.kind, ContactFeature::Kind::kEnvironmentVertex);
    EXPECT_EQ(contacts[1].feature.objectIndex, 0);  // on the square's edge 0 (the bottom face)
    EXPECT_EQ(contacts[1].feature.environmentRing, 0);
}

TEST(ContactDetectorTable, Row09FloorAndWallAsSeparateOutlines) {
    // Floor and wall examined separately (no union): the floor gives the two bottom corners with
    // n = (0, 1), the wall at x = 0.5 the two right corners with n = (-1, 0).
    const Polygon wall = box(0.5, 0, 1.5, 2);
    EXPECT_TRUE(contactSetIs(perPieceContacts(kUnitSquare, {kTable, wall}, Pose2(0, 0.5, 0)),
                             {{{-0.5, 0}, kUp, 0.0},
                              {{0.5, 0}, kUp, 0.0},
                              {{0.5, 0}, {-1, 0}, 0.0},
                              {{0.5, 1}, {-1, 0}, 0.0}}));
}

TEST(ContactDetectorTable, Row10CornerOnCornerGivesBothConeNormals) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_TRUE(contactSetIs(detector.contacts(Pose2(2.5, 0.5, 0)), {{{2, 0}, kUp, 0.0}, {{2, 0}, {1, 0}, 0.0}}));
}

TEST(ContactDetectorTable, Row11FlatOnTwentyDegreeSlope) {
    const double slope = 20.0 * kPi / 180.0;
    const Pose2 tilt(0, 0, slope);
    const ContactDetector detector(kUnitSquare, {transformPolygon(box(-3, -1, 3, 0), tilt)}, kTableParameters);
    const Pose2 X(tilt.transformPoint({0, 0.5}), slope);
    const Vector2 n(-std::sin(slope), std::cos(slope));
    EXPECT_NEAR(n.x(), -0.3420, 1e-4);
    EXPECT_NEAR(n.y(), 0.9397, 1e-4);
    EXPECT_TRUE(contactsAre(detector.contacts(X),
                            {{tilt.transformPoint({-0.5, 0}), n, 0.0}, {tilt.transformPoint({0.5, 0}), n, 0.0}}, 1e-12));
}

TEST(ContactDetectorTable, Row12TStandingOnItsStem) {
    const ContactDetector detector(kTallT, {kTable}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2()), {{{-0.5, 0}, kUp, 0.0}, {{0.5, 0}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row13TUpsideDownOnItsBar) {
    // Rotated by pi about the origin and lifted by 3: the bar becomes [-1.5, 1.5] x [0, 1].
    const ContactDetector detector(kTallT, {kTable}, kTableParameters);
    EXPECT_TRUE(contactSetIs(detector.contacts(Pose2(0, 3, kPi)), {{{-1.5, 0}, kUp, 0.0}, {{1.5, 0}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row14THookedOnALedge) {
    // The ledge [0.5, 1.2] x [0, 2] touches the stem's right face and the bar's underside; the
    // T's reflex corner (0.5, 2) is never a contact point of its own, the ledge corner there is
    // (with both normals).
    const ContactDetector detector(kTallT, {box(0.5, 0, 1.2, 2)}, kTableParameters);
    const Vector2 left(-1, 0);
    EXPECT_TRUE(contactSetIs(detector.contacts(Pose2()),
                             {{{0.5, 0}, left, 0.0}, {{0.5, 2}, left, 0.0}, {{0.5, 2}, kUp, 0.0}, {{1.2, 2}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row15aSeamWithoutUnionGivesSpuriousContact) {
    // The floor as two pieces meeting at x = 0, examined piece by piece: each piece's corner at
    // the seam lies on the object's bottom edge, giving a third, spurious contact at (0, 0).
    const std::vector<Polygon> floor = {box(-2, -1, 0, 0), box(0, -1, 2, 0)};
    EXPECT_TRUE(contactSetIs(perPieceContacts(kUnitSquare, floor, Pose2(0, 0.5, 0)),
                             {{{-0.5, 0}, kUp, 0.0}, {{0, 0}, kUp, 0.0}, {{0.5, 0}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row15bSeamAfterUnionGivesExactlyTwo) {
    const ContactDetector detector(kUnitSquare, {box(-2, -1, 0, 0), box(0, -1, 2, 0)}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(0, 0.5, 0)), {{{-0.5, 0}, kUp, 0.0}, {{0.5, 0}, kUp, 0.0}}));
}

TEST(ContactDetectorTable, Row16LShapedUnionInTheConcaveCorner) {
    // Floor and wall overlap and are unioned into an L; the L's reflex corner (0.5, 0) is skipped,
    // the object's corner there gets both normals. Order: object vertex 0 (-0.5, 0), vertex 1
    // (0.5, 0) against the wall edge (ring edge 5) before the floor edge (ring edge 6), vertex 2.
    const ContactDetector detector(kUnitSquare, {kTable, box(0.5, -1, 1.5, 2)}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(0, 0.5, 0)),
                            {{{-0.5, 0}, kUp, 0.0}, {{0.5, 0}, {-1, 0}, 0.0}, {{0.5, 0}, kUp, 0.0}, {{0.5, 1}, {-1, 0}, 0.0}}));
}

TEST(ContactDetectorTable, Row17ThinPlateHasNoBackFaceContacts) {
    // A plate 0.5 eps thick: its underside is within the window of the object's corners but
    // behind them, so only n = (0, 1) is reported.
    const ContactDetector detector(kUnitSquare, {box(-2, -5e-5, 2, 0)}, kTableParameters);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(0, 0.5, 0)), {{{-0.5, 0}, kUp, 0.0}, {{0.5, 0}, kUp, 0.0}}));
}

// ---- further contact-set properties ----

TEST(ContactDetector, RigidTransformOfTheSceneTransformsTheContacts) {
    struct Scene {
        std::vector<Polygon> object;
        std::vector<Polygon> environment;
        Pose2 X;
    };
    const std::vector<Scene> scenes = {
        {kUnitSquare, {kTable}, Pose2(0, 0.5, 0)},
        {kUnitSquare, {kTable}, squareResting(0, 5e-5, 0.0)},
        {kUnitSquare, {kTable}, Pose2(1.8, 0.5, 0)},
        {kUnitSquare, {kTable}, Pose2(2.5, 0.5, 0)},
        {kTallT, {box(0.5, 0, 1.2, 2)}, Pose2()},
        // Sunk 3e-5 into the table beside a wall, 1e-7 short of the corner: a vertex exactly at the
        // end of an edge it penetrates would be measured behind the edge or past its end as
        // round-off decides (gaps are measured to the segment).
        {kUnitSquare, {kTable, box(0.5, -1, 1.5, 2)}, Pose2(-1e-7, 0.5 - 3e-5, 0)},
    };
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> offset(-20.0, 20.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const Scene& scene = scenes[s];
        const auto reference = ContactDetector(scene.object, scene.environment, kTableParameters).contacts(scene.X);
        ASSERT_FALSE(reference.empty());
        for (int trial = 0; trial < 10; ++trial) {
            const Pose2 Y(offset(rng), offset(rng), angle(rng));
            std::vector<Polygon> moved;
            for (const Polygon& p : scene.environment) moved.push_back(transformPolygon(p, Y));
            std::vector<Expected> expected;
            for (const Contact& c : reference) expected.push_back({Y.transformPoint(c.point), Y.rotateVector(c.normal), c.distance});
            const auto actual = ContactDetector(scene.object, moved, kTableParameters).contacts(Y * scene.X);
            EXPECT_TRUE(contactSetIs(actual, expected, 1e-9)) << "scene " << s << " trial " << trial;
        }
    }
}

TEST(ContactDetector, BandBoundaryIsInclusive) {
    // d = eps - 1e-12 is a contact, d = eps + 1e-12 is not; likewise at d = -maxPen.
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_EQ(detector.contacts(Pose2(0, 0.5 + kBand - 1e-12, 0)).size(), 2u);
    EXPECT_TRUE(detector.contacts(Pose2(0, 0.5 + kBand + 1e-12, 0)).empty());
    EXPECT_EQ(detector.contacts(Pose2(0, 0.5 - kMaxPen + 1e-12, 0)).size(), 2u);
    EXPECT_TRUE(detector.contacts(Pose2(0, 0.5 - kMaxPen - 1e-12, 0)).empty());
}

TEST(ContactDetector, ProjectionWindowExtendsTheBandBeyondEdgeEnds) {
    // The square just beyond the table's right end at x = 2, resting at table height, delta
    // beside it: its corner (2 + delta, 0) is delta past the end of the top edge and delta from the
    // table's side; the table corner (2, 0) is delta past the end of the square's bottom edge and
    // delta from its left edge (gaps are measured to the segments). All four exactly when
    // delta <= eps.
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    const double inside = kBand * (1 - 1e-6);
    const double outside = kBand * (1 + 1e-6);
    const Vector2 right(1, 0);
    EXPECT_TRUE(contactsAre(detector.contacts(Pose2(2.5 + inside, 0.5, 0)),
                            {{{2 + inside, 0}, right, inside},
                             {{2 + inside, 0}, kUp, inside},
                             {{2, 0}, kUp, inside},
                             {{2, 0}, right, inside}},
                            1e-12));
    EXPECT_TRUE(detector.contacts(Pose2(2.5 + outside, 0.5, 0)).empty());
    // Exactly at the end (t = 0) the corner-on-corner case of row 10 applies.
    EXPECT_EQ(detector.contacts(Pose2(2.5, 0.5, 0)).size(), 2u);
}

TEST(ContactDetector, HalfBandGapIsFoundFarFromTheOriginAndRotated) {
    // A 1 x 0.2 bar stood up (theta = pi/2) at x = 700 on a long floor, 0.5 eps above it: the
    // broadphase must use the posed, not the body-frame, AABB (a forgotten computeAABB).
    const ContactDetector detector({box(-0.5, -0.1, 0.5, 0.1)}, {box(-1000, -1, 1000, 0)}, kTableParameters);
    const auto contacts = detector.contacts(Pose2(700, 0.5 + 5e-5, kPi / 2));
    EXPECT_TRUE(contactSetIs(contacts, {{{699.9, 5e-5}, kUp, 5e-5}, {{700.1, 5e-5}, kUp, 5e-5}}, 1e-9));
}

// A floor of `teeth` unit-wide boxes from x = first, alternately 1.0 and 0.6 high: its union is one
// outline with about two vertices per tooth.
std::vector<Polygon> sawtoothFloor(int first, int teeth) {
    std::vector<Polygon> pieces;
    for (int k = first; k < first + teeth; ++k) pieces.push_back(box(k, 0, k + 1, k % 2 == 0 ? 1.0 : 0.6));
    return pieces;
}

TEST(ContactDetector, LongOutlineGivesTheContactsOfItsNeighbourhood) {
    // 40 teeth make an outline long enough for the edge index; 6 teeth around the same poses make
    // a short one, examined edge by edge. Near the middle both must give the same contacts.
    const ContactDetectorParameters parameters{1e-2, 1e-3};
    const ContactDetector longFloor(kUnitSquare, sawtoothFloor(0, 40), parameters);
    const ContactDetector shortFloor(kUnitSquare, sawtoothFloor(17, 6), parameters);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> x(19.0, 21.0);
    std::uniform_real_distribution<double> angle(-0.3, 0.3);
    std::uniform_real_distribution<double> gap(-1e-3, 1.5e-2);
    std::size_t contacts = 0;
    for (int k = 0; k < 2000; ++k) {
        const double top = k % 2 == 0 ? 1.0 : 0.6;
        const Pose2 X = squareResting(x(random), angle(random), top + gap(random));
        std::vector<Expected> expected;
        for (const Contact& c : shortFloor.contacts(X)) expected.push_back({c.point, c.normal, c.distance});
        const std::vector<Contact> actual = longFloor.contacts(X);
        EXPECT_TRUE(contactSetIs(actual, expected, 0.0)) << "at " << X.x() << ", " << X.y() << ", " << X.theta;
        contacts += actual.size();
    }
    EXPECT_GT(contacts, 500u);
    // The square fits the slot of the low tooth 19 between the high teeth 18 and 20: its bottom
    // corners on the slot's floor, and on each wall its corner and the wall's top corner.
    EXPECT_TRUE(contactSetIs(longFloor.contacts(Pose2(19.5, 1.1, 0)),
                             {{{19, 0.6}, kUp, 0.0}, {{20, 0.6}, kUp, 0.0}, {{19, 0.6}, {1, 0}, 0.0},
                              {{19, 1.0}, {1, 0}, 0.0}, {{20, 0.6}, {-1, 0}, 0.0}, {{20, 1.0}, {-1, 0}, 0.0}}));
}

TEST(ContactDetector, OrderIsDeterministic) {
    const ContactDetector detector(kTallT, {box(0.5, 0, 1.2, 2), kTable}, kTableParameters);
    const Pose2 X(0, 2e-5, 1e-6);
    const auto first = detector.contacts(X);
    ASSERT_FALSE(first.empty());
    for (int i = 0; i < 5; ++i) {
        const auto again = detector.contacts(X);
        ASSERT_EQ(again.size(), first.size());
        for (std::size_t k = 0; k < first.size(); ++k) {
            EXPECT_EQ(again[k].point, first[k].point);
            EXPECT_EQ(again[k].normal, first[k].normal);
            EXPECT_EQ(again[k].feature, first[k].feature);
        }
    }
}

TEST(ContactDetector, ConcurrentQueriesAgreeWithSerialOnes) {
    // Several planners share one detector: two threads querying at once get the serial answers.
    const ContactDetector detector(kTallT, {kTable, box(0.5, 0, 1.2, 2), box(-3, -1, -2, 4)}, kTableParameters);
    std::vector<Pose2> poses;
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> small(-5e-5, 5e-5);
    for (int i = 0; i < 400; ++i) poses.emplace_back(small(rng), small(rng), small(rng));
    std::vector<std::size_t> serial;
    for (const Pose2& X : poses) serial.push_back(detector.contacts(X).size() * 1000 + (detector.overlaps(X) ? 1 : 0));
    std::vector<std::size_t> results[2];
    auto work = [&](int t) {
        for (int repeat = 0; repeat < 5; ++repeat) {
            for (const Pose2& X : poses) {
                results[t].push_back(detector.contacts(X).size() * 1000 + (detector.overlaps(X) ? 1 : 0));
            }
        }
    };
    std::thread a(work, 0);
    std::thread b(work, 1);
    a.join();
    b.join();
    for (int t = 0; t < 2; ++t) {
        ASSERT_EQ(results[t].size(), 5 * poses.size());
        for (std::size_t i = 0; i < results[t].size(); ++i) EXPECT_EQ(results[t][i], serial[i % poses.size()]);
    }
}

// ---- distances, depths, overlap ----

TEST(ContactDetector, SignedDistanceAndPenetrationDepthHandValues) {
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    EXPECT_NEAR(detector.signedDistance(Pose2(0, 0.8, 0), 1.0), 0.3, 1e-15);
    EXPECT_DOUBLE_EQ(detector.signedDistance(Pose2(0, 0.8, 0), 0.1), 0.1);  // capped
    EXPECT_NEAR(detector.signedDistance(Pose2(0, 0.5 - 2e-3, 0), 1.0), -2e-3, 1e-15);
    EXPECT_NEAR(detector.penetrationDepth(Pose2(0, 0.5 - 2e-3, 0)), 2e-3, 1e-15);
    EXPECT_EQ(detector.penetrationDepth(Pose2(0, 0.5 + 1e-6, 0)), 0.0);
    EXPECT_EQ(detector.penetrationDepth(Pose2(0, 0.5, 0)), 0.0);
    // Corner to corner: the square's corner (2.3, 0.4) is 0.5 from the table corner (2, 0).
    EXPECT_NEAR(detector.signedDistance(Pose2(2.8, 0.9, 0), 1.0), 0.5, 1e-15);
    // Rotated 30 deg with its lowest corner 1e-3 deep: the minimum translation is 1e-3 upwards.
    EXPECT_NEAR(detector.penetrationDepth(squareResting(0, kPi / 6, -1e-3)), 1e-3, 1e-15);
    // Into a floor (1e-3) and a wall (2e-3): the deepest pair counts.
    const ContactDetector corner(kUnitSquare, {kTable, box(0.5, 0, 1.5, 2)}, kTableParameters);
    EXPECT_NEAR(corner.penetrationDepth(Pose2(2e-3, 0.5 - 1e-3, 0)), 2e-3, 1e-15);
    EXPECT_NEAR(corner.signedDistance(Pose2(2e-3, 0.5 - 1e-3, 0), 1.0), -2e-3, 1e-15);
    // Deep inside: the SAT depth is the shortest way out (up by 0.5 + 0.3 = 0.8 to clear the top).
    EXPECT_NEAR(detector.penetrationDepth(Pose2(0, -0.3, 0)), 0.8, 1e-15);
}

TEST(ContactDetector, OverlapsAtSmallGapsAndPenetrations) {
    const ContactDetector boxes(kUnitSquare, {kTable}, kTableParameters);
    const Polygon hexagon = {{1, 0}, {0.5, 0.8}, {-0.5, 0.8}, {-1, 0}, {-0.5, -0.8}, {0.5, -0.8}};
    const ContactDetector convex({hexagon}, {{{-3, -1}, {3, -1}, {3, 0}, {0, 0.0}, {-3, 0}}}, kTableParameters);
    for (const double gap : {1e-2, 1e-4, 1e-6}) {
        EXPECT_FALSE(boxes.overlaps(Pose2(0, 0.5 + gap, 0))) << gap;
        EXPECT_TRUE(boxes.overlaps(Pose2(0, 0.5 - gap, 0))) << gap;
        EXPECT_FALSE(convex.overlaps(Pose2(0, 0.8 + gap, 0))) << gap;
        EXPECT_TRUE(convex.overlaps(Pose2(0, 0.8 - gap, 0))) << gap;
    }
    EXPECT_FALSE(boxes.overlaps(Pose2(10, 0.4, 0)));  // beside the table
}

// A random convex polygon: a rectangle or a regular-ish n-gon (3, 5, 6, 8) with jittered radii.
Polygon randomConvex(std::mt19937& rng) {
    std::uniform_int_distribution<int> kind(0, 4);
    std::uniform_real_distribution<double> size(0.3, 2.0);
    const int k = kind(rng);
    if (k == 0) {
        const double w = size(rng);
        const double h = size(rng);
        return box(-w / 2, -h / 2, w / 2, h / 2);
    }
    const int sides[] = {3, 5, 6, 8};
    const int n = sides[k - 1];
    const double radius = size(rng);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    Polygon p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (i + jitter(rng)) / n;
        p.emplace_back(radius * std::cos(a), radius * std::sin(a));
    }
    return p;
}

TEST(ContactDetector, FclOverlapAgreesWithExactSatNearContact) {
    // contacts.md 2.3 / 4: random convex pairs (rectangles -> fcl::Box, others -> fcl::Convex)
    // placed by bisection at an exact 2D signed distance d ~ U(+-1e-6) or U(+-1e-3), 10 % exactly
    // 0; FCL's boolean overlap must agree with d < 0 whenever |d| > 1e-9. 500 pairs x 100 poses.
    std::mt19937 rng(2021);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    int mismatches = 0;
    int checked = 0;
    for (int pair = 0; pair < 500; ++pair) {
        const Polygon object = randomConvex(rng);
        const Polygon obstacle = transformPolygon(randomConvex(rng), Pose2(0, 0, angle(rng)));
        if (!isConvexCounterClockwise(object) || !isConvexCounterClockwise(obstacle)) continue;
        const ContactDetector detector({object}, {obstacle}, ContactDetectorParameters{1e-3, 1e-3});
        const Vector2 centre = areaCentroid(obstacle);
        for (int sample = 0; sample < 100; ++sample) {
            // A quarter of the orientations equal the obstacle's (parallel faces).
            const double theta = unit(rng) < 0.25 ? 0.0 : angle(rng);
            const double scale = unit(rng) < 0.5 ? 1e-6 : 1e-3;
            const double target = unit(rng) < 0.1 ? 0.0 : scale * (2 * unit(rng) - 1);
            const double direction = angle(rng);
            const Vector2 u(std::cos(direction), std::sin(direction));
            const Vector2 base = centre - Pose2(0, 0, theta).rotateVector(areaCentroid(object));
            auto phi = [&](double s) { return detector.signedDistance(Pose2(base + s * u, theta), 10.0); };
            // The signed distance is convex along the ray and negative at s = 0: one crossing.
            double lo = 0.0;
            double hi = 10.0;
            for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
                const double mid = 0.5 * (lo + hi);
                (phi(mid) < target ? lo : hi) = mid;
            }
            const Pose2 X(base + hi * u, theta);
            const double d = detector.signedDistance(X, 10.0);
            if (std::abs(d) <= 1e-9) continue;
            ++checked;
            if (detector.overlaps(X) != (d < 0.0)) ++mismatches;
        }
    }
    EXPECT_GT(checked, 40000);
    EXPECT_EQ(mismatches, 0);
}

// ---- fingers ----

TEST(ContactDetector, FingerClearance) {
    // A disk of radius r centred r above the floor touches it: clearance 0, valid with any
    // tolerance; centred r - 2 tol above it, the clearance is -2 tol, invalid.
    const ContactDetector detector(kUnitSquare, {kTable}, kTableParameters);
    const double r = 0.15;
    const double tol = 1e-3;
    EXPECT_NEAR(detector.fingerClearance({0.3, r}, r), 0.0, 1e-15);
    EXPECT_GE(detector.fingerClearance({0.3, r}, r), -tol);
    EXPECT_NEAR(detector.fingerClearance({0.3, r - 2 * tol}, r), -2 * tol, 1e-15);
    EXPECT_LT(detector.fingerClearance({0.3, r - 2 * tol}, r), -tol);
    // Beyond the table corner (2, 0): Euclidean distance 0.5 to the corner.
    EXPECT_NEAR(detector.fingerClearance({2.3, 0.4}, r), 0.5 - r, 1e-15);
    // Inside the table: minus the depth, minus the radius.
    EXPECT_NEAR(detector.fingerClearance({0, -0.2}, r), -0.2 - r, 1e-15);
    // Far from everything (no broadphase candidate): still the exact distance.
    EXPECT_NEAR(detector.fingerClearance({0, 10}, r), 10 - r, 1e-15);
    // Over the seam of a two-piece floor the distance is that of the union's surface.
    const ContactDetector seam(kUnitSquare, {box(-2, -1, 0, 0), box(0, -1, 2, 0)}, kTableParameters);
    EXPECT_NEAR(seam.fingerClearance({0, r}, r), 0.0, 1e-15);
    // No environment: nothing to hit.
    EXPECT_EQ(ContactDetector(kUnitSquare, {}, kTableParameters).fingerClearance({0, 0}, r),
              std::numeric_limits<double>::infinity());
}

TEST(ContactDetector, FingerClearanceFarFromALargeSceneIsTheExactMinimum) {
    // 400 scattered boxes of random sizes (more than the scenes measured exhaustively): in free
    // space the nearest-piece search must return exactly the minimum over every piece, bit for bit.
    std::mt19937_64 random(17);
    std::uniform_real_distribution<double> corner(-50.0, 50.0);
    std::uniform_real_distribution<double> side(0.01, 2.0);
    std::vector<Polygon> obstacles;
    for (int i = 0; i < 400; ++i) {
        const double x = corner(random);
        const double y = corner(random);
        obstacles.push_back(box(x, y, x + side(random), y + side(random)));
    }
    const ContactDetector detector(kUnitSquare, obstacles, kTableParameters);
    const double r = 0.1;
    std::uniform_real_distribution<double> point(-80.0, 80.0);
    for (int k = 0; k < 500; ++k) {
        const Vector2 p(point(random), point(random));
        double nearest = std::numeric_limits<double>::infinity();
        for (const Polygon& obstacle : obstacles) nearest = std::min(nearest, signedDistanceToConvex(p, obstacle));
        EXPECT_EQ(detector.fingerClearance(p, r), nearest - r) << "at " << p.transpose();
    }
}

TEST(ContactDetector, EmptyEnvironmentHasNoContacts) {
    const ContactDetector detector(kUnitSquare, {}, kTableParameters);
    EXPECT_TRUE(detector.contacts(Pose2(1, 2, 3)).empty());
    EXPECT_FALSE(detector.overlaps(Pose2(1, 2, 3)));
    EXPECT_EQ(detector.penetrationDepth(Pose2()), 0.0);
    EXPECT_EQ(detector.signedDistance(Pose2(), 0.25), 0.25);
}

TEST(ContactDetector, RejectsInvalidInput) {
    CMGP_EXPECT_THROW_WITH(ContactDetector({}, {kTable}), "no pieces");
    CMGP_EXPECT_THROW_WITH(ContactDetector(kUnitSquare, {kTable}, ContactDetectorParameters{0.0, 1e-3}), "contactBand");
    CMGP_EXPECT_THROW_WITH(ContactDetector(kUnitSquare, {kTable}, ContactDetectorParameters{1e-3, -1.0}),
                           "maxPenetration");
    Polygon clockwise = kTable;
    std::reverse(clockwise.begin(), clockwise.end());
    CMGP_EXPECT_THROW_WITH(ContactDetector(kUnitSquare, {kTable, clockwise}), "environment piece 1");
    CMGP_EXPECT_THROW_WITH(ContactDetector({box(0, 0, 1, 1), box(3, 0, 4, 1)}, {kTable}), "one connected region");
    // Moving keeps the detector usable.
    ContactDetector moved(kUnitSquare, {kTable}, kTableParameters);
    ContactDetector target = std::move(moved);
    EXPECT_EQ(target.contacts(Pose2(0, 0.5, 0)).size(), 2u);
    EXPECT_EQ(target.parameters().contactBand, kBand);
}

// ---- following a pair through a motion (followPair, pairSlip) ----

// The band of the plan checker's candidate pairs [m].
const ContactDetectorParameters kPairingParameters{1e-2, 1e-3};
// The unit square's object-frame bottom corners and bottom edge (edge 0 runs from corner 0 to 1).
const Vector2 kBottomLeft(-0.5, -0.5);
const Vector2 kBottomRight(0.5, -0.5);
constexpr int kBottomEdge = 0;

// The contact of `contacts` with this kind and object feature index; fails the test if absent.
Contact pairWith(const std::vector<Contact>& contacts, ContactFeature::Kind kind, int objectIndex) {
    for (const Contact& c : contacts) {
        if (c.feature.kind == kind && c.feature.objectIndex == objectIndex) return c;
    }
    ADD_FAILURE() << "no pair of object feature " << objectIndex << " in\n" << describe(contacts);
    return Contact{};
}

// The pose X rotated by angle about the world point p_W.
Pose2 rotatedAbout(const Pose2& X, const Vector2& p_W, double angle) {
    return Pose2(p_W, angle) * Pose2(-p_W, 0.0) * X;
}

TEST(ContactDetectorPairs, FollowingAtTheFirstPoseReproducesTheContact) {
    const ContactDetector detector(kUnitSquare, {kTable}, kPairingParameters);
    const Pose2 X1(0.0, 0.5 + 0.004, 0.0);
    for (const Contact& c : detector.contacts(X1)) {
        const Contact followed = detector.followPair(c.feature, X1);
        EXPECT_NEAR(followed.distance, c.distance, kTight);
        EXPECT_LE((followed.normal - c.normal).norm(), kTight);
        EXPECT_TRUE(followed.feature == c.feature);
    }
}

TEST(ContactDetectorPairs, ObjectVertexTranslatedAlongPlusXSlidesRight) {
    // The floor's normal is +y, so t = (n_y, -n_x) = +x: moving the block along +x is a right-slide.
    const ContactDetector detector(kUnitSquare, {kTable}, kPairingParameters);
    const Pose2 X1(0.0, 0.5, 0.0);
    const Pose2 X2(0.1, 0.503, 0.0);
    const Contact corner = pairWith(detector.contacts(X1), ContactFeature::Kind::kObjectVertex, 1);
    const Contact followed = detector.followPair(corner.feature, X2);
    EXPECT_NEAR(followed.distance, 0.003, kTight);
    EXPECT_LE((followed.point - Vector2(0.6, 0.0)).norm(), kTight);
    EXPECT_LE((followed.normal - kUp).norm(), kTight);
    EXPECT_NEAR(detector.pairSlip(corner.feature, X1, X2), 0.1, kTight);
    EXPECT_NEAR(detector.pairSlip(corner.feature, X2, X1), -0.1, kTight);
}

TEST(ContactDetectorPairs, RotationAboutTheContactVertexDoesNotSlip) {
    const ContactDetector detector(kUnitSquare, {kTable}, kPairingParameters);
    const Pose2 X1(0.0, 0.5, 0.0);
    const Vector2 pivot_W = X1.transformPoint(kBottomRight);
    const double angle = -0.2;  // clockwise: the left corner lifts
    const Pose2 X2 = rotatedAbout(X1, pivot_W, angle);
    const std::vector<Contact> contacts = detector.contacts(X1);
    const Contact pivot = pairWith(contacts, ContactFeature::Kind::kObjectVertex, 1);
    EXPECT_NEAR(detector.pairSlip(pivot.feature, X1, X2), 0.0, kTight);
    EXPECT_NEAR(detector.followPair(pivot.feature, X2).distance, 0.0, kTight);
    // The left corner, one side length from the pivot, rises by sin 0.2 and moves 1 - cos 0.2 along +x.
    const Contact lifted = pairWith(contacts, ContactFeature::Kind::kObjectVertex, 0);
    EXPECT_NEAR(detector.followPair(lifted.feature, X2).distance, std::sin(0.2), kTight);
    EXPECT_NEAR(detector.pairSlip(lifted.feature, X1, X2), 1.0 - std::cos(0.2), kTight);
}

TEST(ContactDetectorPairs, VertexPastTheEndOfTheSegmentMeasuresToTheEndpoint) {
    // The right corner starts exactly on the table's end (2, 0) and moves 3 cm beyond it.
    const ContactDetector detector(kUnitSquare, {kTable}, kPairingParameters);
    const Pose2 X1(1.5, 0.5, 0.0);
    const Contact corner = pairWith(detector.contacts(X1), ContactFeature::Kind::kObjectVertex, 1);
    const Vector2 tableEnd(2.0, 0.0);
    const double expected = std::hypot(0.03, 0.004);
    for (const double dy : {0.004, -0.004}) {  // above or below the edge's line: it has left the edge
        const Contact followed = detector.followPair(corner.feature, Pose2(1.53, 0.5 + dy, 0.0));
        EXPECT_NEAR(followed.distance, expected, kTight) << "dy = " << dy;
        EXPECT_LE((followed.point - tableEnd).norm(), kTight);
    }
}

TEST(ContactDetectorPairs, EnvironmentVertexOnObjectEdge) {
    // The table's corner (2, 0) under the block's bottom edge: normal = the edge's inward normal (+y).
    const ContactDetector detector(kUnitSquare, {kTable}, kPairingParameters);
    const Pose2 X1(1.8, 0.5, 0.0);
    const Contact corner = pairWith(detector.contacts(X1), ContactFeature::Kind::kEnvironmentVertex, kBottomEdge);
    const Pose2 X2(1.9, 0.502, 0.0);
    const Contact followed = detector.followPair(corner.feature, X2);
    EXPECT_NEAR(followed.distance, 0.002, kTight);
    EXPECT_LE((followed.point - Vector2(2.0, 0.002)).norm(), kTight);
    EXPECT_LE((followed.normal - kUp).norm(), kTight);
    // The block's material point over the corner moves along +x: a right-slide, as for a vertex.
    EXPECT_NEAR(detector.pairSlip(corner.feature, X1, X2), 0.1, kTight);
    // Rotating about the table corner keeps it at the same point of the edge: no slip, still touching.
    const Pose2 tilted = rotatedAbout(X1, Vector2(2.0, 0.0), 0.2);
    EXPECT_NEAR(detector.pairSlip(corner.feature, X1, tilted), 0.0, kTight);
    EXPECT_NEAR(detector.followPair(corner.feature, tilted).distance, 0.0, kTight);
}

TEST(ContactDetectorPairs, RejectsFeaturesOutOfRange) {
    const ContactDetector detector(kUnitSquare, {kTable}, kPairingParameters);
    const std::vector<Contact> contacts = detector.contacts(Pose2(0.0, 0.5, 0.0));
    ContactFeature feature = pairWith(contacts, ContactFeature::Kind::kObjectVertex, 1).feature;
    feature.environmentRing = 7;
    CMGP_EXPECT_THROW_WITH(detector.followPair(feature, Pose2()), "ring");
    feature.environmentRing = 0;
    feature.objectIndex = 4;
    CMGP_EXPECT_THROW_WITH(detector.pairSlip(feature, Pose2(), Pose2()), "object index");
}

// ---- the reference problems' start poses ----

ContactDetector detectorFor(const Problem& problem) {
    std::vector<Polygon> environment;
    for (const Obstacle& obstacle : problem.environment) environment.push_back(obstacle.polygon);
    return ContactDetector(problem.objectPieces, environment);
}

TEST(ContactDetectorProblems, StartPoseContacts) {
    // Start poses (problem files): 1 the 2 x 2 block on the table at (2, 1); 2 the blade on the
    // table top y = 2; 3 the box on the floor y = -1 between two blocks 0.11 away; 4 and 5 unit
    // blocks on floors; 6 the T in free space below the palm; 7 the planar pusher clear of walls.
    const std::vector<std::vector<Expected>> expected = {
        {{{1, 0}, kUp, 0.0}, {{3, 0}, kUp, 0.0}},
        {{{-1, 2}, kUp, 0.0}, {{1, 2}, kUp, 0.0}},
        {{{-0.89, -1}, kUp, 0.0}, {{-0.11, -1}, kUp, 0.0}},
        {{{4, 0}, kUp, 0.0}, {{5, 0}, kUp, 0.0}},
        {{{-3, 1}, kUp, 0.0}, {{-2, 1}, kUp, 0.0}},
        {},
        {},
    };
    const auto paths = test::referenceProblemPaths();
    ASSERT_EQ(paths.size(), expected.size());
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const Problem problem = loadProblem(paths[i]);
        const ContactDetector detector = detectorFor(problem);
        EXPECT_TRUE(contactsAre(detector.contacts(problem.start), expected[i], 1e-12)) << paths[i];
        EXPECT_EQ(detector.penetrationDepth(problem.start), 0.0) << paths[i];
    }
}

TEST(ContactDetectorProblems, InitialFingersClearTheEnvironment) {
    // Problem 6 starts with its fingers at (-0.5, 0.25) and (0.5, 0.25) (start pose = identity),
    // 1.25 below the palm's underside y = 1.5 and within its width, so the clearance is
    // 1.25 - 0.15 = 1.1.
    const Problem problem = loadProblem(test::problemPath("06_inhand_t_shape"));
    const ContactDetector detector = detectorFor(problem);
    ASSERT_EQ(problem.initialFingers.size(), 2u);
    for (const Vector2& p_O : problem.initialFingers) {
        const Vector2 p_W = problem.start.transformPoint(p_O);
        EXPECT_NEAR(detector.fingerClearance(p_W, problem.fingerRadius), 1.5 - p_W.y() - problem.fingerRadius, 1e-12);
    }
}

}  // namespace
}  // namespace cmgp
