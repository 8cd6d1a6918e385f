#include "BenchConfiguration.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <sstream>
#include <utility>

#include "Command.h"
#include "PlannerSettings.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/GeometricBaseline.h"

namespace cmgp::cli {

namespace {

const char* const kNameCharacters = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.";

/// A ContactModeRRT (or ContactModeTree) that also stops after a number of iterations, so that a
/// Benchmark, whose termination condition is its time limit, can run it deterministically.
template <typename ModePlanner>
class IterationLimited : public ModePlanner {
public:
    IterationLimited(const ompl::control::SpaceInformationPtr& si, std::uint64_t maxIterations)
        : ModePlanner(si), maxIterations_(maxIterations) {}

    using ModePlanner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override {
        return ModePlanner::solve(ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition([this] { return this->iterations() >= maxIterations_; })));
    }

private:
    std::uint64_t maxIterations_;
};

std::string knownPlanners() {
    std::string list;
    for (const std::string& name : benchPlannerNames()) list += (list.empty() ? "" : ", ") + name;
    return list;
}

bool isPhysics(const std::string& key) {
    const std::vector<std::string>& physics = ManipulationSetup::physicsParameterNames();
    return std::find(physics.begin(), physics.end(), key) != physics.end();
}

std::vector<ParameterSetting> physicsOf(const std::vector<ParameterSetting>& settings) {
    std::vector<ParameterSetting> physics;
    std::copy_if(settings.begin(), settings.end(), std::back_inserter(physics),
                 [](const ParameterSetting& setting) { return isPhysics(setting.key); });
    return physics;
}

// Applies the non-physics settings; `strict`: every key must be declared, else those not declared are skipped.
void applySettings(ompl::base::Planner& planner, const std::vector<ParameterSetting>& settings, bool strict) {
    checkSettingValues(planner.params(), settings);
    for (const ParameterSetting& setting : settings) {
        if (isPhysics(setting.key) || (!strict && !planner.params().hasParam(setting.key))) continue;
        ManipulationSetup::applyPlannerSetting(planner, setting);
    }
}

ompl::base::PlannerPtr makeControlPlanner(const ManipulationSetup& setup, const std::string& planner,
                                          const std::optional<std::uint64_t>& maxIterations) {
    if (!maxIterations) return setup.allocatePlanner(planner);
    if (planner == "ContactModeRRT") {
        return std::make_shared<IterationLimited<ContactModeRRT>>(setup.getSpaceInformation(), *maxIterations);
    }
    if (planner == "ContactModeTree") {
        return std::make_shared<IterationLimited<ContactModeTree>>(setup.getSpaceInformation(), *maxIterations);
    }
    throw UsageError("--max-iterations: only ContactModeRRT and ContactModeTree count iterations, not " + planner);
}

}  // namespace

void checkBenchPlanner(const std::string& planner, const std::string& origin) {
    const std::vector<std::string> known = benchPlannerNames();
    if (std::find(known.begin(), known.end(), planner) == known.end()) {
        throw UsageError(origin + ": unknown planner \"" + planner + "\" (known: " + knownPlanners() + ")");
    }
}

void checkConfigurationName(const std::string& name, const std::string& origin) {
    if (name.empty() || name.find_first_not_of(kNameCharacters) != std::string::npos) {
        throw UsageError(origin + ": the name \"" + name + "\" must be letters, digits, '_', '-' and '.'");
    }
}

std::vector<std::string> benchPlannerNames() {
    std::vector<std::string> names = ManipulationSetup::plannerNames();
    const std::vector<std::string>& geometric = geometricPlannerNames();
    names.insert(names.end(), geometric.begin(), geometric.end());
    return names;
}

bool isGeometricPlanner(const std::string& planner) {
    const std::vector<std::string>& geometric = geometricPlannerNames();
    return std::find(geometric.begin(), geometric.end(), planner) != geometric.end();
}

