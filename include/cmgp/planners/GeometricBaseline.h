#pragma once

/// \file
/// \brief The paper's "regular sampling-based planner" baseline: OMPL's geometric planners on the
/// manipulation state space, with physics in the state validity checker and the motion validator
/// (docs/ompl.md section 3).

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <string>
#include <vector>

#include "cmgp/domain/Plan.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// Longest sub-step of a checked segment, |dx| + |dy| + |dtheta| [m + rad] (below the plan format's 0.25).
inline constexpr double kGeometricSubStep = 0.2;

/// \brief The plan of a straight-line path through `states` (the first is the start): per segment
/// (a, b), a `relocate` step at a's pose when the fingers differ (to b's fingers), then `move` steps
/// with b's fingers held through poses interpolated linearly in x, y and the wrapped theta
/// difference, each at most kGeometricSubStep long. No forces or modes are written (the plan
/// checker derives its own). `solved` is whether the last pose is in the goal region. No states
/// give a plan without steps.
Plan geometricPlan(const ManipulationStateSpace& space, const std::vector<const ompl::base::State*>& states,
                   PlanPlannerInfo info = {});

/// \brief A state is valid when it is geometrically valid (ManipulationValidityChecker: no
/// penetration, finger disks clear, workspaces) and the object is in static equilibrium with the
/// state's fingers plus every environment contact sticking. Thread-safe.
class PhysicsValidityChecker : public ompl::base::StateValidityChecker {
public:
    /// @throws cmgp::Exception if the state space of `si` is not a ManipulationStateSpace
    explicit PhysicsValidityChecker(const ompl::base::SpaceInformationPtr& si);
    /// Geometric validity, then ModeQp::staticEquilibrium() with the state's fingers.
    bool isValid(const ompl::base::State* state) const override;

private:
    const ManipulationStateSpace* space_;
    std::shared_ptr<ompl::base::StateValidityChecker> geometric_;
};

/// \brief A straight segment is valid when its geometricPlan() (start and goal rules aside) passes
/// every rule of the plan checker: the finger relocation at the first state keeps the object in
/// equilibrium with the fingers that stay, and every sub-step of the move with the second state's
/// fingers held is quasi-statically feasible, penetration-free and collision-free.
class PhysicsMotionValidator : public ompl::base::MotionValidator {
public:
    /// @throws cmgp::Exception if the state space of `si` is not a ManipulationStateSpace
    explicit PhysicsMotionValidator(const ompl::base::SpaceInformationPtr& si);
    /// Valid when s2 is valid and every sub-step passes.
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    /// \brief As checkMotion(s1, s2), reporting the last valid point of an invalid segment in
    /// `lastValid`: .second the valid fraction of the moves in [0, 1); .first (if not null) the
    /// state there, s2's fingers (s1's when the fraction is 0) at the pose interpolated linearly in
    /// x, y and the wrapped theta difference.
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

private:
    /// The fraction of the segment valid before its first violation (1 when valid).
    double validFraction(const ompl::base::State* s1, const ompl::base::State* s2) const;
    const ManipulationStateSpace* space_;
};

/// \brief A geometric::SimpleSetup on a ManipulationStateSpace like the control setup's (same model,
/// weights and layout, so states copy across) with its start and goal, a PhysicsValidityChecker and
/// a PhysicsMotionValidator; no planner is set. Independent of `controlSetup` except for the
/// shared model.
std::unique_ptr<ompl::geometric::SimpleSetup> makeGeometricSetup(const ManipulationSetup& controlSetup);

/// The geometric planners allocateGeometricPlanner() accepts: GeometricRRT (OMPL's geometric RRT;
/// its OMPL name, in logs and plans, stays "RRT"). ManipulationSetup::plannerNames() lists the
/// control planners.
const std::vector<std::string>& geometricPlannerNames();

/// \brief Allocates a geometric planner by name (for tools::Benchmark or tools::ParallelPlan on the
/// setup of makeGeometricSetup(), whose space information `si` is), with its default parameters.
/// @throws cmgp::Exception `unknown geometric planner "NAME" (known: GeometricRRT)`
ompl::base::PlannerPtr allocateGeometricPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name);

}  // namespace cmgp
