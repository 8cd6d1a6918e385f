// planQuality() on a hand-made plan (a push right, a relocation, a pivot), and the planner block's
// "simplification" report through the writer and the reader.

#include <gtest/gtest.h>

#include "cmgp/common/Exception.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/PlanWriter.h"

namespace cmgp {
namespace {

PlanStep step(const Pose2& pose, PlanEvent event, std::vector<ContactState> modes) {
    PlanStep s;
    s.pose = pose;
    s.event = event;
    for (std::size_t i = 0; i < modes.size(); ++i) {
        PlanContact contact;
        contact.point = Vector2(static_cast<double>(i), 0.0);
        contact.mode = modes[i];
        s.envContacts.push_back(contact);
    }
    return s;
}

// start, two sliding pushes of 0.1 m, a relocation, a pivot of 0.2 rad about the right corner
// (the left contact separates), another pivot step, a push with a far contact labelled separate.
Plan handMadePlan() {
    using S = ContactState;
    Plan plan;
    plan.problemName = "hand_made";
    plan.steps = {
        step(Pose2(0.0, 0.0, 0.0), PlanEvent::kStart, {S::kRightSlide, S::kRightSlide}),
        step(Pose2(0.1, 0.0, 0.0), PlanEvent::kMove, {S::kRightSlide, S::kRightSlide}),
        step(Pose2(0.2, 0.0, 0.0), PlanEvent::kMove, {S::kFixed, S::kFixed}),
        step(Pose2(0.2, 0.0, 0.0), PlanEvent::kRelocate, {S::kSeparate, S::kFixed}),
        step(Pose2(0.2, 0.1, -0.2), PlanEvent::kMove, {S::kSeparate, S::kFixed}),
        step(Pose2(0.2, 0.2, -0.4), PlanEvent::kMove, {S::kFixed}),
        step(Pose2(0.2, 0.2, -0.4), PlanEvent::kMove, {S::kFixed, S::kSeparate}),
    };
    return plan;
}

TEST(PlanQuality, CountsRelocationsModeSwitchesAndLength) {
    const PlanQuality quality = planQuality(handMadePlan());
    EXPECT_EQ(quality.relocations, 1u);
    // move -> move pairs: (1, 2) r r -> f f switches; (4, 5) f -> f; (5, 6) f -> f (a separating
    // contact is not a mode of the motion): one switch.
    EXPECT_EQ(quality.modeSwitches, 1u);
    EXPECT_NEAR(quality.length, 0.1 + 0.1 + 0.0 + (0.1 + 0.2) + (0.1 + 0.2) + 0.0, 1e-12);
}

TEST(PlanQuality, SimplificationReportRoundTripsThroughTheFile) {
    Plan plan = handMadePlan();
    plan.planner.name = "ContactModeRRT";
    PlanSimplification simplification;
    simplification.timeSeconds = 0.25;
    simplification.before = {6, 12, 7.5};
    simplification.after = {1, 3, 4.0};
    plan.planner.simplification = simplification;
    const Plan read = parsePlan(planToJson(plan), "plan.json");
    ASSERT_TRUE(read.planner.simplification.has_value());
    EXPECT_DOUBLE_EQ(read.planner.simplification->timeSeconds, 0.25);
    EXPECT_EQ(read.planner.simplification->before.relocations, 6u);
    EXPECT_EQ(read.planner.simplification->before.modeSwitches, 12u);
    EXPECT_DOUBLE_EQ(read.planner.simplification->before.length, 7.5);
    EXPECT_EQ(read.planner.simplification->after.relocations, 1u);
    EXPECT_EQ(read.planner.simplification->after.modeSwitches, 3u);
    EXPECT_DOUBLE_EQ(read.planner.simplification->after.length, 4.0);
}

TEST(PlanQuality, ABadSimplificationReportNamesTheField) {
    Plan plan = handMadePlan();
    plan.planner.simplification = PlanSimplification{};
    std::string json = planToJson(plan);
    const std::string key = "\"relocations\":0";
    const std::size_t at = json.find(key);
    ASSERT_NE(at, std::string::npos);
    json.replace(at, key.size(), "\"relocations\":-1");
    try {
        parsePlan(json, "plan.json");
        FAIL() << "a negative relocation count was accepted";
    } catch (const Exception& error) {
        EXPECT_NE(std::string(error.what()).find("planner.simplification.before.relocations"), std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace cmgp
