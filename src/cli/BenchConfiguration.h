#pragma once

// The planner configurations of `cmgp bench`: a planner by name with settings of its own, logged
// under a name of its own (so two configurations of one planner are two planners of the log), and
// the setup and planner one run of a configuration builds.

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cmgp/domain/Problem.h"
#include "cmgp/planners/ManipulationSetup.h"

namespace cmgp::cli {

/// One planner configuration: its runs are logged as planner "control_<log name>" or
/// "geometric_<log name>", the log name being `name` when `named`, else the planner's OMPL name
/// (so `--planners GeometricRRT` logs "geometric_RRT", as OMPL's own benchmarks do).
struct PlannerConfiguration {
    std::string name;                        ///< unique in the benchmark; the summary lines' name
    std::string planner;                     ///< one of benchPlannerNames()
    std::vector<ParameterSetting> settings;  ///< its own settings, applied last, strictly
    bool named{false};                       ///< given a name of its own (--config, a file's name:)
};

/// The planners `cmgp bench` accepts: ManipulationSetup::plannerNames(), then geometricPlannerNames().
std::vector<std::string> benchPlannerNames();

/// Whether `planner` (one of benchPlannerNames()) runs on the geometric baseline's setup.
bool isGeometricPlanner(const std::string& planner);

/// Refuses a planner that is not one of benchPlannerNames(). @throws UsageError "<origin>: unknown planner ..."
void checkBenchPlanner(const std::string& planner, const std::string& origin);

/// Refuses a configuration name with other than letters, digits, '_', '-' and '.'. @throws UsageError
void checkConfigurationName(const std::string& name, const std::string& origin);

/// "A,B,...": one configuration per planner, named after it. @throws UsageError "<option>: ..."
std::vector<PlannerConfiguration> parsePlannerList(const std::string& text, const std::string& option);

/// "NAME:PLANNER[:KEY=VALUE,...]" (NAME of letters, digits, '_', '-', '.'); the settings' origin is
/// "<origin> NAME: KEY". @throws UsageError "<origin>: ..."
PlannerConfiguration parseConfiguration(const std::string& text, const std::string& origin);

/// Refuses two configurations of one name. @throws UsageError "<origin>: "NAME" given twice"
void checkDistinctNames(const std::vector<PlannerConfiguration>& configurations, const std::string& origin);

/// Refuses two configurations of one kind (control or geometric) whose planners have one log name.
/// @throws UsageError "<origin>: "A" and "B" would both be logged as planner "NAME""
void checkDistinctLogNames(const std::vector<PlannerConfiguration>& configurations,
                           const std::vector<ompl::base::PlannerPtr>& planners, const std::string& origin);

/// What every run of a benchmark shares.
struct BenchSettings {
    /// For every planner that declares the key, and the physics (after the problem's planner: block).
    std::vector<ParameterSetting> common;
    /// Stop ContactModeRRT and ContactModeTree after this many iterations (with the time limit).
    std::optional<std::uint64_t> maxIterations;
    /// The path simplifier's budget per solved run of a control planner [s]; 0: not simplified.
    double simplifyTime{1.0};
};

/**
 * The setup and the planner of one configuration on one problem: a ManipulationSetup with the
 * physics of the problem's block, the common settings and the configuration's (in that order), and
 * for a geometric planner the baseline's geometric setup on it; the planner gets the problem's
 * block and the common settings it declares, then the configuration's own settings (each of which
 * it must declare).
 */
class ConfiguredRun {
public:
    /// @throws cmgp::Exception "<origin>: ..." for a refused setting; UsageError for
    /// --max-iterations with a planner that does not count iterations
    ConfiguredRun(const Problem& problem, const PlannerConfiguration& configuration, const BenchSettings& settings);

    bool geometric() const { return geometricSetup_ != nullptr; }
    const ManipulationSetup& setup() const { return *setup_; }
    ManipulationSetup& setup() { return *setup_; }
    /// The geometric setup, or null for a control planner.
    ompl::geometric::SimpleSetup* geometricSetup() const { return geometricSetup_.get(); }
    const ompl::base::PlannerPtr& planner() const { return planner_; }

private:
    std::unique_ptr<ManipulationSetup> setup_;
    std::unique_ptr<ompl::geometric::SimpleSetup> geometricSetup_;
    ompl::base::PlannerPtr planner_;
};

}  // namespace cmgp::cli
