#pragma once

// A hand-made plan for reference problem 01 (the 2 x 2 block on the table, centre (2, 1), weight
// 10 N, mu = 0.3), for the renderer tests:
//   steps 0-3  two fingers on the left face (body (-1, +-0.5)) push the block +x by 0.2 per step;
//              both bottom corners right-slide (steps 0-2; step 3 rests: fixed, fixed)
//   step 4     relocate: finger 1 moves to the top face (body (0, 1)); modes separate, fixed
//   steps 5-7  pivot by -0.07 rad per step about the bottom-right corner (3.6, 0): one fixed contact
// Key steps (planKeySteps): 0 (start), 3 (modes r,r -> f,f), 4 (relocate), 5 (contacts s,f -> f),
// 7 (last); intermediate steps 1, 2, 6.

#include "cmgp/domain/Plan.h"
#include "cmgp/checker/PlanVerdict.h"
#include "cmgp/domain/Problem.h"

namespace cmgp::test {

inline PlanContact handContact(const Vector2& point, ContactState mode, const Vector2& force) {
    PlanContact contact;
    contact.point = point;
    contact.normal = Vector2::UnitY();
    contact.mode = mode;
    contact.force = force;
    return contact;
}

inline Plan handMadePlan() {
    Plan plan;
    plan.problemName = "move_and_pivot_block";
    plan.solved = false;
    plan.planner.name = "hand-made";
    const double mu = 0.3;
    const auto rs = ContactState::kRightSlide;
    for (int k = 0; k < 4; ++k) {
        PlanStep step;
        step.pose = Pose2(2.0 + 0.2 * k, 1.0, 0.0);
        step.event = k == 0 ? PlanEvent::kStart : PlanEvent::kMove;
        step.fingers = {Vector2(-1.0, 0.5), Vector2(-1.0, -0.5)};
        const bool resting = k == 3;
        const double push = resting ? 0.5 : 1.5;
        step.fingerForces = {Vector2(push, 0.0), Vector2(push, 0.0)};
        const double x = step.pose.x();
        const ContactState mode = resting ? ContactState::kFixed : rs;
        const double friction = resting ? -0.5 : -mu * 5.0;
        step.envContacts = {handContact(Vector2(x - 1.0, 0.0), mode, Vector2(5.0, friction)),
                            handContact(Vector2(x + 1.0, 0.0), mode, Vector2(5.0, friction))};
        plan.steps.push_back(step);
    }
    PlanStep relocate = plan.steps.back();
    relocate.event = PlanEvent::kRelocate;
    relocate.fingers = {Vector2(-1.0, 0.5), Vector2(0.0, 1.0)};
    relocate.fingerForces = {Vector2(2.0, 0.0), Vector2(2.0, 0.0)};
    relocate.envContacts = {handContact(Vector2(1.6, 0.0), ContactState::kSeparate, Vector2(0.0, 0.0)),
                            handContact(Vector2(3.6, 0.0), ContactState::kFixed, Vector2(8.0, -2.0))};
    plan.steps.push_back(relocate);
    const Vector2 pivot(3.6, 0.0);
    for (int k = 1; k <= 3; ++k) {
        const double angle = -0.07 * k;
        const Vector2 r = Pose2(0.0, 0.0, angle).rotateVector(relocate.pose.translation - pivot);
        PlanStep step = relocate;
        step.event = PlanEvent::kMove;
        step.pose = Pose2(pivot + r, angle);
        step.fingerForces = {Vector2(2.0, 0.0), Vector2(3.0, 0.0)};
        step.envContacts = {handContact(pivot, ContactState::kFixed, Vector2(10.0, -1.0))};
        plan.steps.push_back(step);
    }
    return plan;
}

// The hand-made plan with step 2 sunk 0.5 m into the table (a penetration no checker tolerates) and
// the verdict of checkPlan() attached: invalid at step 2 at least.
inline Plan penetratingPlan(const Problem& problem) {
    Plan plan = handMadePlan();
    plan.steps[2].pose.translation.y() -= 0.5;
    return checkedPlan(problem, plan);
}

// The hand-made plan with a verdict that has no violations (what a valid plan carries).
inline Plan planWithCleanVerdict() {
    Plan plan = handMadePlan();
    plan.verdict = PlanVerdict{};
    return plan;
}

}  // namespace cmgp::test
