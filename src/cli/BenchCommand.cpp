// `cmgp bench [PROBLEM.yaml...] [options]`: runs ompl::tools::Benchmark over problems and planners
// and writes OMPL benchmark logs (one experiment per problem) that Debian's
// ompl_benchmark_statistics turns into an SQLite database.

#include <ompl/config.h>
#include <ompl/control/PathControl.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "Command.h"
#include "PlannerSettings.h"
#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/GeometricBaseline.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PathStatistics.h"
#include "cmgp/planners/PlanBuilder.h"

namespace cmgp::cli {

namespace {

constexpr unsigned long kDefaultRuns = 10;
constexpr double kDefaultTimeLimit = 30.0;         // [s] per run
// Benchmark stops a run when the process RSS exceeds its value at the benchmark's start plus this
// (whole process, ompl#1091): generous, so only a runaway planner is cut off.
constexpr double kMemoryLimitMegabytes = 16384.0;  // [MB]
constexpr double kProgressPeriod = 0.1;            // [s] between samples of the progress properties
// Shard K of N runs with seed S + (K - 1) * kShardSeedStride (mod 2^64, 0 read as 1), so shards draw
// different numbers.
constexpr std::uint64_t kShardSeedStride = 7919;
// At most this many runs per planner and problem: the run matrix is held in memory.
constexpr std::uint64_t kMaxRuns = 1000000;
// At most this many shards.
constexpr std::uint64_t kMaxShards = 1000000;
const char* const kDefaultPlanners = "ContactModeRRT,RRT,KPIECE1,SST";
const char* const kDefaultProblemDirectory = "examples/problems";
const char* const kDefaultLog = "cmgp-bench.log";

/// Which slice of the (problem, planner, run) matrix this process runs: cells i with i mod count == index.
struct Shard {
    std::uint64_t index{0};  ///< 0-based (K - 1)
    std::uint64_t count{1};  ///< N
};

Shard parseShard(const std::string& text) {
    const auto slash = text.find('/');
    const std::string usage = "--shard: expected K/N with 1 <= K <= N, got \"" + text + "\"";
    if (slash == std::string::npos) throw UsageError(usage);
    std::uint64_t k = 0;
    std::uint64_t n = 0;
    try {
        k = parseInteger(text.substr(0, slash), "--shard", 1, kMaxShards);
        n = parseInteger(text.substr(slash + 1), "--shard", 1, kMaxShards);
    } catch (const UsageError&) {
        throw UsageError(usage);
    }
    if (k < 1 || n < 1 || k > n) throw UsageError(usage);
    return Shard{k - 1, n};
}

/// Stock geometric::RRT with the physics validity checker and motion validator (a geometric setup).
const char* const kGeometricRRT = "GeometricRRT";

/// The planners `--planners` accepts: ManipulationSetup's and GeometricRRT.
std::vector<std::string> benchPlannerNames() {
    std::vector<std::string> names = ManipulationSetup::plannerNames();
    names.emplace_back(kGeometricRRT);
    return names;
}

bool isGeometric(const std::string& name) { return name == kGeometricRRT; }

std::vector<std::string> parsePlanners(const std::string& text) {
    const std::vector<std::string> known = benchPlannerNames();
    std::vector<std::string> planners;
    std::stringstream stream(text);
    std::string name;
    while (std::getline(stream, name, ',')) {
        if (name.empty()) throw UsageError("--planners: empty planner name in \"" + text + "\"");
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            throw UsageError("--planners: unknown planner \"" + name + "\" (known: " + list + ")");
        }
        if (std::find(planners.begin(), planners.end(), name) != planners.end()) {
            throw UsageError("--planners: \"" + name + "\" given twice");
        }
        planners.push_back(name);
    }
    if (planners.empty() || text.back() == ',') throw UsageError("--planners: expected A,B,..., got \"" + text + "\"");
    return planners;
}

/// The problem files: the positional arguments, or every *.yaml in examples/problems of the current directory.
std::vector<std::string> problemFiles(const std::vector<std::string>& positional) {
    if (!positional.empty()) return positional;
    namespace fs = std::filesystem;
    std::error_code error;
    if (!fs::is_directory(kDefaultProblemDirectory, error)) {
        throw UsageError(std::string("no PROBLEM.yaml given and no ") + kDefaultProblemDirectory +
                         "/ in the current directory");
    }
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(kDefaultProblemDirectory)) {
        if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw UsageError(std::string("no PROBLEM.yaml given and none in ") + kDefaultProblemDirectory);
    return files;
}

/// The log of one problem: `base` itself for a single problem, else "<base without .log>.<problem>.log";
/// geometric planners' runs go to the same name with ".geometric" before ".log".
std::string logPathFor(const std::string& base, const std::string& problemName, bool severalProblems,
                       bool geometric) {
    if (!severalProblems && !geometric) return base;
    const std::string suffix = ".log";
    std::string stem = base;
    if (stem.size() >= suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
        stem.resize(stem.size() - suffix.size());
    }
    if (severalProblems) stem += "." + problemName;
    if (geometric) stem += ".geometric";
    return stem + suffix;
}

/// Applies the problem's `planner:` settings that `planner` declares (stock planners lack cmgp's keys).
void applyProblemSettings(const Problem& problem, ompl::base::Planner& planner) {
    const std::vector<ParameterSetting> settings = ManipulationSetup::problemSettings(problem);
    checkSettingValues(planner.params(), settings);
    for (const ParameterSetting& setting : settings) {
        if (!planner.params().hasParam(setting.key)) continue;
        CMGP_THROW_UNLESS(planner.params().setParam(setting.key, setting.value),
                          setting.origin << ": \"" << setting.value << "\" is not a valid value");
    }
}

std::string booleanValue(bool value) { return value ? "1" : "0"; }

/// The log with omplVersion() on its "OMPL version" line where Benchmark wrote OMPL_VERSION,
/// which Debian's OMPL leaves empty (ompl_benchmark_statistics reads it into experiments.version).
std::string withOmplVersion(std::string log) {
    const std::string emptyVersionLine = "OMPL version \n";
    if (log.compare(0, emptyVersionLine.size(), emptyVersionLine) == 0) {
        log.replace(0, emptyVersionLine.size(), "OMPL version " + omplVersion() + "\n");
    }
    return log;
}

/**
 * A Benchmark that runs one planner per benchmark() call (each with its own memory baseline and its
 * own number of runs, as a shard needs) and merges the calls into one experiment, one log.
 */
class MergingBenchmark : public ompl::tools::Benchmark {
public:
    MergingBenchmark(ompl::control::SimpleSetup& setup, const std::string& name) : Benchmark(setup, name) {}
    MergingBenchmark(ompl::geometric::SimpleSetup& setup, const std::string& name) : Benchmark(setup, name) {}

