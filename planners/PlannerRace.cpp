#include "cmgp/planners/PlannerRace.h"

#include <ompl/base/ProblemDefinition.h>

#include <atomic>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "cmgp/common/Exception.h"

namespace cmgp {

PlannerRace::PlannerRace(std::vector<std::shared_ptr<ContactModeRRT>> planners) : planners_(std::move(planners)) {
    CMGP_THROW_UNLESS(!planners_.empty(), "PlannerRace: no planners");
    for (const auto& planner : planners_) CMGP_THROW_UNLESS(planner != nullptr, "PlannerRace: a null planner");
}

PlannerRace::Outcome PlannerRace::run(const TerminationFactory& limits) {
    const std::size_t n = planners_.size();
    // The fewest iterations an exact solution has needed so far; a planner past it stops.
    std::atomic<std::size_t> bestIterations{std::numeric_limits<std::size_t>::max()};
    std::vector<ompl::base::PlannerStatus> statuses(n);
    std::vector<std::size_t> solvedAt(n, std::numeric_limits<std::size_t>::max());
    std::mutex resultsMutex;
    const auto solveOne = [&](std::size_t k) {
        ContactModeRRT& planner = *planners_[k];
        const ompl::base::PlannerTerminationCondition own = limits(planner);
        // Strictly more: during iteration c, iterations() is c, so a planner that may still tie the
        // best count (and win on its lower index) finishes that iteration uncut.
        const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerOrTerminationCondition(
            own, ompl::base::PlannerTerminationCondition(
                     [&planner, &bestIterations] { return planner.iterations() > bestIterations.load(); }));
        const ompl::base::PlannerStatus status = planner.solve(ptc);
        std::lock_guard<std::mutex> lock(resultsMutex);
        statuses[k] = status;
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION) {
            solvedAt[k] = planner.iterations();
            if (solvedAt[k] < bestIterations.load()) bestIterations = solvedAt[k];
        }
    };
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < n; ++k) threads.emplace_back(solveOne, k);
    solveOne(0);
    for (std::thread& thread : threads) thread.join();

    Outcome outcome;
    for (std::size_t k = 0; k < n; ++k) {
        if (solvedAt[k] < solvedAt[outcome.winner]) outcome.winner = k;
    }
    if (solvedAt[outcome.winner] == std::numeric_limits<std::size_t>::max()) {
        // No exact solution: the approximate one closest to the goal.
        double closest = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < n; ++k) {
            const auto& pdef = planners_[k]->getProblemDefinition();
            if (!pdef->hasSolution()) continue;
            const double difference = pdef->getSolutionDifference();
            if (difference < closest) {
                closest = difference;
                outcome.winner = k;
            }
        }
    }
    outcome.status = statuses[outcome.winner];
    for (const ompl::base::PlannerStatus& status : statuses) {
        if (status == ompl::base::PlannerStatus::CRASH) outcome.status = status;
    }
    return outcome;
}

}  // namespace cmgp
