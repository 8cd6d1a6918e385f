// PerimeterStateSpace: OMPL's sanity checks plus the seam tests that sanityChecks() misses
// (docs/ompl.md 4.4: a wrap written as fmod(x, L) + L returns exactly L for x = -1e-17).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>

#include "cmgp/spaces/PerimeterStateSpace.h"

namespace cmgp {
namespace {

constexpr double kPerimeter = 4.0;

class PerimeterStateSpaceTest : public ::testing::Test {
protected:
    void SetUp() override {
        space_ = std::make_shared<PerimeterStateSpace>(2, kPerimeter);
        space_->setup();
        a_ = space_->allocState();
        b_ = space_->allocState();
        c_ = space_->allocState();
    }
    void TearDown() override {
        space_->freeState(a_);
        space_->freeState(b_);
        space_->freeState(c_);
    }
    void set(ompl::base::State* s, std::optional<double> s0, std::optional<double> s1) const {
        s->as<PerimeterStateSpace::StateType>()->setCoordinate(0, s0);
        s->as<PerimeterStateSpace::StateType>()->setCoordinate(1, s1);
    }
    // The coordinate of an on-object finger.
    double value(const ompl::base::State* s, unsigned int i) const {
        return s->as<PerimeterStateSpace::StateType>()->coordinate(i).value();
    }
    bool offObject(const ompl::base::State* s, unsigned int i) const {
        return !s->as<PerimeterStateSpace::StateType>()->coordinate(i).has_value();
    }
    std::shared_ptr<PerimeterStateSpace> space_;
    ompl::base::State* a_{nullptr};
    ompl::base::State* b_{nullptr};
    ompl::base::State* c_{nullptr};
};

TEST_F(PerimeterStateSpaceTest, PassesOmplSanityChecks) { EXPECT_NO_THROW(space_->sanityChecks()); }

TEST_F(PerimeterStateSpaceTest, WrapStaysInHalfOpenRange) {
    EXPECT_EQ(space_->wrap(-1e-17), 0.0);
    EXPECT_LT(space_->wrap(kPerimeter - 1e-17), kPerimeter);
    EXPECT_EQ(space_->wrap(kPerimeter), 0.0);
    EXPECT_NEAR(space_->wrap(-0.5), kPerimeter - 0.5, 1e-15);
    EXPECT_NEAR(space_->wrap(9.25), 1.25, 1e-15);
}

TEST_F(PerimeterStateSpaceTest, EnforceBoundsWrapsJustBelowZero) {
    set(a_, -1e-17, kPerimeter + 0.5);
    space_->enforceBounds(a_);
    EXPECT_TRUE(space_->satisfiesBounds(a_));
    EXPECT_EQ(value(a_, 0), 0.0);
    EXPECT_NEAR(value(a_, 1), 0.5, 1e-15);
}

TEST_F(PerimeterStateSpaceTest, DistanceGoesAcrossTheSeam) {
    // 0.1 and L - 0.1 are 0.2 apart the short way round (not 3.8).
    set(a_, 0.1, 1.0);
    set(b_, kPerimeter - 0.1, 1.0);
    EXPECT_NEAR(space_->distance(a_, b_), 0.2, 1e-12);
    EXPECT_NEAR(space_->distance(b_, a_), 0.2, 1e-12);
}

TEST_F(PerimeterStateSpaceTest, InterpolationCrossesTheSeamAndMayAlias) {
    set(a_, 0.1, 1.0);
    set(b_, kPerimeter - 0.1, 3.0);
    space_->interpolate(a_, b_, 0.5, c_);
    EXPECT_NEAR(space_->arcDistance(value(c_, 0), 0.0), 0.0, 1e-12);  // the midpoint is on the seam
    EXPECT_NEAR(value(c_, 1), 2.0, 1e-12);
    space_->interpolate(a_, b_, 0.0, c_);
    EXPECT_TRUE(space_->equalStates(c_, a_));
    space_->interpolate(a_, b_, 1.0, c_);
    EXPECT_TRUE(space_->equalStates(c_, b_));
    // Output aliasing the input.
    space_->copyState(c_, a_);
    space_->interpolate(c_, b_, 0.25, c_);
    EXPECT_NEAR(space_->distance(a_, c_), 0.25 * space_->distance(a_, b_), 1e-12);
    EXPECT_TRUE(space_->satisfiesBounds(c_));
}

TEST_F(PerimeterStateSpaceTest, SerializationRoundTrip) {
    set(a_, 0.123456789012345, std::nullopt);
    std::vector<unsigned char> buffer(space_->getSerializationLength());
    space_->serialize(buffer.data(), a_);
    space_->deserialize(b_, buffer.data());
    EXPECT_EQ(value(b_, 0), value(a_, 0));
    EXPECT_TRUE(offObject(b_, 1));
}

TEST_F(PerimeterStateSpaceTest, OffObjectFingersAreHalfAPerimeterAway) {
    set(a_, 1.0, 2.0);
    set(b_, std::nullopt, 2.0);
    EXPECT_NEAR(space_->distance(a_, b_), kPerimeter / 2.0, 1e-12);
    EXPECT_TRUE(space_->satisfiesBounds(b_));
    EXPECT_FALSE(space_->equalStates(a_, b_));
    EXPECT_LE(space_->distance(a_, b_), space_->getMaximumExtent());
}

TEST(PerimeterStateSpace, NeverSamplesForbiddenArcs) {
    // Allowed: [0.5, 1.5] and [2.0, 4.0]; forbidden [0, 0.5), (1.5, 2.0).
    auto space = std::make_shared<PerimeterStateSpace>(
        3, kPerimeter, std::vector<std::pair<double, double>>{{0.5, 1.5}, {2.0, 4.0}});
    space->setup();
    EXPECT_NO_THROW(space->sanityChecks());
    auto sampler = space->allocDefaultStateSampler();
    ompl::base::State* s = space->allocState();
    ompl::base::State* near = space->allocState();
    for (unsigned int i = 0; i < 3; ++i) near->as<PerimeterStateSpace::StateType>()->setCoordinate(i, 1.4);
    const auto coordinate = [&](unsigned int i) {
        return s->as<PerimeterStateSpace::StateType>()->coordinate(i).value();
    };
    int inShortArc = 0;
    for (int k = 0; k < 20000; ++k) {
        sampler->sampleUniform(s);
        for (unsigned int i = 0; i < 3; ++i) {
            const double v = coordinate(i);
            ASSERT_TRUE(space->isAllowed(v)) << v;
            if (v <= 1.5) ++inShortArc;
        }
        sampler->sampleUniformNear(s, near, 0.5);
        for (unsigned int i = 0; i < 3; ++i) ASSERT_TRUE(space->isAllowed(coordinate(i)));
        sampler->sampleGaussian(s, near, 0.5);
        for (unsigned int i = 0; i < 3; ++i) ASSERT_TRUE(space->isAllowed(coordinate(i)));
    }
    // Uniform by length: the 1 m arc holds a third of the 3 m of allowed outline.
    EXPECT_NEAR(inShortArc / 60000.0, 1.0 / 3.0, 0.01);
    space->freeState(s);
    space->freeState(near);
}

TEST(PerimeterStateSpace, RejectsInvalidConstruction) {
    EXPECT_THROW(PerimeterStateSpace(0, kPerimeter), std::runtime_error);
    EXPECT_THROW(PerimeterStateSpace(1, -1.0), std::runtime_error);
    EXPECT_THROW(PerimeterStateSpace(1, kPerimeter, {{1.0, 0.5}}), std::runtime_error);
    EXPECT_THROW(PerimeterStateSpace(1, kPerimeter, {{0.0, 5.0}}), std::runtime_error);
}

}  // namespace
}  // namespace cmgp
