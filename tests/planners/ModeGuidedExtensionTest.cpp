// The extension step on problem 01 (a 2 x 2 block of 1 kg resting on a table at (2, 1), two
// fingers of at most 6 N, table friction 0.3): with both table contacts fixed nothing moves the
// block sideways, so the kinematic pre-check rules the mode out; with both sliding right (+x,
// v_t > 0 along t = (n_y, -n_x) for the table normal n = (0, 1)) a push can, and since the block
// rests on the table without fingers, CHANGE-MANIP-CONTACT places fingers and the integration
// pushes the block toward the target, ending at rest. A goal region stops the edge inside the
// integrator, and the engine is a pure function of its random numbers.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/ModeGuidedExtension.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr std::uint_fast32_t kSeed = 7;
const Pose2 kTarget(3.0, 1.0, 0.0);

class ModeGuidedExtensionTest : public ::testing::Test {
protected:
    ModeGuidedExtensionTest()
        : setup_(loadProblem(test::problemPath("01_move_and_pivot_block"))), start_(setup_.getStateSpace()) {
        setup_.setup();
        ManipulationStateSpace::setPose(start_.get(), setup_.model().problem().start);
        for (unsigned int i = 0; i < 2; ++i) {
            ManipulationStateSpace::setFinger(start_.get(), i, std::nullopt);
        }
    }

    ExtensionSource source(const ModeGuidedExtension& extension) const {
        const Pose2 pose = ManipulationStateSpace::pose(start_.get());
        return extension.source(start_.get(), setup_.model().contacts(pose));
    }

    // Both table contacts in `state`.
    static ContactMode uniform(ContactState state) { return ContactMode(std::vector<ContactState>(2, state)); }

    // The first relocated edge toward kTarget under "both sliding right", drawn with kSeed.
    std::optional<ExtensionEdge> firstPush(ModeGuidedExtension& extension, FingerCoordinates* fingers = nullptr) {
        const ExtensionSource from = source(extension);
        const ContactMode mode = uniform(ContactState::kRightSlide);
        const std::vector<Twist2> directions = extension.progressDirections(from, mode, kTarget);
        ompl::RNG rng(kSeed);
        std::optional<ExtensionEdge> taken;
        extension.extendRelocated(
            from, mode, kTarget, directions, false, rng,
            [&](const ExtensionEdge& edge) {
                taken = edge;
                if (fingers != nullptr) {
                    *fingers = setup_.manipulationSpace()->fingers(edge.fingers);
                }
                return true;
            },
            [] { return false; });
        return taken;
    }

    ManipulationSetup setup_;
    ompl::base::ScopedState<> start_;
};

TEST_F(ModeGuidedExtensionTest, KinematicPreCheckRulesOutFixedContactsForASidewaysTarget) {
    ModeGuidedExtension extension(setup_.getSpaceInformation().get());
    const ExtensionSource from = source(extension);
    ASSERT_EQ(from.environment_O.size(), 2u);
    EXPECT_TRUE(extension.progressDirections(from, uniform(ContactState::kFixed), kTarget).empty());
    EXPECT_FALSE(extension.progressDirections(from, uniform(ContactState::kRightSlide), kTarget).empty());
    EXPECT_TRUE(extension.progressDirections(from, uniform(ContactState::kLeftSlide), kTarget).empty());
}

TEST_F(ModeGuidedExtensionTest, HeldExtensionWithoutFingersDoesNotMove) {
    ModeGuidedExtension extension(setup_.getSpaceInformation().get());
    const IntegrationResult held =
        extension.extendHeld(source(extension), uniform(ContactState::kRightSlide), kTarget, [] { return false; });
    EXPECT_EQ(held.steps(), 0u);
    EXPECT_EQ(extension.statistics().integrations.load(), 0u);
}

