#include "cmgp/planners/PlanColumns.h"

#include <ompl/control/PathControl.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>

#include <functional>
#include <optional>
#include <set>
#include <vector>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/planners/GeometricBaseline.h"
#include "cmgp/planners/PathStatistics.h"
#include "cmgp/planners/PlanBuilder.h"

namespace cmgp {

namespace {

std::string booleanValue(bool value) { return value ? "1" : "0"; }

// The run's "time REAL", or 0 when the Benchmark did not record it.
double runTime(const ompl::tools::Benchmark::RunProperties& run) {
    const auto time = run.find("time REAL");
    return time == run.end() ? 0.0 : std::stod(time->second);
}

// The plan columns of the plan `makePlan` builds; returns why it could not be built, or empty.
std::string recordPlan(const Problem& problem, const std::function<Plan()>& makePlan,
                       ompl::tools::Benchmark::RunProperties& run) {
    Plan plan;
    try {
        plan = makePlan();
    } catch (const std::exception& error) {
        // A path the plan builder cannot replay is not a valid plan; the run itself stays recorded.
        run["plan valid BOOLEAN"] = booleanValue(false);
        return std::string("cannot build the plan: ") + error.what();
    }
    const PlanCheckReport report = checkPlan(problem, plan);
    run["plan valid BOOLEAN"] = booleanValue(report.valid());
    run["plan violations INTEGER"] = std::to_string(report.violations.size());
    run["plan steps INTEGER"] = std::to_string(plan.steps.size());
    run["plan reaches goal BOOLEAN"] = booleanValue(plan.solved);
    std::set<std::string> rules;
    for (const PlanViolation& violation : report.violations) rules.insert(violation.rule);
    std::string broken;
    for (const std::string& rule : rules) broken += (broken.empty() ? "" : ",") + rule;
    run["plan broken rules VARCHAR"] = broken;
    return {};
}

template <typename Setup>
void addColumns(ompl::tools::Benchmark& benchmark, const Setup& setup) {
    benchmark.setPostRunEvent([&setup](const ompl::base::PlannerPtr& planner,
                                       ompl::tools::Benchmark::RunProperties& run) {
        const std::string error = recordPlanColumns(setup, *planner, run);
        if (!error.empty()) OMPL_WARN("%s: %s", planner->getName().c_str(), error.c_str());
    });
}

}  // namespace

std::string recordPlanColumns(const ManipulationSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run) {
    if (!setup.haveSolutionPath()) return {};
    const auto* path =
        static_cast<const ompl::control::PathControl*>(setup.getProblemDefinition()->getSolutionPath().get());
    const PathStatistics statistics = pathStatistics(*path);
    run["path nodes INTEGER"] = std::to_string(statistics.nodes);
    run["path contact modes INTEGER"] = std::to_string(statistics.contactModes);
    return recordPlan(setup.model().problem(), [&] {
        return buildPlan(*setup.manipulationSpace(), path, plannerInfo(setup, planner, runTime(run)));
    }, run);
}

std::string recordPlanColumns(const ompl::geometric::SimpleSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run) {
    if (!setup.haveSolutionPath()) return {};
    // getStates() is non-const in OMPL 1.5; the path is only read here.
    auto* path = static_cast<ompl::geometric::PathGeometric*>(setup.getProblemDefinition()->getSolutionPath().get());
    run["path nodes INTEGER"] = std::to_string(path->getStateCount());
    const std::vector<const ompl::base::State*> states(path->getStates().begin(), path->getStates().end());
    const auto& space = static_cast<const ManipulationStateSpace&>(*setup.getStateSpace());
    PlanPlannerInfo info;
    info.name = planner.getName();
    info.seed = ompl::RNG::getSeed();
    info.timeSeconds = runTime(run);
    return recordPlan(space.model().problem(), [&] { return geometricPlan(space, states, info); }, run);
}

namespace {

void recordQuality(const std::string& prefix, const PlanQuality& quality, double cost,
                   ompl::tools::Benchmark::RunProperties& run) {
    run[prefix + "relocations INTEGER"] = std::to_string(quality.relocations);
    run[prefix + "mode switches INTEGER"] = std::to_string(quality.modeSwitches);
    run[prefix + "length REAL"] = ompl::toString(quality.length);
    run[prefix + "cost REAL"] = ompl::toString(cost);
}

}  // namespace

void recordSimplificationColumns(ManipulationSetup& setup, double maxSeconds, const PlanObjective& objective,
                                 ompl::tools::Benchmark::RunProperties& run) {
    const std::optional<PlanSimplification> simplification = setup.simplifySolution(maxSeconds, objective);
    if (!simplification) return;
    const double l = setup.model().mechanics().characteristicLength;
    recordQuality("plan ", simplification->before, objective.cost(simplification->before, l), run);
    recordQuality("simplified plan ", simplification->after, objective.cost(simplification->after, l), run);
    run["simplification time REAL"] = ompl::toString(simplification->timeSeconds);
    const Plan plan = buildPlan(*setup.manipulationSpace(), &setup.getSolutionPath(), {});
    run["simplified plan valid BOOLEAN"] = booleanValue(plan.solved && checkPlan(setup.model().problem(), plan).valid());
}

void addPlanColumns(ompl::tools::Benchmark& benchmark, const ManipulationSetup& setup) { addColumns(benchmark, setup); }

void addPlanColumns(ompl::tools::Benchmark& benchmark, ManipulationSetup& setup, double simplifyTime) {
    benchmark.setPostRunEvent([&setup, simplifyTime](const ompl::base::PlannerPtr& planner,
                                                     ompl::tools::Benchmark::RunProperties& run) {
        const std::string error = recordPlanColumns(setup, *planner, run);
        if (!error.empty()) OMPL_WARN("%s: %s", planner->getName().c_str(), error.c_str());
        recordSimplificationColumns(setup, simplifyTime, PlanObjective{}, run);
    });
}

void addPlanColumns(ompl::tools::Benchmark& benchmark, const ompl::geometric::SimpleSetup& setup) {
    addColumns(benchmark, setup);
}

}  // namespace cmgp
