// `cmgp plan PROBLEM.yaml [options]`: plans with ContactModeRRT (or another planner), writes the
// plan, optionally its SVG figure and HTML animation.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "Command.h"
#include "cmgp/io/AtomicFile.h"
#include "PlannerSettings.h"
#include "cmgp/common/Exception.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/checker/PlanVerdict.h"
#include "cmgp/io/PlanWriter.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "cmgp/planners/PlanObjective.h"
#include "cmgp/render/HtmlRenderer.h"
#include "cmgp/render/SvgRenderer.h"
#include "cmgp/spaces/ManipulationGoal.h"

namespace cmgp::cli {

namespace {

constexpr double kDefaultTimeLimit = 30.0;        // [s]
constexpr double kDefaultSimplifyTime = 1.0;      // [s] the path simplifier's budget
constexpr std::uint64_t kMaxThreads = 64;         // --threads: planners (and threads) at most
constexpr auto kProgressPeriod = std::chrono::seconds(1);

// Prints "cmgp: planning P: 3 s of 30 s, 120 nodes, 400 iterations, closest goal distance 2.31"
// to stderr every second until stopped (the goal distance is ManipulationGoal's: 1 at the goal
// region's boundary).
class ProgressReporter {
public:
    ProgressReporter(std::string problem, const ContactModeRRT* planner, const ManipulationGoal* goal,
                     double timeLimit, bool enabled)
        : problem_(std::move(problem)), planner_(planner), goal_(goal) {
        if (timeLimit < kUnlimitedTimeSeconds) {
            std::ostringstream limit;
            limit << " of " << timeLimit << " s";
            ofTimeLimit_ = limit.str();
        }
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
            std::ostringstream line;
            line << "cmgp: planning " << problem_ << ": " << std::fixed << std::setprecision(0) << elapsed << " s";
            line << ofTimeLimit_;
            if (planner_ != nullptr) {
                line << ", " << planner_->treeNodes() << " nodes, " << planner_->iterations() << " iterations";
            }
            if (goal_ != nullptr && std::isfinite(goal_->closestDistance())) {
                line << ", closest goal distance " << std::fixed << std::setprecision(2) << goal_->closestDistance();
            }
            std::cerr << line.str() << std::endl;
        }
    }

    std::string problem_;
    const ContactModeRRT* planner_;
    const ManipulationGoal* goal_;
    std::string ofTimeLimit_;  // " of 30 s", empty without a time limit
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_{false};
    std::thread thread_;
};

// The limits of one run, from the command line.
struct PlanLimits {
    double timeLimit{kDefaultTimeLimit};          // [s], clamped to kUnlimitedTimeSeconds
    std::optional<std::uint64_t> maxNodes;
    std::optional<std::uint64_t> maxIterations;
    double simplifyTime{kDefaultSimplifyTime};     // [s]; 0: the path is not simplified
    unsigned int threads{1};                      // independent planners (ManipulationSetup::solveInParallel)
};

PlanLimits parseLimits(const ArgumentParser& parser) {
    constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint64_t>::max();
    PlanLimits limits;
    if (const auto text = parser.value("--time-limit")) limits.timeLimit = parseTimeLimit(*text, "--time-limit");
    if (const auto text = parser.value("--max-nodes")) {
        limits.maxNodes = parseInteger(*text, "--max-nodes", 1, kMaxCount);
    }
    if (const auto text = parser.value("--max-iterations")) {
        limits.maxIterations = parseInteger(*text, "--max-iterations", 1, kMaxCount);
    }
    if (const auto text = parser.value("--simplify-time")) {
        limits.simplifyTime = parseSimplifyTime(*text, "--simplify-time");
    }
    if (const auto text = parser.value("--threads")) {
        limits.threads = static_cast<unsigned int>(parseInteger(*text, "--threads", 1, kMaxThreads));
    }
    return limits;
}

// Stops at the time limit, or when the tree or the iteration count reaches its limit.
ompl::base::PlannerTerminationCondition terminationCondition(const PlanLimits& limits,
                                                             const ContactModeRRT* modePlanner) {
    if ((limits.maxNodes || limits.maxIterations) && modePlanner == nullptr) {
        throw UsageError(std::string(limits.maxNodes ? "--max-nodes" : "--max-iterations") +
                         ": only ContactModeRRT and ContactModeTree count nodes and iterations");
    }
    ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(limits.timeLimit);
    if (const auto maxNodes = limits.maxNodes) {
        ptc = ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition(
                     [modePlanner, maxNodes] { return modePlanner->treeNodes() >= *maxNodes; }));
    }
    if (const auto maxIterations = limits.maxIterations) {
        ptc = ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition(
                     [modePlanner, maxIterations] { return modePlanner->iterations() >= *maxIterations; }));
    }
    return ptc;
}

