// `cmgp bench`: a tiny benchmark end to end through Debian's ompl_benchmark_statistics (log ->
// SQLite, read back with the sqlite3 shell), the per-problem log names, the shard partition of the
// (problem, configuration, run) matrix, --jobs against serial runs, named configurations, --set,
// the benchmark file, the progress output, and one-line usage errors. Time-limited runs are
// asserted only on what every run must record; exact comparisons use --max-iterations.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

/// Runs a shell command, capturing both streams.
test::CommandResult runShell(const std::string& command) {
    const std::string dir = test::makeTempDir();
    const std::string outPath = dir + "/stdout";
    const std::string errPath = dir + "/stderr";
    const int status = std::system((command + " >'" + outPath + "' 2>'" + errPath + "' </dev/null").c_str());
    test::CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = test::readFile(outPath);
    result.err = test::readFile(errPath);
    return result;
}

/// Converts logs into a fresh database with ompl_benchmark_statistics; fails the test if it fails.
void makeDatabase(const std::string& logs, const std::string& database) {
    const test::CommandResult result = runShell("ompl_benchmark_statistics " + logs + " -d '" + database + "'");
    ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
    ASSERT_TRUE(std::filesystem::exists(database));
}

/// The sqlite3 shell's answer to one query (rows on lines, columns separated by '|').
std::string query(const std::string& database, const std::string& sql) {
    const test::CommandResult result = runShell("sqlite3 '" + database + "' \"" + sql + "\"");
    EXPECT_EQ(result.exitCode, 0) << result.err;
    return result.out;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

TEST(BenchCommand, TinyBenchmarkGoesThroughOmplBenchmarkStatistics) {
    const std::string dir = test::makeTempDir();
    const std::string log = dir + "/tiny.log";
    const test::CommandResult result =
        test::runCmgp("bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                      " --runs 2 --time-limit 1 --planners ContactModeRRT,RRT --seed 7 --log " + quoted(log));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_NE(result.err.find("cmgp: bench move_and_pivot_block ContactModeRRT: "), std::string::npos) << result.err;
    // The summary counts valid plans beside solved runs ("2/2 solved, 0 valid, median time ...").
    EXPECT_NE(result.err.find("cmgp: bench move_and_pivot_block RRT: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(" valid, median time "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("cmgp: wrote " + log), std::string::npos) << result.err;

    // A complete OMPL log: both planners, ending with the terminating "." of the last planner.
    const std::string text = test::readFile(log);
    EXPECT_NE(text.find("Experiment move_and_pivot_block\n"), std::string::npos);
    EXPECT_NE(text.find("\n7 is the random seed\n"), std::string::npos);
    EXPECT_NE(text.find("\n2 planners\ncontrol_ContactModeRRT\n"), std::string::npos);
    EXPECT_NE(text.find("\ncontrol_RRT\n"), std::string::npos);
    ASSERT_GE(text.size(), 3u);
    EXPECT_EQ(text.substr(text.size() - 3), "\n.\n");

    const std::string database = dir + "/tiny.db";
    makeDatabase(quoted(log), database);
    EXPECT_EQ(query(database, "SELECT name, problem, world, fingers, obstacles, ompl_version, seed FROM experiments"),
              "move_and_pivot_block|move_and_pivot_block|vertical|2|1|1.5.2|7\n");
    EXPECT_EQ(text.rfind("OMPL version 1.5.2\n", 0), 0u) << text.substr(0, 40);
    // ompl_benchmark_statistics stores "<library> <version>" from the log's first line (was "OMPL version").
    EXPECT_EQ(query(database, "SELECT version FROM experiments"), "OMPL 1.5.2\n");
    // The physics parameters are among every planner's logged settings.
    EXPECT_EQ(query(database, "SELECT count(*) FROM plannerConfigs WHERE settings LIKE '%contact_band%' AND "
                              "settings LIKE '%step_size%'"),
              "2\n");
    EXPECT_EQ(query(database, "SELECT p.name, count(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                              "GROUP BY p.name ORDER BY p.name"),
              "control_ContactModeRRT|2\ncontrol_RRT|2\n");
    // Our columns exist (a missing column is an SQL error, hence an empty answer).
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs WHERE run_index IN (0, 1) AND tree_nodes >= 1 AND "
                              "time > 0 AND status IS NOT NULL"),
              "4\n");
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE "
                              "p.name = 'control_ContactModeRRT' AND iterations >= 0 AND mode_enumerations >= 0 "
                              "AND integrations >= 0 AND integration_steps >= 0 AND relocations >= 0 AND "
                              "enumeration_time >= 0 AND integration_time >= 0 AND relocation_time >= 0"),
              "2\n");
    // Every run with a path (approximate ones included) has its plan checked; ContactModeRRT always
    // reports a path (at worst the approximate one of the root alone).
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs WHERE path_nodes IS NOT NULL AND (plan_valid IS NULL OR "
                              "path_contact_modes IS NULL OR plan_steps IS NULL)"),
              "0\n");
    // Every ContactModeRRT node moved the object or its fingers, so each adds at least one plan step.
    // Stock RRT keeps controls that leave the state as it was (an infeasible mode stays put), and
    // when few iterations ran (a loaded machine, a sanitizer build) its approximate path can end on
    // such a node: a step the replay rightly does not repeat.
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE "
                              "p.name = 'control_ContactModeRRT' AND plan_steps < path_nodes"),
              "0\n");
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE "
                              "p.name = 'control_ContactModeRRT' AND path_nodes >= 1"),
              "2\n");
    // ContactModeRRT's exact solutions are valid plans that reach the goal and that OMPL re-propagates.
    // (Stock RRT relocates fingers without an equilibrium test, so its plans may legitimately fail.)
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE "
                              "p.name = 'control_ContactModeRRT' AND solved = 1 AND NOT (plan_valid = 1 AND "
                              "plan_reaches_goal = 1 AND correct_solution = 1)"),
              "0\n");
}

