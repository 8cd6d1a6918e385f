#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cmgp/common/PlanTolerances.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/math/Pose2.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using Fingers = std::vector<std::optional<Vector2>>;


PlanStep makeStep(const Pose2& pose, const Fingers& fingers, PlanEvent event = PlanEvent::kMove) {
    PlanStep step;
    step.pose = pose;
    step.fingers = fingers;
    step.event = event;
    return step;
}

Plan makePlan(const Problem& problem, std::vector<PlanStep> steps, bool solved = false) {
    Plan plan;
    plan.problemName = problem.name;
    plan.solved = solved;
    plan.planner.name = "hand-made";
    plan.steps = std::move(steps);
    return plan;
}

/// Every violation, one per line, for failure messages.
std::string describe(const PlanCheckReport& report) {
    std::string text;
    for (const PlanViolation& violation : report.violations) text += formatViolation(violation) + "\n";
    return text.empty() ? "(no violations)\n" : text;
}

bool reported(const PlanCheckReport& report, std::size_t step, const std::string& rule) {
    for (const PlanViolation& violation : report.violations) {
        if (violation.step == step && violation.rule == rule) return true;
    }
    return false;
}

const Problem& blockProblem() {
    static const Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    return problem;
}

/// Problem 01: the 2 x 2 block on the table (top at y = 0) pushed along +x in `steps` steps of `dx`
/// by finger 0 at the middle of its left face; finger 1 is off the object.
Plan pushPlan(int steps, double dx = 0.05) {
    const Problem& problem = blockProblem();
    const Fingers fingers{Vector2(-1.0, 0.0), std::nullopt};
    std::vector<PlanStep> plan{makeStep(problem.start, fingers, PlanEvent::kStart)};
    for (int k = 1; k <= steps; ++k) {
        plan.push_back(makeStep(Pose2(problem.start.x() + k * dx, problem.start.y(), 0.0), fingers));
    }
    return makePlan(problem, plan);
}

TEST(PlanChecker, PushAlongTheTableIsValid) {
    // Sliding right, each floor corner carries tangential -0.3 N per newton of normal force: the
    // floor resists with 0.3 * 10 = 3 N, which the finger supplies with normal force 3 N < 6 N; at
    // the face's mid-height the torque balances with floor normals 3.5 N (left) and 6.5 N (right).
    const PlanCheckReport report = checkPlan(blockProblem(), pushPlan(6));
    EXPECT_TRUE(report.valid()) << describe(report);
    EXPECT_EQ(report.steps, 7u);
    EXPECT_EQ(formatSummary(report), "valid: 7 steps, 0 violations");
}

TEST(PlanChecker, PivotAboutTheRightCornerIsValid) {
    // Rotate clockwise about the bottom-right corner (body (1, -1)), which sticks while the left
    // corner lifts: body twist xi = (-omega J c, omega), c = (1, -1), omega = -0.05 per step. At
    // theta = 0 a left-face finger alone cannot do it (it needs a floor friction ratio of 0.36 > 0.3);
    // a second finger on the top face near the pivot, pushing down and left, adds the normal force
    // the pivot's friction needs (e.g. finger forces (3.67, 2.93) and (1.6, 2) N).
    const Problem& problem = blockProblem();
    const Fingers fingers{Vector2(-1.0, 0.9), Vector2(0.8, 1.0)};
    const double omega = -0.05;
    const Vector2 pivot(1.0, -1.0);
    const Twist2 xi(-omega * perpendicular(pivot).x(), -omega * perpendicular(pivot).y(), omega);
    std::vector<PlanStep> steps{makeStep(problem.start, fingers, PlanEvent::kStart)};
    for (int k = 1; k <= 6; ++k) steps.push_back(makeStep(exponential(steps.back().pose, xi), fingers));
    // The pivot corner stays at the world point (3, 0).
    EXPECT_TRUE(test::matricesNear(steps.back().pose.transformPoint(pivot), Vector2(3.0, 0.0), 1e-12));
    const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanChecker, RelocationOfARestingBlockIsValid) {
    // The block rests on the floor (two sticking corners carry 5 N each), so it stays in
    // equilibrium whatever the fingers do.
    const Problem& problem = blockProblem();
    const std::vector<PlanStep> steps{
        makeStep(problem.start, {Vector2(-1.0, 0.0), std::nullopt}, PlanEvent::kStart),
        makeStep(problem.start, {Vector2(-1.0, 0.0), Vector2(1.0, 0.5)}, PlanEvent::kRelocate),
        makeStep(problem.start, {std::nullopt, Vector2(1.0, 0.5)}, PlanEvent::kRelocate),
    };
    const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanChecker, ObjectPenetrationIsReported) {
    Plan plan = pushPlan(6);
    plan.steps[3].pose.translation.y() -= 0.01;  // 0.01 m into the table, limit 0.002 m
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 3, "penetration")) << describe(report);
    EXPECT_EQ(report.count("penetration"), 1u) << describe(report);
}

