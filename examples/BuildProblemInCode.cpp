// Builds a new problem entirely in code and solves it: two weak fingers push a box along the floor
// and tip it up onto a low shelf. They cannot lift it (2 x 0.8 x 2.5 N of friction < 4.9 N weight),
// so the plan has to use the floor and the shelf edge.
//
//   example_BuildProblemInCode [TIME_LIMIT_S] [PROBLEM_OUT.yaml] [PLAN_OUT.json]
//
// The problem can be saved as a problem file, e.g. for example_BenchmarkPlanners or `cmgp plan`.
// Exit status: 0 solved, 1 bad input, 2 not solved within the time limit.

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <exception>
#include <iostream>
#include <string>

#include "cmgp/io/AtomicFile.h"
#include "cmgp/io/PlanWriter.h"
#include "cmgp/io/ProblemBuilder.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDefaultTimeLimitSeconds = 10.0;
constexpr unsigned long kSeed = 1;

// Every field mirrors one of the problem format; build() validates it and derives the rest
// (outline, centre of mass, box corners) exactly as loading the equivalent file would.
cmgp::ProblemBuilder boxOntoShelf() {
    cmgp::ProblemBuilder builder("box_onto_shelf");
    builder.description("Two weak fingers push a 0.6 m box along the floor and tip it onto a 0.2 m shelf.")
        .verticalWorld({0.0, -9.81})                                            // gravity [m/s^2], world frame
        .addObjectPiece({{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}})  // body frame [m], CCW
        .mass(0.5)                                                              // [kg]
        .addBoxObstacle("floor", {0.0, -0.5}, {10.0, 1.0})                     // top face at y = 0
        .addBoxObstacle("shelf", {2.5, 0.1}, {3.0, 0.2})                       // x in [1, 4], top at y = 0.2
        .friction(0.5, 0.8)                                                     // environment, fingers
        .fingers(2, 0.05)                                                       // count, disk radius [m]
        .maxFingerNormalForce(2.5)                                              // [N]
        .start({-1.0, 0.3, 0.0})                                                // resting on the floor
        .goal({2.0, 0.5, 0.0}, {0.3, 0.05, 0.3})                                // resting on the shelf
        .bounds({{{-2.0, 4.0}, {0.0, 2.0}, {-kPi, kPi}}});
    return builder;
}

}  // namespace

int main(int argc, char** argv) {
    ompl::RNG::setSeed(kSeed);  // before any random number generator exists
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    if (argc > 4) {
        std::cerr << "usage: " << argv[0] << " [TIME_LIMIT_S] [PROBLEM_OUT.yaml] [PLAN_OUT.json]\n";
        return 1;
    }
    try {
        const double timeLimit = argc > 1 ? std::stod(argv[1]) : kDefaultTimeLimitSeconds;  // wall time
        const cmgp::ProblemBuilder builder = boxOntoShelf();
        if (argc > 2) cmgp::writeFileAtomically(argv[2], builder.toYaml());
        const cmgp::Problem problem = builder.build();
        std::cout << problem.name << ": object outline of " << problem.objectOutline.vertices().size()
                  << " vertices, centre of mass (" << problem.centerOfMass.transpose() << "), weight "
                  << problem.weight() << " N\n";

        cmgp::ManipulationSetup setup(problem);  // ContactModeRRT with its default parameters
        setup.setup();
        const ompl::base::PlannerStatus status = setup.solve(timeLimit);
        const auto& planner = dynamic_cast<const cmgp::ContactModeRRT&>(*setup.getPlanner());

        cmgp::PlanPlannerInfo info;
        info.name = planner.getName();
        info.seed = ompl::RNG::getSeed();
        info.treeNodes = planner.treeNodes();
        const cmgp::Plan plan =
            cmgp::buildPlan(*setup.manipulationSpace(), setup.haveSolutionPath() ? &setup.getSolutionPath() : nullptr,
                            info);
        if (argc > 3) cmgp::writePlan(argv[3], plan);

        // A move step's contact mode is one letter per environment contact; count the changes.
        std::size_t modeChanges = 0;
        for (std::size_t k = 1; k < plan.steps.size(); ++k) {
            std::string before, after;
            for (const cmgp::PlanContact& c : plan.steps[k - 1].envContacts) before += cmgp::contactStateLetter(c.mode);
            for (const cmgp::PlanContact& c : plan.steps[k].envContacts) after += cmgp::contactStateLetter(c.mode);
            if (before != after) ++modeChanges;
        }
        std::cout << problem.name << ": " << status.asString() << ", " << info.treeNodes << " tree nodes, "
                  << plan.steps.size() << " plan steps, " << modeChanges << " contact-mode changes, "
                  << (plan.solved ? "on the shelf" : "not on the shelf") << "\n";
        return plan.solved ? 0 : 2;
    } catch (const std::exception& error) {
        std::cerr << argv[0] << ": error: " << error.what() << "\n";
        return 1;
    }
}