TEST(BenchCommand, ShardsPartitionTheRunMatrixAndTogetherMakeTheUnshardedRuns) {
    // 1 problem x 2 planners x 3 runs = cells 0..5; shard 1/2 takes the even cells: ContactModeRRT
    // runs 0 and 2, ContactModeTree run 1; shard 2/2 the odd ones. Each run is seeded by its cell,
    // so under an iteration limit the two shards' runs are the unsharded benchmark's runs.
    const std::string dir = test::makeTempDir();
    const std::string common = "bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                               " --runs 3 --time-limit 60 --max-iterations 5 --planners ContactModeRRT,ContactModeTree"
                               " --seed 5 --quiet";
    for (const std::string shard : {"1", "2"}) {
        const test::CommandResult result =
            test::runCmgp(common + " --shard " + shard + "/2 --log " + quoted(dir + "/shard" + shard + ".log"));
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_TRUE(result.err.empty()) << result.err;
    }
    const test::CommandResult whole = test::runCmgp(common + " --log " + quoted(dir + "/whole.log"));
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    const std::string database = dir + "/all.db";
    makeDatabase(quoted(dir + "/shard1.log") + " " + quoted(dir + "/shard2.log"), database);
    EXPECT_EQ(query(database, "SELECT e.shard, p.name, r.run_index FROM runs r JOIN plannerConfigs p ON "
                              "p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid "
                              "ORDER BY e.shard, p.name, r.run_index"),
              "1|control_ContactModeRRT|0\n1|control_ContactModeRRT|2\n1|control_ContactModeTree|1\n"
              "2|control_ContactModeRRT|1\n2|control_ContactModeTree|0\n2|control_ContactModeTree|2\n");
    // Both shards log the benchmark's seed; the six runs have six distinct seeds.
    EXPECT_EQ(query(database, "SELECT shard, shards, seed FROM experiments ORDER BY shard"), "1|2|5\n2|2|5\n");
    EXPECT_EQ(query(database, "SELECT count(DISTINCT run_seed) FROM runs WHERE run_seed >= 1"), "6\n");
    const std::string wholeDatabase = dir + "/whole.db";
    makeDatabase(quoted(dir + "/whole.log"), wholeDatabase);
    const std::string perRun = "SELECT p.name, run_index, run_seed, solved, iterations, tree_nodes, path_nodes, "
                               "plan_steps FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                               "ORDER BY p.name, run_index";
    EXPECT_EQ(query(database, perRun), query(wholeDatabase, perRun));
}