TEST(PlanChecker, FingerDiskInsideTheTableIsReported) {
    // Finger at body (-1, -0.95) = world (1, 0.05): its 0.15 m disk reaches 0.1 m into the table.
    const Problem& problem = blockProblem();
    const Plan plan =
        makePlan(problem, {makeStep(problem.start, {Vector2(-1.0, -0.95), std::nullopt}, PlanEvent::kStart)});
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reported(report, 0, "finger-penetration")) << describe(report);
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
}

TEST(PlanChecker, LiftingWithWeakFingersIsNotQuasistatic) {
    // Two fingers squeezing the side faces hold at most 2 * 0.8 * 6 = 9.6 N of friction < 10 N weight,
    // and the floor separates when the block moves up.
    const Problem& problem = blockProblem();
    const Fingers pinch{Vector2(-1.0, 0.0), Vector2(1.0, 0.0)};
    const Plan plan =
        makePlan(problem, {makeStep(problem.start, pinch, PlanEvent::kStart), makeStep(Pose2(2.0, 1.05, 0.0), pinch)});
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reported(report, 1, "quasistatic")) << describe(report);
    EXPECT_TRUE(reported(report, 1, "rest")) << describe(report);  // the plan ends in mid-air
    EXPECT_EQ(report.violations.size(), 2u) << describe(report);
}

TEST(PlanChecker, TeleportIsNotDense) {
    Plan plan = pushPlan(3);
    plan.steps.push_back(makeStep(Pose2(plan.steps.back().pose.x() + 0.3, 1.0, 0.0), plan.steps.back().fingers));
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 4, "dense")) << describe(report);
    EXPECT_EQ(report.count("dense"), 1u);
}

TEST(PlanChecker, FingersChangedDuringAMoveAreReported) {
    Plan plan = pushPlan(4);
    plan.steps[2].fingers[0] = Vector2(-1.0, 0.1);  // slid along the face while moving
    plan.steps[3].fingers[0] = Vector2(-1.0, 0.1);
    plan.steps[4].fingers[0] = Vector2(-1.0, 0.1);
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 2, "fingers-changed")) << describe(report);
    EXPECT_EQ(report.count("fingers-changed"), 1u) << describe(report);
}

TEST(PlanChecker, UnsupportedRelocationIsReported) {
    // Problem 03 (max normal force 100 N) with the object held in mid-air, well above the blocks, by
    // two fingers pinching its side faces: lifting it is feasible (each finger carries 5 N of
    // friction), but relocating finger 1 leaves one finger alone, whose friction cone cannot hold
    // the 10 N weight.
    Problem problem = loadProblem(test::problemPath("03_unpacking"));
    problem.start = Pose2(0.5, 3.0, 0.0);
    problem.initialFingers = {Vector2(-0.39, 0.0), Vector2(0.39, 0.0)};  // at rest at the start (rule 5)
    const Fingers pinch{Vector2(-0.39, 0.0), Vector2(0.39, 0.0)};
    const Fingers moved{Vector2(-0.39, 0.0), Vector2(0.39, 0.5)};
    const Plan plan =
        makePlan(problem, {makeStep(problem.start, pinch, PlanEvent::kStart), makeStep(Pose2(0.5, 3.05, 0.0), pinch),
                           makeStep(Pose2(0.5, 3.05, 0.0), moved, PlanEvent::kRelocate)});
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reported(report, 2, "relocate-equilibrium")) << describe(report);
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
}

TEST(PlanChecker, RelocationThatMovesTheObjectIsReported) {
    const Problem& problem = blockProblem();
    const Plan plan = makePlan(
        problem, {makeStep(problem.start, {Vector2(-1.0, 0.0), std::nullopt}, PlanEvent::kStart),
                  makeStep(Pose2(2.01, 1.0, 0.0), {Vector2(-1.0, 0.0), Vector2(1.0, 0.0)}, PlanEvent::kRelocate)});
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reported(report, 1, "relocate-pose")) << describe(report);
}

TEST(PlanChecker, WrongStartIsReported) {
    Plan plan = pushPlan(2);
    plan.steps[0].pose.translation.x() += 1e-3;  // limit 1e-6
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 0, "start")) << describe(report);
    EXPECT_EQ(report.count("start"), 1u);
}

TEST(PlanChecker, StartEventOnlyOnTheFirstStep) {
    Plan plan = pushPlan(2);
    plan.steps[0].event = PlanEvent::kMove;
    plan.steps[2].event = PlanEvent::kStart;
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 0, "event")) << describe(report);
    EXPECT_TRUE(reported(report, 2, "event")) << describe(report);
    EXPECT_EQ(report.violations.size(), 2u) << describe(report);
}