// The --objective NAME, "weighted" by default.
PlanObjective parseObjective(const ArgumentParser& parser) {
    const std::string name = parser.value("--objective").value_or("weighted");
    try {
        return PlanObjective::named(name);
    } catch (const Exception& error) {
        throw UsageError(std::string("--objective: ") + error.what());
    }
}

// Refuses an unknown --planner NAME before the problem is set up.
void checkPlannerOption(const std::string& name) {
    try {
        ManipulationSetup::checkPlannerName(name);
    } catch (const Exception& error) {
        throw UsageError(std::string("--planner: ") + error.what());
    }
}

// "valid" or "invalid: 12 violations, the first at step 49: relocate-equilibrium: ...".
std::string verdictSummary(const PlanVerdict& verdict) {
    if (verdict.valid()) return "valid";
    const PlanVerdictViolation& first = verdict.violations.front();
    return "invalid: " + std::to_string(verdict.violations.size()) + " violation" +
           (verdict.violations.size() == 1 ? "" : "s") + ", the first at " +
           formatViolation({first.step, first.rule, first.what});
}

// "simplified in 0.02 s: relocations 6 -> 1, mode switches 12 -> 3, length 7.3 -> 4.1".
std::string simplificationSummary(const PlanSimplification& simplification) {
    std::ostringstream text;
    text << std::setprecision(3) << "simplified in " << simplification.timeSeconds
         << " s: relocations " << simplification.before.relocations << " -> " << simplification.after.relocations
         << ", mode switches " << simplification.before.modeSwitches << " -> " << simplification.after.modeSwitches
         << ", length " << simplification.before.length << " -> " << simplification.after.length;
    return text.str();
}

// The smallest goal distance (ManipulationGoal's: 1 at the region's boundary) along the plan.
double closestGoalDistance(const Problem& problem, const Plan& plan) {
    double closest = std::numeric_limits<double>::infinity();
    for (const PlanStep& step : plan.steps) closest = std::min(closest, std::sqrt(problem.goal.normalizedDistance(step.pose)));
    return closest;
}

void printSummary(const Plan& plan, const Problem& problem) {
    std::ostringstream line;
    line << "cmgp: " << (plan.solved ? "solved " : "not solved ") << problem.name << " with " << plan.planner.name
         << " in " << std::setprecision(3) << plan.planner.timeSeconds << " s (seed " << plan.planner.seed << ", "
         << plan.planner.treeNodes << " tree nodes, " << plan.steps.size() << " steps";
    if (plan.planner.simplification) line << "; " << simplificationSummary(*plan.planner.simplification);
    if (!plan.solved && !plan.steps.empty()) {
        line << "; closest goal distance " << std::fixed << std::setprecision(2) << closestGoalDistance(problem, plan)
             << std::defaultfloat << ", 1 at the goal region's boundary";
    }
    line << "); the plan is " << verdictSummary(*plan.verdict);
    std::cerr << singleLine(line.str()) << "\n";
}

std::vector<OutputFile> outputFiles(const ArgumentParser& parser) {
    std::vector<OutputFile> outputs;
    for (const char* option : {"--out", "--svg", "--html", "--tree"}) {
        if (const auto path = parser.value(option)) outputs.push_back({option, *path});
    }
    return outputs;
}

// Writes the plan (to --out, or standard output), its figure and its viewer; everything is
// rendered before anything is written, so a failure leaves no partial set of outputs.
void writeOutputs(const ArgumentParser& parser, const Problem& problem, const Plan& plan, const PlanningTree& tree) {
    std::vector<std::pair<std::string, std::string>> files;
    if (const auto out = parser.value("--out")) files.emplace_back(*out, planToJson(plan));
    if (const auto svg = parser.value("--svg")) files.emplace_back(*svg, renderSvg(problem, &plan, &tree));
    if (const auto html = parser.value("--html")) files.emplace_back(*html, renderHtml(problem, &plan, &tree));
    if (const auto treeFile = parser.value("--tree")) files.emplace_back(*treeFile, treeToJson(tree, problem.name));
    for (const auto& [path, contents] : files) writeFileAtomically(path, contents);
    if (!parser.value("--out")) printToStandardOutput(planToJson(plan));
}