TEST(BenchCommand, JobsRunInParallelAndWriteTheSerialRuns) {
    // Under an iteration limit every run is a function of its seed: two at once (in the order they
    // end) give the runs one at a time gives, column for column, apart from times and memory.
    const std::string dir = test::makeTempDir();
    const std::string common = "bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                               " --runs 3 --time-limit 60 --max-iterations 10 --planners ContactModeRRT,ContactModeTree"
                               " --seed 11 --quiet";
    for (const std::string jobs : {"1", "2"}) {
        const test::CommandResult result =
            test::runCmgp(common + " --jobs " + jobs + " --log " + quoted(dir + "/jobs" + jobs + ".log"));
        ASSERT_EQ(result.exitCode, 0) << result.err;
        makeDatabase(quoted(dir + "/jobs" + jobs + ".log"), dir + "/jobs" + jobs + ".db");
    }
    const std::string perRun = "SELECT p.name, run_index, run_seed, status, solved, iterations, tree_nodes, "
                               "mode_enumerations, integrations, path_nodes, path_contact_modes, plan_valid, "
                               "plan_steps, plan_broken_rules, graph_motions FROM runs r JOIN plannerConfigs p ON "
                               "p.id = r.plannerid ORDER BY p.name, run_index";
    const std::string serial = query(dir + "/jobs1.db", perRun);
    EXPECT_EQ(std::count(serial.begin(), serial.end(), '\n'), 6) << serial;
    EXPECT_EQ(query(dir + "/jobs2.db", perRun), serial);
    const std::string planners = "SELECT name, settings FROM plannerConfigs ORDER BY name";
    EXPECT_EQ(query(dir + "/jobs2.db", planners), query(dir + "/jobs1.db", planners));
    EXPECT_EQ(query(dir + "/jobs2.db", "SELECT runcount, seed FROM experiments"), "3|11\n");
}

TEST(BenchCommand, NamedConfigurationsOfOnePlannerAreTwoPlannersOfTheLog) {
    const std::string dir = test::makeTempDir();
    const std::string log = dir + "/configs.log";
    const test::CommandResult result = test::runCmgp(
        "bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
        " --runs 1 --time-limit 60 --max-iterations 3 --config low:ContactModeRRT:goal_bias=0.25,relocation_attempts=2"
        " --config high:ContactModeRRT:goal_bias=0.9 --set step_size=0.05 --set duplicate_distance=0.02 --log " +
        quoted(log));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.err.find("cmgp: bench move_and_pivot_block low: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("cmgp: bench move_and_pivot_block high: "), std::string::npos) << result.err;
    const std::string database = dir + "/configs.db";
    makeDatabase(quoted(log), database);
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs ORDER BY name"), "control_high\ncontrol_low\n");
    // Each configuration's own settings, and --set's for both (a planner key and a physics key).
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs WHERE settings LIKE '%goal_bias = 0.25%' AND "
                              "settings LIKE '%relocation_attempts = 2%'"),
              "control_low\n");
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs WHERE settings LIKE '%goal_bias = 0.9%'"),
              "control_high\n");
    EXPECT_EQ(query(database, "SELECT count(*) FROM plannerConfigs WHERE settings LIKE '%step_size = 0.05%' AND "
                              "settings LIKE '%duplicate_distance = 0.02%'"),
              "2\n");
}

TEST(BenchCommand, SetReachesEveryPlannerThatDeclaresTheKey) {
    // goal_bias is declared by ContactModeRRT and OMPL's RRT; relocation_attempts by ContactModeRRT only.
    const std::string dir = test::makeTempDir();
    const std::string log = dir + "/set.log";
    const test::CommandResult result = test::runCmgp(
        "bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
        " --runs 1 --time-limit 0.2 --planners ContactModeRRT,RRT --set goal_bias=0.3 --set relocation_attempts=3"
        " --quiet --log " + quoted(log));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string database = dir + "/set.db";
    makeDatabase(quoted(log), database);
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs WHERE settings LIKE '%goal_bias = 0.3%' ORDER BY name"),
              "control_ContactModeRRT\ncontrol_RRT\n");
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs WHERE settings LIKE '%relocation_attempts = 3%'"),
              "control_ContactModeRRT\n");
}