TEST(PlanChecker, EmptyPlanHasNoStart) {
    const PlanCheckReport report = checkPlan(blockProblem(), makePlan(blockProblem(), {}));
    EXPECT_TRUE(reported(report, 0, "start")) << describe(report);
}

TEST(PlanChecker, SolvedPlanOutsideTheGoalIsReported) {
    // The goal of problem 01 is the block pivoted by -90 degrees; a push leaves theta = 0.
    Plan plan = pushPlan(3);
    const PlanCheckReport unsolved = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(unsolved.valid()) << describe(unsolved);
    plan.solved = true;
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 3, "goal")) << describe(report);
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
}

TEST(PlanChecker, FingerOffTheOutlineIsReported) {
    const Problem& problem = blockProblem();
    const Plan plan =
        makePlan(problem, {makeStep(problem.start, {Vector2(-0.9, 0.0), std::nullopt}, PlanEvent::kStart)});
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reported(report, 0, "finger-off-outline")) << describe(report);
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
}

TEST(PlanChecker, FingerCountMustMatchTheProblem) {
    const Problem& problem = blockProblem();
    const Plan plan = makePlan(problem, {makeStep(problem.start, {Vector2(-1.0, 0.0)}, PlanEvent::kStart)});
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reported(report, 0, "finger-count")) << describe(report);
}

TEST(PlanChecker, FingerOnAForbiddenSegmentIsReported) {
    // Problem 02: the blade's short edges x = +-1 are forbidden; the long top edge is allowed.
    const Problem problem = loadProblem(test::problemPath("02_pick_up_blade"));
    const Plan allowed =
        makePlan(problem, {makeStep(problem.start, {Vector2(0.9, 0.2), Vector2(-0.5, 0.2)}, PlanEvent::kStart)});
    const PlanCheckReport allowedReport = checkPlan(problem, allowed);
    EXPECT_TRUE(allowedReport.valid()) << describe(allowedReport);

    const Plan forbidden =
        makePlan(problem, {makeStep(problem.start, {Vector2(1.0, 0.0), Vector2(-0.5, 0.2)}, PlanEvent::kStart)});
    const PlanCheckReport report = checkPlan(problem, forbidden);
    EXPECT_TRUE(reported(report, 0, "finger-forbidden")) << describe(report);
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
}

TEST(PlanChecker, FingerOutsideItsWorkspaceIsReported) {
    // Problem 06: finger 0 must stay in the left half (x <= 0), finger 1 in the right half.
    const Problem problem = loadProblem(test::problemPath("06_inhand_t_shape"));
    const Fingers initial{problem.initialFingers[0], problem.initialFingers[1]};
    const PlanCheckReport initialReport =
        checkPlan(problem, makePlan(problem, {makeStep(problem.start, initial, PlanEvent::kStart)}));
    EXPECT_TRUE(initialReport.valid()) << describe(initialReport);

    const Fingers swapped{problem.initialFingers[1], problem.initialFingers[0]};
    const PlanCheckReport report =
        checkPlan(problem, makePlan(problem, {makeStep(problem.start, swapped, PlanEvent::kStart)}));
    EXPECT_TRUE(reported(report, 0, "finger-workspace")) << describe(report);
    ASSERT_EQ(report.violations.size(), 1u) << describe(report);  // one per (step, rule), both fingers named
    EXPECT_NE(report.violations[0].message.find("finger 0"), std::string::npos);
    EXPECT_NE(report.violations[0].message.find("finger 1"), std::string::npos);
}

TEST(PlanChecker, NonFiniteNumbersAreReported) {
    Plan plan = pushPlan(2);
    plan.steps[1].pose.theta = std::numeric_limits<double>::quiet_NaN();
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reported(report, 1, "finite")) << describe(report);
}

/// The push plan with the forces of its analytic solution written at every step: finger [3, 0],
/// floor corners [3.5, -1.05] (left) and [6.5, -1.95] (right), right-sliding.
Plan pushPlanWithForces(double fingerNormal, double tangentialSign) {
    Plan plan = pushPlan(4);
    for (PlanStep& step : plan.steps) {
        step.fingerForces = {Vector2(fingerNormal, 0.0), std::nullopt};
        const double x = step.pose.x();
        step.envContacts = {
            PlanContact{Vector2(x - 1.0, 0.0), Vector2(0.0, 1.0), ContactState::kRightSlide,
                        Vector2(3.5, -tangentialSign * 1.05)},
            PlanContact{Vector2(x + 1.0, 0.0), Vector2(0.0, 1.0), ContactState::kRightSlide,
                        Vector2(6.5, -tangentialSign * 1.95)},
        };
    }
    return plan;
}

