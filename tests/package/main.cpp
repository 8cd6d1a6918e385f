// Consumer of an installed cmgp: loads a problem, runs a few iterations of ContactModeRRT through
// ManipulationSetup and prints what it found. Usage: plan_consumer PROBLEM.yaml ITERATIONS

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"

int main(int argc, char** argv) {
    ompl::RNG::setSeed(1);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    if (argc != 3) {
        std::cerr << "usage: plan_consumer PROBLEM.yaml ITERATIONS\n";
        return 1;
    }
    try {
        const std::size_t iterations = std::stoul(argv[2]);
        cmgp::ManipulationSetup setup(cmgp::loadProblem(argv[1]));
        setup.setup();
        const auto& planner = dynamic_cast<const cmgp::ContactModeRRT&>(*setup.getPlanner());
        const ompl::base::PlannerStatus status = setup.solve(ompl::base::PlannerTerminationCondition(
            [&planner, iterations] { return planner.iterations() >= iterations; }));
        const cmgp::Plan plan = cmgp::buildPlan(*setup.manipulationSpace(),
                                                setup.haveSolutionPath() ? &setup.getSolutionPath() : nullptr, {});
        std::cout << setup.model().problem().name << ": " << status.asString() << ", " << planner.treeNodes()
                  << " tree nodes, " << plan.steps.size() << " plan steps\n";
    } catch (const std::exception& error) {
        std::cerr << "plan_consumer: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
