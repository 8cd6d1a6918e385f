// Tests of FORWARD-INTEGRATE (cmgp::ForwardIntegrator, docs/mechanics.md 7): stopping on contact
// boundaries, pivots, infeasible pushes, the projection property, planar pushing, finger
// collisions, corner hand-over, curved sliding, and on every path the plan-validity invariants
// (penetration, step size, balanced forces in their cones), acceptance by the independent plan
// checker (cmgp::checkPlan) and exact replay.

#include "cmgp/mechanics/ForwardIntegrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cmgp/common/PlanTolerances.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/mechanics/ManipulationModel.h"
#include "cmgp/modes/ModeEnumeration.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using test::matricesNear;

constexpr double kWindow = 1e-4;  // ForwardIntegratorParameters::backoffWindow

Polygon box(double xmin, double ymin, double xmax, double ymax) {
    return {Vector2(xmin, ymin), Vector2(xmax, ymin), Vector2(xmax, ymax), Vector2(xmin, ymax)};
}

Contact finger(double px, double py, double nx, double ny) {
    Contact c;
    c.point = Vector2(px, py);
    c.normal = Vector2(nx, ny);
    return c;
}

// A 2 x 1 block (half-size (1, 1/2)) resting on a floor at y = 0, with extra obstacles.
Problem blockOnFloor(const std::vector<Polygon>& obstacles) {
    Problem problem;
    problem.name = "block_on_floor";
    problem.worldType = WorldType::kVertical;
    problem.gravity = Vector2(0.0, -10.0);
    problem.objectPieces = {box(-1.0, -0.5, 1.0, 0.5)};
    problem.objectOutline = Outline(problem.objectPieces.front());
    problem.mass = 1.0;
    problem.environment.push_back({"floor", box(-10.0, -1.0, 10.0, 0.0)});
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
        problem.environment.push_back({"obstacle" + std::to_string(i), obstacles[i]});
    }
    problem.muEnvironment = 0.3;
    problem.muManipulator = 0.8;
    problem.fingerCount = 2;
    problem.fingerRadius = 0.15;
    problem.start = Pose2(0.0, 0.5, 0.0);
    return problem;
}

std::vector<Polygon> environmentOf(const Problem& problem) {
    std::vector<Polygon> pieces;
    for (const Obstacle& obstacle : problem.environment) pieces.push_back(obstacle.polygon);
    return pieces;
}

// The mode with state `pick(contact_W)` per start contact.
template <typename Pick>
ContactMode modeAt(const ContactDetector& detector, const Pose2& X, Pick pick) {
    std::vector<ContactState> states;
    for (const Contact& c : detector.contacts(X)) states.push_back(pick(c));
    return ContactMode(states);
}

// Equilibrium and cones of one recorded state: its contacts (world frame, moved into the object
// frame), its fingers, the recorded forces, gravity or the support wrench of the motion V.
::testing::AssertionResult stateIsBalanced(const MechanicsModel& model, const IntegrationState& state,
                                           const FingerContacts& fingers_O, const Twist2& V) {
    if (state.mode.size() != state.contacts_W.size() || state.environmentForces.size() != state.contacts_W.size() ||
        state.fingerForces.size() != fingers_O.size()) {
        return ::testing::AssertionFailure() << "state sizes disagree";
    }
    const std::vector<Contact> contacts_O = toObjectFrame(state.contacts_W, state.pose);
    Wrench2 total = model.worldType == WorldType::kVertical ? gravityWrench(model, state.pose)
                                                            : supportWrench(model, V);
    const double tol = 1e-8 * model.forceScale;
    for (std::size_t j = 0; j < fingers_O.size(); ++j) {
        if (state.fingerForces[j].has_value() != fingers_O[j].has_value()) {
            return ::testing::AssertionFailure() << "finger " << j << ": a force exactly when it is on the object";
        }
        if (!fingers_O[j]) continue;
        const Vector2 f = *state.fingerForces[j];
        total += contactWrench(*fingers_O[j], f);
        if (f.x() < -tol || std::abs(f.y()) > model.muManipulator * f.x() + tol ||
            (model.fingerMaxNormalForce && f.x() > *model.fingerMaxNormalForce + tol)) {
            return ::testing::AssertionFailure() << "finger " << j << " force " << f.transpose();
        }
    }
    for (std::size_t i = 0; i < contacts_O.size(); ++i) {
        const Vector2 f = state.environmentForces[i];
        total += contactWrench(contacts_O[i], f);
        const double mu = model.muEnvironment;
        bool ok = f.x() >= -tol;
        switch (state.mode[i]) {
            case ContactState::kFixed:
                ok = ok && std::abs(f.y()) <= mu * f.x() + tol;
                break;
            case ContactState::kRightSlide:
                ok = ok && std::abs(f.y() + mu * f.x()) <= tol;
                break;
            case ContactState::kLeftSlide:
                ok = ok && std::abs(f.y() - mu * f.x()) <= tol;
                break;
            case ContactState::kSeparate:
                ok = f.norm() <= tol;
                break;
        }
        if (!ok) {
            return ::testing::AssertionFailure() << "contact " << i << " " << contactStateLetter(state.mode[i])
                                                 << " force " << f.transpose();
        }
    }
    total.z() /= model.characteristicLength;
    if (total.norm() > 1e-8 * model.forceScale) {
        return ::testing::AssertionFailure() << "unbalanced wrench " << total.transpose();
    }
    return ::testing::AssertionSuccess();
}

