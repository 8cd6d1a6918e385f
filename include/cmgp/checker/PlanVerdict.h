#pragma once

/**
 * \file
 * \brief The verdict a plan carries (`valid`, `violations`): checkPlan()'s report in the plan's terms.
 */

#include "cmgp/domain/Plan.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/domain/Problem.h"

namespace cmgp {

/**
 * \brief A check report as the verdict a plan file records.
 * @param[in] report a report from checkPlan()
 * @return one PlanVerdictViolation per violation of the report, in its order
 */
PlanVerdict planVerdict(const PlanCheckReport& report);

/**
 * \brief The plan with the verdict of checkPlan(problem, plan) attached, replacing any verdict it had.
 * @param[in] problem the problem the plan is for
 * @param[in] plan any plan
 * @return `plan` with Plan::verdict set
 * @throws cmgp::Exception as checkPlan()
 */
Plan checkedPlan(const Problem& problem, Plan plan);

}  // namespace cmgp