TEST(BenchCommand, ABenchFileGivesTheOptionsAndTheCommandLineOverridesThem) {
    const std::string dir = test::makeTempDir();
    std::filesystem::copy_file(test::problemPath("01_move_and_pivot_block"), dir + "/p01.yaml");
    const std::string file = test::writeFile(dir, "study.yaml",
                    "format: cmgp-bench/1\n"
                    "problems: [p01.yaml]\n"
                    "runs: 5\n"
                    "time_limit: 60\n"
                    "max_iterations: 3\n"
                    "seed: 21\n"
                    "log: out.log\n"
                    "set: {duplicate_distance: 0.02}\n"
                    "planners:\n"
                    "  - planner: ContactModeRRT\n"
                    "  - name: greedy\n"
                    "    planner: ContactModeRRT\n"
                    "    set: {goal_bias: 0.95}\n");
    const test::CommandResult result = test::runCmgp("bench --file " + quoted(file) + " --runs 2 --quiet");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string database = dir + "/study.db";
    makeDatabase(quoted(dir + "/out.log"), database);
    EXPECT_EQ(query(database, "SELECT name, runcount, seed FROM experiments"), "move_and_pivot_block|2|21\n");
    EXPECT_EQ(query(database, "SELECT p.name, count(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                              "GROUP BY p.name ORDER BY p.name"),
              "control_ContactModeRRT|2\ncontrol_greedy|2\n");
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs WHERE settings LIKE '%goal_bias = 0.95%' AND "
                              "settings LIKE '%duplicate_distance = 0.02%'"),
              "control_greedy\n");
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs WHERE iterations <= 3"), "4\n");
}

TEST(BenchCommand, TheExampleBenchFileRuns) {
    // examples/bench/goal_bias.yaml (the README's sweep), shortened from the command line.
    const std::string file = std::string(CMGP_PROBLEMS_DIR) + "/../bench/goal_bias.yaml";
    const std::string dir = test::makeTempDir();
    const test::CommandResult result = test::runCmgp("bench --file " + quoted(file) +
                                                     " --runs 1 --max-iterations 2 --quiet --log " +
                                                     quoted(dir + "/sweep.log"));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string database = dir + "/sweep.db";
    makeDatabase(quoted(dir + "/sweep.log"), database);
    EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs WHERE settings LIKE '%step_size = 0.05%' ORDER BY name"),
              "control_ContactModeRRT\ncontrol_bias03\ncontrol_bias09\n");
}

struct BadFile {
    std::string text;
    std::string field;  ///< what the one error line names after "cmgp: error: <file>: "
};

class BenchFileErrors : public ::testing::TestWithParam<BadFile> {};

TEST_P(BenchFileErrors, ExitOneWithOneLineNamingFileAndField) {
    const std::string dir = test::makeTempDir();
    const std::string file = test::writeFile(dir, "bad.yaml", GetParam().text);
    const test::CommandResult result =
        test::runCmgp("bench " + quoted(test::problemPath("01_move_and_pivot_block")) + " --file " + quoted(file) +
                      " --log " + quoted(dir + "/never.log"));
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: " + file + ": " + GetParam().field, 0), 0u) << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/never.log"));
}

INSTANTIATE_TEST_SUITE_P(
    Fields, BenchFileErrors,
    ::testing::Values(BadFile{"runs: 3\n", "format: expected cmgp-bench/1"},
                      BadFile{"format: cmgp-bench/1\nruns: many\n", "runs: "},
                      BadFile{"format: cmgp-bench/1\nrums: 3\n", "rums: unknown key"},
                      BadFile{"format: cmgp-bench/1\ntime_limit: -1\n", "time_limit: "},
                      BadFile{"format: cmgp-bench/1\nplanners: [{planner: Dijkstra}]\n", "planners[0].planner: unknown planner"},
                      BadFile{"format: cmgp-bench/1\nplanners: [{name: a}]\n", "planners[0]: missing key"},
                      BadFile{"format: cmgp-bench/1\nplanners: [{planner: RRT, colour: red}]\n",
                              "planners[0].colour: unknown key"},
                      BadFile{"format: cmgp-bench/1\nplanners: [{planner: ContactModeRRT, set: {goal_bias: 2}}]\n",
                              "planners[0].set.goal_bias: "},
                      BadFile{"format: cmgp-bench/1\nset: {goal_bias: [1]}\n", "set.goal_bias: expected a value"},
                      BadFile{"format: cmgp-bench/1\nplanners: [\n", "line "}));