void expectCheckerAccepts(Problem problem, const IntegrationResult& result, const FingerContacts& fingers);

// The labels of the motion from `state` to pose `next`, against that exact motion (plan rule 7): a
// touching label only on a pair within eps_gap at both poses, a fixed one slipping at most
// eps_slip, a sliding one never backwards by more.
void expectHonestLabels(const Problem& problem, const ContactDetector& detector, const IntegrationState& state,
                        const Pose2& next) {
    const ObjectTolerances tolerances = ObjectTolerances::forArea(problem.objectOutline.area());
    for (std::size_t i = 0; i < state.contacts_W.size(); ++i) {
        const ContactState label = state.mode[i];
        if (!isContacting(label)) continue;
        const ContactFeature& pair = state.contacts_W[i].feature;
        EXPECT_LE(state.contacts_W[i].distance, tolerances.gap) << "contact " << i;
        EXPECT_LE(detector.followPair(pair, next).distance, tolerances.gap) << "contact " << i;
        const double slip = detector.pairSlip(pair, state.pose, next);
        if (label == ContactState::kFixed) {
            EXPECT_LE(std::abs(slip), tolerances.slip) << "contact " << i;
        } else if (label == ContactState::kRightSlide) {
            EXPECT_GE(slip, -tolerances.slip) << "contact " << i;
        } else {
            EXPECT_LE(slip, tolerances.slip) << "contact " << i;
        }
    }
}

// Every state: penetration at most the back-off window, every step within the plan limit, every
// contact pairing within the band, the recorded mode true of the exact motion, forces balanced in
// the cones of that mode.
void expectValidPath(const Problem& problem, const ContactDetector& detector, const IntegrationResult& result,
                     const FingerContacts& fingers) {
    const MechanicsModel model = MechanicsModel::fromProblem(problem);
    ASSERT_FALSE(result.path.empty());
    for (std::size_t k = 0; k < result.path.size(); ++k) {
        const IntegrationState& state = result.path[k];
        EXPECT_LE(detector.penetrationDepth(state.pose), kWindow + 1e-9) << "state " << k;
        for (const Contact& c : state.contacts_W) EXPECT_LE(c.distance, detector.parameters().contactBand);
        // A start where the mode QP is infeasible has no balancing forces at all.
        const bool unbalanceable = result.steps() == 0 && result.stop == IntegrationStop::kNoFeasibleMotion;
        Twist2 V = Twist2::Zero();
        if (k + 1 < result.path.size()) {
            const Pose2& a = state.pose;
            const Pose2& b = result.path[k + 1].pose;
            EXPECT_LE(std::abs(b.x() - a.x()) + std::abs(b.y() - a.y()) + std::abs(wrapAngle(b.theta - a.theta)),
                      0.2 + 1e-9)
                << "step " << k;
            V = logarithm(a, b);
            expectHonestLabels(problem, detector, state, b);
        }
        if (!unbalanceable) {
            EXPECT_TRUE(stateIsBalanced(model, state, fingers, V)) << "state " << k << " of " << result.path.size();
        }
    }
    if (result.steps() > 0) expectCheckerAccepts(problem, result, fingers);
}

// The path as a plan (start, then moves), checked by the independent plan checker, which
// re-detects contacts, derives every twist and re-solves the quasi-static feasibility itself.
// The fingers on the object are the plan's fingers, renumbered.
void expectCheckerAccepts(Problem problem, const IntegrationResult& result, const FingerContacts& fingers) {
    const std::vector<Contact> fingers_O = placedContacts(fingers);
    // The path's start with its fingers is the problem's start (plan rule 5).
    problem.start = result.path.front().pose;
    if (!fingers_O.empty()) {
        problem.fingerCount = static_cast<int>(fingers_O.size());
        problem.initialFingers.clear();
        for (const Contact& finger : fingers_O) problem.initialFingers.push_back(finger.point);
    }
    Plan plan;
    plan.problemName = problem.name;
    for (std::size_t k = 0; k < result.path.size(); ++k) {
        const IntegrationState& state = result.path[k];
        PlanStep step;
        step.pose = state.pose;
        step.event = k == 0 ? PlanEvent::kStart : PlanEvent::kMove;
        FingerForces placedForces;
        for (std::size_t i = 0; i < fingers.size(); ++i) {
            if (fingers[i]) placedForces.push_back(state.fingerForces.at(i));
        }
        for (int f = 0; f < problem.fingerCount; ++f) {
            const auto i = static_cast<std::size_t>(f);
            step.fingers.push_back(i < fingers_O.size() ? std::optional<Vector2>(fingers_O[i].point) : std::nullopt);
            step.fingerForces.push_back(i < fingers_O.size() ? placedForces[i] : std::nullopt);
        }
        for (std::size_t i = 0; i < state.contacts_W.size(); ++i) {
            step.envContacts.push_back(
                {state.contacts_W[i].point, state.contacts_W[i].normal, state.mode[i], state.environmentForces[i]});
        }
        plan.steps.push_back(std::move(step));
    }
    const PlanCheckReport report = checkPlan(problem, plan);
    std::string violations;
    for (const PlanViolation& violation : report.violations) violations += formatViolation(violation) + "\n";
    EXPECT_TRUE(report.valid()) << formatSummary(report) << "\n" << violations;
}

