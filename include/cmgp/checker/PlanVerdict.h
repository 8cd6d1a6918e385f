#pragma once

/// \file
/// \brief The verdict a plan carries (`valid`, `violations`): checkPlan()'s report in the plan's terms.

#include "cmgp/domain/Plan.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/domain/Problem.h"

namespace cmgp {

/// One PlanVerdictViolation per violation of `report`, in its order.
PlanVerdict planVerdict(const PlanCheckReport& report);

/// \brief `plan` with the verdict of checkPlan(problem, plan) as Plan::verdict, replacing any it had.
/// @throws cmgp::Exception as checkPlan()
Plan checkedPlan(const Problem& problem, Plan plan);

}  // namespace cmgp
