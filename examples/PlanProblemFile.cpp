// Plans a problem file with ContactModeRRT through ompl::control::SimpleSetup and writes the plan.
//
//   example_PlanProblemFile PROBLEM.yaml PLAN.json [TIME_LIMIT_S] [SEED]
//
// This is `cmgp plan` in a few lines: load, set up, solve, turn the path into a dense plan, write.
// Exit status: 0 solved, 1 bad input, 2 not solved within the time limit (the partial plan is written).

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <exception>
#include <iostream>
#include <string>

#include "cmgp/io/PlanWriter.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"

namespace {

constexpr double kDefaultTimeLimitSeconds = 10.0;
constexpr unsigned long kDefaultSeed = 1;

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 5) {
        std::cerr << "usage: " << argv[0] << " PROBLEM.yaml PLAN.json [TIME_LIMIT_S] [SEED]\n";
        return 1;
    }
    try {
        // Seed OMPL before any of its random number generators exists: the same seed, the same tree.
        ompl::RNG::setSeed(argc > 4 ? std::stoul(argv[4]) : kDefaultSeed);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const double timeLimit = argc > 3 ? std::stod(argv[3]) : kDefaultTimeLimitSeconds;  // wall time

        // ManipulationSetup applies the problem's own `planner:` block over the defaults (as `cmgp plan` does).
        const cmgp::Problem problem = cmgp::loadProblem(argv[1]);
        cmgp::ManipulationSetup setup(problem, {}, "ContactModeRRT");
        setup.setup();

        // ManipulationSetup is a control::SimpleSetup: solve() runs the planner on its problem definition.
        const ompl::base::PlannerStatus status = setup.solve(timeLimit);
        const auto& planner = dynamic_cast<const cmgp::ContactModeRRT&>(*setup.getPlanner());

        // The dense plan replays every edge step by step, with contact modes and forces at each step.
        cmgp::PlanPlannerInfo info;
        info.name = planner.getName();
        info.seed = ompl::RNG::getSeed();
        info.timeSeconds = setup.getLastPlanComputationTime();
        info.treeNodes = planner.treeNodes();
        info.parameters = setup.parameterValues();
        const cmgp::Plan plan =
            cmgp::buildPlan(*setup.manipulationSpace(), setup.haveSolutionPath() ? &setup.getSolutionPath() : nullptr,
                            info);
        cmgp::writePlan(argv[2], plan);

        std::cout << problem.name << ": " << status.asString() << " after " << info.timeSeconds << " s, "
                  << info.treeNodes << " tree nodes; plan of " << plan.steps.size() << " steps ("
                  << (plan.solved ? "reaches" : "does not reach") << " the goal) written to " << argv[2] << "\n";
        return plan.solved ? 0 : 2;
    } catch (const std::exception& error) {
        std::cerr << argv[0] << ": error: " << error.what() << "\n";
        return 1;
    }
}
