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

PlannerRace::Outcome PlannerRace::run(const TerminationFactory& limits, Rule rule) {
    constexpr std::size_t kUnsolved = std::numeric_limits<std::size_t>::max();
    const std::size_t n = planners_.size();
    // The rank of each exact solution (its iteration count, or its place in the order of finishing)
    // and the best rank so far; a planner that can no longer beat it stops.
    std::atomic<std::size_t> bestRank{kUnsolved};
    std::vector<ompl::base::PlannerStatus> statuses(n);
    std::vector<std::size_t> rank(n, kUnsolved);
    std::size_t finished = 0;
    std::mutex resultsMutex;
    const auto solveOne = [&](std::size_t k) {
        ContactModeRRT& planner = *planners_[k];
        const ompl::base::PlannerTerminationCondition own = limits(planner);
        // Fewest iterations: strictly more, since during iteration c iterations() is c, so a planner
        // that may still tie the best count (and win on its lower index) finishes that iteration uncut.
        const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerOrTerminationCondition(
            own, ompl::base::PlannerTerminationCondition([&planner, &bestRank, rule] {
                return rule == Rule::kFewestIterations ? planner.iterations() > bestRank.load()
                                                       : bestRank.load() != kUnsolved;
            }));
        const ompl::base::PlannerStatus status = planner.solve(ptc);
        std::lock_guard<std::mutex> lock(resultsMutex);
        statuses[k] = status;
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION) {
            rank[k] = rule == Rule::kFewestIterations ? planner.iterations() : finished++;
            if (rank[k] < bestRank.load()) bestRank = rank[k];
        }
    };
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < n; ++k) threads.emplace_back(solveOne, k);
    solveOne(0);
    for (std::thread& thread : threads) thread.join();

    Outcome outcome;
    for (std::size_t k = 0; k < n; ++k) {
        if (rank[k] < rank[outcome.winner]) outcome.winner = k;
    }
    if (rank[outcome.winner] == kUnsolved) {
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