    /// Runs `planner` once per entry of `runIndices` and appends the results to the experiment.
    void runPlanner(const ompl::base::PlannerPtr& planner, const std::vector<std::uint64_t>& runIndices,
                    const Request& request) {
        clearPlanners();
        addPlanner(planner);
        Request r = request;
        r.runCount = static_cast<unsigned int>(runIndices.size());
        benchmark(r);
        planner->clear();  // free the last run's tree before the next planner
        allPlanners_.push_back(planner);
        if (merged_.planners.empty()) {
            merged_ = exp_;
        } else {
            merged_.planners.insert(merged_.planners.end(), exp_.planners.begin(), exp_.planners.end());
            merged_.totalDuration += exp_.totalDuration;
            merged_.runCount = std::max(merged_.runCount, exp_.runCount);
        }
    }

    /// The last call's results.
    const PlannerExperiment& lastPlanner() const { return exp_.planners.back(); }

    /// The merged experiment as an OMPL benchmark log.
    std::string log() {
        std::ostringstream setupInfo;
        if (csetup_ != nullptr) {
            csetup_->print(setupInfo);
        } else {
            gsetup_->print(setupInfo);
        }
        setupInfo << "\nProperties of benchmarked planners:\n";
        for (const ompl::base::PlannerPtr& planner : allPlanners_) planner->printProperties(setupInfo);
        merged_.setupInfo = setupInfo.str();
        merged_.parameters = exp_.parameters;
        exp_ = merged_;
        std::ostringstream out;
        saveResultsToStream(out);
        return withOmplVersion(out.str());
    }

private:
    CompleteExperiment merged_;
    std::vector<ompl::base::PlannerPtr> allPlanners_;
};

/// The plan columns of a run: does the plan of its path pass `cmgp check`?
void recordPlan(const Problem& problem, const ompl::base::Planner& planner, std::uint64_t runIndex,
                const std::function<Plan()>& makePlan, ompl::tools::Benchmark::RunProperties& run) {
    try {
        const Plan plan = makePlan();
        const PlanCheckReport report = checkPlan(problem, plan);
        run["plan valid BOOLEAN"] = booleanValue(report.valid());
        run["plan violations INTEGER"] = std::to_string(report.violations.size());
        run["plan steps INTEGER"] = std::to_string(plan.steps.size());
        run["plan reaches goal BOOLEAN"] = booleanValue(plan.solved);
        std::set<std::string> rules;
        for (const PlanViolation& violation : report.violations) rules.insert(violation.rule);
        std::string broken;
        for (const std::string& rule : rules) broken += (broken.empty() ? "" : ",") + rule;
        run["plan broken rules VARCHAR"] = broken;
    } catch (const std::exception& error) {
        // A path the plan builder cannot replay is not a valid plan; the run itself stays recorded.
        std::cerr << "cmgp: warning: " << problem.name << ": " << planner.getName() << " run " << runIndex
                  << ": cannot build the plan: " << error.what() << "\n";
        run["plan valid BOOLEAN"] = booleanValue(false);
    }
}

PlanPlannerInfo plannerInfo(const ompl::base::Planner& planner) {
    PlanPlannerInfo info;
    info.name = planner.getName();
    info.seed = ompl::RNG::getSeed();
    return info;
}

/// What the post-run event adds to a control run: our counters, the path statistics and the plan check.
void recordControlRun(const ManipulationSetup& setup, const ompl::base::Planner& planner, std::uint64_t runIndex,
                      ompl::tools::Benchmark::RunProperties& run) {
    run["run index INTEGER"] = std::to_string(runIndex);
    if (const auto* modePlanner = dynamic_cast<const ContactModeRRT*>(&planner)) {
        const ContactModePlannerStatistics statistics = modePlanner->statistics();
        run["iterations INTEGER"] = std::to_string(modePlanner->iterations());
        run["tree nodes INTEGER"] = std::to_string(modePlanner->treeNodes());
        run["relocations INTEGER"] = std::to_string(statistics.relocations);
        run["mode enumerations INTEGER"] = std::to_string(statistics.modeEnumerations);
        run["integrations INTEGER"] = std::to_string(statistics.integrations);
        run["integration steps INTEGER"] = std::to_string(statistics.integrationSteps);
        run["enumeration time REAL"] = std::to_string(statistics.enumerationSeconds);
        run["integration time REAL"] = std::to_string(statistics.integrationSeconds);
        run["relocation time REAL"] = std::to_string(statistics.relocationSeconds);
    } else if (const auto states = run.find("graph states INTEGER"); states != run.end()) {
        run["tree nodes INTEGER"] = states->second;
    }
    if (!setup.haveSolutionPath()) return;
    const auto* path =
        static_cast<const ompl::control::PathControl*>(setup.getProblemDefinition()->getSolutionPath().get());
    const PathStatistics statistics = pathStatistics(*path);
    run["path nodes INTEGER"] = std::to_string(statistics.nodes);
    run["path contact modes INTEGER"] = std::to_string(statistics.contactModes);
    recordPlan(setup.model().problem(), planner, runIndex,
               [&] { return buildPlan(*setup.manipulationSpace(), path, plannerInfo(planner)); }, run);
}

/// The same for a geometric run (no contact modes: a geometric path has none).
void recordGeometricRun(const ompl::geometric::SimpleSetup& geometricSetup, const ManipulationSetup& setup,
                        const ompl::base::Planner& planner, std::uint64_t runIndex,
                        ompl::tools::Benchmark::RunProperties& run) {
    run["run index INTEGER"] = std::to_string(runIndex);
    if (const auto states = run.find("graph states INTEGER"); states != run.end()) {
        run["tree nodes INTEGER"] = states->second;
    }
    if (!geometricSetup.haveSolutionPath()) return;
    // getStates() is non-const in OMPL 1.5; the path is only read here.
    auto* path = static_cast<ompl::geometric::PathGeometric*>(
        geometricSetup.getProblemDefinition()->getSolutionPath().get());
    run["path nodes INTEGER"] = std::to_string(path->getStateCount());
    const std::vector<const ompl::base::State*> states(path->getStates().begin(), path->getStates().end());
    const auto& space = static_cast<const ManipulationStateSpace&>(*geometricSetup.getStateSpace());
    recordPlan(setup.model().problem(), planner, runIndex,
               [&] { return geometricPlan(space, states, plannerInfo(planner)); }, run);
}

/// "8/10 solved, median 1.23 s" for a planner's runs.
std::string summary(const ompl::tools::Benchmark::PlannerExperiment& experiment) {
    std::size_t solved = 0;
    std::vector<double> times;
    for (const auto& run : experiment.runs) {
        const auto s = run.find("solved BOOLEAN");
        if (s != run.end() && s->second == "1") ++solved;
        const auto t = run.find("time REAL");
        if (t != run.end()) times.push_back(std::stod(t->second));
    }
    std::ostringstream out;
    out << solved << "/" << experiment.runs.size() << " solved";
    if (!times.empty()) {
        std::sort(times.begin(), times.end());
        const std::size_t n = times.size();
        const double median = n % 2 == 1 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
        out << ", median time " << std::fixed << std::setprecision(2) << median << " s";
    }
    return out.str();
}

std::string worldName(WorldType type) { return type == WorldType::kPlanar ? "planar" : "vertical"; }

/// The experiment parameters of a problem's logs (names are SQL identifiers once spaces are dropped).
void addExperimentParameters(ompl::tools::Benchmark& benchmark, const Problem& problem, const Shard& shard) {
    benchmark.addExperimentParameter("problem", "VARCHAR", problem.name);
    benchmark.addExperimentParameter("world", "VARCHAR", worldName(problem.worldType));
    benchmark.addExperimentParameter("fingers", "INTEGER", std::to_string(problem.fingerCount));
    benchmark.addExperimentParameter("obstacles", "INTEGER", std::to_string(problem.environment.size()));
    benchmark.addExperimentParameter("object_vertices", "INTEGER",
                                     std::to_string(problem.objectOutline.vertices().size()));
    benchmark.addExperimentParameter("ompl_version", "VARCHAR", omplVersion());
    benchmark.addExperimentParameter("ompl_version_value", "INTEGER", std::to_string(OMPL_VERSION_VALUE));
    benchmark.addExperimentParameter("shard", "INTEGER", std::to_string(shard.index + 1));
    benchmark.addExperimentParameter("shards", "INTEGER", std::to_string(shard.count));
}

/// The runs of one problem, control and geometric planners in separate benchmarks (and logs).
class ProblemBenchmark {
public:
    ProblemBenchmark(ManipulationSetup& setup, const Shard& shard) : setup_(setup), shard_(shard) {}

