#include "cmgp/mechanics/StabilityMargin.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr double kWeight = 10.0;  // m g [N] of the reference problems

Contact makeContact(double px, double py, double nx, double ny) {
    Contact c;
    c.point = Vector2(px, py);
    c.normal = Vector2(nx, ny).normalized();
    return c;
}

Wrench2 gravityAtOrigin(double weight) { return Wrench2(0.0, -weight, 0.0); }

/// Independent oracle: the distance from the origin to the boundary of the zonotope from its
/// convex hull, found by brute force over the 2^k vertices F_G + sum_{i in S} g_i (every plane
/// through three vertices with all vertices on one side is a facet plane); 0 if the origin is not
/// strictly inside.
double hullMarginOracle(const std::vector<Wrench2>& generators, const Wrench2& F_G) {
    const std::size_t k = generators.size();
    std::vector<Vector3> vertices;
    for (std::size_t subset = 0; subset < (std::size_t{1} << k); ++subset) {
        Vector3 q = F_G;
        for (std::size_t i = 0; i < k; ++i) {
            if (subset & (std::size_t{1} << i)) q += generators[i];
        }
        vertices.push_back(q);
    }
    double scale = F_G.norm();
    for (const Wrench2& g : generators) scale += g.norm();
    const double planeTolerance = 1e-9 * scale;
    double margin = std::numeric_limits<double>::infinity();
    bool foundFacet = false;
    for (std::size_t a = 0; a < vertices.size(); ++a) {
        for (std::size_t b = a + 1; b < vertices.size(); ++b) {
            for (std::size_t c = b + 1; c < vertices.size(); ++c) {
                Vector3 normal = (vertices[b] - vertices[a]).cross(vertices[c] - vertices[a]);
                if (normal.norm() <= 1e-9 * scale * scale) continue;
                normal.normalize();
                double low = 0.0, high = 0.0;
                for (const Vector3& q : vertices) {
                    const double s = normal.dot(q - vertices[a]);
                    low = std::min(low, s);
                    high = std::max(high, s);
                }
                if (high > planeTolerance && low < -planeTolerance) continue;
                // Orient the normal outwards (all vertices on its negative side).
                if (high > planeTolerance) normal = -normal;
                foundFacet = true;
                margin = std::min(margin, normal.dot(vertices[a]));
            }
        }
    }
    if (!foundFacet || margin <= kStabilityMarginBalanceTolerance) return 0.0;
    return margin;
}

double oracleFor(const StabilityMarginInput& input) {
    const Wrench2 F_G(input.externalWrench_O.x(), input.externalWrench_O.y(),
                      input.externalWrench_O.z() / input.characteristicLength);
    return hullMarginOracle(stabilityMarginGenerators(input), F_G);
}

/// A bar pinched by two fingers at (-a, 0) and (a, 0) with inward normals, no environment.
StabilityMarginInput symmetricGrasp(double a, double mu, double maxForce, double weight) {
    StabilityMarginInput input;
    input.fingers_O = {makeContact(-a, 0.0, 1.0, 0.0), makeContact(a, 0.0, -1.0, 0.0)};
    input.muManipulator = mu;
    input.maxForce = maxForce;
    input.externalWrench_O = gravityAtOrigin(weight);
    input.characteristicLength = a;
    return input;
}

/// Closed form of the symmetric grasp (derivation in SymmetricTwoFingerGraspMatchesClosedForm).
double symmetricGraspMargin(double mu, double maxForce, double weight) {
    const double k = maxForce / std::sqrt(1.0 + 2.0 * mu * mu);
    return std::max(0.0, (2.0 * k * mu - weight) / std::sqrt(2.0));
}

StabilityMarginInput mirrored(const StabilityMarginInput& input) {
    auto mirror = [](const Contact& c) { return makeContact(-c.point.x(), c.point.y(), -c.normal.x(), c.normal.y()); };
    StabilityMarginInput out = input;
    out.environment_O.clear();
    out.fingers_O.clear();
    for (const Contact& c : input.environment_O) out.environment_O.push_back(mirror(c));
    for (const Contact& c : input.fingers_O) out.fingers_O.push_back(mirror(c));
    std::vector<ContactState> states = input.environmentMode.states();
    for (ContactState& s : states) {
        if (s == ContactState::kRightSlide) {
            s = ContactState::kLeftSlide;
        } else if (s == ContactState::kLeftSlide) {
            s = ContactState::kRightSlide;
        }
    }
    out.environmentMode = ContactMode(states);
    out.externalWrench_O = Wrench2(-input.externalWrench_O.x(), input.externalWrench_O.y(), -input.externalWrench_O.z());
    return out;
}

