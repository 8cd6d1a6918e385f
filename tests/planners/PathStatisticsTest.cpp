// pathStatistics(): Table I's "nodes in path" and "contact modes in path" for any planner's path.
// A path relocate, move A, move A, move B, relocate, move B, hold has 8 states and counts
// 1 (relocate) + 1 (A) + 0 (A again) + 1 (B) + 1 (relocate) + 1 (B after a relocation) + 0 (hold) = 5.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/control/PathControl.h>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PathStatistics.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

TEST(PathStatistics, CountsRelocationsAndModeChanges) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const auto& si = setup.getSpaceInformation();
    ompl::control::PathControl path(si);
    ompl::base::ScopedState<> state(setup.getStateSpace());
    ManipulationStateSpace::setPose(state.get(), setup.model().problem().start);
    path.append(state.get());

    FeatureMode slideRight;
    slideRight.state = ContactState::kRightSlide;
    FeatureMode stick;
    stick.state = ContactState::kFixed;
    auto append = [&](Kind kind, const std::vector<FeatureMode>& mode) {
        ompl::control::Control* control = si->allocControl();
        auto* c = control->as<ControlType>();
        c->kind = kind;
        c->move.mode = mode;
        c->fingers.assign(2, std::nullopt);
        path.append(state.get(), control, 1.0);
        si->freeControl(control);
    };
    const std::vector<FeatureMode> a = {slideRight, slideRight};
    const std::vector<FeatureMode> b = {stick, slideRight};
    append(Kind::kRelocate, {});
    append(Kind::kMove, a);
    append(Kind::kMove, a);
    append(Kind::kMove, b);
    append(Kind::kRelocate, {});
    append(Kind::kMove, b);
    append(Kind::kHold, {});

    const PathStatistics statistics = pathStatistics(path);
    EXPECT_EQ(statistics.nodes, 8u);
    EXPECT_EQ(statistics.contactModes, 5u);
}

}  // namespace
}  // namespace cmgp
