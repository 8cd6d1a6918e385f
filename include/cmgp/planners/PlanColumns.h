#pragma once

/// \file
/// \brief The plan columns of an OMPL Benchmark log: each run's solution path as a `cmgp-plan/1`
/// plan, judged by the rules of `cmgp check`, so that any ompl::tools::Benchmark over a
/// ManipulationSetup (or the geometric baseline's setup) records what `cmgp bench` records.

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanObjective.h"

namespace cmgp {

/// \brief Adds to `run` the plan columns of the run that just ended on `setup` with `planner`, when
/// the setup has a solution path (an approximate one too): "path nodes INTEGER", "path contact
/// modes INTEGER", "plan valid BOOLEAN" (the plan passes `cmgp check`), "plan violations INTEGER",
/// "plan steps INTEGER", "plan reaches goal BOOLEAN" and "plan broken rules VARCHAR" (the check's
/// rule ids, sorted, comma-separated). A path the plan builder cannot replay gives "plan valid" 0
/// and no other plan column. The plan's planner time is the run's "time REAL" when present.
/// `planner` is the post-run event's argument.
/// @return why no plan could be built, or empty
std::string recordPlanColumns(const ManipulationSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run);

/// The same for a run on a geometric setup from makeGeometricSetup() (no "path contact modes": a
/// geometric path has none; the plan is geometricPlan()'s).
std::string recordPlanColumns(const ompl::geometric::SimpleSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run);

/// \brief The path simplifier's columns of a run with an exact solution (nothing without one):
/// "plan relocations INTEGER", "plan mode switches INTEGER", "plan length REAL" and "plan cost
/// REAL" of the planner's plan, then the solution simplified in place
/// (ManipulationSetup::simplifySolution()) and "simplification time REAL", "simplified plan
/// relocations INTEGER", "simplified plan mode switches INTEGER", "simplified plan length REAL",
/// "simplified plan cost REAL" and "simplified plan valid BOOLEAN" (what ompl_benchmark_statistics
/// shows beside the geometric planners' "simplified solution ..." columns). `maxSeconds` is the
/// simplifier's budget [s].
void recordSimplificationColumns(ManipulationSetup& setup, double maxSeconds, const PlanObjective& objective,
                                 ompl::tools::Benchmark::RunProperties& run);

/// \brief Sets the post-run event of `benchmark` to recordPlanColumns() (a plan that cannot be built
/// is reported with OMPL_WARN). It replaces an earlier post-run event; to keep your own, call
/// recordPlanColumns() from it instead. `benchmark` must be constructed on `setup`, and `setup`
/// must outlive its runs.
void addPlanColumns(ompl::tools::Benchmark& benchmark, const ManipulationSetup& setup);

/// The same, then recordSimplificationColumns() with the default objective and `simplifyTime` [s]
/// > 0 per run; each run's solution is simplified in place.
void addPlanColumns(ompl::tools::Benchmark& benchmark, ManipulationSetup& setup, double simplifyTime);

/// The same for a Benchmark on a geometric setup from makeGeometricSetup().
void addPlanColumns(ompl::tools::Benchmark& benchmark, const ompl::geometric::SimpleSetup& setup);

}  // namespace cmgp