/// The 2 x 2 block of problem 1 resting on the table: floor contacts at its bottom corners.
StabilityMarginInput blockOnFloor() {
    StabilityMarginInput input;
    input.environment_O = {makeContact(-1, -1, 0, 1), makeContact(1, -1, 0, 1)};
    input.environmentMode = ContactMode::fromString("ff");
    input.muEnvironment = 0.3;
    input.maxForce = 100.0;
    input.externalWrench_O = gravityAtOrigin(kWeight);
    return input;
}

TEST(StabilityMargin, GeneratorsAreWrenchesTheContactsApply) {
    // Floor contact at (0, -1), n = (0, 1), t = (1, 0), mu = 0.5, L = 1: fixed gives the edges
    // (0.5, 1) and (-0.5, 1) with torques p x f = 0.5 and -0.5, each normalised to F_max = 2, i.e.
    // 2 (0.5, 1, 0.5) / sqrt(1.5). Right-slide (material point moving +x) gets only the edge with
    // friction along -x; left-slide the one along +x. A finger on top, n = (0, -1), pushes down.
    StabilityMarginInput input;
    input.environment_O = {makeContact(0, -1, 0, 1), makeContact(0, -1, 0, 1), makeContact(0, -1, 0, 1),
                           makeContact(0, -1, 0, 1)};
    input.environmentMode = ContactMode::fromString("frls");
    input.fingers_O = {makeContact(0, 1, 0, -1)};
    input.muEnvironment = 0.5;
    input.muManipulator = 0.5;
    input.maxForce = 2.0;
    const std::vector<Wrench2> g = stabilityMarginGenerators(input);
    ASSERT_EQ(g.size(), 6u);
    const double s = 2.0 / std::sqrt(1.5);
    EXPECT_TRUE(test::matricesNear(g[0], s * Vector3(0.5, 1, 0.5), 1e-14));
    EXPECT_TRUE(test::matricesNear(g[1], s * Vector3(-0.5, 1, -0.5), 1e-14));
    EXPECT_TRUE(test::matricesNear(g[2], s * Vector3(-0.5, 1, -0.5), 1e-14));  // r: friction along -t
    EXPECT_TRUE(test::matricesNear(g[3], s * Vector3(0.5, 1, 0.5), 1e-14));    // l: friction along +t
    // Finger at (0, 1), n = (0, -1), t = (-1, 0): n + mu t = (-0.5, -1), torque 0 - 1 * (-0.5) = 0.5.
    EXPECT_TRUE(test::matricesNear(g[4], s * Vector3(-0.5, -1, 0.5), 1e-14));
    EXPECT_TRUE(test::matricesNear(g[5], s * Vector3(0.5, -1, -0.5), 1e-14));
    for (const Wrench2& w : g) EXPECT_NEAR(w.norm(), 2.0, 1e-14);
}

TEST(StabilityMargin, GeneratorTorquesAreScaledByCharacteristicLength) {
    // Same floor edge at (0, -1) with L = 0.5: scaled wrench (0.5, 1, 0.5 / 0.5) before normalising.
    StabilityMarginInput input;
    input.environment_O = {makeContact(0, -1, 0, 1)};
    input.environmentMode = ContactMode::fromString("r");
    input.muEnvironment = 0.5;
    input.characteristicLength = 0.5;
    const std::vector<Wrench2> g = stabilityMarginGenerators(input);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_TRUE(test::matricesNear(g[0], Vector3(-0.5, 1, -1) / 1.5, 1e-14));
}

TEST(StabilityMargin, SingleSupportCannotBalance) {
    // One contact: all its wrenches (f; p x f) lie in a plane (linear in f), so the generators span 2
    // dimensions and nothing resists a torque disturbance: margin 0.
    StabilityMarginInput input;
    input.environment_O = {makeContact(0, -1, 0, 1)};
    input.environmentMode = ContactMode::fromString("f");
    input.muEnvironment = 0.3;
    input.maxForce = 100.0;
    input.externalWrench_O = gravityAtOrigin(kWeight);
    EXPECT_EQ(geometricStabilityMargin(input), 0.0);
}

