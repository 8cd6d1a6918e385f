// `cmgp plan PROBLEM.yaml [options]`: plans with ContactModeRRT (or another planner), writes the
// plan, optionally its SVG figure and HTML animation.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>

#include "Command.h"
#include "cmgp/io/AtomicFile.h"
#include "cmgp/io/PlanChecker.h"
#include "cmgp/io/PlanWriter.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "cmgp/render/HtmlRenderer.h"
#include "cmgp/render/SvgRenderer.h"

namespace cmgp::cli {

namespace {

constexpr double kDefaultTimeLimit = 30.0;        // [s]
constexpr auto kProgressPeriod = std::chrono::seconds(1);

// Fails early (before planning) when an output path is an input or cannot be written.
void checkOutputPath(const std::string& option, const std::string& path, const std::string& problemPath) {
    namespace fs = std::filesystem;
    std::error_code error;
    if (fs::exists(path, error) && fs::equivalent(path, problemPath, error)) {
        throw UsageError(option + ": " + path + " is the problem file; refusing to overwrite an input");
    }
    const fs::path parent = fs::absolute(path).parent_path();
    if (!fs::is_directory(parent, error)) {
        throw UsageError(option + ": " + path + ": directory " + parent.string() + " does not exist");
    }
}

// Prints "cmgp: planning ...: 3 s, 120 nodes" to stderr every second until stopped.
class ProgressReporter {
public:
    ProgressReporter(std::string problem, const ContactModeRRT* planner, bool enabled)
        : problem_(std::move(problem)), planner_(planner) {
        if (enabled) thread_ = std::thread([this] { run(); });
    }
    ~ProgressReporter() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
        }
        wake_.notify_all();
        if (thread_.joinable()) thread_.join();
    }

private:
    void run() {
        const auto start = std::chrono::steady_clock::now();
        std::unique_lock<std::mutex> lock(mutex_);
        while (!wake_.wait_for(lock, kProgressPeriod, [this] { return done_; })) {
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::cerr << "cmgp: planning " << problem_ << ": " << std::fixed << std::setprecision(0) << elapsed
                      << " s";
            if (planner_ != nullptr) {
                std::cerr << ", " << planner_->treeNodes() << " nodes, " << planner_->iterations() << " iterations";
            }
            std::cerr << std::endl;
        }
    }

    std::string problem_;
    const ContactModeRRT* planner_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_{false};
    std::thread thread_;
};

std::vector<ParameterSetting> commandLineSettings(const std::vector<std::string>& sets) {
    std::vector<ParameterSetting> settings;
    for (const std::string& set : sets) {
        const auto eq = set.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError("--set: expected KEY=VALUE, got \"" + set + "\"");
        const std::string key = set.substr(0, eq);
        settings.push_back({key, set.substr(eq + 1), "--set " + key});
    }
    return settings;
}