TEST(PlanChecker, WrittenForcesThatBalancePass) {
    const PlanCheckReport report = checkPlan(blockProblem(), pushPlanWithForces(3.0, 1.0));
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanChecker, WrittenForcesThatDoNotBalanceAreReported) {
    // A 1 N finger push leaves 2 N of the 3 N floor friction unbalanced.
    const PlanCheckReport weak = checkPlan(blockProblem(), pushPlanWithForces(1.0, 1.0));
    EXPECT_TRUE(reported(weak, 0, "forces")) << describe(weak);
    EXPECT_EQ(weak.count("forces"), 5u) << describe(weak);
    EXPECT_EQ(weak.violations.size(), 5u) << describe(weak);  // the motion itself is feasible

    // Friction pointing along the slip instead of against it: the wrong cone edge.
    const PlanCheckReport wrongEdge = checkPlan(blockProblem(), pushPlanWithForces(3.0, -1.0));
    EXPECT_TRUE(reported(wrongEdge, 0, "forces")) << describe(wrongEdge);
    EXPECT_NE(wrongEdge.violations[0].message.find("slides"), std::string::npos) << describe(wrongEdge);
}

TEST(PlanChecker, PlanarCentredPushIsValidAndOffCentreTranslationIsNot) {
    // Problem 07 (planar, f_max = 1 N): pushing the 1 x 2 block at the middle of its left face
    // translates it along +x against the support force (1, 0, 0) N; from 0.8 m above the middle
    // a pure translation would need a torque the support does not supply.
    const Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    for (const double height : {0.0, 0.8}) {
        const Fingers fingers{Vector2(-0.5, height)};
        std::vector<PlanStep> steps{makeStep(problem.start, fingers, PlanEvent::kStart)};
        for (int k = 1; k <= 3; ++k) {
            steps.push_back(makeStep(Pose2(problem.start.x() + 0.05 * k, problem.start.y(), 0.0), fingers));
        }
        const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
        if (height == 0.0) {
            EXPECT_TRUE(report.valid()) << describe(report);
        } else {
            EXPECT_TRUE(reported(report, 1, "quasistatic")) << describe(report);
            EXPECT_EQ(report.count("quasistatic"), 3u) << describe(report);
        }
    }
}

TEST(PlanChecker, PlanarRotationAboutTheFingerIsNotQuasistatic) {
    // Problem 07: a pure rotation about the finger point c = (-0.5, 0). The finger's force has no
    // moment about c, while the support's friction (limit-surface wrench about the COM, which moves
    // along +y) has the moment -f_max omega (c_s^2 + 0.25) / |xi_G|_D about c: nothing balances it.
    const Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    const Fingers fingers{Vector2(-0.5, 0.0)};
    const double omega = 0.05;
    const Vector2 c(-0.5, 0.0);
    const Twist2 xi(-omega * perpendicular(c).x(), -omega * perpendicular(c).y(), omega);
    std::vector<PlanStep> steps{makeStep(problem.start, fingers, PlanEvent::kStart)};
    steps.push_back(makeStep(exponential(problem.start, xi), fingers));
    const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
    EXPECT_TRUE(reported(report, 1, "quasistatic")) << describe(report);
}

// ---- the revised rules (plan-format.md rules 3, 5 and 7; issues 13 and 18) ----

