#pragma once

/// \file
/// \brief The plan columns of an OMPL Benchmark log, so that any Benchmark over a ManipulationSetup (or
/// a geometric one) records what `cmgp bench` records (docs/ompl.md 5.1).

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanObjective.h"

namespace cmgp {

/// \brief Adds to `run` (of `planner` on `setup`, when it has a solution path, approximate too) "path
/// nodes INTEGER", "path contact modes INTEGER", "plan valid BOOLEAN" (`cmgp check` passes), "plan
/// violations INTEGER", "plan steps INTEGER", "plan reaches goal BOOLEAN" and "plan broken rules
/// VARCHAR" (sorted, comma-separated rule ids); only "plan valid" 0 when the path cannot be
/// replayed. The plan's planner time is the run's "time REAL" when present.
/// @return why no plan could be built, or empty
std::string recordPlanColumns(const ManipulationSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run);

/// The same for a geometric setup from makeGeometricSetup(), with no "path contact modes".
std::string recordPlanColumns(const ompl::geometric::SimpleSetup& setup, const ompl::base::Planner& planner,
                              ompl::tools::Benchmark::RunProperties& run);

/// \brief With an exact solution: "plan relocations INTEGER", "plan mode switches INTEGER", "plan
/// length REAL" and "plan cost REAL", then the same prefixed "simplified " after
/// ManipulationSetup::simplifySolution() in place within `maxSeconds` [s], "simplified plan valid
/// BOOLEAN" and "simplification time REAL".
void recordSimplificationColumns(ManipulationSetup& setup, double maxSeconds, const PlanObjective& objective,
                                 ompl::tools::Benchmark::RunProperties& run);

/// \brief Sets `benchmark`'s post-run event (replacing any: call recordPlanColumns() from your own) to
/// recordPlanColumns(). `benchmark` must be built on `setup`, which must outlive its runs.
void addPlanColumns(ompl::tools::Benchmark& benchmark, const ManipulationSetup& setup);

/// The same, then recordSimplificationColumns() with the default objective, `simplifyTime` [s] > 0.
void addPlanColumns(ompl::tools::Benchmark& benchmark, ManipulationSetup& setup, double simplifyTime);

/// The same for a Benchmark on a geometric setup from makeGeometricSetup().
void addPlanColumns(ompl::tools::Benchmark& benchmark, const ompl::geometric::SimpleSetup& setup);

}  // namespace cmgp
