// `cmgp check PROBLEM.yaml PLAN.json`: re-verifies a plan against the rules of docs/plan-format.md,
// independently of how it was made. One line per violation, then a summary line, on stdout;
// exit 0 when valid, 2 when invalid, 1 on bad input.

#include <iostream>
#include <string>
#include <vector>

#include "Command.h"
#include "cmgp/common/Exception.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/io/ProblemLoader.h"

namespace cmgp::cli {

namespace {

constexpr const char* kCheckHelp =
    "Re-verifies PLAN.json (cmgp-plan/1) against PROBLEM.yaml by the validity rules of the plan format:\n"
    "start and goal, penetration of the object and of the finger disks, fingers on the outline, off\n"
    "forbidden segments and inside their workspaces, fingers held during moves, quasi-static\n"
    "feasibility of every move (own contact detection and force QP; the plan's modes are ignored),\n"
    "static equilibrium during finger relocations, dense steps, finite numbers, and balance of any\n"
    "forces the plan writes.\n\n"
    "Prints one line per violation, \"step <index>: <rule>: <what is wrong>\", then a summary line.\n"
    "Exit code: 0 valid, 2 invalid, 1 bad input (unreadable files, or the plan is for another problem).\n";

int runCheck(const std::vector<std::string>& arguments) {
    ArgumentParser parser({}, {});
    parser.parse(arguments, 2, 2);
    const std::string& problemPath = parser.positional()[0];
    const std::string& planPath = parser.positional()[1];
    const Problem problem = loadProblem(problemPath);
    const Plan plan = readPlan(planPath);
    CMGP_THROW_UNLESS(plan.problemName == problem.name, planPath << ": problem: the plan is for problem \""
                                                                 << plan.problemName << "\", but " << problemPath
                                                                 << " is \"" << problem.name << "\"");
    const PlanCheckReport report = checkPlan(problem, plan);
    std::string text;
    for (const PlanViolation& violation : report.violations) text += formatViolation(violation) + "\n";
    printToStandardOutput(text + formatSummary(report) + "\n");
    return report.valid() ? kSuccess : kNegativeAnswer;
}

const CommandRegistration kCheckRegistration{Command{"check", "re-verifies a plan from scratch: one line per broken rule and a summary",
                                                      "PROBLEM.yaml PLAN.json", kCheckHelp, &runCheck}};

}  // namespace

}  // namespace cmgp::cli