/// Whether the violation of `rule` at `step` exists and its message holds every one of `parts`.
::testing::AssertionResult reportedWith(const PlanCheckReport& report, std::size_t step, const std::string& rule,
                                        const std::vector<std::string>& parts) {
    for (const PlanViolation& violation : report.violations) {
        if (violation.step != step || violation.rule != rule) continue;
        for (const std::string& part : parts) {
            if (violation.message.find(part) == std::string::npos) {
                return ::testing::AssertionFailure() << "\"" << part << "\" not in: " << formatViolation(violation);
            }
        }
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "no " << rule << " at step " << step << " in:\n" << describe(report);
}

/// A number rounded to the plan format's text resolution kPlanRounding.
double rounded(double value) { return std::round(value / kPlanRounding) * kPlanRounding; }
Vector2 rounded(const Vector2& v) { return Vector2(rounded(v.x()), rounded(v.y())); }
std::optional<Vector2> rounded(const std::optional<Vector2>& v) {
    return v ? std::optional<Vector2>(rounded(*v)) : std::nullopt;
}

/// The plan with every pose, finger point, contact point and force rounded to kPlanRounding, as a
/// plan written with six decimals reads back.
Plan roundedPlan(Plan plan) {
    for (PlanStep& step : plan.steps) {
        step.pose = Pose2(rounded(step.pose.x()), rounded(step.pose.y()), rounded(step.pose.theta));
        for (auto& finger : step.fingers) finger = rounded(finger);
        for (auto& force : step.fingerForces) force = rounded(force);
        for (PlanContact& contact : step.envContacts) {
            contact.point = rounded(contact.point);
            contact.normal = rounded(contact.normal);
            contact.force = rounded(contact.force);
        }
    }
    return plan;
}

/// The body twist of a rotation by omega about the body point c: v = -omega J c.
Twist2 rotationAbout(const Vector2& c, double omega) {
    return Twist2(-omega * perpendicular(c).x(), -omega * perpendicular(c).y(), omega);
}

/// A plan of `steps` exact SE(2) rotations by omega about the body point `pivot_O` from the start,
/// `fingers` held; every step declares the pivot on the floor (normal +y) fixed.
Plan pivotPlan(const Problem& problem, const Fingers& fingers, const Vector2& pivot_O, double omega, int steps) {
    std::vector<PlanStep> plan{makeStep(problem.start, fingers, PlanEvent::kStart)};
    const Twist2 xi = rotationAbout(pivot_O, omega);
    for (int k = 1; k <= steps; ++k) plan.push_back(makeStep(exponential(plan.back().pose, xi), fingers));
    for (PlanStep& step : plan) {
        const Vector2 pivot_W = step.pose.transformPoint(pivot_O);
        step.envContacts = {PlanContact{pivot_W, Vector2(0.0, 1.0), ContactState::kFixed, std::nullopt}};
    }
    return makePlan(problem, plan);
}

/// Problem 01: pivot clockwise about the bottom-right corner (body (1, -1)) in steps of 0.08 rad,
/// the largest that keep |dx| + |dy| + |dtheta| <= 0.25 (the centre, sqrt 2 from the pivot, moves
/// by at most 2 * 0.08); fingers on the left face and on the top face near the pivot.
Plan blockPivotPlan() {
    return pivotPlan(blockProblem(), {Vector2(-1.0, 0.9), Vector2(0.8, 1.0)}, Vector2(1.0, -1.0), -0.08, 8);
}

/// A number as YAML, exactly.
std::string yamlNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

/// Problem 01's scene scaled by `scale` (a block of side 2 scale on the table, top at y = 0; the same
/// mass, friction and finger force): its statics are problem 01's with every torque times `scale`.
Problem scaledBlockProblem(double scale) {
    const std::string h = yamlNumber(scale);
    const std::string minusH = yamlNumber(-scale);
    const std::string start = yamlNumber(2.0 * scale) + ", " + h;
    const std::string yaml =
        "format: cmgp-problem/1\nname: scaled_block\nworld: {type: vertical, gravity: [0.0, -10.0]}\n"
        "object:\n  pieces:\n    - [[" + minusH + ", " + minusH + "], [" + h + ", " + minusH + "], [" + h + ", " + h +
        "], [" + minusH + ", " + h + "]]\n  mass: 1.0\n"
        "environment:\n  - {name: table, box: {center: [0.0, " + yamlNumber(-1.5 * scale) + "], size: [" +
        yamlNumber(20.0 * scale) + ", " + yamlNumber(3.0 * scale) + "], angle: 0.0}}\n"
        "friction: {environment: 0.3, manipulator: 0.8}\n"
        "fingers: {count: 2, radius: " + yamlNumber(0.15 * scale) + ", max_normal_force: 6.0}\n"
        "start: [" + start + ", 0.0]\n"
        "goal: {pose: [" + start + ", -1.5707963267948966], tolerance: [" + yamlNumber(0.632 * scale) + ", " +
        yamlNumber(0.632 * scale) + ", 0.0632]}\n"
        "bounds: [[0.0, " + yamlNumber(4.0 * scale) + "], [0.0, " + yamlNumber(4.0 * scale) + "], [-6.3, 6.3]]\n";
    return parseProblem(yaml, "scaled_block.yaml");
}

constexpr double kSmallScale = 0.05;  // a 0.1 m block
constexpr double kLargeScale = 10.0;  // a 20 m block

const Problem& smallBlockProblem() {
    static const Problem problem = scaledBlockProblem(kSmallScale);
    return problem;
}

const Problem& largeBlockProblem() {
    static const Problem problem = scaledBlockProblem(kLargeScale);
    return problem;
}

/// blockPivotPlan scaled: fingers and pivot at the scaled points, `steps` rotations by omega.
Plan scaledPivotPlan(const Problem& problem, double scale, double omega, int steps) {
    return pivotPlan(problem, {Vector2(-1.0, 0.9) * scale, Vector2(0.8, 1.0) * scale}, Vector2(1.0, -1.0) * scale,
                     omega, steps);
}

/// The 0.1 m block pivoted in exact steps of 0.2 rad (dense: the centre moves by at most
/// 2 * 0.05 * 0.2 per step).
Plan smallBlockPivotPlan() { return scaledPivotPlan(smallBlockProblem(), kSmallScale, -0.2, 3); }

/// The 20 m block pivoted in exact steps of 0.01 rad (the centre moves by at most 2 * 10 * 0.01).
Plan largeBlockPivotPlan() { return scaledPivotPlan(largeBlockProblem(), kLargeScale, -0.01, 8); }

TEST(PlanCheckerRevised, PivotAboutAFixedCornerIsValid) {
    const Plan plan = blockPivotPlan();
    const Vector2 pivot_W = plan.steps.back().pose.transformPoint(Vector2(1.0, -1.0));
    EXPECT_TRUE(test::matricesNear(pivot_W, Vector2(3.0, 0.0), 1e-12));  // the corner stays put
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanCheckerRevised, PivotOfTheSmallBlockIsValid) {
    const PlanCheckReport report = checkPlan(smallBlockProblem(), smallBlockPivotPlan());
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanCheckerRevised, PivotOfTheLargeBlockIsValid) {
    const PlanCheckReport report = checkPlan(largeBlockProblem(), largeBlockPivotPlan());
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanCheckerRevised, RelocationLeavingATiltedSmallBlockOnOneCornerIsRejected) {
    // The 0.1 m block pivoted by 0.6 rad onto its right corner, then both fingers let go: its
    // centre of mass lies to the left of the corner and the left corner is far above the table.
    Plan plan = smallBlockPivotPlan();
    PlanStep released = plan.steps.back();
    released.fingers = {std::nullopt, std::nullopt};
    released.event = PlanEvent::kRelocate;
    plan.steps.push_back(released);
    const std::size_t last = plan.steps.size() - 1;
    const PlanCheckReport report = checkPlan(smallBlockProblem(), plan);
    EXPECT_TRUE(reportedWith(report, last, "relocate-equilibrium",
                             {"the kept fingers []",
                              "0 finger(s) and 1 environment pair(s) within the gap limit of 1 mm",
                              "(limit 0.05 N, 0.005 N m)"}));
    EXPECT_TRUE(reportedWith(report, last, "rest", {"not at rest at the last step"}));
    EXPECT_EQ(report.violations.size(), 2u) << describe(report);
}

TEST(PlanCheckerRevised, ValidPlansRoundedToMicrometresStayValid) {
    const std::vector<std::pair<const Problem*, Plan>> plans{
        {&blockProblem(), pushPlanWithForces(3.0, 1.0)},
        {&blockProblem(), blockPivotPlan()},
        {&smallBlockProblem(), smallBlockPivotPlan()},
        {&largeBlockProblem(), largeBlockPivotPlan()},
    };
    for (std::size_t i = 0; i < plans.size(); ++i) {
        const PlanCheckReport exact = checkPlan(*plans[i].first, plans[i].second);
        EXPECT_TRUE(exact.valid()) << "plan " << i << ":\n" << describe(exact);
        const PlanCheckReport report = checkPlan(*plans[i].first, roundedPlan(plans[i].second));
        EXPECT_TRUE(report.valid()) << "plan " << i << ":\n" << describe(report);
    }
}

TEST(PlanCheckerRevised, PlanarPushRoundedToMicrometresStaysValid) {
    const Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    const Fingers fingers{Vector2(-0.5, 0.0)};
    std::vector<PlanStep> steps{makeStep(problem.start, fingers, PlanEvent::kStart)};
    for (int k = 1; k <= 3; ++k) {
        steps.push_back(makeStep(Pose2(problem.start.x() + 0.05 * k, problem.start.y(), 0.0), fingers));
    }
    const PlanCheckReport report = checkPlan(problem, roundedPlan(makePlan(problem, steps)));
    EXPECT_TRUE(report.valid()) << describe(report);
}

TEST(PlanCheckerRevised, BlockRisingWithoutFingersIsRejected) {
    // Nothing holds the 10 N block once its corners leave the table: 3 mm after the first step.
    const Problem& problem = blockProblem();
    const Fingers none{std::nullopt, std::nullopt};
    std::vector<PlanStep> steps{makeStep(problem.start, none, PlanEvent::kStart)};
    for (int k = 1; k <= 4; ++k) steps.push_back(makeStep(Pose2(2.0, 1.0 + 0.003 * k, 0.0), none));
    const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
    EXPECT_TRUE(reportedWith(report, 1, "quasistatic", {"2 apart (gap >= 3 mm, limit 1 mm)", "leave 10 N"}));
    EXPECT_EQ(report.count("quasistatic"), 4u) << describe(report);
    EXPECT_TRUE(reportedWith(report, 4, "rest", {"leave 10 N"}));
}

TEST(PlanCheckerRevised, PushFloatingAboveTheTableIsRejected) {
    // Pushed 0.5 m by a finger at mid-height while floating 9 mm above the table: the corners are
    // candidates (within 1 cm) but may carry no force, and one finger cannot hold 10 N.
    Problem problem = blockProblem();
    problem.start = Pose2(2.0, 1.009, 0.0);
    const Fingers fingers{Vector2(-1.0, 0.0), std::nullopt};
    std::vector<PlanStep> steps{makeStep(problem.start, fingers, PlanEvent::kStart)};
    for (int k = 1; k <= 10; ++k) steps.push_back(makeStep(Pose2(2.0 + 0.05 * k, 1.009, 0.0), fingers));
    const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
    EXPECT_EQ(report.count("quasistatic"), 10u) << describe(report);
    EXPECT_TRUE(reportedWith(report, 1, "quasistatic", {"2 apart (gap >= 9 mm, limit 1 mm)", "1 finger(s)"}));
    EXPECT_TRUE(reportedWith(report, 0, "rest", {"0 environment pair(s) within the gap limit of 1 mm"}));
}

TEST(PlanCheckerRevised, PivotCornerSlippingTheWrongWayIsRejected) {
    // One step of the pivot also moves the block 5 mm along -x: the corner declared fixed slips
    // 5 mm along -t, and the fingers cannot make that slide quasi-static.
    Plan plan = blockPivotPlan();
    constexpr std::size_t kSlipStep = 3;
    for (std::size_t k = kSlipStep; k < plan.steps.size(); ++k) {
        plan.steps[k].pose.translation.x() -= 0.005;
        plan.steps[k].envContacts[0].point.x() -= 0.005;
    }
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reportedWith(report, kSlipStep - 1, "labels",
                             {"env_contacts[0] is declared fixed but slips 5 mm along -t", "(limit 0.1 mm)"}));
    EXPECT_TRUE(reportedWith(report, kSlipStep, "quasistatic", {"0 sticking, 1 sliding"}));
    EXPECT_EQ(report.count("labels"), 1u) << describe(report);
}

