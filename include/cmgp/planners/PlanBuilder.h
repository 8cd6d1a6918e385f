#pragma once

/// \file
/// \brief Turning a solution PathControl into a dense `cmgp-plan/1` plan, and the planner's tree into
/// a drawable PlanningTree.

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>

#include "cmgp/domain/Plan.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/domain/PlanningTree.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief The dense plan of a path: every move edge is replayed step by step with the forward
/// integrator (exactly the steps the planner took), giving each step's pose, fingers (body frame),
/// environment contacts with the mode and forces of the motion to the next step; every relocation
/// edge becomes one `relocate` step. Steps before a relocation and the last step carry the static
/// equilibrium forces of the fingers kept (omitted when none exist). Theta is continuous along the
/// plan and the first pose is the problem's start exactly. `solved` is whether the last pose is in
/// the goal region. The modes and forces of a move step are the integrator's: those of the motion
/// actually taken, which fit the plan checker's rules by construction (ForwardIntegrator::step()).
/// A null (or empty) `path` gives a plan of the problem's start and initial fingers alone.
/// @return poses X_WO, fingers p_OF [m] in the body frame, contacts and forces [N]
/// @throws cmgp::Exception as ForwardIntegrator::replay()
Plan buildPlan(const ManipulationStateSpace& space, const ompl::control::PathControl* path, PlanPlannerInfo info);

/// \brief What a plan records about `planner` after it ran on `setup`: its name, OMPL's seed of the
/// process, `timeSeconds`, its tree nodes (ContactModeRRT's and ContactModeTree's own count, else
/// the vertices of its planner data) and its parameters with the physics parameters, sorted by name.
/// `planner` need not be setup.getPlanner() (e.g. one a Benchmark ran); `timeSeconds` [s].
PlanPlannerInfo plannerInfo(const ManipulationSetup& setup, const ompl::base::Planner& planner, double timeSeconds);

/// \brief The dense plan of a solved (or unsolved) setup after setup.solve(): buildPlan() of its
/// solution path (the start alone when it has none) with plannerInfo() of its planner and its last
/// plan computation time. The plan is not checked: see checkedPlan() of cmgp/checker/PlanVerdict.h.
/// @throws cmgp::Exception as buildPlan()
Plan buildPlan(const ManipulationSetup& setup);

/// One object pose X_WO per vertex (vertex order) and one (parent, child) pair per edge of planner
/// data over ManipulationStateSpace states.
PlanningTree planningTree(const ompl::base::PlannerData& data);

}  // namespace cmgp
