// The manipulation state space, control space, propagator and validity checker on the reference
// problems: OMPL's sanity checks, the eq. (8) metric, workspace-respecting sampling, control
// serialization, and step-wise propagation reproducing the forward integrator exactly.

#include <gtest/gtest.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/control/PathControl.h>

#include <limits>
#include <memory>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/spaces/ManipulationGoal.h"
#include "cmgp/spaces/QuasistaticPropagator.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

TEST(ManipulationStateSpace, PassesOmplSanityChecksOnEveryReferenceProblem) {
    for (const std::string& path : test::referenceProblemPaths()) {
        ManipulationSetup setup(loadProblem(path));
        setup.setup();
        EXPECT_NO_THROW(setup.getStateSpace()->sanityChecks()) << path;
        EXPECT_EQ(setup.getStateSpace()->getDefaultProjection()->getDimension(), 2u) << path;
    }
}

TEST(ManipulationStateSpace, DistanceIsTheWeightedSe2MetricPlusFingers) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    const auto& space = setup.manipulationSpace();
    ompl::base::ScopedState<> a(space);
    ompl::base::ScopedState<> b(space);
    ManipulationStateSpace::setPose(a.get(), Pose2(0.0, 0.0, 0.0));
    ManipulationStateSpace::setPose(b.get(), Pose2(3.0, 4.0, 3.0));
    for (unsigned int i = 0; i < space->fingerCount(); ++i) {
        ManipulationStateSpace::setFinger(a.get(), i, 1.0);
        ManipulationStateSpace::setFinger(b.get(), i, 1.0);
    }
    // |dp| = 5 and w_r |dtheta| with the state space's w_r = 1: 5 + 3.
    EXPECT_NEAR(space->distance(a.get(), b.get()), 8.0, 1e-12);
    // theta wraps: 3 and -3 are 2 pi - 6 apart.
    ManipulationStateSpace::setPose(b.get(), Pose2(0.0, 0.0, -3.0));
    ManipulationStateSpace::setPose(a.get(), Pose2(0.0, 0.0, 3.0));
    EXPECT_NEAR(space->distance(a.get(), b.get()), 2.0 * M_PI - 6.0, 1e-12);
}

TEST(ManipulationStateSpace, StatesAreAllocatedAsItsStateType) {
    // The accessors downcast to StateType; a plain CompoundState (CompoundStateSpace's allocation)
    // made that undefined behaviour, which clang's UBSan reported on every planner run. Copies and
    // space-information allocations go through allocState() too.
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    const auto& space = setup.manipulationSpace();
    ompl::base::State* state = space->allocState();
    EXPECT_NE(dynamic_cast<ManipulationStateSpace::StateType*>(state), nullptr);
    ompl::base::State* copy = setup.getSpaceInformation()->cloneState(state);
    EXPECT_NE(dynamic_cast<ManipulationStateSpace::StateType*>(copy), nullptr);
    space->freeState(copy);
    space->freeState(state);
}

TEST(ManipulationStateSpace, SamplingRespectsWorkspacesAndForbiddenSegments) {
    // Problem 06 confines finger 1 to x <= 0 and finger 2 to x >= 0 (world frame); problem 02
    // forbids the blade's short edges.
    for (const char* name : {"06_inhand_t_shape", "02_pick_up_blade"}) {
        ManipulationSetup setup(loadProblem(test::problemPath(name)));
        setup.setup();
        const auto& space = setup.manipulationSpace();
        const Problem& problem = setup.model().problem();
        auto sampler = space->allocStateSampler();
        ompl::base::ScopedState<> s(space);
        for (int k = 0; k < 5000; ++k) {
            sampler->sampleUniform(s.get());
            const Pose2 X = ManipulationStateSpace::pose(s.get());
            for (unsigned int i = 0; i < space->fingerCount(); ++i) {
                const std::optional<double> f = ManipulationStateSpace::fingerCoordinate(s.get(), i);
                if (!f) continue;
                ASSERT_TRUE(space->perimeterSpace().isAllowed(*f)) << name;
                if (!problem.fingerWorkspaces.empty()) {
                    ASSERT_TRUE(problem.fingerWorkspaces[i].contains(
                        X.transformPoint(problem.objectOutline.at(*f).point), 1e-12))
                        << name;
                }
            }
        }
    }
}