TEST(PlanCheckerRevised, FingerNearACornerPushingWithTheNeighbouringFaceConeIsRejected) {
    // Finger 0 is 0.5 mm from the top-left corner on the top face (inward normal -y), not on the
    // left face (+x). Sliding the block along +x then needs 0.8 f >= 0.3 (10 + f), f >= 6 N, above
    // the 5 N limit; the declared forces are those of a left-face push at the corner (3 N along +x,
    // floor normals 2 N and 8 N), which in the top face's frame push 3 N down and nothing along +x.
    Problem problem = blockProblem();
    problem.fingerMaxNormalForce = 5.0;
    const Fingers fingers{Vector2(-1.0 + 5e-4, 1.0), std::nullopt};
    std::vector<PlanStep> steps{makeStep(problem.start, fingers, PlanEvent::kStart)};
    for (int k = 1; k <= 3; ++k) steps.push_back(makeStep(Pose2(2.0 + 0.05 * k, 1.0, 0.0), fingers));
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        const double x = steps[k].pose.x();
        steps[k].fingerForces = {Vector2(3.0, 0.0), std::nullopt};
        steps[k].envContacts = {
            PlanContact{Vector2(x - 1.0, 0.0), Vector2(0.0, 1.0), ContactState::kRightSlide, Vector2(2.0, -0.6)},
            PlanContact{Vector2(x + 1.0, 0.0), Vector2(0.0, 1.0), ContactState::kRightSlide, Vector2(8.0, -2.4)},
        };
    }
    const PlanCheckReport report = checkPlan(problem, makePlan(problem, steps));
    EXPECT_TRUE(reportedWith(report, 1, "quasistatic", {"0 sticking, 2 sliding", "1 finger(s)"}));
    EXPECT_TRUE(reportedWith(report, 0, "forces", {"the declared forces leave 4.243 N"}));
}