// integrate() with the recorded step count, and step() applied that many times, reproduce the path.
void expectExactReplay(const ForwardIntegrator& integrator, ManipulationData& data, const IntegrationResult& original,
                       const FingerContacts& fingers_O) {
    const Pose2 start = original.path.front().pose;
    const IntegrationResult replay = integrator.integrate(data, start, fingers_O, original.command, original.steps());
    ASSERT_EQ(replay.path.size(), original.path.size());
    for (std::size_t k = 0; k < replay.path.size(); ++k) {
        EXPECT_EQ(replay.path[k].pose.translation, original.path[k].pose.translation) << k;
        EXPECT_EQ(replay.path[k].pose.theta, original.path[k].pose.theta) << k;
        EXPECT_EQ(replay.path[k].mode, original.path[k].mode) << k;
        EXPECT_EQ(replay.path[k].environmentForces, original.path[k].environmentForces) << k;
        EXPECT_EQ(replay.path[k].fingerForces, original.path[k].fingerForces) << k;
    }
    Pose2 X = start;
    for (std::size_t k = 0; k < original.steps(); ++k) {
        const StepResult step = integrator.step(data, X, fingers_O, original.command);
        ASSERT_TRUE(step.moved) << k;
        X = step.next;
        EXPECT_EQ(X.translation, original.path[k + 1].pose.translation) << k;
        EXPECT_EQ(X.theta, original.path[k + 1].pose.theta) << k;
    }
}

// Pushed right along the floor (mode rr, finger on the left face) the block stops at a wall at
// x = wall: its right face ends on the wall within the back-off window, the wall contacts are in
// the final state. Several wall positions make the contact appear both at a small gap and already
// penetrating after a full step.
TEST(ForwardIntegrator, SlidingBlockStopsOnTheWall) {
    for (const double wall : {3.0, 3.037, 3.061, 3.1}) {
        const Problem problem = blockOnFloor({box(wall, 0.0, wall + 1.0, 3.0)});
        const ContactDetector detector(problem.objectPieces, environmentOf(problem));
        ForwardIntegrator integrator(problem, detector);
        ManipulationData data(MechanicsModel::fromProblem(problem));
        const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0)};
        const ContactMode mode = ContactMode::fromString("rr");
        ASSERT_EQ(detector.contacts(problem.start).size(), 2u);
        const IntegrationResult result = integrator.integrate(data, problem.start, mode, fingers, Pose2(6.0, 0.5, 0.0));
        EXPECT_EQ(result.stop, IntegrationStop::kNewContact) << integrationStopName(result.stop);
        const IntegrationState& last = result.path.back();
        EXPECT_NEAR(last.pose.x(), wall - 1.0, kWindow) << "wall " << wall;
        EXPECT_NEAR(last.pose.y(), 0.5, 1e-9);
        EXPECT_NEAR(last.pose.theta, 0.0, 1e-9);
        int onWall = 0;
        for (const Contact& c : last.contacts_W) {
            if (c.normal.x() < -0.99) {
                ++onWall;
                EXPECT_LE(std::abs(c.distance), kWindow);
            }
        }
        EXPECT_EQ(onWall, 2);
        // While sliding the floor contacts right-slide and carry friction against the motion.
        EXPECT_EQ(result.path.front().mode.toString(), "rr");
        expectValidPath(problem, detector, result, fingers);
        expectExactReplay(integrator, data, result, fingers);
    }
}