// Problem 01 with workspaces: finger 1, held on the block's left face, must stay at x <= 2.4 and
// finger 0 at x >= 2.3. The integrator holds finger i to workspace i by its index, whichever
// fingers are lifted (matched in order instead, the lone finger 1 would fit workspace 0 once it
// leaves workspace 1).
TEST(ManipulationStateSpace, EdgesEndWhereAFingerLeavesItsOwnWorkspace) {
    Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    problem.fingerWorkspaces = {Box2{{2.3, -10.0}, {10.0, 10.0}}, Box2{{-10.0, -10.0}, {2.4, 10.0}}};
    ManipulationSetup setup(problem);
    setup.setup();
    const auto& space = setup.manipulationSpace();
    const double leftFace = 0.875 * problem.objectOutline.perimeter();
    const Vector2 p_OF = setup.model().fingerContact(leftFace).point;
    ASSERT_NEAR(p_OF.x(), -1.0, 1e-12);
    ompl::base::ScopedState<> fingers(space);
    ManipulationStateSpace::setPose(fingers.get(), problem.start);
    ManipulationStateSpace::setFinger(fingers.get(), 0, std::nullopt);
    ManipulationStateSpace::setFinger(fingers.get(), 1, leftFace);
    const FingerContacts lifted = space->fingerContacts(fingers.get());
    ASSERT_FALSE(lifted[0].has_value());

    // Pushing the block right along the table from x = 2 toward x = 4 under sliding "rr": the edge
    // ends at the last pose before finger 1 passes x = 2.4, at most one step (|dx| <= maxStepL1)
    // short of x = 3.4.
    ManipulationData data = setup.model().createData();
    const ContactMode rr = ContactMode::fromString("rr");
    const Pose2 target(4.0, 1.0, 0.0);
    const IntegrationResult edge = setup.model().integrator().integrate(data, problem.start, rr, lifted, target);
    ASSERT_GE(edge.steps(), 1u);
    EXPECT_EQ(edge.stop, IntegrationStop::kLeftWorkspace) << integrationStopName(edge.stop);
    for (const IntegrationState& state : edge.path) {
        EXPECT_TRUE(problem.fingerWorkspaces[1].contains(state.pose.transformPoint(p_OF))) << state.pose.x();
    }
    EXPECT_GT(edge.path.back().pose.x(), 3.4 - setup.model().parameters().integrator.maxStepL1);

    // Without workspaces the same push goes on past x = 3.4.
    ManipulationSetup unconfined(loadProblem(test::problemPath("01_move_and_pivot_block")));
    unconfined.setup();
    ManipulationData unconfinedData = unconfined.model().createData();
    const IntegrationResult free =
        unconfined.model().integrator().integrate(unconfinedData, problem.start, rr, lifted, target);
    EXPECT_NE(free.stop, IntegrationStop::kLeftWorkspace);
    EXPECT_GT(free.path.back().pose.x(), 3.5);
}

TEST(ContactModeControlSpace, SerializationRoundTripsEveryKind) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const auto& cs = setup.getControlSpace();
    ompl::control::Control* move = cs->allocControl();
    ompl::control::Control* back = cs->allocControl();
    auto* m = move->as<ControlType>();
    m->kind = Kind::kMove;
    m->move.target = Pose2(1.25, -0.5, 7.0);
    FeatureMode fm;
    fm.feature.kind = ContactFeature::Kind::kEnvironmentVertex;
    fm.feature.objectIndex = 3;
    fm.feature.environmentRing = 1;
    fm.feature.environmentIndex = 7;
    fm.state = ContactState::kLeftSlide;
    m->move.mode = {fm, fm};
    m->move.mode[1].state = ContactState::kSeparate;
    std::vector<unsigned char> buffer(cs->getSerializationLength());
    cs->serialize(buffer.data(), move);
    cs->deserialize(back, buffer.data());
    EXPECT_TRUE(cs->equalControls(move, back));

    m->kind = Kind::kRelocate;
    m->fingers = {0.5, std::nullopt};
    cs->serialize(buffer.data(), move);
    cs->deserialize(back, buffer.data());
    EXPECT_TRUE(cs->equalControls(move, back));
    EXPECT_EQ(back->as<ControlType>()->fingers[1], std::nullopt);

    cs->nullControl(back);
    EXPECT_EQ(back->as<ControlType>()->kind, Kind::kHold);
    EXPECT_FALSE(cs->equalControls(move, back));
    cs->copyControl(back, move);
    EXPECT_TRUE(cs->equalControls(move, back));
    cs->freeControl(move);
    cs->freeControl(back);
}