int runPlan(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--seed", "--time-limit", "--max-nodes", "--max-iterations", "--simplify-time",
                           "--objective", "--planner", "--out", "--svg", "--html", "--tree", "--threads"},
                          {"--quiet", "--optimize"}, {"--set"});
    parser.parse(arguments, 1, 1);
    const std::string problemPath = parser.positional()[0];

    // Seed OMPL before any random number generator exists.
    if (const auto seed = parser.value("--seed")) ompl::RNG::setSeed(parseSeed(*seed, "--seed"));
    const bool quiet = parser.flag("--quiet");
    ompl::msg::setLogLevel(quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN);
    const PlanLimits limits = parseLimits(parser);
    const PlanObjective objective = parseObjective(parser);
    checkOutputFiles(outputFiles(parser), {{"the problem file", problemPath}});

    Problem problem = loadProblem(problemPath);
    const std::string plannerName = parser.value("--planner").value_or("ContactModeRRT");
    checkPlannerOption(plannerName);
    const std::vector<ParameterSetting> commandLine = commandLineSettings(parser.values("--set"));
    ManipulationSetup setup(problem, commandLine, plannerName);
    std::vector<ParameterSetting> settings = ManipulationSetup::problemSettings(problem);
    settings.insert(settings.end(), commandLine.begin(), commandLine.end());
    checkSettingValues(setup.getPlanner()->params(), settings);
    setup.setup();

    const auto* modePlanner = dynamic_cast<const ContactModeRRT*>(setup.getPlanner().get());
    const ompl::base::PlannerTerminationCondition ptc = terminationCondition(limits, modePlanner);
    if (limits.threads > 1 && modePlanner == nullptr) {
        throw UsageError("--threads: only ContactModeRRT and ContactModeTree plan on several threads");
    }
    if (parser.flag("--optimize") && limits.timeLimit >= kUnlimitedTimeSeconds) {
        throw UsageError("--optimize: needs a time limit (--time-limit S below 1e9): the anytime loop runs until it");
    }
    if (limits.threads > 1 && parser.flag("--optimize")) {
        throw UsageError("--threads: not with --optimize (the anytime loop plans one run after another)");
    }
    ompl::base::PlannerStatus status;
    std::optional<ManipulationSetup::AnytimeResult> anytime;
    const auto started = std::chrono::steady_clock::now();
    {
        ProgressReporter progress(problem.name, modePlanner,
                                  dynamic_cast<const ManipulationGoal*>(setup.getGoal().get()), limits.timeLimit,
                                  !quiet);
        // With an iteration or node limit, the parallel run is deterministic; without, the fastest.
        const auto rule = limits.maxIterations || limits.maxNodes ? PlannerRace::Rule::kFewestIterations
                                                                  : PlannerRace::Rule::kFirstInTime;
        if (parser.flag("--optimize")) {
            anytime = setup.solveAnytime(ptc, {limits.simplifyTime, objective, 0});
            status = anytime->status;
        } else if (limits.threads > 1) {
            status = setup.solveInParallel(
                limits.threads,
                [&limits](const ContactModeRRT& planner) { return terminationCondition(limits, &planner); }, rule);
        } else {
            status = setup.solve(ptc);
        }
    }
    const double planningSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (status == ompl::base::PlannerStatus::CRASH) {
        std::cerr << "cmgp: internal error: the planner failed (see the message above)\n";
        return kInternalError;
    }
    if (status == ompl::base::PlannerStatus::INVALID_START) {
        throw UsageError(problemPath + ": fingers.initial: the start state is invalid (a finger disk collides with "
                                       "the environment or leaves its workspace)");
    }

    ompl::control::PlannerData data(setup.getSpaceInformation());
    setup.getPlannerData(data);
    PlanPlannerInfo info =
        plannerInfo(setup, *setup.getPlanner(), anytime ? planningSeconds : setup.getLastPlanComputationTime());
    if (anytime) {
        info.simplification = anytime->simplification;
    } else if (limits.simplifyTime > 0.0) {
        // A run limited by iterations or nodes is deterministic: no clock may cut its simplification.
        const bool deterministic = limits.maxIterations || limits.maxNodes;
        info.simplification =
            setup.simplifySolution(deterministic ? kUnlimitedTimeSeconds : limits.simplifyTime, objective);
    }
    const bool havePath = setup.haveSolutionPath();
    const Plan plan = checkedPlan(
        problem, buildPlan(*setup.manipulationSpace(), havePath ? &setup.getSolutionPath() : nullptr, info));
    writeOutputs(parser, problem, plan, planningTree(data));

    if (!quiet) printSummary(plan, problem);
    return plan.solved && plan.verdict->valid() ? kSuccess : kNegativeAnswer;
}