TEST(PlanCheckerRevised, BlockOnASteepSlopeWithoutFingersIsNotAtRest) {
    // A unit block on a 30 degree slope: tan 30 deg = 0.577 > mu = 0.3, so it slides away.
    Problem problem = parseProblem(test::blockOnSlopeProblem("0.7"), "slope.yaml");
    const Plan plan = makePlan(problem, {makeStep(problem.start, {std::nullopt}, PlanEvent::kStart)}, true);
    EXPECT_TRUE(checkPlan(problem, plan).valid()) << describe(checkPlan(problem, plan));
    problem.muEnvironment = 0.3;  // the loader rejects this problem; the checker must too
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(reportedWith(report, 0, "rest",
                             {"not at rest at the start", "2 environment pair(s) within the gap limit of 1 mm",
                              "leave 2.3", "(limit 0.05 N, 0.05 N m)"}));
    EXPECT_EQ(report.violations.size(), 1u) << describe(report);
}

/// The valid push with forces, forged by `forge` at every step that declares forces.
PlanCheckReport checkForgedPush(const std::function<void(PlanStep&)>& forge) {
    Plan plan = pushPlanWithForces(3.0, 1.0);
    for (PlanStep& step : plan.steps) forge(step);
    return checkPlan(blockProblem(), plan);
}

