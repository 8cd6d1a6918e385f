#include "cmgp/planners/ManipulationSetup.h"

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

#include "cmgp/common/Exception.h"
#include "cmgp/planners/CheckedParam.h"
#include "cmgp/planners/ContactModePathSimplifier.h"
#include "cmgp/planners/PlanBuilder.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ModeGuidedControlSampler.h"
#include "cmgp/spaces/ManipulationGoal.h"
#include "cmgp/spaces/ManipulationValidityChecker.h"
#include "cmgp/spaces/QuasistaticPropagator.h"

namespace cmgp {

namespace {

// Weight of the finger coordinates in the state-space distance, relative to the pose part.
constexpr double kFingerWeight = 0.1;
// Default w_r of the state space (the planner's own metric has its own rotation_weight).
constexpr double kStateRotationWeight = 1.0;
// Control durations (in integration steps) the stock control planners sample from.
constexpr unsigned int kMinControlSteps = 1;
constexpr unsigned int kMaxControlSteps = 20;

struct PhysicsField {
    const char* name;
    std::function<double&(PhysicsParameters&)> field;
    NumericRange range;
};

const std::vector<PhysicsField>& physicsFields() {
    static const std::vector<PhysicsField> fields = {
        {"contact_band", [](PhysicsParameters& p) -> double& { return p.contacts.contactBand; }, {1e-6, 1e-2}},
        {"max_penetration", [](PhysicsParameters& p) -> double& { return p.contacts.maxPenetration; },
         {1e-7, 1.9e-3}},
        {"step_size", [](PhysicsParameters& p) -> double& { return p.integrator.stepLength; }, {1e-3, 1.0}},
        {"friction_margin", [](PhysicsParameters& p) -> double& { return p.modeQp.frictionMargin; }, {0.0, 0.5}},
        {"velocity_margin", [](PhysicsParameters& p) -> double& { return p.modeQp.velocityMargin; }, {0.0, 0.1}},
        {"force_regularization", [](PhysicsParameters& p) -> double& { return p.modeQp.forceRegularization; },
         {1e-9, 1e-1}},
    };
    return fields;
}

double parseValue(const ParameterSetting& setting) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(setting.value.c_str(), &end);
    CMGP_THROW_UNLESS(!setting.value.empty() && end == setting.value.c_str() + setting.value.size() &&
                          errno != ERANGE && std::isfinite(value),
                      setting.origin << ": \"" << setting.value << "\" is not a finite number");
    return value;
}

std::string formatValue(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::control::SpaceInformationPtr& si) {
    if (name == "ContactModeRRT") return std::make_shared<ContactModeRRT>(si);
    if (name == "ContactModeTree") return std::make_shared<ContactModeTree>(si);
    if (name == "RRT") return std::make_shared<ompl::control::RRT>(si);
    if (name == "KPIECE1") return std::make_shared<ompl::control::KPIECE1>(si);
    if (name == "SST") return std::make_shared<ompl::control::SST>(si);
    if (name == "EST") return std::make_shared<ompl::control::EST>(si);
    if (name == "PDST") return std::make_shared<ompl::control::PDST>(si);
    if (name == "ModeGuidedRRT") return std::make_shared<ModeGuidedRRT>(si);
    return nullptr;
}

// Declares every physics parameter, read-only, on `space`'s ParamSet: every SpaceInformation
// includes it, also after SpaceInformation::setup() rebuilds its own set, so Benchmark logs them.
void declarePhysicsParameters(ManipulationStateSpace& space) {
    PhysicsParameters physics = space.model().parameters();
    for (const PhysicsField& field : physicsFields()) {
        const std::string name = field.name;
        const std::string value = formatValue(field.field(physics));
        declareCheckedParam<std::string>(
            space.params(), name,
            [name](const std::string&) {
                throw Exception(name + ": physics parameters are fixed when the ManipulationSetup is built");
            },
            [value] { return value; });
    }
}

// The state space of a setup: the model with the physics of `settings`, its parameters declared.
std::shared_ptr<ManipulationStateSpace> makeStateSpace(const Problem& problem,
                                                       const std::vector<ParameterSetting>& settings) {
    auto space = std::make_shared<ManipulationStateSpace>(
        std::make_shared<const ManipulationModel>(problem, ManipulationSetup::physicsFrom(problem, settings)),
        kStateRotationWeight, kFingerWeight);
    declarePhysicsParameters(*space);
    return space;
}

// The problem's `planner:` block, then `settings`.
std::vector<ParameterSetting> withProblemSettings(const Problem& problem, const std::vector<ParameterSetting>& settings) {
    std::vector<ParameterSetting> all = ManipulationSetup::problemSettings(problem);
    all.insert(all.end(), settings.begin(), settings.end());
    return all;
}

}  // namespace