// Problem 01: pivoting the 2 x 2 block about its bottom-right corner (that contact fixed, the
// other separating) with a finger on the left face and one on top. The target lies beyond the
// quarter turn, so the pivot runs until the right face lands on the table: theta = -pi/2, centre
// (4, 1), the new contact on the boundary. The table's friction is raised from 0.3 to 0.8 (as in
// problem 06): with 0.3 the corner cannot take the fingers' horizontal push in the first and last
// tenths of the turn (checked with the mode QP along the pivot), so the quasi-static pivot would
// stop early with kNoFeasibleMotion.
TEST(ForwardIntegrator, PivotStopsWhenTheNextFaceLands) {
    Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    problem.muEnvironment = 0.8;
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-1.0, 0.9, 1.0, 0.0), finger(0.5, 1.0, 0.0, -1.0)};
    const ContactMode mode = modeAt(detector, problem.start, [](const Contact& c) {
        return c.point.x() > 2.5 ? ContactState::kFixed : ContactState::kSeparate;
    });
    const IntegrationResult result = integrator.integrate(data, problem.start, mode, fingers, Pose2(4.5, 1.0, -2.2));
    EXPECT_EQ(result.stop, IntegrationStop::kNewContact) << integrationStopName(result.stop);
    const Pose2& last = result.path.back().pose;
    EXPECT_NEAR(last.theta, -kPi / 2.0, 1e-3);
    EXPECT_TRUE(matricesNear(last.translation, Vector2(4.0, 1.0), 2e-3));
    // The pivot corner never moved.
    for (const IntegrationState& state : result.path) {
        EXPECT_TRUE(matricesNear(state.pose.transformPoint(Vector2(1.0, -1.0)), Vector2(3.0, 0.0), 1e-9));
    }
    EXPECT_GT(result.steps(), 5u);
    expectValidPath(problem, detector, result, fingers);
    expectExactReplay(integrator, data, result, fingers);
}

// A finger limited to 2 N cannot push the 10 N block (the floor friction alone needs 3 N): the
// mode QP is infeasible at the start and the integration stops there.
TEST(ForwardIntegrator, WeakFingerCannotPush) {
    Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    problem.fingerMaxNormalForce = 2.0;
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0)};
    const ContactMode mode(std::vector<ContactState>(detector.contacts(problem.start).size(), ContactState::kRightSlide));
    const IntegrationResult result = integrator.integrate(data, problem.start, mode, fingers, Pose2(3.0, 1.0, 0.0));
    EXPECT_EQ(result.stop, IntegrationStop::kNoFeasibleMotion);
    EXPECT_EQ(result.steps(), 0u);
    EXPECT_EQ(result.path.front().pose.translation, problem.start.translation);
}

// Property 1 (projection): a start on the mode manifold that is the target, or the closest point
// of the manifold to it, is returned unchanged with zero steps.
TEST(ForwardIntegrator, ProjectionFixesPointsOfTheManifold) {
    const Problem problem = blockOnFloor({});
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0)};
    const ContactMode rr = ContactMode::fromString("rr");
    const IntegrationResult atTarget = integrator.integrate(data, problem.start, rr, fingers, problem.start);
    EXPECT_EQ(atTarget.stop, IntegrationStop::kReachedTarget);
    EXPECT_EQ(atTarget.steps(), 0u);
    // Sliding right cannot approach a target on the left: the start is its projection.
    const IntegrationResult behind = integrator.integrate(data, problem.start, rr, fingers, Pose2(-2.0, 0.5, 0.0));
    EXPECT_EQ(behind.stop, IntegrationStop::kFixedPoint);
    EXPECT_EQ(behind.steps(), 0u);
    EXPECT_EQ(behind.path.front().pose.translation, problem.start.translation);
    expectValidPath(problem, detector, behind, fingers);
    // A reachable target on the floor is reached.
    const IntegrationResult ahead = integrator.integrate(data, problem.start, rr, fingers, Pose2(1.5, 0.5, 0.0));
    EXPECT_EQ(ahead.stop, IntegrationStop::kReachedTarget);
    EXPECT_NEAR(ahead.path.back().pose.x(), 1.5, 1e-3 * problem.characteristicLength());
    expectValidPath(problem, detector, ahead, fingers);
}

// Problem 07 (planar): one finger under the block pushes it up the left corridor toward a target
// straight ahead; the weighted distance to the target decreases at every step and it is reached.
TEST(ForwardIntegrator, PlanarPushMovesTowardTheTarget) {
    const Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    ASSERT_TRUE(detector.contacts(problem.start).empty());
    const FingerContacts fingers{finger(0.0, -1.0, 0.0, 1.0)};
    const Pose2 target(-2.0, -0.25, 0.0);
    const IntegrationResult result = integrator.integrate(data, problem.start, ContactMode(), fingers, target);
    EXPECT_EQ(result.stop, IntegrationStop::kReachedTarget) << integrationStopName(result.stop);
    double previous = std::numeric_limits<double>::infinity();
    for (const IntegrationState& state : result.path) {
        const double distance = weightedDistance(state.pose, target, problem.characteristicLength());
        EXPECT_LT(distance, previous);
        previous = distance;
    }
    EXPECT_LE(previous, 2e-3 * problem.characteristicLength());
    // Pushing through the centre: the finger force is the support's f_max, straight up.
    EXPECT_TRUE(matricesNear(result.path.front().fingerForces[0].value_or(Vector2::Zero()), Vector2(problem.supportMaxForce, 0.0), 1e-6));
    expectValidPath(problem, detector, result, fingers);
    expectExactReplay(integrator, data, result, fingers);
}

