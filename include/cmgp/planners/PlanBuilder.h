#pragma once

/**
 * \file
 * \brief Turning a solution PathControl into a dense `cmgp-plan/1` plan, and the planner's tree into
 * a drawable PlanningTree.
 */

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/PlanningTree.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/**
 * \brief The dense plan of a path: every move edge is replayed step by step with the forward
 * integrator (exactly the steps the planner took), giving each step's pose, fingers (body frame),
 * environment contacts with the mode and forces of the motion to the next step; every relocation
 * edge becomes one `relocate` step. Steps before a relocation and the last step carry the static
 * equilibrium forces of the fingers kept (omitted when none exist). Theta is continuous along the
 * plan and the first pose is the problem's start exactly. `solved` is whether the last pose is in
 * the goal region. The modes and forces of a move step are the integrator's: those of the motion
 * actually taken, which fit the plan checker's rules by construction (ForwardIntegrator::step()).
 * @param[in] space the state space of `path`
 * @param[in] path a path over `space`, or null (or empty) for a plan of the problem's start and
 * initial fingers alone
 * @param[in] info what the plan records about its planner (name, seed, time, tree nodes, parameters)
 * @return the dense plan: poses X_WO, fingers p_OF [m] in the body frame, contacts and forces [N]
 * @throws cmgp::Exception as ManipulationModel::leaseIntegrator()
 */
Plan buildPlan(const ManipulationStateSpace& space, const ompl::control::PathControl* path, PlanPlannerInfo info);

/**
 * \brief The planner's tree from its PlannerData.
 * @param[in] data planner data whose vertex states are ManipulationStateSpace states
 * @return one object pose X_WO per vertex (vertex order) and one (parent, child) pair per edge
 */
PlanningTree planningTree(const ompl::base::PlannerData& data);

}  // namespace cmgp
