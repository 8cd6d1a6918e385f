#pragma once

/**
 * \file
 * \brief The plan columns of an OMPL Benchmark log: each run's solution path as a `cmgp-plan/1`
 * plan, judged by the rules of `cmgp check`, so that any ompl::tools::Benchmark over a
 * ManipulationSetup (or the geometric baseline's setup) records what `cmgp bench` records.
 */

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanObjective.h"

namespace cmgp {

/**
 * \brief Adds to `run` the plan columns of the run that just ended on `setup` with `planner`, when
 * the setup has a solution path (an approximate one too): "path nodes INTEGER", "path contact
 * modes INTEGER", "plan valid BOOLEAN" (the plan passes `cmgp check`), "plan violations INTEGER",
 * "plan steps INTEGER", "plan reaches goal BOOLEAN" and "plan broken rules VARCHAR" (the check's
 * rule ids, sorted, comma-separated). A path the plan builder cannot replay gives "plan valid" 0
 * and no other plan column. The plan's planner time is the run's "time REAL" when present.
 * @param[in] setup the setup the Benchmark runs on
 * @param[in] planner the planner of the run (the post-run event's argument)
 * @param[in,out] run the run's properties
 * @return why no plan could be built, or empty
 */
std::string recordPlanColumns(const ManipulationSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run);

/// \brief The same for a run on a geometric setup from makeGeometricSetup() (no "path contact
/// modes": a geometric path has none; the plan is geometricPlan()'s).
/// @param[in] setup the geometric setup the Benchmark runs on
/// @param[in] planner the planner of the run
/// @param[in,out] run the run's properties
/// @return why no plan could be built, or empty
std::string recordPlanColumns(const ompl::geometric::SimpleSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run);

/**
 * \brief The path simplifier's columns of a run with an exact solution (nothing without one):
 * "plan relocations INTEGER", "plan mode switches INTEGER", "plan length REAL" and "plan cost
 * REAL" of the planner's plan, then the solution simplified in place
 * (ManipulationSetup::simplifySolution()) and "simplification time REAL", "simplified plan
 * relocations INTEGER", "simplified plan mode switches INTEGER", "simplified plan length REAL",
 * "simplified plan cost REAL" and "simplified plan valid BOOLEAN" (what ompl_benchmark_statistics
 * shows beside the geometric planners' "simplified solution ..." columns).
 * @param[in,out] setup the setup the Benchmark runs on; its solution path is simplified
 * @param[in] maxSeconds the simplifier's budget [s]
 * @param[in] objective the plan cost
 * @param[in,out] run the run's properties
 */
void recordSimplificationColumns(ManipulationSetup& setup, double maxSeconds, const PlanObjective& objective,
                                 ompl::tools::Benchmark::RunProperties& run);

/**
 * \brief Sets the post-run event of `benchmark` to recordPlanColumns() (a plan that cannot be built
 * is reported with OMPL_WARN). It replaces an earlier post-run event; to keep your own, call
 * recordPlanColumns() from it instead. `setup` must outlive the benchmark's runs.
 * @param[in,out] benchmark a Benchmark constructed on `setup`
 * @param[in] setup its setup
 */
void addPlanColumns(ompl::tools::Benchmark& benchmark, const ManipulationSetup& setup);

/// \brief The same, then recordSimplificationColumns() with `simplifyTime` and the default objective.
/// @param[in,out] benchmark a Benchmark constructed on `setup`
/// @param[in,out] setup its setup; each run's solution is simplified
/// @param[in] simplifyTime the simplifier's budget per run [s], > 0
void addPlanColumns(ompl::tools::Benchmark& benchmark, ManipulationSetup& setup, double simplifyTime);

/// \brief The same for a Benchmark on a geometric setup from makeGeometricSetup().
/// @param[in,out] benchmark a Benchmark constructed on `setup`
/// @param[in] setup its setup
void addPlanColumns(ompl::tools::Benchmark& benchmark, const ompl::geometric::SimpleSetup& setup);

}  // namespace cmgp