// Width of the key column in the --set list of the help.
constexpr int kSetKeyColumn = 28;

// The --set keys with the values they accept, from the tables the setters and physicsFrom() check.
std::string setKeysHelp() {
    std::ostringstream out;
    out << "--set keys of ContactModeRRT and ContactModeTree (OMPL's planners declare their own):\n";
    for (const ContactModeRRT::ParameterRange& parameter : ContactModeRRT::parameterRanges()) {
        out << "  " << std::left << std::setw(kSetKeyColumn) << parameter.name << parameter.range.text() << "\n";
    }
    out << "physics keys, for every planner:\n";
    for (const auto& [name, range] : ManipulationSetup::physicsParameterRanges()) {
        out << "  " << std::left << std::setw(kSetKeyColumn) << name << range.text() << "\n";
    }
    return out.str();
}

const CommandRegistration registration({
    "plan",
    "plans a problem and writes the plan, checked, with its verdict",
    "PROBLEM.yaml [--seed N] [--time-limit S] [--max-nodes N] [--max-iterations N] [--simplify-time S]\n"
    "          [--objective NAME] [--optimize] [--threads N] [--planner NAME]\n"
    "          [--set KEY=VALUE]... [--out PLAN.json] [--svg FILE.svg] [--html FILE.html] [--tree TREE.json]\n"
    "          [--quiet]",
    "Plans the problem and writes the plan (cmgp-plan/1 JSON) to --out, or to standard output.\n"
    "  --seed N            seed of OMPL's random number generator, in [1, 2^64 - 1] (default: random,\n"
    "                      reported in the plan)\n"
    "  --time-limit S      wall-clock limit in seconds (default 30; 1e9 or more: until solved or\n"
    "                      another limit)\n"
    "  --max-nodes N       stop when the tree has N nodes (ContactModeRRT, ContactModeTree)\n"
    "  --max-iterations N  stop after N iterations (deterministic with --seed)\n"
    "  --simplify-time S   budget of the path simplifier in seconds (default 1; 0: the planner's own\n"
    "                      path); it shortcuts with the planner's extension step and stops earlier when\n"
    "                      no shortcut helps; with --max-iterations or --max-nodes it runs to its end\n"
    "                      (at most 8 passes per phase and 1000 integration steps per plan step), so\n"
    "                      the plan stays deterministic\n"
    "  --objective NAME    the plan cost the simplifier lowers: weighted (default: length / l +\n"
    "                      relocations + mode switches), length, relocations or mode-switches\n"
    "  --optimize          anytime: plan, simplify, plan again from scratch until the time limit and\n"
    "                      keep the plan of lowest cost (--max-nodes and --max-iterations limit each run)\n"
    "  --threads N         N independent planners, one thread each, in [1, 64] (default 1); with\n"
    "                      --max-iterations or --max-nodes the plan of the one that solved in the fewest\n"
    "                      iterations (deterministic with --seed and the same N), otherwise of the first\n"
    "                      to solve (ContactModeRRT, ContactModeTree)\n"
    "  --planner NAME      ContactModeRRT (default), ContactModeTree, OMPL's control RRT, KPIECE1, SST,\n"
    "                      EST, PDST (random contact modes, no mode guidance), or ModeGuidedRRT (OMPL's\n"
    "                      control RRT steering by contact modes)\n"
    "  --set KEY=VALUE     overrides a planner or physics parameter (after the problem's planner: block)\n"
    "  --svg, --html       also write the SVG figure / the animated HTML viewer of the plan\n"
    "  --tree TREE.json    also write the planning tree (cmgp-tree/1), for `cmgp render --tree`\n"
    "  --quiet             no progress or summary lines on standard error\n"
    "Every plan is checked with the rules of `cmgp check` and written with its verdict: \"valid\" and\n"
    "\"violations\" (one {\"step\", \"rule\", \"what\"} per broken rule); the summary line names the first.\n"
    "Exit status: 0 solved and valid, 1 bad input, 2 not solved within the limits (the best partial\n"
    "plan is still written, with \"solved\": false) or a plan that fails the check, 3 internal error.\n" +
        setKeysHelp(),
    runPlan,
});

}  // namespace

}  // namespace cmgp::cli