TEST(PlanCheckerRevised, SwappedModeLabelsAreRejected) {
    const PlanCheckReport left = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.mode = ContactState::kLeftSlide;
    });
    EXPECT_TRUE(reportedWith(left, 0, "labels",
                             {"env_contacts[0] is declared left-slide but slips 50 mm along +t", "the other way"}));
    const PlanCheckReport fixed = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.mode = ContactState::kFixed;
    });
    EXPECT_TRUE(reportedWith(fixed, 0, "labels", {"declared fixed but slips 50 mm along +t", "(limit 0.1 mm)"}));
    const PlanCheckReport separate = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.mode = ContactState::kSeparate;
    });
    EXPECT_TRUE(reportedWith(separate, 0, "forces", {"env_contacts[0] is declared separate but carries 3.654 N"}));
}

TEST(PlanCheckerRevised, DeclaredSlideNeedsItsForceOnTheConeEdge) {
    // The pivot corner sticks, but a step that declares it right-sliding commands a slide: its
    // force must lie on the cone edge opposing +t, tangential -0.3 * 5 N.
    Plan plan = blockPivotPlan();
    plan.steps[0].envContacts[0].mode = ContactState::kRightSlide;
    plan.steps[0].envContacts[0].force = Vector2(5.0, 0.0);
    const PlanCheckReport report = checkPlan(blockProblem(), plan);
    EXPECT_TRUE(reportedWith(report, 0, "forces",
                             {"env_contacts[0] slides along +t (declared right-slide, slip ",
                              "its tangential force must be -1.5 N, not 0 N"}));
    EXPECT_EQ(report.count("labels"), 0u) << describe(report);
}

TEST(PlanCheckerRevised, PulledScaledAndZeroedForcesAreRejected) {
    const PlanCheckReport pulled = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.force = -*contact.force;
    });
    EXPECT_TRUE(reportedWith(pulled, 0, "forces", {"env_contacts[0] pulls: normal force -3.5 N < 0"}));
    const PlanCheckReport scaled = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.force = 3.0 * *contact.force;
        for (auto& force : step.fingerForces) force = force ? std::optional<Vector2>(3.0 * *force) : std::nullopt;
    });
    EXPECT_TRUE(reportedWith(scaled, 0, "forces", {"the declared forces leave 20 N", "(limit 0.05 N, 0.1 N m)"}));
    const PlanCheckReport zeroed = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.force = Vector2::Zero();
        for (auto& force : step.fingerForces) force = force ? std::optional<Vector2>(Vector2::Zero()) : std::nullopt;
    });
    EXPECT_TRUE(reportedWith(zeroed, 0, "forces", {"the declared forces leave 10 N"}));
}

TEST(PlanCheckerRevised, FlippedNormalsAndDeletedFingersAreRejected) {
    const PlanCheckReport flipped = checkForgedPush([](PlanStep& step) {
        for (PlanContact& contact : step.envContacts) contact.normal = -contact.normal;
    });
    EXPECT_TRUE(reportedWith(flipped, 0, "forces",
                             {"env_contacts[0] at (1, 0) carries 3.654 N",
                              "but no object-environment pair within 10 mm"}));
    const PlanCheckReport deleted = checkForgedPush([](PlanStep& step) { step.fingers[0] = std::nullopt; });
    EXPECT_TRUE(reportedWith(deleted, 0, "forces", {"finger 0 does not touch the object but carries 3 N"}));
    EXPECT_TRUE(reportedWith(deleted, 1, "quasistatic", {"0 finger(s)", "2 sliding"}));
}

TEST(PlanCheckerRevised, ForceAcrossAGapIsRejected) {
    // The push lifted 1.5 mm off the table while the corners keep their declared forces.
    Plan plan = pushPlanWithForces(3.0, 1.0);
    for (PlanStep& step : plan.steps) step.pose.translation.y() += 0.0015;
    Problem problem = blockProblem();
    problem.start = plan.steps[0].pose;
    const PlanCheckReport report = checkPlan(problem, plan);
    EXPECT_TRUE(
        reportedWith(report, 0, "forces", {"env_contacts[0] carries 3.654 N across a gap of 1.5 mm (limit 1 mm)"}));
}

TEST(PlanChecker, FormatsViolationsAndSummaries) {
    const PlanViolation violation{12, "penetration", "the object penetrates the environment by 0.0031 m"};
    EXPECT_EQ(formatViolation(violation), "step 12: penetration: the object penetrates the environment by 0.0031 m");
    PlanCheckReport report;
    report.steps = 234;
    EXPECT_EQ(formatSummary(report), "valid: 234 steps, 0 violations");
    report.violations = {violation, violation, violation};
    EXPECT_EQ(formatSummary(report), "invalid: 3 violations in 234 steps");
    report.violations.resize(1);
    EXPECT_EQ(formatSummary(report), "invalid: 1 violation in 234 steps");
}

}  // namespace
}  // namespace cmgp
