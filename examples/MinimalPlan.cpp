// example_MinimalPlan PROBLEM.yaml PLAN.json: plans with ContactModeRRT and writes the plan.
// Exit status: 0 solved, 1 usage, 2 not solved within 10 s (the partial plan is still written).

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>

#include "cmgp/io/PlanWriter.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: " << argv[0] << " PROBLEM.yaml PLAN.json\n";
        return 1;
    }
    ompl::RNG::setSeed(1);  // first: before any OMPL random number generator exists
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    cmgp::ManipulationSetup setup(cmgp::loadProblem(argv[1]));  // an ompl::control::SimpleSetup
    setup.setup();
    setup.solve(10.0);  // wall-time limit [s]; ContactModeRRT stops at the first exact solution
    setup.simplifySolution(1.0);  // fewer regrasps and mode switches, as `cmgp plan` does; budget [s]

    const cmgp::Plan plan = cmgp::buildPlan(setup);  // the solution path (or the start), planner recorded
    cmgp::writePlan(argv[2], plan);  // cmgp-plan/1 JSON, for `cmgp check` and `cmgp render`
    std::cout << (plan.solved ? "solved" : "not solved") << ", " << plan.steps.size() << " steps\n";
    return plan.solved ? 0 : 2;
}