// Propagates `result.command` step by step from `start` (an OMPL state with the integration's start
// pose and fingers) with the QuasistaticPropagator: every step's pose must equal the integrator's
// bit for bit, and OMPL's PathControl::check() must accept the edge.
void expectStepwisePropagationReproduces(ManipulationSetup& setup, const ompl::base::ScopedState<>& start,
                                         const IntegrationResult& result) {
    ompl::control::Control* control = setup.getControlSpace()->allocControl();
    control->as<ControlType>()->kind = Kind::kMove;
    control->as<ControlType>()->move = result.command;
    QuasistaticPropagator propagator(setup.getSpaceInformation());
    ompl::base::ScopedState<> state(start);
    for (std::size_t k = 1; k <= result.steps(); ++k) {
        propagator.propagate(state.get(), control, 1.0, state.get());
        const Pose2 expected = result.path[k].pose;
        const Pose2 actual = ManipulationStateSpace::pose(state.get());
        EXPECT_EQ(actual.translation, expected.translation) << k;
        EXPECT_EQ(actual.theta, expected.theta) << k;
    }
    ompl::base::ScopedState<> end(start);
    ManipulationStateSpace::setPose(end.get(), result.path.back().pose);
    ompl::control::PathControl path(setup.getSpaceInformation());
    path.append(start.get());
    path.append(end.get(), control, static_cast<double>(result.steps()));
    EXPECT_TRUE(path.check());
    setup.getControlSpace()->freeControl(control);
}

TEST(QuasistaticPropagator, StepwisePropagationReproducesTheIntegrator) {
    // Problem 01: push the block along the table with both fingers on its left face; OMPL
    // propagates one step per call, which must give bit-identical poses to integrate().
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const auto& space = setup.manipulationSpace();
    const ManipulationModel& model = setup.model();
    const Problem& problem = model.problem();
    ompl::base::ScopedState<> start(space);
    ManipulationStateSpace::setPose(start.get(), problem.start);
    const double left = problem.objectOutline.project(Vector2(-1.0, -0.5));
    ManipulationStateSpace::setFinger(start.get(), 0, left);
    ManipulationStateSpace::setFinger(start.get(), 1, problem.objectOutline.project(Vector2(-1.0, 0.0)));
    const std::vector<Contact> contacts = model.contacts(problem.start);
    ASSERT_EQ(contacts.size(), 2u);
    const Pose2 target(3.0, 1.0, 0.0);
    ManipulationData data = model.createData();
    const IntegrationResult result = model.integrator().integrate(data, problem.start, ContactMode::fromString("rr"),
                                                                  space->fingerContacts(start.get()), target);
    ASSERT_GT(result.steps(), 0u);
    EXPECT_GT(result.path.back().pose.x(), problem.start.x());
    expectStepwisePropagationReproduces(setup, start, result);
}

// Turning through theta = pi (planar: problem 07's block in free space, grasped at the middles of
// its long faces, turned in place from theta = 3 by +0.6 rad). The states keep theta in [-pi, pi),
// so past the seam each step starts from an angle 2 pi below the one the integrator would have
// carried on with: step-wise propagation must still give bit-identical poses to integrate(), and
// OMPL's PathControl::check() must accept the edge.
TEST(QuasistaticPropagator, StepwisePropagationThroughThetaPiReproducesTheIntegrator) {
    Problem problem = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    problem.environment.clear();
    problem.fingerCount = 2;
    problem.start = Pose2(0.0, 0.0, 3.0);
    ManipulationSetup setup(problem);
    setup.setup();
    const auto& space = setup.manipulationSpace();
    ompl::base::ScopedState<> start(space);
    ManipulationStateSpace::setPose(start.get(), problem.start);
    ManipulationStateSpace::setFinger(start.get(), 0, problem.objectOutline.project(Vector2(-0.5, 0.0)));
    ManipulationStateSpace::setFinger(start.get(), 1, problem.objectOutline.project(Vector2(0.5, 0.0)));
    ManipulationData data = setup.model().createData();
    const IntegrationResult result = setup.model().integrator().integrate(
        data, problem.start, ContactMode(), space->fingerContacts(start.get()), Pose2(0.0, 0.0, 3.6));
    ASSERT_EQ(result.stop, IntegrationStop::kReachedTarget) << integrationStopName(result.stop);
    EXPECT_LT(result.path.back().pose.theta, 0.0);
    expectStepwisePropagationReproduces(setup, start, result);
}

