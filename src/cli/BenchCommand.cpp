// `cmgp bench [PROBLEM.yaml...] [options]`: runs ompl::tools::Benchmark over problems and planner
// configurations and writes OMPL benchmark logs (one experiment per problem) that Debian's
// ompl_benchmark_statistics turns into an SQLite database. Every run is one Benchmark run in a
// worker process of its own, seeded with the run's own seed, so that `--jobs N` runs N at once
// and writes the log the serial benchmark writes.

#include <ompl/config.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "BenchConfiguration.h"
#include "BenchOptions.h"
#include "BenchProgress.h"
#include "BenchWorkers.h"
#include "Command.h"
#include "PlannerSettings.h"
#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanColumns.h"

namespace cmgp::cli {

namespace {

// Benchmark stops a run when the process RSS exceeds its value at the run's start plus this
// (whole process, ompl#1091): generous, so only a runaway planner is cut off.
constexpr double kMemoryLimitMegabytes = 16384.0;  // [MB]
constexpr double kProgressPeriod = 0.1;            // [s] between samples of the progress properties
// At most this many shards.
constexpr std::uint64_t kMaxShards = 1000000;
// Run seeds stay below 2^63, so that SQLite's signed INTEGER column holds them exactly.
constexpr std::uint64_t kRunSeedMask = std::numeric_limits<std::uint64_t>::max() >> 1;
// SplitMix64's constants (Steele, Lea, Flood 2014): one well-mixed seed per matrix cell.
constexpr std::uint64_t kSplitMixIncrement = 0x9e3779b97f4a7c15ULL;
constexpr std::uint64_t kSplitMixMultiplier1 = 0xbf58476d1ce4e5b9ULL;
constexpr std::uint64_t kSplitMixMultiplier2 = 0x94d049bb133111ebULL;
constexpr int kSplitMixShift1 = 30;
constexpr int kSplitMixShift2 = 27;
constexpr int kSplitMixShift3 = 31;
const char* const kDefaultPlanners = "ContactModeRRT,RRT,KPIECE1,SST";
const char* const kDefaultProblemDirectory = "examples/problems";

/// The seed of the run in matrix cell `cell`: SplitMix64 of the base seed advanced `cell` times,
/// in [1, 2^63 - 1]. A cell's seed does not depend on the shard or the job that runs it.
std::uint64_t runSeed(std::uint64_t baseSeed, std::uint64_t cell) {
    std::uint64_t z = baseSeed + (cell + 1) * kSplitMixIncrement;
    z = (z ^ (z >> kSplitMixShift1)) * kSplitMixMultiplier1;
    z = (z ^ (z >> kSplitMixShift2)) * kSplitMixMultiplier2;
    z = (z ^ (z >> kSplitMixShift3)) & kRunSeedMask;
    return z == 0 ? kMinSeed : z;
}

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
    if (k > n) throw UsageError(usage);
    return Shard{k - 1, n};
}

/// The problem files: the positional arguments; else every *.yaml in examples/problems/ of the
/// current directory; else those installed beside the executable (<prefix>/share/cmgp/problems).
std::vector<std::string> problemFiles(const std::vector<std::string>& given) {
    if (!given.empty()) return given;
    namespace fs = std::filesystem;
    std::error_code error;
    fs::path directory = kDefaultProblemDirectory;
    if (!fs::is_directory(directory, error)) {
        const fs::path installed = fs::read_symlink("/proc/self/exe", error).parent_path() / CMGP_PROBLEMS_FROM_BINDIR;
        if (error || !fs::is_directory(installed, error)) {
            throw UsageError(std::string("no PROBLEM.yaml given, no ") + kDefaultProblemDirectory +
                             "/ in the current directory and no installed problems in " + installed.string());
        }
        directory = installed.lexically_normal();
    }
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(directory)) {
        if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw UsageError("no PROBLEM.yaml given and none in " + directory.string());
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

/// The log with omplVersion() on its "OMPL version" line where Benchmark wrote OMPL_VERSION,
/// which Debian's OMPL leaves empty (ompl_benchmark_statistics reads it into experiments.version).
std::string withOmplVersion(std::string log) {
    const std::string emptyVersionLine = "OMPL version \n";
    if (log.compare(0, emptyVersionLine.size(), emptyVersionLine) == 0) {
        log.replace(0, emptyVersionLine.size(), "OMPL version " + omplVersion() + "\n");
    }
    return log;
}

/// Writes a merged experiment in Benchmark's own log format (saveResultsToStream()).
class LogWriter : public ompl::tools::Benchmark {
public:
    explicit LogWriter(ompl::control::SimpleSetup& setup) : Benchmark(setup) {}

    std::string log(ompl::tools::Benchmark::CompleteExperiment experiment) {
        exp_ = std::move(experiment);
        std::ostringstream out;
        saveResultsToStream(out);
        return withOmplVersion(out.str());
    }
};

/// What the post-run event adds to a run: its index and seed, our counters and the plan columns;
/// returns why no plan could be built, or empty.
std::string recordRun(ConfiguredRun& configured, const ompl::base::Planner& planner, std::uint64_t runIndex,
                      std::uint64_t seed, double simplifyTime, ompl::tools::Benchmark::RunProperties& run) {
    run["run index INTEGER"] = std::to_string(runIndex);
    run["run seed INTEGER"] = std::to_string(seed);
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
    if (configured.geometric()) return recordPlanColumns(*configured.geometricSetup(), planner, run);
    const std::string warning = recordPlanColumns(configured.setup(), planner, run);
    if (simplifyTime > 0.0) recordSimplificationColumns(configured.setup(), simplifyTime, PlanObjective{}, run);
    return warning;
}

/// One cell of the run matrix this process runs.
struct Cell {
    std::size_t problem;
    std::size_t configuration;
    std::uint64_t run;
    std::uint64_t seed;
};

/// Runs one cell with a Benchmark of one run (in a worker process: OMPL is seeded with the cell's seed).
RunRecord runCell(const Problem& problem, const PlannerConfiguration& configuration, const BenchSettings& settings,
                  const Cell& cell, double timeLimit) {
    // OMPL objects of this process drew their seeds already; the error it logs for that is moot,
    // since everything of the run is built after.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(cell.seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ConfiguredRun configured(problem, configuration, settings);
    std::unique_ptr<ompl::tools::Benchmark> benchmark;
    if (configured.geometric()) {
        benchmark = std::make_unique<ompl::tools::Benchmark>(*configured.geometricSetup(), problem.name);
    } else {
        benchmark = std::make_unique<ompl::tools::Benchmark>(configured.setup(), problem.name);
    }
    RunRecord record;
    benchmark->setPostRunEvent([&](const ompl::base::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& run) {
        // Iteration-limited runs are the same on any machine: no clock may cut their simplification.
        const double simplifyTime =
            settings.maxIterations && settings.simplifyTime > 0.0 ? kUnlimitedTimeSeconds : settings.simplifyTime;
        record.warning = recordRun(configured, *planner, cell.run, cell.seed, simplifyTime, run);
    });
    benchmark->addPlanner(configured.planner());
    const ompl::tools::Benchmark::Request request(timeLimit, kMemoryLimitMegabytes, 1, kProgressPeriod,
                                                  /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                                  /*simplify=*/false);
    benchmark->benchmark(request);
    const ompl::tools::Benchmark::CompleteExperiment& experiment = benchmark->getRecordedExperimentData();
    CMGP_THROW_UNLESS(experiment.planners.size() == 1 && experiment.planners[0].runs.size() == 1,
                      "the Benchmark recorded no run");
    const ompl::tools::Benchmark::PlannerExperiment& planner = experiment.planners[0];
    record.properties = planner.runs[0];
    if (!planner.runsProgressData.empty()) record.progress = planner.runsProgressData[0];
    record.progressNames = planner.progressPropertyNames;
    record.common = planner.common;
    record.setupInfo = experiment.setupInfo;
    record.seconds = experiment.totalDuration;
    return record;
}

/// The record of a run whose worker failed: OMPL's CRASH status, unsolved.
RunRecord crashRecord(const Cell& cell) {
    RunRecord record;
    record.properties["run index INTEGER"] = std::to_string(cell.run);
    record.properties["run seed INTEGER"] = std::to_string(cell.seed);
    record.properties["status ENUM"] = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
    record.properties["solved BOOLEAN"] = "0";
    return record;
}

bool isTrue(const RunRecord& record, const std::string& column) {
    const auto value = record.properties.find(column);
    return value != record.properties.end() && value->second == "1";
}

bool solved(const RunRecord& record) { return isTrue(record, "solved BOOLEAN"); }
bool solvedAndValid(const RunRecord& record) { return solved(record) && isTrue(record, "plan valid BOOLEAN"); }

/// "3/3 solved, 2 valid, median time 1.23 s" for a configuration's runs.
std::string summary(const std::vector<RunRecord>& runs) {
    std::size_t solvedRuns = 0;
    std::size_t validRuns = 0;
    std::vector<double> times;
    for (const RunRecord& run : runs) {
        solvedRuns += solved(run) ? 1 : 0;
        validRuns += solvedAndValid(run) ? 1 : 0;
        const auto t = run.properties.find("time REAL");
        if (t != run.properties.end()) times.push_back(std::stod(t->second));
    }
    std::ostringstream out;
    out << solvedRuns << "/" << runs.size() << " solved, " << validRuns << " valid";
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
std::map<std::string, std::string> experimentParameters(const Problem& problem, const Shard& shard) {
    return {{"problem VARCHAR", problem.name},
            {"world VARCHAR", worldName(problem.worldType)},
            {"fingers INTEGER", std::to_string(problem.fingerCount)},
            {"obstacles INTEGER", std::to_string(problem.environment.size())},
            {"object_vertices INTEGER", std::to_string(problem.objectOutline.vertices().size())},
            {"ompl_version VARCHAR", omplVersion()},
            {"ompl_version_value INTEGER", std::to_string(OMPL_VERSION_VALUE)},
            {"shard INTEGER", std::to_string(shard.index + 1)},
            {"shards INTEGER", std::to_string(shard.count)}};
}

/// A problem and its configurations' setups, built (hence validated) before the first run.
struct ProblemEntry {
    Problem problem;
    std::vector<std::unique_ptr<ConfiguredRun>> configured;  ///< one per configuration
};

/// The records of one configuration's runs on one problem, by run index.
using RunRecords = std::map<std::uint64_t, RunRecord>;

const char* const kPlannerPropertiesHeading = "\nProperties of benchmarked planners:\n";

/**
 * The experiment of one problem's control or geometric configurations, as one Benchmark over them
 * would have recorded it: the setup information of the first run (with the properties of every
 * configuration's planner), per configuration its name, parameters and runs in run order, and the
 * sum of the runs' durations.
 */
ompl::tools::Benchmark::CompleteExperiment mergedExperiment(const ProblemEntry& entry, bool geometric,
                                                             const std::vector<PlannerConfiguration>& configurations,
                                                             const std::vector<RunRecords>& records,
                                                             const BenchOptions& options, std::uint64_t baseSeed,
                                                             const ompl::time::point& start) {
    ompl::tools::Benchmark::CompleteExperiment experiment;
    experiment.name = entry.problem.name;
    experiment.parameters = experimentParameters(entry.problem, options.shard);
    experiment.host = ompl::machine::getHostname();
    experiment.cpuInfo = ompl::machine::getCPUInfo();
    experiment.seed = baseSeed;
    experiment.startTime = start;
    experiment.maxTime = options.timeLimit;
    experiment.maxMem = kMemoryLimitMegabytes;
    experiment.runCount = static_cast<unsigned int>(options.runs);
    experiment.totalDuration = 0.0;
    std::string setupPrint;
    std::string plannerProperties;
    for (std::size_t c = 0; c < configurations.size(); ++c) {
        if (isGeometricPlanner(configurations[c].planner) != geometric || records[c].empty()) continue;
        ompl::tools::Benchmark::PlannerExperiment planner;
        planner.name = std::string(geometric ? "geometric_" : "control_") + entry.configured[c]->planner()->getName();
        const bool progress = entry.configured[c]->planner()->getPlannerProgressProperties().size() > 0;
        bool described = false;
        for (const auto& [run, record] : records[c]) {
            planner.runs.push_back(record.properties);
            if (progress) planner.runsProgressData.push_back(record.progress);
            experiment.totalDuration += record.seconds;
            if (described || record.setupInfo.empty()) continue;
            described = true;
            planner.common = record.common;
            planner.progressPropertyNames = record.progressNames;
            const auto heading = record.setupInfo.find(kPlannerPropertiesHeading);
            if (setupPrint.empty()) setupPrint = record.setupInfo.substr(0, heading);
            if (heading != std::string::npos) {
                plannerProperties += record.setupInfo.substr(heading + std::string(kPlannerPropertiesHeading).size());
            }
        }
        experiment.planners.push_back(std::move(planner));
    }
    experiment.setupInfo = setupPrint + kPlannerPropertiesHeading + plannerProperties;
    return experiment;
}

/// The options of the command line over those of the benchmark file, if one is given.
BenchOptions benchOptions(const ArgumentParser& parser) {
    BenchOptions options;
    if (const auto file = parser.value("--file")) readBenchFile(*file, options);
    if (!parser.positional().empty()) options.problems = parser.positional();
    if (const auto text = parser.value("--runs")) options.runs = parseInteger(*text, "--runs", 1, kMaxRuns);
    if (const auto text = parser.value("--time-limit")) options.timeLimit = parseTimeLimit(*text, "--time-limit");
    if (const auto text = parser.value("--max-iterations")) {
        options.settings.maxIterations =
            parseInteger(*text, "--max-iterations", 1, std::numeric_limits<std::uint64_t>::max());
    }
    if (const auto text = parser.value("--simplify-time")) {
        options.settings.simplifyTime = parseSimplifyTime(*text, "--simplify-time");
    }
    if (const auto text = parser.value("--seed")) options.seed = parseSeed(*text, "--seed");
    if (const auto text = parser.value("--jobs")) {
        options.jobs = static_cast<unsigned>(parseInteger(*text, "--jobs", 1, kMaxJobs));
    }
    if (const auto text = parser.value("--shard")) options.shard = parseShard(*text);
    if (const auto text = parser.value("--log")) options.log = *text;
    if (options.log.empty()) throw UsageError("--log: empty file name");
    const std::vector<ParameterSetting> sets = commandLineSettings(parser.values("--set"));
    options.settings.common.insert(options.settings.common.end(), sets.begin(), sets.end());
    // --planners and --config together replace the file's planners.
    const auto plannerList = parser.value("--planners");
    const std::vector<std::string> configs = parser.values("--config");
    if (plannerList || !configs.empty()) {
        options.configurations.clear();
        if (plannerList) options.configurations = parsePlannerList(*plannerList, "--planners");
        for (const std::string& config : configs) options.configurations.push_back(parseConfiguration(config, "--config"));
        checkDistinctNames(options.configurations, configs.empty() ? "--planners" : "--config");
    }
    if (options.configurations.empty()) options.configurations = parsePlannerList(kDefaultPlanners, "--planners");
    return options;
}

/// Refuses a common planner setting (not physics) that no configured planner declares.
void checkCommonSettingsUsed(const ProblemEntry& entry, const BenchSettings& settings) {
    const std::vector<std::string>& physics = ManipulationSetup::physicsParameterNames();
    for (const ParameterSetting& setting : settings.common) {
        if (std::find(physics.begin(), physics.end(), setting.key) != physics.end()) continue;
        const bool declared = std::any_of(entry.configured.begin(), entry.configured.end(), [&](const auto& run) {
            return run->planner()->params().hasParam(setting.key);
        });
        if (!declared) throw UsageError(setting.origin + ": no planner of the benchmark has this parameter");
    }
}

int runBench(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--runs", "--time-limit", "--max-iterations", "--simplify-time", "--planners", "--log",
                           "--shard", "--seed", "--jobs", "--file"},
                          {"--quiet"}, {"--set", "--config"});
    parser.parse(arguments, 0, std::numeric_limits<std::size_t>::max());
    const BenchOptions options = benchOptions(parser);
    const std::vector<PlannerConfiguration>& configurations = options.configurations;
    const std::vector<std::string> files = problemFiles(options.problems);

    // The parent's own random numbers do not reach any run (each seeds itself), but its seed is the log's.
    if (options.seed) ompl::RNG::setSeed(*options.seed);
    const std::uint64_t baseSeed = ompl::RNG::getSeed();
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    // Load and validate everything before the first run.
    std::vector<ProblemEntry> entries;
    std::map<std::string, std::string> fileOfName;
    for (const std::string& file : files) {
        ProblemEntry entry{loadProblem(file), {}};
        if (const auto it = fileOfName.find(entry.problem.name); it != fileOfName.end()) {
            throw UsageError(file + ": name: \"" + entry.problem.name + "\" is also the name of " + it->second +
                             " (the logs are named after the problems)");
        }
        fileOfName[entry.problem.name] = file;
        for (const PlannerConfiguration& configuration : configurations) {
            entry.configured.push_back(std::make_unique<ConfiguredRun>(entry.problem, configuration, options.settings));
        }
        checkCommonSettingsUsed(entry, options.settings);
        std::vector<ompl::base::PlannerPtr> planners;
        for (const auto& configured : entry.configured) planners.push_back(configured->planner());
        checkDistinctLogNames(configurations, planners, "--config");
        entries.push_back(std::move(entry));
    }
    const bool severalProblems = entries.size() > 1;
    std::vector<OutputFile> logs;
    for (const ProblemEntry& entry : entries) {
        for (const bool geometric : {false, true}) {
            logs.push_back({"--log", logPathFor(options.log, entry.problem.name, severalProblems, geometric)});
        }
    }
    std::vector<InputFile> inputs;
    for (const std::string& file : files) inputs.push_back({"an input file", file});
    checkOutputFiles(logs, inputs);

    // This shard's cells, in matrix order ((problem * configurations + configuration) * runs + run).
    std::vector<Cell> cells;
    std::vector<std::vector<std::uint64_t>> remaining(entries.size(), std::vector<std::uint64_t>(configurations.size()));
    for (std::size_t p = 0; p < entries.size(); ++p) {
        for (std::size_t c = 0; c < configurations.size(); ++c) {
            for (std::uint64_t r = 0; r < options.runs; ++r) {
                const std::uint64_t cell = (p * configurations.size() + c) * options.runs + r;
                if (cell % options.shard.count != options.shard.index) continue;
                cells.push_back({p, c, r, runSeed(baseSeed, cell)});
                ++remaining[p][c];
            }
        }
    }
    const bool quiet = parser.flag("--quiet");
    if (cells.empty()) {
        if (!quiet) {
            std::cerr << "cmgp: bench: shard " << options.shard.index + 1 << "/" << options.shard.count
                      << " has no runs; no log written\n";
        }
        return kSuccess;
    }

    const ompl::time::point start = ompl::time::now();
    std::vector<std::vector<RunRecords>> records(entries.size(), std::vector<RunRecords>(configurations.size()));
    BenchProgress progress(BenchProgress::modeFor(quiet), cells.size(), options.timeLimit, options.jobs);
    runInWorkers(
        cells.size(), options.jobs,
        [&](std::size_t i) {
            const Cell& cell = cells[i];
            return runCell(entries[cell.problem].problem, configurations[cell.configuration], options.settings, cell,
                           options.timeLimit);
        },
        [&](std::size_t i, const WorkerOutcome& outcome) {
            const Cell& cell = cells[i];
            const std::string what = entries[cell.problem].problem.name + " " + configurations[cell.configuration].name;
            RunRecord record = outcome.record ? *outcome.record : crashRecord(cell);
            if (!outcome.record) {
                progress.print("cmgp: warning: " + what + " run " + std::to_string(cell.run) + ": " + outcome.failure);
            } else if (!record.warning.empty()) {
                progress.print("cmgp: warning: " + what + " run " + std::to_string(cell.run) + ": " + record.warning);
            }
            progress.runFinished(solved(record), solvedAndValid(record));
            RunRecords& runs = records[cell.problem][cell.configuration];
            runs[cell.run] = std::move(record);
            if (--remaining[cell.problem][cell.configuration] == 0) {
                std::vector<RunRecord> all;
                for (const auto& [run, r] : runs) all.push_back(r);
                progress.print("cmgp: bench " + what + ": " + summary(all));
            }
        },
        [&] { progress.redraw(); });
    progress.finish();

    for (std::size_t p = 0; p < entries.size(); ++p) {
        for (const bool geometric : {false, true}) {
            ompl::tools::Benchmark::CompleteExperiment experiment =
                mergedExperiment(entries[p], geometric, configurations, records[p], options, baseSeed, start);
            if (experiment.planners.empty()) continue;
            const std::string path = logPathFor(options.log, entries[p].problem.name, severalProblems, geometric);
            writeFileAtomically(path, LogWriter(entries[p].configured.front()->setup()).log(std::move(experiment)));
            if (!quiet) std::cerr << "cmgp: wrote " << path << "\n";
        }
    }
    return kSuccess;
}

const CommandRegistration registration({
    "bench",
    "benchmarks planners on problems with OMPL's Benchmark and writes OMPL benchmark logs",
    "[PROBLEM.yaml...] [--file BENCH.yaml] [--runs N] [--time-limit S] [--max-iterations N] [--simplify-time S]\n"
    "          [--planners A,B,...] [--config NAME:PLANNER[:KEY=VALUE,...]]... [--set KEY=VALUE]...\n"
    "          [--jobs N] [--log FILE.log] [--shard K/N] [--seed N] [--quiet]",
    "Benchmarks planner configurations on problems with OMPL's Benchmark and writes OMPL benchmark logs;\n"
    "turn them into an SQLite database with `ompl_benchmark_statistics FILE.log ... -d bench.db`.\n"
    "  PROBLEM.yaml...     problem files (default: the file's problems, else every *.yaml in\n"
    "                      examples/problems/ of the current directory, else the installed\n"
    "                      share/cmgp/problems/); one experiment per problem, named after the problem\n"
    "  --file BENCH.yaml   a benchmark file (format cmgp-bench/1: problems, runs, time_limit,\n"
    "                      max_iterations, seed, jobs, log, set, planners); options given here override it\n"
    "  --runs N            runs per configuration and problem, in [1, 1000000] (default 10)\n"
    "  --time-limit S      wall-clock limit of one run in seconds (default 30)\n"
    "  --max-iterations N  also stop ContactModeRRT/ContactModeTree runs after N iterations (with --seed:\n"
    "                      the same runs on any machine, whatever --jobs)\n"
    "  --simplify-time S   the path simplifier's budget after each solved run of a control planner, in\n"
    "                      seconds (default 1; 0: off); adds the simplification time and the plan's\n"
    "                      relocations, mode switches, length and cost before and after (\"plan ...\",\n"
    "                      \"simplified plan ...\"); outside the run's \"time\"\n"
    "  --planners A,B,...  planners to compare, each a configuration named after it (default\n"
    "                      ContactModeRRT,RRT,KPIECE1,SST unless --config is given); known: ContactModeRRT,\n"
    "                      ContactModeTree, OMPL's control RRT, KPIECE1, SST, EST, PDST (random contact\n"
    "                      modes, no mode guidance), ModeGuidedRRT (OMPL's control RRT steering by contact\n"
    "                      modes), GeometricRRT (OMPL's geometric RRT with physics validity checks)\n"
    "  --config NAME:PLANNER[:KEY=VALUE,...]\n"
    "                      a named configuration of a planner with its own parameters, logged as planner\n"
    "                      NAME (e.g. --config bias03:ContactModeRRT:goal_bias=0.3); may repeat\n"
    "  --set KEY=VALUE     a planner or physics parameter for every configuration whose planner declares\n"
    "                      it (the keys and ranges of `cmgp plan --set`); may repeat\n"
    "  --jobs N            runs at once, in [1, 1024] (default 1); each run seeds itself, so the log is\n"
    "                      the one --jobs 1 writes (apart from times and memory)\n"
    "  --log FILE.log      the log (default cmgp-bench.log); with several problems one log per problem,\n"
    "                      FILE.<problem>.log (a trailing .log of FILE is dropped first); GeometricRRT's\n"
    "                      runs go to FILE[.<problem>].geometric.log (same experiment name)\n"
    "  --shard K/N         run only the K-th of N disjoint slices of the (problem, configuration, run)\n"
    "                      matrix: cell ((problem * configurations + configuration) * runs + run) belongs\n"
    "                      to shard (cell mod N) + 1; merge the shards' logs with ompl_benchmark_statistics\n"
    "  --seed N            the benchmark's seed, in [1, 2^64 - 1] (default: random, logged); the run in\n"
    "                      cell C is seeded with SplitMix64(N, C) in [1, 2^63 - 1] (its run seed column),\n"
    "                      so the shards together make the unsharded benchmark\n"
    "  --quiet             nothing on standard error but errors (default: a progress bar on a terminal,\n"
    "                      and one summary line per configuration and problem: solved, valid, median time)\n"
    "Each run records OMPL's columns plus: run index, run seed, tree nodes, path nodes, path contact modes,\n"
    "plan valid (the plan passes `cmgp check`), plan violations, plan broken rules (the check's rule ids),\n"
    "plan steps, plan reaches goal, and\n"
    "for ContactModeRRT/ContactModeTree iterations, relocations, mode enumerations, integrations,\n"
    "integration steps, enumeration/integration/relocation time.\n"
    "Exit status: 0 the logs were written, 1 bad input, 3 internal error.\n",
    runBench,
});

}  // namespace

}  // namespace cmgp::cli