    /// Runs `plannerName` for `runIndices`; returns the summary line.
    std::string run(const std::string& plannerName, const std::vector<std::uint64_t>& runIndices,
                    const ompl::tools::Benchmark::Request& request) {
        const Problem& problem = setup_.model().problem();
        ompl::base::PlannerPtr planner;
        MergingBenchmark* benchmark = nullptr;
        if (isGeometric(plannerName)) {
            if (!geometric_) {
                geometricSetup_ = makeGeometricSetup(setup_);
                geometric_ = makeBenchmark(*geometricSetup_);
                geometric_->setPostRunEvent(
                    [this](const ompl::base::PlannerPtr& p, ompl::tools::Benchmark::RunProperties& run) {
                        recordGeometricRun(*geometricSetup_, setup_, *p, nextRunIndex(), run);
                    });
            }
            planner = std::make_shared<ompl::geometric::RRT>(geometricSetup_->getSpaceInformation());
            benchmark = geometric_.get();
        } else {
            if (!control_) {
                control_ = makeBenchmark(setup_);
                control_->setPostRunEvent(
                    [this](const ompl::base::PlannerPtr& p, ompl::tools::Benchmark::RunProperties& run) {
                        recordControlRun(setup_, *p, nextRunIndex(), run);
                    });
            }
            planner = setup_.allocatePlanner(plannerName);
            benchmark = control_.get();
        }
        applyProblemSettings(problem, *planner);
        pending_.assign(runIndices.begin(), runIndices.end());
        benchmark->runPlanner(planner, runIndices, request);
        return summary(benchmark->lastPlanner());
    }