TEST(StabilityMargin, SupportsOnOneSideOfTheWeightCannotBalance) {
    // Floor contacts at x = 0.5 and x = 1 (y = -0.5) under a weight at the origin, mu = 0.3: any
    // support force has torque x f_y + 0.5 f_x >= (x - 0.15) f_y > 0 while gravity has none, so the
    // net torque cannot vanish: the origin is outside P and the margin is 0 (the span is 3-D).
    StabilityMarginInput input;
    input.environment_O = {makeContact(0.5, -0.5, 0, 1), makeContact(1.0, -0.5, 0, 1)};
    input.environmentMode = ContactMode::fromString("ff");
    input.muEnvironment = 0.3;
    input.maxForce = 100.0;
    input.externalWrench_O = gravityAtOrigin(kWeight);
    EXPECT_EQ(geometricStabilityMargin(input), 0.0);
    EXPECT_EQ(oracleFor(input), 0.0);
}

TEST(StabilityMargin, SymmetricTwoFingerGraspMatchesClosedForm) {
    // Fingers at (-a, 0), n = (1, 0) and (a, 0), n = (-1, 0), L = a, weight W at the origin. Scaled
    // generators, k = F / sqrt(1 + 2 mu^2): g1 = k(1, -mu, mu), g2 = k(1, mu, -mu), g3 = k(-1, mu, mu),
    // g4 = k(-1, -mu, -mu); they sum to 0, so h(u) = u.F_G + 1/2 sum |u.g_i|. The six pair normals
    // are (0, 1, 1), (0, -1, 1), (mu, +-1, 0), (mu, 0, +-1) (unnormalised), with support values
    // 2 k mu / sqrt(2) -+ W / sqrt(2), (2 k mu -+ W) / sqrt(1 + mu^2) and 2 k mu / sqrt(1 + mu^2).
    // For mu < 1 the smallest is (2 k mu - W) / sqrt(2): with mu = 0.8, F = 100, W = 10 that is
    // (2 * 0.8 * 100 / sqrt(2.28) - 10) / sqrt(2) = 67.8558 N.
    const StabilityMarginInput input = symmetricGrasp(0.5, 0.8, 100.0, kWeight);
    const double expected = symmetricGraspMargin(0.8, 100.0, kWeight);
    EXPECT_NEAR(expected, 67.8558, 1e-4);
    EXPECT_NEAR(geometricStabilityMargin(input), expected, 1e-10);
    EXPECT_NEAR(oracleFor(input), expected, 1e-9);
}

TEST(StabilityMargin, WeakFingersCannotLift) {
    // Same grasp with F = 6: 2 k mu = 2 * 0.8 * 6 / sqrt(2.28) = 6.36 N < 10 N, so the origin is
    // outside P (the problem-1 situation: the fingers cannot lift the block): margin 0.
    EXPECT_EQ(geometricStabilityMargin(symmetricGrasp(0.5, 0.8, 6.0, kWeight)), 0.0);
}

TEST(StabilityMargin, MarginGrowsWithMaxForceAndShrinksWithWeight) {
    double previous = 0.0;
    for (double force : {10.0, 20.0, 50.0, 100.0, 200.0}) {
        const double margin = geometricStabilityMargin(symmetricGrasp(0.5, 0.8, force, kWeight));
        EXPECT_NEAR(margin, symmetricGraspMargin(0.8, force, kWeight), 1e-10) << "F_max = " << force;
        EXPECT_GT(margin, previous) << "F_max = " << force;
        previous = margin;
    }
    previous = std::numeric_limits<double>::infinity();
    for (double weight : {0.0, 5.0, 10.0, 40.0, 80.0}) {
        const double margin = geometricStabilityMargin(symmetricGrasp(0.5, 0.8, 100.0, weight));
        EXPECT_NEAR(margin, symmetricGraspMargin(0.8, 100.0, weight), 1e-10) << "W = " << weight;
        EXPECT_LT(margin, previous) << "W = " << weight;
        previous = margin;
    }
    // Beyond 2 k mu = 105.96 N of weight the grasp fails.
    EXPECT_EQ(geometricStabilityMargin(symmetricGrasp(0.5, 0.8, 100.0, 110.0)), 0.0);
}

TEST(StabilityMargin, MirroredInputGivesTheSameMargin) {
    // Mirroring x -> -x maps every generator (f_x, f_y, tau) to (-f_x, f_y, -tau) (the cone edges
    // swap, r <-> l), a linear isometry of the scaled wrench space: the margin is unchanged.
    StabilityMarginInput symmetric = symmetricGrasp(0.5, 0.8, 100.0, kWeight);
    EXPECT_NEAR(geometricStabilityMargin(mirrored(symmetric)), geometricStabilityMargin(symmetric), 1e-10);

    StabilityMarginInput asymmetric;
    asymmetric.environment_O = {makeContact(-0.4, -0.5, 0, 1), makeContact(0.3, -0.5, 0, 1),
                                makeContact(-0.5, 0.2, 1, 0)};
    asymmetric.environmentMode = ContactMode::fromString("frl");
    asymmetric.fingers_O = {makeContact(0.5, 0.1, -1, 0), makeContact(0.1, 0.5, 0.2, -1)};
    asymmetric.muEnvironment = 0.3;
    asymmetric.muManipulator = 0.8;
    asymmetric.maxForce = 20.0;
    asymmetric.externalWrench_O = Wrench2(1.0, -kWeight, 0.7);
    asymmetric.characteristicLength = 0.5;
    const double margin = geometricStabilityMargin(asymmetric);
    EXPECT_GT(margin, 0.0);
    EXPECT_NEAR(geometricStabilityMargin(mirrored(asymmetric)), margin, 1e-10);
}