// Sliding past the end of a short table (x <= 3): the right corner's contact hands over from
// "block corner on the table top" to "table corner under the block's bottom face" and keeps its
// right-slide state, so the push goes on past x = 2 (neither a new nor a lost contact). It ends
// once the weight no longer stays between the two supports (the block would tip off the table
// corner around x = 3), with every state still balanced.
TEST(ForwardIntegrator, SlidingPastATableCornerKeepsTheContact) {
    Problem problem = blockOnFloor({});
    problem.environment = {{"table", box(-10.0, -1.0, 3.0, 0.0)}};
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0)};
    const IntegrationResult result =
        integrator.integrate(data, problem.start, ContactMode::fromString("rr"), fingers, Pose2(6.0, 0.5, 0.0));
    EXPECT_NE(result.stop, IntegrationStop::kNewContact) << integrationStopName(result.stop);
    EXPECT_NE(result.stop, IntegrationStop::kContactLost) << integrationStopName(result.stop);
    EXPECT_GT(result.path.back().pose.x(), 2.5) << integrationStopName(result.stop) << " after " << result.steps();
    EXPECT_LT(result.path.back().pose.x(), 3.0 + 0.1);
    for (const IntegrationState& state : result.path) EXPECT_NEAR(state.pose.theta, 0.0, 1e-9);
    expectValidPath(problem, detector, result, fingers);
    expectExactReplay(integrator, data, result, fingers);
}

// Two fingers push the block right; a ceiling starting at x = 3, 5 cm above the block, leaves the
// block through but not the disk of the finger on its top face (radius 0.15): the integration
// stops before the step that would collide it, with that finger still clear.
TEST(ForwardIntegrator, FingerCollisionStopsBeforeTheStep) {
    const Problem problem = blockOnFloor({box(3.0, 1.05, 6.0, 2.0)});
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0), finger(0.0, 0.5, 0.0, -1.0)};
    const IntegrationResult result =
        integrator.integrate(data, problem.start, ContactMode::fromString("rr"), fingers, Pose2(6.0, 0.5, 0.0));
    EXPECT_EQ(result.stop, IntegrationStop::kFingerCollision) << integrationStopName(result.stop);
    const Pose2& last = result.path.back().pose;
    const double tolerance = integrator.parameters().fingerTolerance;
    for (const Contact& f : placedContacts(fingers)) {
        EXPECT_GE(detector.fingerClearance(last.transformPoint(f.point), problem.fingerRadius), -tolerance);
    }
    // The disk touches the ceiling when its centre passes x = 3 - sqrt(0.15^2 - 0.05^2) ~ 2.859;
    // the last pose is within one step of that.
    const double touch = 3.0 - std::sqrt(0.15 * 0.15 - 0.05 * 0.05);
    EXPECT_LT(last.x(), touch + tolerance);
    EXPECT_GT(last.x(), touch - 0.1 * problem.characteristicLength() - 1e-9);
    expectValidPath(problem, detector, result, fingers);
}

// A finger that would leave its workspace box stops the motion before the step (kLeftWorkspace),
// finger i held to workspace i by its index: with finger 0 lifted, the pushing finger 1 is bound by
// workspace 1 (matched in order instead, it would take workspace 0's).
TEST(ForwardIntegrator, FingerWorkspaceBoundsTheMotion) {
    const Box2 anywhere{Vector2(-5.0, -5.0), Vector2(5.0, 5.0)};
    const Box2 left{Vector2(-5.0, -5.0), Vector2(1.0, 5.0)};
    for (const bool lifted : {false, true}) {
        Problem problem = blockOnFloor({});
        problem.fingerWorkspaces = lifted ? std::vector<Box2>{anywhere, left} : std::vector<Box2>{left, anywhere};
        const ContactDetector detector(problem.objectPieces, environmentOf(problem));
        ForwardIntegrator integrator(problem, detector);
        ManipulationData data(MechanicsModel::fromProblem(problem));
        // The pusher on the left face is confined to x <= 1: finger 0 beside finger 1 on the top
        // face, or finger 1 alone.
        const Contact pusher = finger(-1.0, 0.0, 1.0, 0.0);
        const FingerContacts fingers = lifted ? FingerContacts{std::nullopt, pusher}
                                              : FingerContacts{pusher, finger(0.0, 0.5, 0.0, -1.0)};
        const IntegrationResult result =
            integrator.integrate(data, problem.start, ContactMode::fromString("rr"), fingers, Pose2(6.0, 0.5, 0.0));
        EXPECT_EQ(result.stop, IntegrationStop::kLeftWorkspace) << integrationStopName(result.stop);
        // The pusher sits at x - 1 and must stay at or below 1.
        EXPECT_LE(result.path.back().pose.x() - 1.0, 1.0) << lifted;
        EXPECT_GT(result.path.back().pose.x() - 1.0, 1.0 - 0.2) << lifted;
    }
}

