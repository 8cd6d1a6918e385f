#pragma once

/// \file
/// \brief The paper's "regular sampling-based planner" baseline: OMPL's geometric planners on the
/// manipulation state space, with physics in the state validity checker and the motion validator
/// (docs/ompl.md section 2.4).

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
/// (a, b) a `relocate` step at a's pose when the fingers differ, then `move` steps with b's fingers
/// through poses interpolated linearly (x, y, wrapped theta), each at most kGeometricSubStep long;
/// no forces or modes (the plan checker derives its own).
Plan geometricPlan(const ManipulationStateSpace& space, const std::vector<const ompl::base::State*>& states,
                   PlanPlannerInfo info = {});

/// \brief A state is valid when ManipulationValidityChecker accepts it and the object is in static
/// equilibrium with the state's fingers and every environment contact sticking. Thread-safe.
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

/// \brief A straight segment is valid when its geometricPlan() passes every rule of the plan checker
/// (start and goal rules aside): the relocation at the first state keeps the object in equilibrium,
/// and every sub-step of the move with the second state's fingers is quasi-statically feasible.
class PhysicsMotionValidator : public ompl::base::MotionValidator {
public:
    /// @throws cmgp::Exception if the state space of `si` is not a ManipulationStateSpace
    explicit PhysicsMotionValidator(const ompl::base::SpaceInformationPtr& si);
    /// Valid when s2 is valid and every sub-step passes.
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    /// \brief As checkMotion(s1, s2), with the last valid point of an invalid segment in `lastValid`:
    /// .second the valid fraction of the moves in [0, 1), .first (if not null) the state there, s2's
    /// fingers (s1's at fraction 0) at the linearly interpolated pose.
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

private:
    /// The fraction of the segment valid before its first violation (1 when valid).
    double validFraction(const ompl::base::State* s1, const ompl::base::State* s2) const;
    const ManipulationStateSpace* space_;
};

/// \brief A geometric::SimpleSetup with the start, goal and state space layout of `controlSetup` (so
/// states copy across; only the model is shared), the physics checkers above and no planner.
std::unique_ptr<ompl::geometric::SimpleSetup> makeGeometricSetup(const ManipulationSetup& controlSetup);

/// The geometric planners allocateGeometricPlanner() accepts: GeometricRRT (OMPL's geometric RRT,
/// whose OMPL name in logs and plans stays "RRT").
const std::vector<std::string>& geometricPlannerNames();

/// \brief A geometric planner by name with default parameters, on makeGeometricSetup()'s `si`.
/// @throws cmgp::Exception `unknown geometric planner "NAME" (known: GeometricRRT)`
ompl::base::PlannerPtr allocateGeometricPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name);

}  // namespace cmgp