TEST(ManipulationValidityChecker, RejectsPenetrationAndCollidingFingers) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const auto& space = setup.manipulationSpace();
    const Problem& problem = setup.model().problem();
    ompl::base::ScopedState<> s(space);
    ManipulationStateSpace::setPose(s.get(), problem.start);
    EXPECT_TRUE(setup.getSpaceInformation()->isValid(s.get()));  // fingers off the object
    ManipulationStateSpace::setPose(s.get(), Pose2(2.0, 0.99, 0.0));  // 1 cm into the table
    EXPECT_FALSE(setup.getSpaceInformation()->isValid(s.get()));
    ManipulationStateSpace::setPose(s.get(), problem.start);
    // A finger at the bottom face's middle: its 0.15 m disk overlaps the table.
    ManipulationStateSpace::setFinger(s.get(), 0, problem.objectOutline.project(Vector2(0.0, -1.0)));
    EXPECT_FALSE(setup.getSpaceInformation()->isValid(s.get()));
    ManipulationStateSpace::setFinger(s.get(), 0, problem.objectOutline.project(Vector2(-1.0, 0.5)));
    EXPECT_TRUE(setup.getSpaceInformation()->isValid(s.get()));
}

TEST(ManipulationGoal, RemembersTheClosestDistanceAskedFor) {
    // Problem 01's goal: pose (2, 1, -pi/2), tolerance 0.632 m in x and y.
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    const auto& goal = dynamic_cast<const ManipulationGoal&>(*setup.getGoal());
    EXPECT_EQ(goal.closestDistance(), std::numeric_limits<double>::infinity());
    ompl::base::ScopedState<> s(setup.manipulationSpace());
    const auto distanceAt = [&](double toleranceWidths) {
        ManipulationStateSpace::setPose(s.get(), Pose2(2.0 + 0.632 * toleranceWidths, 1.0, -M_PI / 2.0));
        return goal.distanceGoal(s.get());
    };
    EXPECT_NEAR(distanceAt(3.0), 3.0, 1e-9);
    EXPECT_NEAR(distanceAt(2.0), 2.0, 1e-9);
    EXPECT_NEAR(distanceAt(4.0), 4.0, 1e-9);
    EXPECT_NEAR(goal.closestDistance(), 2.0, 1e-9);
    const_cast<ManipulationGoal&>(goal).resetClosestDistance();
    EXPECT_EQ(goal.closestDistance(), std::numeric_limits<double>::infinity());
}

TEST(ManipulationGoal, APlainGoalStateCountsTheFingersAndManipulationGoalDoesNot) {
    // At the goal pose with a finger on the object where the goal state has none: ManipulationGoal
    // is satisfied, a plain GoalState (state-space distance, fingers included) is not, even with a
    // threshold of half the finger term.
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    const ompl::base::SpaceInformationPtr& si = setup.getSpaceInformation();
    const Problem& problem = setup.model().problem();
    ompl::base::ScopedState<> goalState(setup.manipulationSpace());
    ManipulationStateSpace::setPose(goalState.get(), problem.goal.pose);
    for (unsigned int i = 0; i < setup.manipulationSpace()->fingerCount(); ++i) {
        ManipulationStateSpace::setFinger(goalState.get(), i, std::nullopt);
    }
    ompl::base::ScopedState<> reached(goalState);
    ManipulationStateSpace::setFinger(reached.get(), 0, problem.objectOutline.project(Vector2(-1.0, 0.0)));
    const double fingerTerm = si->distance(goalState.get(), reached.get());
    ASSERT_GT(fingerTerm, 0.0);

    ompl::base::GoalState plain(si);
    plain.setState(goalState);
    EXPECT_FALSE(plain.isSatisfied(reached.get()));
    plain.setThreshold(0.5 * fingerTerm);
    EXPECT_FALSE(plain.isSatisfied(reached.get()));
    EXPECT_DOUBLE_EQ(plain.distanceGoal(reached.get()), fingerTerm);

    const ManipulationGoal& manipulationGoal = dynamic_cast<const ManipulationGoal&>(*setup.getGoal());
    EXPECT_TRUE(manipulationGoal.isSatisfied(reached.get()));
    EXPECT_DOUBLE_EQ(manipulationGoal.distanceGoal(reached.get()), 0.0);
}

}  // namespace
}  // namespace cmgp
