// Reads a plan (cmgp-plan/1 JSON) back and walks it step by step: the event, the object pose, the
// contact mode of the environment contacts with their forces, and the fingers with theirs.
//
//   example_InspectPlan PLAN.json [PROBLEM.yaml]
//
// With the problem, the plan is also re-verified by the independent plan checker (rules 1-5 of
// the plan format). Exit status: 0 (and, with a problem, a valid plan), 1 bad input, 2 invalid plan.

#include <cstddef>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/ProblemLoader.h"

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::cerr << "usage: " << argv[0] << " PLAN.json [PROBLEM.yaml]\n";
        return 1;
    }
    try {
        const cmgp::Plan plan = cmgp::readPlan(argv[1]);
        std::cout << "plan for " << plan.problemName << " by " << plan.planner.name << " (seed " << plan.planner.seed
                  << "): " << plan.steps.size() << " steps, " << (plan.solved ? "solved" : "not solved") << "\n";

        std::size_t relocations = 0;
        std::size_t modeSwitches = 0;
        std::string previousMode;
        std::cout << std::fixed << std::setprecision(3);
        for (std::size_t k = 0; k < plan.steps.size(); ++k) {
            const cmgp::PlanStep& step = plan.steps[k];
            // Environment contacts (world frame): the mode of the motion to the next step, one letter
            // per contact (f fixed, s separate, r right-slide, l left-slide), and the normal forces [N].
            std::string mode;
            double envNormalForce = 0.0;
            for (const cmgp::PlanContact& contact : step.envContacts) {
                mode += cmgp::contactStateLetter(contact.mode);
                if (contact.force) envNormalForce += contact.force->x();  // [normal, tangential]
            }
            // Fingers: a body-frame contact point each, or none when lifted off the object.
            std::size_t touching = 0;
            double fingerNormalForce = 0.0;
            for (std::size_t i = 0; i < step.fingers.size(); ++i) {
                if (step.fingers[i]) ++touching;
                const bool hasForce = i < step.fingerForces.size() && step.fingerForces[i].has_value();
                if (hasForce) fingerNormalForce += step.fingerForces[i]->x();
            }
            if (step.event == cmgp::PlanEvent::kRelocate) ++relocations;
            if (step.event == cmgp::PlanEvent::kMove && mode != previousMode) ++modeSwitches;
            if (step.event == cmgp::PlanEvent::kMove) previousMode = mode;

            std::cout << std::setw(5) << k << " " << std::left << std::setw(9) << cmgp::planEventName(step.event)
                      << std::right << "pose (" << step.pose.x() << ", " << step.pose.y() << ", " << step.pose.theta
                      << ")  env " << step.envContacts.size() << " [" << mode << "] sum f_n " << envNormalForce
                      << " N  fingers " << touching << "/" << step.fingers.size() << " sum f_n " << fingerNormalForce
                      << " N\n";
        }
        std::cout << "summary: " << relocations << " relocations, " << modeSwitches << " contact-mode segments\n";

        if (argc > 2) {
            const cmgp::PlanCheckReport report = cmgp::checkPlan(cmgp::loadProblem(argv[2]), plan);
            for (const cmgp::PlanViolation& violation : report.violations) {
                std::cout << cmgp::formatViolation(violation) << "\n";
            }
            std::cout << "check: " << cmgp::formatSummary(report) << "\n";
            return report.valid() ? 0 : 2;
        }
        return 0;
    } catch (const std::exception& error) {
        std::cerr << argv[0] << ": error: " << error.what() << "\n";
        return 1;
    }
}