int runPlan(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--seed", "--time-limit", "--max-nodes", "--max-iterations", "--planner", "--out", "--svg",
                           "--html"},
                          {"--quiet"}, {"--set"});
    parser.parse(arguments, 1, 1);
    const std::string problemPath = parser.positional()[0];

    // Seed OMPL before any random number generator exists.
    if (const auto seed = parser.value("--seed")) {
        const unsigned long value = parseCount(*seed, "--seed");
        if (value == 0) throw UsageError("--seed: must be >= 1");
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(value));
    }
    const bool quiet = parser.flag("--quiet");
    ompl::msg::setLogLevel(quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN);

    const double timeLimit = parser.value("--time-limit") ? parseNumber(*parser.value("--time-limit"), "--time-limit")
                                                          : kDefaultTimeLimit;
    if (timeLimit <= 0.0) throw UsageError("--time-limit: must be > 0 seconds");
    const unsigned long maxNodes =
        parser.value("--max-nodes") ? parseCount(*parser.value("--max-nodes"), "--max-nodes") : 0;
    const unsigned long maxIterations =
        parser.value("--max-iterations") ? parseCount(*parser.value("--max-iterations"), "--max-iterations") : 0;
    for (const char* option : {"--out", "--svg", "--html"}) {
        if (const auto path = parser.value(option)) checkOutputPath(option, *path, problemPath);
    }

    Problem problem = loadProblem(problemPath);
    std::vector<ParameterSetting> settings = ManipulationSetup::problemSettings(problem);
    for (ParameterSetting& setting : commandLineSettings(parser.values("--set"))) settings.push_back(setting);
    const std::string plannerName = parser.value("--planner").value_or("ContactModeRRT");
    ManipulationSetup setup(problem, settings, plannerName);
    setup.setup();

    const auto* modePlanner = dynamic_cast<const ContactModeRRT*>(setup.getPlanner().get());
    for (const char* option : {"--max-nodes", "--max-iterations"}) {
        if (parser.value(option) && modePlanner == nullptr) {
            throw UsageError(std::string(option) + ": only ContactModeRRT and ContactModeTree count nodes and "
                                                   "iterations");
        }
    }
    ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(timeLimit);
    if (parser.value("--max-nodes")) {
        ptc = ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition([modePlanner, maxNodes] {
                return modePlanner->treeNodes() >= maxNodes;
            }));
    }
    if (parser.value("--max-iterations")) {
        ptc = ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition([modePlanner, maxIterations] {
                return modePlanner->iterations() >= maxIterations;
            }));
    }

    ompl::base::PlannerStatus status;
    {
        ProgressReporter progress(problem.name, modePlanner, !quiet);
        status = setup.solve(ptc);
    }
    if (status == ompl::base::PlannerStatus::CRASH) {
        std::cerr << "cmgp: internal error: the planner failed (see the message above)\n";
        return kInternalError;
    }
    if (status == ompl::base::PlannerStatus::INVALID_START) {
        throw UsageError(problemPath + ": fingers.initial: the start state is invalid (a finger disk collides with "
                                       "the environment or leaves its workspace)");
    }

    PlanPlannerInfo info;
    info.name = setup.getPlanner()->getName();
    info.seed = ompl::RNG::getSeed();
    info.timeSeconds = setup.getLastPlanComputationTime();
    info.treeNodes = modePlanner != nullptr ? modePlanner->treeNodes() : 0;
    info.parameters = setup.parameterValues();
    ompl::control::PlannerData data(setup.getSpaceInformation());
    setup.getPlannerData(data);
    if (modePlanner == nullptr) info.treeNodes = data.numVertices();

    const bool havePath = setup.haveSolutionPath();
    const Plan plan = buildPlan(*setup.manipulationSpace(), havePath ? &setup.getSolutionPath() : nullptr, info);
    const PlanCheckReport report = checkPlan(problem, plan);
    if (!report.valid()) {
        std::cerr << "cmgp: internal error: the plan fails its own check (" << formatViolation(report.violations.front())
                  << "); not writing it\n";
        return kInternalError;
    }
    const std::string json = planToJson(plan);
    if (const auto out = parser.value("--out")) {
        writeFileAtomically(*out, json);
    } else {
        std::cout << json;
    }
    const PlanningTree tree = planningTree(data);
    if (const auto svg = parser.value("--svg")) writeFileAtomically(*svg, renderSvg(problem, &plan, &tree));
    if (const auto html = parser.value("--html")) writeFileAtomically(*html, renderHtml(problem, &plan, &tree));

    if (!quiet) {
        std::cerr << "cmgp: " << (plan.solved ? "solved " : "not solved ") << problem.name << " with " << info.name
                  << " in " << std::setprecision(3) << info.timeSeconds << " s (seed " << info.seed << ", "
                  << info.treeNodes << " tree nodes, " << plan.steps.size() << " steps)\n";
    }
    return plan.solved ? kSuccess : kNegativeAnswer;
}

const CommandRegistration registration({
    "plan",
    "PROBLEM.yaml [--seed N] [--time-limit S] [--max-nodes N] [--max-iterations N] [--planner NAME]\n"
    "          [--set KEY=VALUE]... [--out PLAN.json] [--svg FILE.svg] [--html FILE.html] [--quiet]",
    "Plans the problem and writes the plan (cmgp-plan/1 JSON) to --out, or to standard output.\n"
    "  --seed N            seed of OMPL's random number generator (>= 1; default: random, reported in the plan)\n"
    "  --time-limit S      wall-clock limit in seconds (default 30)\n"
    "  --max-nodes N       stop when the tree has N nodes (ContactModeRRT, ContactModeTree)\n"
    "  --max-iterations N  stop after N iterations (deterministic with --seed)\n"
    "  --planner NAME      ContactModeRRT (default), ContactModeTree, or OMPL's control RRT, KPIECE1, SST,\n"
    "                      EST, PDST (random contact modes, no mode guidance)\n"
    "  --set KEY=VALUE     overrides a planner or physics parameter (after the problem's planner: block)\n"
    "  --svg, --html       also write the SVG figure / the animated HTML viewer of the plan\n"
    "  --quiet             no progress or summary lines on standard error\n"
    "Exit status: 0 solved, 1 bad input, 2 not solved within the limits (the best partial plan is\n"
    "still written, with \"solved\": false), 3 internal error.\n",
    runPlan,
});

}  // namespace

}  // namespace cmgp::cli