const std::vector<std::string>& ManipulationSetup::plannerNames() {
    static const std::vector<std::string> names = {"ContactModeRRT", "ContactModeTree", "RRT", "KPIECE1",
                                                   "SST", "EST", "PDST", "ModeGuidedRRT"};
    return names;
}

const std::vector<std::string>& ManipulationSetup::physicsParameterNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> result;
        for (const PhysicsField& field : physicsFields()) result.emplace_back(field.name);
        return result;
    }();
    return names;
}

std::vector<std::pair<std::string, NumericRange>> ManipulationSetup::physicsParameterRanges() {
    std::vector<std::pair<std::string, NumericRange>> ranges;
    for (const PhysicsField& field : physicsFields()) ranges.emplace_back(field.name, field.range);
    return ranges;
}

PhysicsParameters ManipulationSetup::physicsFrom(const Problem& problem,
                                                 const std::vector<ParameterSetting>& settings) {
    PhysicsParameters parameters = PhysicsParameters::forProblem(problem);
    for (const ParameterSetting& setting : settings) {
        for (const PhysicsField& field : physicsFields()) {
            if (setting.key != field.name) continue;
            const double value = parseValue(setting);
            CMGP_THROW_UNLESS(field.range.contains(value),
                              setting.origin << ": must be in " << field.range.text() << ", got " << setting.value);
            field.field(parameters) = value;
        }
    }
    return parameters;
}

std::vector<ParameterSetting> ManipulationSetup::problemSettings(const Problem& problem) {
    std::vector<ParameterSetting> settings;
    for (const auto& [key, value] : problem.plannerParameters) {
        settings.push_back({key, value, problem.sourcePath + ": planner." + key});
    }
    return settings;
}

void ManipulationSetup::checkPlannerName(const std::string& name) {
    const std::vector<std::string>& names = plannerNames();
    if (std::find(names.begin(), names.end(), name) != names.end()) return;
    std::string known;
    for (const std::string& k : names) known += (known.empty() ? "" : ", ") + k;
    throw Exception("unknown planner \"" + name + "\" (known: " + known + ")");
}

ManipulationSetup::ManipulationSetup(Problem problem, const std::vector<ParameterSetting>& settings,
                                     const std::string& plannerName)
    : ompl::control::SimpleSetup(std::make_shared<ContactModeControlSpace>(
          makeStateSpace(problem, withProblemSettings(problem, settings)))),
      plannerName_(plannerName) {
    checkPlannerName(plannerName);
    auto controlSpace = std::static_pointer_cast<ContactModeControlSpace>(getControlSpace());
    manipulationSpace_ = std::static_pointer_cast<ManipulationStateSpace>(getStateSpace());
    model_ = manipulationSpace_->modelPointer();
    const Problem& p = model_->problem();

    const ompl::control::SpaceInformationPtr& si = getSpaceInformation();
    si->setPropagationStepSize(1.0);
    si->setMinMaxControlDuration(kMinControlSteps, kMaxControlSteps);
    setStatePropagator(std::make_shared<QuasistaticPropagator>(si));
    setStateValidityChecker(std::make_shared<ManipulationValidityChecker>(si));

    ompl::base::ScopedState<> start(manipulationSpace_);
    ManipulationStateSpace::setPose(start.get(), p.start);
    ManipulationStateSpace::setFingers(start.get(), model_->initialFingers());
    setStartState(start);
    setGoal(std::make_shared<ManipulationGoal>(si, p.goal));

    ompl::base::PlannerPtr planner = makePlanner(plannerName, si);
    const auto physics = physicsParameterNames();
    for (const ParameterSetting& setting : withProblemSettings(problem, settings)) {
        if (std::find(physics.begin(), physics.end(), setting.key) == physics.end()) {
            applyPlannerSetting(*planner, setting);
        }
    }
    setPlanner(planner);
}

void ManipulationSetup::applyPlannerSetting(ompl::base::Planner& planner, const ParameterSetting& setting) {
    CMGP_THROW_UNLESS(planner.params().hasParam(setting.key),
                      setting.origin << ": " << planner.getName() << " has no parameter \"" << setting.key << "\"");
    const ompl::base::GenericParamPtr param = planner.params().getParam(setting.key);
    if (auto* strict = dynamic_cast<StrictParam*>(param.get())) {
        try {
            strict->setValueOrThrow(setting.value);
        } catch (const std::exception& error) {
            throw Exception(setting.origin + ": " + error.what());
        }
        return;
    }
    CMGP_THROW_UNLESS(param->setValue(setting.value),
                      setting.origin << ": \"" << setting.value << "\" is not a valid value");
}

ompl::base::PlannerPtr ManipulationSetup::allocatePlanner(const std::string& name) const {
    checkPlannerName(name);
    return makePlanner(name, getSpaceInformation());
}

