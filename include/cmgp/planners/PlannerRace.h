#pragma once

/// \file
/// \brief Several ContactModeRRT planners solving one problem concurrently; the first solution wins.

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "cmgp/planners/ContactModeRRT.h"

namespace cmgp {

/// \brief The race: planner k runs on thread k, each on its own problem definition and random numbers.
/// Without an exact solution the approximate one closest to the goal wins, the lowest index among equals.
class PlannerRace {
public:
    /// A planner's own termination condition (e.g. time, nodes and iterations of that planner).
    using TerminationFactory = std::function<ompl::base::PlannerTerminationCondition(const ContactModeRRT&)>;

    /// Which exact solution wins.
    enum class Rule {
        /// The one found in the fewest iterations, the lowest index among equals. A planner stops
        /// once past the best exact solution's count (it can no longer win); up to that count nothing
        /// another thread does reaches it, so under iteration or node limits the winner and its plan
        /// are the same on every run.
        kFewestIterations,
        /// The first one found in wall-clock time; every other planner stops then (OMPL's
        /// ParallelPlan). Fastest, and as timing-dependent as a time limit.
        kFirstInTime,
    };

    /// What the race produced.
    struct Outcome {
        std::size_t winner{0};                  ///< index of the chosen planner
        ompl::base::PlannerStatus status;       ///< its status (CRASH when any planner crashed)
    };

    /// \brief Planners set up on their own problem definitions; they may share one SpaceInformation.
    /// @throws cmgp::Exception if `planners` is empty or holds a null pointer
    explicit PlannerRace(std::vector<std::shared_ptr<ContactModeRRT>> planners);

    /// Solves with every planner, one thread each (the calling thread runs planner 0), and picks the
    /// winner; `limits` is called once per planner.
    Outcome run(const TerminationFactory& limits, Rule rule);

private:
    std::vector<std::shared_ptr<ContactModeRRT>> planners_;
};

}  // namespace cmgp
