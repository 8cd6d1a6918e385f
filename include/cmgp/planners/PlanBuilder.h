#pragma once

/// \file
/// \brief Solution paths into dense `cmgp-plan/1` plans, planner data into drawable trees.

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>

#include <cstddef>
#include <functional>

#include "cmgp/domain/Plan.h"
#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/domain/PlanningTree.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief The dense plan of a path: each move edge replayed with the forward integrator, exactly the
/// planner's steps, so the contacts, modes and forces are those of the motion taken and fit the
/// plan checker's rules by construction; each relocation edge is one `relocate` step, and the steps
/// before it and the last carry rest forces. A null or empty `path` gives the start alone.
/// @return poses X_WO, fingers p_OF [m] in the body frame, contacts and forces [N]
/// `integrated`, when given, returns for control i of a move the dense path its integration already
/// gave (exactly what replaying it would: the integrator is deterministic), or null to replay it;
/// the path simplifier costs its candidates this way without integrating them twice.
/// @throws cmgp::Exception as ForwardIntegrator::replay()
Plan buildPlan(const ManipulationStateSpace& space, const ompl::control::PathControl* path, PlanPlannerInfo info,
               const std::function<const IntegrationResult*(std::size_t control)>& integrated = {});

/// \brief What a plan records about `planner` (maybe not setup.getPlanner(), e.g. a Benchmark's): name,
/// OMPL's seed, `timeSeconds` [s], tree nodes, its and the physics parameters sorted by name.
PlanPlannerInfo plannerInfo(const ManipulationSetup& setup, const ompl::base::Planner& planner, double timeSeconds);

/// \brief buildPlan() of the setup's solution path (the start alone without one) with plannerInfo() and
/// the last plan computation time. Not checked: see checkedPlan() of cmgp/checker/PlanVerdict.h.
/// @throws cmgp::Exception as buildPlan()
Plan buildPlan(const ManipulationSetup& setup);

/// One X_WO per vertex and one (parent, child) pair per edge of planner data over manipulation states.
PlanningTree planningTree(const ompl::base::PlannerData& data);

}  // namespace cmgp