TEST(BenchCommand, ProgressBarOnATerminalOneLinePerConfigurationElsewhere) {
    // `script` runs the benchmark on a pseudo-terminal: the bar is redrawn in place ("\r" and
    // ANSI erase-line) with runs done, solved and valid; through a pipe only the summary lines come.
    const std::string dir = test::makeTempDir();
    const std::string bench = std::string(CMGP_EXECUTABLE) + " bench " +
                              quoted(test::problemPath("01_move_and_pivot_block")) +
                              " --runs 2 --time-limit 60 --max-iterations 3 --planners ContactModeRRT --seed 3 --log " +
                              quoted(dir + "/tty.log");
    const test::CommandResult onTerminal =
        runShell("script -qec " + quoted(bench) + " /dev/null");
    ASSERT_EQ(onTerminal.exitCode, 0) << onTerminal.out << onTerminal.err;
    EXPECT_NE(onTerminal.out.find("\r\033[Kcmgp: bench [#"), std::string::npos) << onTerminal.out;
    EXPECT_NE(onTerminal.out.find("] 2/2 runs, "), std::string::npos) << onTerminal.out;
    EXPECT_NE(onTerminal.out.find(" solved, "), std::string::npos) << onTerminal.out;
    const test::CommandResult piped = runShell(bench);
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
    EXPECT_NE(piped.err.find("cmgp: bench move_and_pivot_block ContactModeRRT: "), std::string::npos) << piped.err;
}

TEST(BenchCommand, SeveralProblemsGetOneLogEach) {
    const std::string dir = test::makeTempDir();
    const test::CommandResult result = test::runCmgp(
        "bench " + quoted(test::problemPath("01_move_and_pivot_block")) + " " +
        quoted(test::problemPath("02_pick_up_blade")) +
        " --runs 1 --time-limit 0.2 --planners ContactModeRRT --quiet --log " + quoted(dir + "/all.log"));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/all.move_and_pivot_block.log"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/all.pick_up_blade.log"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/all.log"));
    EXPECT_NE(test::readFile(dir + "/all.pick_up_blade.log").find("Experiment pick_up_blade\n"), std::string::npos);
}