// The step budget bounds the path; terminate() stops it at once.
TEST(ForwardIntegrator, BudgetAndTermination) {
    const Problem problem = blockOnFloor({});
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0)};
    const ContactMode rr = ContactMode::fromString("rr");
    const IntegrationResult limited = integrator.integrate(data, problem.start, rr, fingers, Pose2(6.0, 0.5, 0.0), 3);
    EXPECT_EQ(limited.stop, IntegrationStop::kStepLimit);
    EXPECT_EQ(limited.steps(), 3u);
    const IntegrationResult stopped =
        integrator.integrate(data, problem.start, rr, fingers, Pose2(6.0, 0.5, 0.0), 0, [] { return true; });
    EXPECT_EQ(stopped.stop, IntegrationStop::kTerminated);
    EXPECT_EQ(stopped.steps(), 0u);
    EXPECT_STREQ(integrationStopName(IntegrationStop::kChattering), "chattering");
}

// A mode with more states than contacts, and more fingers than workspaces, are rejected.
TEST(ForwardIntegrator, RejectsAModeOfTheWrongSize) {
    const Problem problem = blockOnFloor({});
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    CMGP_EXPECT_THROW_WITH(integrator.integrate(data, problem.start, ContactMode::fromString("rrr"), {}, Pose2()),
                           "3 states");
    ForwardIntegratorParameters bad;
    bad.maxStepL1 = 0.3;
    CMGP_EXPECT_THROW_WITH(ForwardIntegrator(problem, detector, bad), "maxStepL1");

    // Finger i is held to workspace i: a finger without one is an error, not an unbounded finger.
    Problem confined = problem;
    confined.fingerWorkspaces.assign(2, Box2{Vector2(-5.0, -5.0), Vector2(5.0, 5.0)});
    const ForwardIntegrator held(confined, detector);
    const FingerContacts three{finger(-1.0, 0.0, 1.0, 0.0), std::nullopt, std::nullopt};
    const auto integrateThree = [&] {
        held.integrate(data, problem.start, ContactMode::fromString("rr"), three, Pose2(3.0, 0.5, 0.0));
    };
    CMGP_EXPECT_THROW_WITH(integrateThree(), "3 fingers but 2 finger workspaces");
}

// The model's integrator is shared and the data is scratch only: one data that has already
// solved other QPs gives the same path, bit for bit, as a fresh one; a bad mode-QP tunable is
// rejected when the model is built, not when a data is first made.
TEST(ManipulationModel, DataIsScratchOnly) {
    const ManipulationModel model(blockOnFloor({box(3.0, 0.0, 4.0, 3.0)}));
    const FingerContacts fingers{finger(-1.0, 0.0, 1.0, 0.0)};
    const Pose2& start = model.problem().start;
    ManipulationData used = model.createData();
    model.integrator().integrate(used, start, ContactMode::fromString("rr"), fingers, Pose2(-2.0, 0.5, 0.3));
    ManipulationData fresh = model.createData();
    const IntegrationResult a =
        model.integrator().integrate(used, start, ContactMode::fromString("rr"), fingers, Pose2(6.0, 0.5, 0.0));
    const IntegrationResult b =
        model.integrator().integrate(fresh, start, ContactMode::fromString("rr"), fingers, Pose2(6.0, 0.5, 0.0));
    ASSERT_GT(a.steps(), 0u);
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t k = 0; k < a.path.size(); ++k) EXPECT_EQ(a.path[k].pose.vector(), b.path[k].pose.vector());

    PhysicsParameters bad = model.parameters();
    bad.modeQp.forceRegularization = 0.0;
    CMGP_EXPECT_THROW_WITH(ManipulationModel(model.problem(), bad), "forceRegularization");
}

// threadData() belongs to the calling thread, and is made again when the thread asks for another
// model's (here one of another mass, so the data's mechanics tell the two apart).
TEST(ManipulationModel, ThreadDataBelongsToTheCallingThread) {
    const ManipulationModel light(blockOnFloor({}));
    Problem heavyBlock = blockOnFloor({});
    heavyBlock.mass = 2.0;
    const ManipulationModel heavy(heavyBlock);
    const ManipulationData* mine = &light.threadData();
    EXPECT_EQ(&light.threadData(), mine);
    bool distinct = false;
    std::thread([&] { distinct = &light.threadData() != mine; }).join();
    EXPECT_TRUE(distinct);
    EXPECT_EQ(heavy.threadData().modeQp().model().gravityForce_W, heavy.mechanics().gravityForce_W);
    EXPECT_EQ(light.threadData().modeQp().model().gravityForce_W, light.mechanics().gravityForce_W);
    EXPECT_NE(light.mechanics().gravityForce_W, heavy.mechanics().gravityForce_W);
}