std::vector<PlannerConfiguration> parsePlannerList(const std::string& text, const std::string& option) {
    std::vector<PlannerConfiguration> configurations;
    std::stringstream stream(text);
    std::string name;
    while (std::getline(stream, name, ',')) {
        if (name.empty()) throw UsageError(option + ": empty planner name in \"" + text + "\"");
        checkBenchPlanner(name, option);
        configurations.push_back({name, name, {}});
    }
    if (configurations.empty() || text.back() == ',') {
        throw UsageError(option + ": expected A,B,..., got \"" + text + "\"");
    }
    checkDistinctNames(configurations, option);
    return configurations;
}

PlannerConfiguration parseConfiguration(const std::string& text, const std::string& origin) {
    const std::string usage = origin + ": expected NAME:PLANNER[:KEY=VALUE,...], got \"" + text + "\"";
    const auto first = text.find(':');
    if (first == std::string::npos || first == 0) throw UsageError(usage);
    PlannerConfiguration configuration;
    configuration.named = true;
    configuration.name = text.substr(0, first);
    checkConfigurationName(configuration.name, origin);
    const auto second = text.find(':', first + 1);
    configuration.planner = text.substr(first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
    checkBenchPlanner(configuration.planner, origin + " " + configuration.name);
    if (second == std::string::npos) return configuration;
    const std::string list = text.substr(second + 1);
    std::stringstream stream(list);
    std::string assignment;
    while (std::getline(stream, assignment, ',')) {
        const auto eq = assignment.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError(usage);
        const std::string key = assignment.substr(0, eq);
        configuration.settings.push_back({key, assignment.substr(eq + 1), origin + " " + configuration.name + ": " + key});
    }
    if (configuration.settings.empty() || list.back() == ',') throw UsageError(usage);
    return configuration;
}

void checkDistinctNames(const std::vector<PlannerConfiguration>& configurations, const std::string& origin) {
    for (std::size_t i = 0; i < configurations.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (configurations[i].name == configurations[j].name) {
                throw UsageError(origin + ": \"" + configurations[i].name + "\" given twice");
            }
        }
    }
}

ConfiguredRun::ConfiguredRun(const Problem& problem, const PlannerConfiguration& configuration,
                             const BenchSettings& settings) {
    std::vector<ParameterSetting> physics = physicsOf(settings.common);
    const std::vector<ParameterSetting> own = physicsOf(configuration.settings);
    physics.insert(physics.end(), own.begin(), own.end());
    setup_ = std::make_unique<ManipulationSetup>(problem, physics);
    if (isGeometricPlanner(configuration.planner)) {
        if (settings.maxIterations) {
            throw UsageError("--max-iterations: only ContactModeRRT and ContactModeTree count iterations, not " +
                             configuration.planner);
        }
        geometricSetup_ = makeGeometricSetup(*setup_);
        planner_ = allocateGeometricPlanner(geometricSetup_->getSpaceInformation(), configuration.planner);
    } else {
        planner_ = makeControlPlanner(*setup_, configuration.planner, settings.maxIterations);
    }
    applySettings(*planner_, ManipulationSetup::problemSettings(problem), false);
    applySettings(*planner_, settings.common, false);
    applySettings(*planner_, configuration.settings, true);
    if (configuration.named) planner_->setName(configuration.name);
}

void checkDistinctLogNames(const std::vector<PlannerConfiguration>& configurations,
                           const std::vector<ompl::base::PlannerPtr>& planners, const std::string& origin) {
    for (std::size_t i = 0; i < configurations.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (planners[i]->getName() == planners[j]->getName() &&
                isGeometricPlanner(configurations[i].planner) == isGeometricPlanner(configurations[j].planner)) {
                throw UsageError(origin + ": \"" + configurations[j].name + "\" and \"" + configurations[i].name +
                                 "\" would both be logged as planner \"" + planners[i]->getName() + "\"");
            }
        }
    }
}

}  // namespace cmgp::cli