TEST_F(ModeGuidedExtensionTest, RelocationPushesTheBlockTowardTheTargetAndEndsAtRest) {
    ModeGuidedExtension extension(setup_.getSpaceInformation().get());
    const std::optional<ExtensionEdge> edge = firstPush(extension);
    ASSERT_TRUE(edge.has_value());
    EXPECT_TRUE(edge->relocated);
    ASSERT_GT(edge->motion.steps(), 0u);
    const Pose2 end = edge->motion.path.back().pose;
    EXPECT_GT(end.x(), 2.0);
    EXPECT_LE(end.x(), kTarget.x() + 1e-9);
    EXPECT_NEAR(end.y(), 1.0, 1e-3);
    // At rest where it ends: the fingers of the edge and the table hold it (plan rule 4).
    const FingerContacts fingers_O = setup_.manipulationSpace()->fingerContacts(edge->fingers);
    EXPECT_FALSE(placedContacts(fingers_O).empty());
    ManipulationData data = setup_.model().createData();
    EXPECT_TRUE(setup_.model().integrator().restState(data, end, fingers_O).has_value());
    EXPECT_GE(extension.statistics().relocations.load(), 1u);
    EXPECT_GE(extension.statistics().integrationSteps.load(), edge->motion.steps());
}

TEST_F(ModeGuidedExtensionTest, GoalRegionEndsTheEdgeInsideTheIntegrator) {
    constexpr double kGoalX = 2.3;
    ModeGuidedExtension extension(setup_.getSpaceInformation().get());
    extension.setGoal([&](const Pose2& X_WO) { return X_WO.x() >= kGoalX; });
    const std::optional<ExtensionEdge> edge = firstPush(extension);
    ASSERT_TRUE(edge.has_value());
    EXPECT_EQ(edge->motion.stop, IntegrationStop::kEnteredGoal);
    const Pose2 end = edge->motion.path.back().pose;
    EXPECT_GE(end.x(), kGoalX);
    // The step before the last one was still outside the goal.
    ASSERT_GE(edge->motion.path.size(), 2u);
    EXPECT_LT(edge->motion.path[edge->motion.path.size() - 2].pose.x(), kGoalX);
}

TEST_F(ModeGuidedExtensionTest, SameRandomNumbersGiveTheSameEdge) {
    ModeGuidedExtension first(setup_.getSpaceInformation().get());
    ModeGuidedExtension second(setup_.getSpaceInformation().get());
    FingerCoordinates fingersFirst;
    FingerCoordinates fingersSecond;
    const std::optional<ExtensionEdge> a = firstPush(first, &fingersFirst);
    const std::optional<ExtensionEdge> b = firstPush(second, &fingersSecond);
    ASSERT_TRUE(a.has_value() && b.has_value());
    EXPECT_EQ(fingersFirst, fingersSecond);
    ASSERT_EQ(a->motion.steps(), b->motion.steps());
    const Pose2 endA = a->motion.path.back().pose;
    const Pose2 endB = b->motion.path.back().pose;
    EXPECT_EQ(endA.x(), endB.x());
    EXPECT_EQ(endA.y(), endB.y());
    EXPECT_EQ(endA.theta, endB.theta);
}

// Grasp choice: the first of the candidates drawn with the same random numbers is the grasp the
// engine offers without a choice, so the chosen one ends at most as far from the target.
TEST_F(ModeGuidedExtensionTest, GraspChoiceEndsNoFartherFromTheTargetThanTheFirstGrasp) {
    constexpr unsigned int kCandidates = 4;
    const double l = setup_.model().mechanics().characteristicLength;
    ModeGuidedExtension first(setup_.getSpaceInformation().get());
    ModeGuidedExtension choosing(setup_.getSpaceInformation().get());
    choosing.settings().graspCandidates = kCandidates;
    const std::optional<ExtensionEdge> a = firstPush(first);
    const std::optional<ExtensionEdge> b = firstPush(choosing);
    ASSERT_TRUE(a.has_value() && b.has_value());
    EXPECT_LE(weightedDistance(b->motion.path.back().pose, kTarget, l),
              weightedDistance(a->motion.path.back().pose, kTarget, l));
    EXPECT_GE(choosing.statistics().integrations.load(), first.statistics().integrations.load());
}

}  // namespace
}  // namespace cmgp