// Problem 05, the state the planner reached with seed 9 right after relocating a finger (before
// contacts had to touch to carry force): the block rests on the ledge, 6 mm from the wall on its
// right. The mode "ssll" made the wall's corner slide along the block's right face, closing the
// gap in one step while carrying force across it; now that contact carries nothing, the fingers
// alone cannot move the block that way, and the motion is infeasible. The planner's modes at this
// pose never let that contact touch.
TEST(ForwardIntegrator, ContactAcrossAGapCarriesNoForce) {
    const Problem problem = loadProblem(test::problemPath("05_obstacle_course"));
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const Pose2 start(-1.0059253106235342, 1.4999660734669547, -6.7850764279672043e-05);
    const std::vector<Contact> contacts = detector.contacts(start);
    ASSERT_EQ(contacts.size(), 4u);
    EXPECT_GT(contacts[3].distance, 5e-3);
    const FingerContacts fingers{finger(0.5, 0.36239080286435255, -1.0, 0.0),
                                       finger(-0.5, 0.20135359281359566, 1.0, 0.0)};
    const Pose2 target(2.5, 1.5, start.theta);
    const IntegrationResult across =
        integrator.integrate(data, start, ContactMode::fromString("ssll"), fingers, target);
    EXPECT_EQ(across.steps(), 0u);
    EXPECT_EQ(across.stop, IntegrationStop::kNoFeasibleMotion);
    const ManipulationModel model(problem);
    const std::vector<EnumeratedMode> modes = model.modes(contacts, start);
    ASSERT_FALSE(modes.empty());
    for (const EnumeratedMode& mode : modes) EXPECT_EQ(mode.mode[3], ContactState::kSeparate) << mode.mode.toString();
}

// Planar, the 1 x 2 block of problem 07 in free space, grasped at the middles of its long faces and
// turned in place from theta = 3 by +0.6 rad: the turn passes theta = pi, where the returned angles
// wrap into [-pi, pi) (the range of OMPL's SO(2)), and goes on to the target 3.6 - 2 pi. A step is
// periodic in theta: from theta - 2 pi it takes the same step (the 2 pi window of the command's
// thetaCentre = 3.3 unwraps both alike).
TEST(ForwardIntegrator, TurningThroughPiWrapsAndGoesOn) {
    Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    problem.environment.clear();
    problem.fingerCount = 2;
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    const FingerContacts fingers{finger(-0.5, 0.0, 1.0, 0.0), finger(0.5, 0.0, -1.0, 0.0)};
    const Pose2 start(0.0, 0.0, 3.0);
    const IntegrationResult result = integrator.integrate(data, start, ContactMode(), fingers, Pose2(0.0, 0.0, 3.6));
    EXPECT_EQ(result.stop, IntegrationStop::kReachedTarget) << integrationStopName(result.stop);
    EXPECT_NEAR(result.command.thetaCentre, 3.3, 1e-12);
    bool wrapped = false;
    for (const IntegrationState& state : result.path) {
        EXPECT_GE(state.pose.theta, -kPi);
        EXPECT_LT(state.pose.theta, kPi);
        EXPECT_TRUE(matricesNear(state.pose.translation, Vector2::Zero(), 1e-9));
        wrapped = wrapped || state.pose.theta < 0.0;
    }
    EXPECT_TRUE(wrapped);
    EXPECT_NEAR(wrapAngle(result.path.back().pose.theta - 3.6), 0.0, integrator.parameters().reachedTolerance);
    expectValidPath(problem, detector, result, fingers);
    expectExactReplay(integrator, data, result, fingers);
    for (std::size_t k = 0; k < result.steps(); ++k) {
        const Pose2& X = result.path[k].pose;
        const StepResult step = integrator.step(data, X, fingers, result.command);
        const StepResult shifted =
            integrator.step(data, Pose2(X.translation, X.theta - 2.0 * kPi), fingers, result.command);
        ASSERT_TRUE(step.moved && shifted.moved) << k;
        EXPECT_TRUE(matricesNear(shifted.next.translation, step.next.translation, 1e-12)) << k;
        EXPECT_NEAR(wrapAngle(shifted.next.theta - step.next.theta), 0.0, 1e-12) << k;
        EXPECT_EQ(shifted.from.mode, step.from.mode) << k;
    }
}