TEST(StabilityMargin, BlockRestingOnFloorIsStable) {
    // The 2 x 2 block on the table (corners (-1, -1), (1, -1), both fixed, mu = 0.3, F = 100 N,
    // W = 10 N at the centre). The generators (f_x, f_y, tau) ~ (+-0.3, 1, -1 +-0.3) and
    // (+-0.3, 1, 1 +-0.3) all lie in the wedge |f_x| <= mu f_y, whose faces f_x = +-mu f_y are facet
    // planes through the vertex F_G = (0, -W, 0) of P. The distance from the origin to them,
    // mu W / sqrt(1 + mu^2) = 3 / sqrt(1.09) = 2.8735 N, is the margin: the smallest horizontal
    // disturbance that makes the block slide (the torque and lifting facets are farther for this F).
    const StabilityMarginInput input = blockOnFloor();
    const double expected = 0.3 * kWeight / std::sqrt(1.0 + 0.3 * 0.3);
    EXPECT_NEAR(geometricStabilityMargin(input), expected, 1e-10);
    EXPECT_NEAR(oracleFor(input), expected, 1e-9);
    // The friction facets pass through F_G, so once the supports are strong enough the margin does
    // not depend on F_max: doubling it leaves the margin unchanged.
    StabilityMarginInput stronger = input;
    stronger.maxForce *= 2.0;
    EXPECT_NEAR(geometricStabilityMargin(stronger), expected, 1e-10);
}

TEST(StabilityMargin, SlidingBlockWithoutPusherCannotBalance) {
    // Both floor contacts right-sliding: friction only along -x, nothing pushes along +x, and the
    // external wrench has no x force: the net f_x cannot vanish with a supporting normal force.
    StabilityMarginInput input = blockOnFloor();
    input.environmentMode = ContactMode::fromString("rr");
    EXPECT_EQ(geometricStabilityMargin(input), 0.0);
}

TEST(StabilityMargin, AllSeparateWithGravityIsZero) {
    // No generators at all: P is the single point F_G != 0.
    StabilityMarginInput input = blockOnFloor();
    input.environmentMode = ContactMode::fromString("ss");
    EXPECT_TRUE(stabilityMarginGenerators(input).empty());
    EXPECT_EQ(geometricStabilityMargin(input), 0.0);
}

TEST(StabilityMargin, FewerThanThreeSpanningDimensionsIsZero) {
    // Frictionless floor contacts: every generator (0, 1, tau) has f_x = 0, so the generators span
    // the (f_y, tau) plane only, even though the weight lies between them.
    StabilityMarginInput input = blockOnFloor();
    input.muEnvironment = 0.0;
    EXPECT_EQ(geometricStabilityMargin(input), 0.0);
    // Two frictionless fingers pinching along one line: generators +-(1, 0, 0), rank 1.
    EXPECT_EQ(geometricStabilityMargin(symmetricGrasp(0.5, 0.0, 100.0, 0.0)), 0.0);
}

TEST(StabilityMargin, ThreeFrictionlessSlidersGiveParallelepipedMargin) {
    // Three generators: P = F_G + {sum b_i g_i, b in [0, 1]^3}. With F_G = -sum beta_i g_i the
    // support values on the facets parallel to g_j, g_k are beta_i |g_i . u_jk| and
    // (1 - beta_i) |g_i . u_jk|. Frictionless sliders: (0, -1), n = (0, 1) gives g1 = 10 (0, 1, 0);
    // (-1, 0), n = (1, 0) gives g2 = 10 (1, 0, 0); (1, -1), n = (0, 1) gives g3 = 10 (0, 1, 1)/sqrt 2.
    // beta = (0.25, 0.5, 0.5): |g1 . u_23| = 10 / sqrt 2, |g2 . u_13| = 10, |g3 . u_12| = 10 / sqrt 2,
    // so the margin is min(0.25 * 7.071, 0.5 * 10, 0.5 * 7.071) = 2.5 / sqrt 2 = 1.7678 N.
    StabilityMarginInput input;
    input.environment_O = {makeContact(0, -1, 0, 1), makeContact(-1, 0, 1, 0), makeContact(1, -1, 0, 1)};
    input.environmentMode = ContactMode::fromString("rlr");
    input.maxForce = 10.0;
    const std::vector<Wrench2> g = stabilityMarginGenerators(input);
    ASSERT_EQ(g.size(), 3u);
    input.externalWrench_O = -(0.25 * g[0] + 0.5 * g[1] + 0.5 * g[2]);
    EXPECT_NEAR(geometricStabilityMargin(input), 2.5 / std::sqrt(2.0), 1e-12);
}

