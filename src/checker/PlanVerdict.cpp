#include "cmgp/checker/PlanVerdict.h"

#include <utility>

namespace cmgp {

PlanVerdict planVerdict(const PlanCheckReport& report) {
    PlanVerdict verdict;
    for (const PlanViolation& violation : report.violations) {
        verdict.violations.push_back({violation.step, violation.rule, violation.message});
    }
    return verdict;
}

Plan checkedPlan(const Problem& problem, Plan plan) {
    plan.verdict = planVerdict(checkPlan(problem, plan));
    return plan;
}

}  // namespace cmgp