// Planar: the 1 x 2 block of problem 07 tilted on one corner against a straight wall (the floor
// box seen from above) slides that corner along it while turning. The exact motion of a contact
// sliding about a centre of rotation below the surface dips into it by ~h^2 / 2R per step (above
// it, lifts off as much); the step's corrector and halving keep the sliding corner on the wall:
// penetration at most 1e-4 and a gap at most half the contact band (5 mm) at every state.
TEST(ForwardIntegrator, CurvedSlidingKeepsTheContactOnTheSurface) {
    Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    problem.environment = {{"wall", box(-10.0, -1.0, 10.0, 0.0)}};
    const ContactDetector detector(problem.objectPieces, environmentOf(problem));
    ForwardIntegrator integrator(problem, detector);
    ManipulationData data(MechanicsModel::fromProblem(problem));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int longRuns = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const double theta = 0.5 * unit(rng);
        double lowest = std::numeric_limits<double>::infinity();
        for (const Vector2& v : problem.objectPieces.front()) {
            lowest = std::min(lowest, Pose2(0.0, 0.0, theta).transformPoint(v).y());
        }
        const Pose2 X(0.0, -lowest, theta);
        const Outline::Point p = problem.objectOutline.at(0.5 * (unit(rng) + 1.0) * problem.objectOutline.perimeter());
        const FingerContacts fingers{finger(p.point.x(), p.point.y(), p.inwardNormal.x(), p.inwardNormal.y())};
        if (detector.contacts(X).size() != 1 ||
            detector.fingerClearance(X.transformPoint(fingers[0]->point), problem.fingerRadius) < 0.0) {
            continue;
        }
        for (const char* slide : {"r", "l"}) {
            const Pose2 target(X.x() + 2.0 * unit(rng), X.y() + unit(rng), X.theta + unit(rng));
            const IntegrationResult result =
                integrator.integrate(data, X, ContactMode::fromString(slide), fingers, target);
            if (result.steps() >= 3) ++longRuns;
            for (const IntegrationState& state : result.path) {
                ASSERT_FALSE(state.contacts_W.empty());
                double closest = std::numeric_limits<double>::infinity();
                for (const Contact& c : state.contacts_W) closest = std::min(closest, c.distance);
                EXPECT_GE(closest, -kWindow);
                EXPECT_LE(closest, 0.5 * detector.parameters().contactBand);
            }
            expectValidPath(problem, detector, result, fingers);
            expectExactReplay(integrator, data, result, fingers);
        }
    }
    EXPECT_GE(longRuns, 10);
}

// Random integrations in the planar corridor scene of problem 07 and on the floor of problem 01:
// random start contacts (the block dropped onto a wall or the floor at a random angle), every
// enumerated mode, random fingers on the outline and random targets. Every path satisfies the
// invariants and replays exactly.
TEST(ForwardIntegrator, RandomIntegrationsKeepTheInvariants) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int moved = 0;
    for (const char* stem : {"07_narrow_passage_pushing", "01_move_and_pivot_block"}) {
        const Problem problem = loadProblem(test::problemPath(stem));
        const ContactDetector detector(problem.objectPieces, environmentOf(problem));
        ForwardIntegrator integrator(problem, detector);
        ManipulationData data(MechanicsModel::fromProblem(problem));
        const double l = problem.characteristicLength();
        for (int trial = 0; trial < 12; ++trial) {
            // Move the tilted block until it touches (the left wall of the corridor, or the table):
            // bisection on the signed distance from a clear pose.
            const bool planar = problem.worldType == WorldType::kPlanar;
            Pose2 X(problem.start.x() + (planar ? 0.0 : 0.3 * unit(rng)), problem.start.y(), 0.3 * unit(rng));
            const Vector2 drop = planar ? Vector2(-1.0, 0.0) : Vector2(0.0, -1.0);
            double lo = planar ? 0.0 : -0.5;
            double hi = 1.5;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                const Pose2 trialPose(X.translation + mid * drop, X.theta);
                (detector.signedDistance(trialPose, 1.0) < -0.5 * kWindow ? hi : lo) = mid;
            }
            X = Pose2(X.translation + lo * drop, X.theta);
            const std::vector<Contact> contacts_O = toObjectFrame(detector.contacts(X), X);
            ModeEnumerationParameters enumeration;
            enumeration.characteristicLength = l;
            const std::vector<EnumeratedMode> modes = enumerateContactModes(contacts_O, enumeration);
            const EnumeratedMode& pick = modes[static_cast<std::size_t>(trial) % modes.size()];
            // Finger f is off the object when its random spot would collide.
            FingerContacts fingers(static_cast<std::size_t>(problem.fingerCount));
            for (std::size_t f = 0; f < fingers.size(); ++f) {
                const Outline::Point p =
                    problem.objectOutline.at(0.5 * (unit(rng) + 1.0) * problem.objectOutline.perimeter());
                Contact c;
                c.point = p.point;
                c.normal = p.inwardNormal;
                if (detector.fingerClearance(X.transformPoint(c.point), problem.fingerRadius) > 0.0) fingers[f] = c;
            }
            const Pose2 target(X.x() + unit(rng), X.y() + unit(rng), X.theta + unit(rng));
            const IntegrationResult result = integrator.integrate(data, X, pick.mode, fingers, target);
            if (result.steps() > 0) ++moved;
            expectValidPath(problem, detector, result, fingers);
            expectExactReplay(integrator, data, result, fingers);
        }
    }
    EXPECT_GT(moved, 5);
}

}  // namespace
}  // namespace cmgp