    /// Writes the logs that have runs; returns their paths.
    std::vector<std::string> write(const std::string& logBase, bool severalProblems) {
        std::vector<std::string> paths;
        const std::string& name = setup_.model().problem().name;
        const std::array<std::pair<MergingBenchmark*, bool>, 2> logs{{{control_.get(), false}, {geometric_.get(), true}}};
        for (const auto& [benchmark, geometric] : logs) {
            if (benchmark == nullptr) continue;
            paths.push_back(logPathFor(logBase, name, severalProblems, geometric));
            writeFileAtomically(paths.back(), benchmark->log());
        }
        return paths;
    }

private:
    template <typename Setup>
    std::unique_ptr<MergingBenchmark> makeBenchmark(Setup& setup) {
        auto benchmark = std::make_unique<MergingBenchmark>(setup, setup_.model().problem().name);
        addExperimentParameters(*benchmark, setup_.model().problem(), shard_);
        return benchmark;
    }

    std::uint64_t nextRunIndex() {
        if (pending_.empty()) return 0;
        const std::uint64_t index = pending_.front();
        pending_.pop_front();
        return index;
    }

    ManipulationSetup& setup_;
    Shard shard_;
    std::unique_ptr<ompl::geometric::SimpleSetup> geometricSetup_;
    std::unique_ptr<MergingBenchmark> control_;
    std::unique_ptr<MergingBenchmark> geometric_;
    std::deque<std::uint64_t> pending_;
};

int runBench(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--runs", "--time-limit", "--planners", "--log", "--shard", "--seed"}, {"--quiet"});
    parser.parse(arguments, 0, std::numeric_limits<std::size_t>::max());

    const std::uint64_t runs =
        parser.value("--runs") ? parseInteger(*parser.value("--runs"), "--runs", 1, kMaxRuns) : kDefaultRuns;
    const auto timeText = parser.value("--time-limit");
    const double timeLimit = timeText ? parseTimeLimit(*timeText, "--time-limit") : kDefaultTimeLimit;
    const std::vector<std::string> planners = parsePlanners(parser.value("--planners").value_or(kDefaultPlanners));
    const Shard shard = parser.value("--shard") ? parseShard(*parser.value("--shard")) : Shard{};
    std::optional<std::uint64_t> seed;
    if (const auto text = parser.value("--seed")) seed = parseSeed(*text, "--seed");
    const bool quiet = parser.flag("--quiet");
    const std::string logBase = parser.value("--log").value_or(kDefaultLog);
    if (logBase.empty()) throw UsageError("--log: empty file name");
    const std::vector<std::string> files = problemFiles(parser.positional());

    // Seed OMPL before any random number generator exists; each shard gets its own seed.
    if (seed) {
        std::uint64_t shardSeed = *seed + shard.index * kShardSeedStride;
        if (shardSeed == 0) shardSeed = kMinSeed;
        ompl::RNG::setSeed(shardSeed);
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    // Load and validate everything before the first run.
    std::vector<std::unique_ptr<ManipulationSetup>> setups;
    std::map<std::string, std::string> fileOfName;
    for (const std::string& file : files) {
        Problem problem = loadProblem(file);
        if (const auto it = fileOfName.find(problem.name); it != fileOfName.end()) {
            throw UsageError(file + ": name: \"" + problem.name + "\" is also the name of " + it->second +
                             " (the logs are named after the problems)");
        }
        fileOfName[problem.name] = file;
        setups.push_back(std::make_unique<ManipulationSetup>(std::move(problem)));
    }
    const bool severalProblems = setups.size() > 1;
    std::vector<OutputFile> logs;
    for (const auto& setup : setups) {
        for (const bool geometric : {false, true}) {
            logs.push_back({"--log", logPathFor(logBase, setup->model().problem().name, severalProblems, geometric)});
        }
    }
    std::vector<InputFile> inputs;
    for (const std::string& file : files) inputs.push_back({"an input file", file});
    checkOutputFiles(logs, inputs);

    ompl::tools::Benchmark::Request request(timeLimit, kMemoryLimitMegabytes, 1, kProgressPeriod,
                                            /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                            /*simplify=*/false);
    const std::uint64_t plannerCount = planners.size();
    std::size_t written = 0;
    for (std::size_t p = 0; p < setups.size(); ++p) {
        ProblemBenchmark benchmark(*setups[p], shard);
        for (std::uint64_t q = 0; q < plannerCount; ++q) {
            std::vector<std::uint64_t> runIndices;
            for (std::uint64_t r = 0; r < runs; ++r) {
                if (((p * plannerCount + q) * runs + r) % shard.count == shard.index) runIndices.push_back(r);
            }
            if (runIndices.empty()) continue;
            const std::string line = benchmark.run(planners[q], runIndices, request);
            if (!quiet) {
                std::cerr << "cmgp: bench " << setups[p]->model().problem().name << " " << planners[q] << ": "
                          << line << std::endl;
            }
        }
        for (const std::string& path : benchmark.write(logBase, severalProblems)) {
            ++written;
            if (!quiet) std::cerr << "cmgp: wrote " << path << "\n";
        }
    }
    if (written == 0 && !quiet) {
        std::cerr << "cmgp: bench: shard " << shard.index + 1 << "/" << shard.count << " has no runs; no log written\n";
    }
    return kSuccess;
}

const CommandRegistration registration({
    "bench",
    "benchmarks planners on problems with OMPL's Benchmark and writes OMPL benchmark logs",
    "[PROBLEM.yaml...] [--runs N] [--time-limit S] [--planners A,B,...] [--log FILE.log]\n"
    "          [--shard K/N] [--seed N] [--quiet]",
    "Benchmarks planners on problems with OMPL's Benchmark and writes OMPL benchmark logs; turn them\n"
    "into an SQLite database with `ompl_benchmark_statistics FILE.log ... -d bench.db`.\n"
    "  PROBLEM.yaml...     problem files (default: every *.yaml in examples/problems/ of the current\n"
    "                      directory); one experiment per problem, named after the problem\n"
    "  --runs N            runs per planner and problem, in [1, 1000000] (default 10)\n"
    "  --time-limit S      wall-clock limit of one run in seconds (default 30)\n"
    "  --planners A,B,...  planners to compare (default ContactModeRRT,RRT,KPIECE1,SST); known: ContactModeRRT,\n"
    "                      ContactModeTree, OMPL's control RRT, KPIECE1, SST, EST, PDST (random contact\n"
    "                      modes, no mode guidance), ModeGuidedRRT (OMPL's control RRT steering by contact\n"
    "                      modes), GeometricRRT (OMPL's geometric RRT with physics validity checks)\n"
    "  --log FILE.log      the log (default cmgp-bench.log); with several problems one log per problem,\n"
    "                      FILE.<problem>.log (a trailing .log of FILE is dropped first); GeometricRRT's\n"
    "                      runs go to FILE[.<problem>].geometric.log (same experiment name)\n"
    "  --shard K/N         run only the K-th of N disjoint slices of the (problem, planner, run) matrix:\n"
    "                      cell ((problem * planners + planner) * runs + run) belongs to shard\n"
    "                      (cell mod N) + 1; merge the shards' logs with ompl_benchmark_statistics\n"
    "  --seed N            seed of OMPL's random number generator, in [1, 2^64 - 1]; shard K uses\n"
    "                      N + (K - 1) * 7919 (mod 2^64) so shards differ (default: random, logged)\n"
    "  --quiet             no per-planner summary lines on standard error\n"
    "Each run records OMPL's columns plus: run index, tree nodes, path nodes, path contact modes,\n"
    "plan valid (the plan passes `cmgp check`), plan violations, plan broken rules (the check's rule ids),\n"
    "plan steps, plan reaches goal, and\n"
    "for ContactModeRRT/ContactModeTree iterations, relocations, mode enumerations, integrations,\n"
    "integration steps, enumeration/integration/relocation time.\n"
    "Exit status: 0 the logs were written, 1 bad input, 3 internal error.\n",
    runBench,
});

}  // namespace

}  // namespace cmgp::cli
