#pragma once

/// \file
/// \brief Several ContactModeRRT planners solving one problem concurrently, each with its own
/// problem definition and random numbers; the first solution wins, "first" in iterations (so that
/// the winner does not depend on thread timing when the runs end by iteration or node limits) or in
/// wall-clock time.

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "cmgp/planners/ContactModeRRT.h"

namespace cmgp {

/// \brief The race: planner k runs on thread k; which exact solution wins is the Rule's choice.
/// Without an exact solution the winner is the approximate solution closest to the goal (OMPL's
/// solution difference), the lowest index among equals.
class PlannerRace {
public:
    /// A planner's own termination condition (e.g. time, nodes and iterations of that planner).
    using TerminationFactory = std::function<ompl::base::PlannerTerminationCondition(const ContactModeRRT&)>;

    /// Which exact solution wins.
    enum class Rule {
        /// The one found in the fewest iterations, the lowest index among equals. A planner stops
        /// once it has run more iterations than the best exact solution so far needed (it can no
        /// longer win); before that nothing another thread does reaches it, so each planner's run up
        /// to the winning count is the run it would make alone, and under iteration or node limits
        /// (no time limit reached) the winner and its plan are the same on every run.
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

    /// \brief Each planner already set up on its own problem definition; they may share one
    /// SpaceInformation.
    /// @throws cmgp::Exception if `planners` is empty or holds a null pointer
    explicit PlannerRace(std::vector<std::shared_ptr<ContactModeRRT>> planners);

    /// Solves with every planner, one thread each (the calling thread runs planner 0), and picks the
    /// winner; `limits` is called once per planner.
    Outcome run(const TerminationFactory& limits, Rule rule);

private:
    std::vector<std::shared_ptr<ContactModeRRT>> planners_;
};

}  // namespace cmgp