ompl::base::PlannerStatus ManipulationSetup::solveInParallel(unsigned int threads,
                                                             const PlannerRace::TerminationFactory& limits,
                                                             PlannerRace::Rule rule) {
    CMGP_THROW_UNLESS(threads >= 1, "ManipulationSetup: solveInParallel needs at least one thread");
    setup();
    auto first = std::dynamic_pointer_cast<ContactModeRRT>(getPlanner());
    CMGP_THROW_UNLESS(first != nullptr, "ManipulationSetup: only ContactModeRRT and ContactModeTree plan in parallel");
    std::vector<std::shared_ptr<ContactModeRRT>> planners{first};
    std::map<std::string, std::string> parameters;
    first->params().getParams(parameters);
    const ompl::control::SpaceInformationPtr& si = getSpaceInformation();
    for (unsigned int k = 1; k < threads; ++k) {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        pdef->addStartState(getProblemDefinition()->getStartState(0));
        pdef->setGoal(std::make_shared<ManipulationGoal>(si, model_->problem().goal));
        auto planner = std::static_pointer_cast<ContactModeRRT>(makePlanner(plannerName_, si));
        planner->params().setParams(parameters, /*ignoreUnknown=*/false);
        planner->setProblemDefinition(pdef);
        planner->setup();
        planners.push_back(std::move(planner));
    }
    const ompl::time::point start = ompl::time::now();
    const PlannerRace::Outcome outcome = PlannerRace(planners).run(limits, rule);
    planTime_ = ompl::time::seconds(ompl::time::now() - start);
    planner_ = planners[outcome.winner];
    pdef_ = planner_->getProblemDefinition();
    last_status_ = outcome.status;
    return outcome.status;
}

std::vector<std::pair<std::string, std::string>> ManipulationSetup::parameterValues() const {
    std::map<std::string, std::string> values;
    std::map<std::string, std::string> plannerValues;
    getPlanner()->params().getParams(plannerValues);
    values.insert(plannerValues.begin(), plannerValues.end());
    PhysicsParameters physics = model_->parameters();
    for (const PhysicsField& field : physicsFields()) values[field.name] = formatValue(field.field(physics));
    return {values.begin(), values.end()};
}

std::optional<PlanSimplification> ManipulationSetup::simplifySolution(double maxSeconds,
                                                                     const PlanObjective& objective) {
    if (!haveExactSolutionPath()) return std::nullopt;
    const auto started = std::chrono::steady_clock::now();
    ContactModePathSimplifier simplifier(getSpaceInformation(), getGoal(), objective);
    if (const auto* planner = dynamic_cast<const ContactModeRRT*>(getPlanner().get())) {
        simplifier.extensionSettings() = {planner->getRelocationAttempts(), planner->getStabilityMarginThreshold(),
                                          planner->getGraspCandidates()};
    }
    const ContactModePathSimplifier::Report report =
        simplifier.simplify(getSolutionPath(), ompl::base::timedPlannerTerminationCondition(maxSeconds));
    PlanSimplification simplification;
    simplification.before = report.before;
    simplification.after = report.after;
    simplification.timeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return simplification;
}

ManipulationSetup::AnytimeResult ManipulationSetup::solveAnytime(const ompl::base::PlannerTerminationCondition& ptc,
                                                                 const AnytimeSettings& settings) {
    AnytimeResult result;
    std::shared_ptr<ompl::control::PathControl> best;
    const double l = model_->mechanics().characteristicLength;
    while (!ptc && (settings.maxRuns == 0 || result.runs < settings.maxRuns)) {
        if (result.runs > 0) {
            getPlanner()->clear();
            getProblemDefinition()->clearSolutionPaths();
        }
        ++result.runs;
        const ompl::base::PlannerStatus status = solve(ptc);
        if (best == nullptr) result.status = status;
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
        ++result.solutions;
        std::optional<PlanSimplification> simplification;
        if (settings.simplifyTime > 0.0) simplification = simplifySolution(settings.simplifyTime, settings.objective);
        // The simplification reports the quality of the path it leaves; without one, build the plan.
        const PlanQuality quality = simplification
                                        ? simplification->after
                                        : planQuality(buildPlan(*manipulationSpace_, &getSolutionPath(), {}));
        const double cost = settings.objective.cost(quality, l);
        if (best == nullptr || cost < result.bestCost) {
            best = std::make_shared<ompl::control::PathControl>(getSolutionPath());
            result.bestCost = cost;
            result.status = status;
            result.simplification = simplification;
        }
    }
    if (best != nullptr) {
        getProblemDefinition()->clearSolutionPaths();
        getProblemDefinition()->addSolutionPath(best, false, 0.0, getPlanner()->getName());
    }
    return result;
}

}  // namespace cmgp