TEST(BenchCommand, GeometricRunsGetTheirOwnLogUnderTheSameExperimentName) {
    // Control and geometric setups cannot share a log; both logs go into one database and name the
    // same experiment, so the runs of the problem group together.
    const std::string dir = test::makeTempDir();
    const std::string log = dir + "/mixed.log";
    const test::CommandResult result =
        test::runCmgp("bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                      " --runs 1 --time-limit 0.3 --planners ModeGuidedRRT,GeometricRRT --quiet --log " + quoted(log));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string geometricLog = dir + "/mixed.geometric.log";
    ASSERT_TRUE(std::filesystem::exists(log));
    ASSERT_TRUE(std::filesystem::exists(geometricLog));
    const std::string database = dir + "/mixed.db";
    makeDatabase(quoted(log) + " " + quoted(geometricLog), database);
    EXPECT_EQ(query(database, "SELECT e.name, p.name, count(*) FROM runs r JOIN plannerConfigs p ON "
                              "p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid "
                              "GROUP BY e.name, p.name ORDER BY p.name"),
              "move_and_pivot_block|control_ModeGuidedRRT|1\nmove_and_pivot_block|geometric_RRT|1\n");
    EXPECT_EQ(query(database, "SELECT count(*) FROM runs WHERE tree_nodes >= 1 AND run_index = 0"), "2\n");
}

TEST(BenchCommand, AShardWithoutRunsWritesNothing) {
    // One cell (1 problem, 1 planner, 1 run) belongs to shard 1/2; shard 2/2 is empty.
    const std::string dir = test::makeTempDir();
    const std::string log = dir + "/empty.log";
    const test::CommandResult result = test::runCmgp("bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                                                     " --runs 1 --planners RRT --shard 2/2 --log " + quoted(log));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_FALSE(std::filesystem::exists(log));
    EXPECT_NE(result.err.find("shard 2/2 has no runs"), std::string::npos) << result.err;
}

struct BadArguments {
    std::string arguments;
    std::string option;  ///< what the one error line must start with after "cmgp: error: "
};

class BenchCommandUsage : public ::testing::TestWithParam<BadArguments> {};

TEST_P(BenchCommandUsage, ExitsOneWithOneLineNamingTheOption) {
    const std::string dir = test::makeTempDir();
    const std::string log = dir + "/never.log";
    const test::CommandResult result = test::runCmgp("bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                                                     " " + GetParam().arguments + " --log " + quoted(log));
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: " + GetParam().option, 0), 0u) << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
    EXPECT_FALSE(std::filesystem::exists(log));
}

INSTANTIATE_TEST_SUITE_P(
    Options, BenchCommandUsage,
    ::testing::Values(BadArguments{"--runs 0", "--runs"}, BadArguments{"--runs many", "--runs"},
                      BadArguments{"--time-limit 0", "--time-limit"}, BadArguments{"--time-limit soon", "--time-limit"},
                      BadArguments{"--planners RRT,Dijkstra", "--planners"}, BadArguments{"--planners RRT,,SST", "--planners"},
                      BadArguments{"--planners RRT,RRT", "--planners"}, BadArguments{"--shard 3/2", "--shard"},
                      BadArguments{"--shard 0/2", "--shard"}, BadArguments{"--shard 1", "--shard"},
                      BadArguments{"--seed 0", "--seed"}, BadArguments{"--seed 18446744073709551616", "--seed"},
                      BadArguments{"--seed ' 7'", "--seed"}, BadArguments{"--seed +7", "--seed"},
                      BadArguments{"--runs 4000000000", "--runs"}, BadArguments{"--runs ' -1'", "--runs"},
                      BadArguments{"--log ''", "--log"}, BadArguments{"--jobs 0", "--jobs"},
                      BadArguments{"--simplify-time -1", "--simplify-time"},
                      BadArguments{"--jobs 2000", "--jobs"}, BadArguments{"--max-iterations 0", "--max-iterations"},
                      BadArguments{"--planners RRT --max-iterations 5", "--max-iterations"},
                      BadArguments{"--set nosuch=1", "--set nosuch"}, BadArguments{"--set goal_bias", "--set"},
                      BadArguments{"--set goal_bias=2 --planners ContactModeRRT", "--set goal_bias"},
                      BadArguments{"--config x", "--config"}, BadArguments{"--config a:Dijkstra", "--config a"},
                      BadArguments{"--config 'a b:RRT'", "--config"},
                      BadArguments{"--config a:RRT:relocation_attempts=3", "--config a: relocation_attempts"},
                      BadArguments{"--config a:RRT --config a:SST", "--config"},
                      BadArguments{"--planners RRT --config RRT:RRT", "--config"},
                      BadArguments{"--file /nonexistent-cmgp.yaml", "/nonexistent-cmgp.yaml"},
                      BadArguments{"--frobnicate 1", "--frobnicate"}));

TEST(BenchCommand, LogInAMissingDirectoryIsAUsageError) {
    const test::CommandResult result = test::runCmgp("bench " + quoted(test::problemPath("01_move_and_pivot_block")) +
                                                     " --runs 1 --log /nonexistent-cmgp-dir/x.log");
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: --log: ", 0), 0u) << result.err;
}

TEST(BenchCommand, MissingProblemFileIsBadInput) {
    const std::string dir = test::makeTempDir();
    const test::CommandResult result =
        test::runCmgp("bench " + quoted(dir + "/missing.yaml") + " --log " + quoted(dir + "/x.log"));
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_NE(result.err.find("missing.yaml"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace cmgp