TEST(StabilityMargin, ScalingGeometryWithCharacteristicLengthKeepsMargin) {
    // Lengths and L times s, torques times s: every scaled wrench is unchanged.
    StabilityMarginInput input = blockOnFloor();
    input.externalWrench_O = Wrench2(0.5, -kWeight, 0.8);
    StabilityMarginInput scaled = input;
    constexpr double kScale = 0.15;
    for (Contact& c : scaled.environment_O) c.point *= kScale;
    scaled.characteristicLength *= kScale;
    scaled.externalWrench_O.z() *= kScale;
    const double margin = geometricStabilityMargin(input);
    EXPECT_GT(margin, 0.0);
    EXPECT_NEAR(geometricStabilityMargin(scaled), margin, 1e-10);
}

TEST(StabilityMargin, MatchesHullOracleOnRandomInstances) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::uniform_int_distribution<int> state(0, 3);
    std::uniform_int_distribution<int> environmentCount(0, 1);  // <= 6 generators for the oracle
    std::uniform_int_distribution<int> fingerCount(1, 2);
    const ContactState states[] = {ContactState::kFixed, ContactState::kSeparate, ContactState::kRightSlide,
                                   ContactState::kLeftSlide};
    int positive = 0;
    for (int instance = 0; instance < 60; ++instance) {
        StabilityMarginInput input;
        std::vector<ContactState> mode;
        auto randomContact = [&]() {
            const double phi = angle(rng);
            return makeContact(coordinate(rng), coordinate(rng), std::cos(phi), std::sin(phi));
        };
        for (int i = environmentCount(rng); i > 0; --i) {
            input.environment_O.push_back(randomContact());
            mode.push_back(states[state(rng)]);
        }
        input.environmentMode = ContactMode(mode);
        for (int i = fingerCount(rng); i > 0; --i) input.fingers_O.push_back(randomContact());
        input.muEnvironment = 0.3;
        input.muManipulator = 0.8;
        input.maxForce = 30.0;
        input.externalWrench_O = Wrench2(coordinate(rng), -kWeight, coordinate(rng));
        input.characteristicLength = 0.5;
        const double margin = geometricStabilityMargin(input);
        EXPECT_NEAR(margin, oracleFor(input), 1e-8) << "instance " << instance;
        if (margin > 0.0) ++positive;
    }
    EXPECT_GT(positive, 5);  // the oracle comparison must cover stable instances too
}

TEST(StabilityMargin, RejectsInvalidInput) {
    StabilityMarginInput input = blockOnFloor();
    input.environmentMode = ContactMode::fromString("f");
    CMGP_EXPECT_THROW_WITH(geometricStabilityMargin(input), "1 states for 2 environment contacts");
    input = blockOnFloor();
    input.muEnvironment = -0.1;
    CMGP_EXPECT_THROW_WITH(geometricStabilityMargin(input), "muEnvironment");
    input = blockOnFloor();
    input.muManipulator = std::nan("");
    CMGP_EXPECT_THROW_WITH(geometricStabilityMargin(input), "muManipulator");
    input = blockOnFloor();
    input.maxForce = 0.0;
    CMGP_EXPECT_THROW_WITH(geometricStabilityMargin(input), "maxForce");
    input = blockOnFloor();
    input.characteristicLength = -1.0;
    CMGP_EXPECT_THROW_WITH(geometricStabilityMargin(input), "characteristicLength");
    input = blockOnFloor();
    input.externalWrench_O.x() = std::numeric_limits<double>::infinity();
    CMGP_EXPECT_THROW_WITH(geometricStabilityMargin(input), "external wrench");
    input = blockOnFloor();
    Contact zeroNormal;
    zeroNormal.normal = Vector2::Zero();
    input.fingers_O = {zeroNormal};
    CMGP_EXPECT_THROW_WITH(stabilityMarginGenerators(input), "finger contact 0 has a zero normal");
}

}  // namespace
}  // namespace cmgp
