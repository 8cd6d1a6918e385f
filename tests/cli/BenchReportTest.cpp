// benchmarks/report on small databases made with the sqlite3 shell in the layout of
// ompl_benchmark_statistics: with the plan_valid column (cmgp bench, addPlanColumns()) it counts
// valid plans; without it (a Benchmark without the plan columns) it says "not recorded" instead
// of reporting 0 valid plans.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

namespace fs = std::filesystem;

// CMGP_PROBLEMS_DIR is <source>/examples/problems.
fs::path reportScript() { return fs::path(CMGP_PROBLEMS_DIR).parent_path().parent_path() / "benchmarks/report"; }

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// Runs a shell command with its output in `log`; returns the exit status (-1 if it did not exit).
int run(const std::string& command, const std::string& log) {
    const int status = std::system((command + " >" + quoted(log) + " 2>&1 </dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A database of three solved runs of planner control_RRT on problem 01, with `runColumns` beyond
// the ones every log has and one row of values per run.
std::string makeDatabase(const std::string& dir, const std::string& runColumns, const std::string& rows) {
    const std::string database = dir + "/bench.db";
    const std::string sql = dir + "/bench.sql";
    test::writeFile(dir, "bench.sql",
                    "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name VARCHAR(512), timelimit REAL);\n"
                    "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name VARCHAR(512), settings TEXT);\n"
                    "CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, "
                    "time REAL, solved BOOLEAN" + runColumns + ");\n"
                    "INSERT INTO experiments VALUES (1, 'move_and_pivot_block', 10);\n"
                    "INSERT INTO plannerConfigs VALUES (1, 'control_RRT', '');\n" + rows);
    EXPECT_EQ(run("sqlite3 " + quoted(database) + " \".read " + sql + "\"", dir + "/sqlite.log"), 0)
        << test::readFile(dir + "/sqlite.log");
    return database;
}

std::string report(const std::string& dir, const std::string& database) {
    EXPECT_EQ(run(quoted(reportScript().string()) + " " + quoted(database) + " --no-plots --out " + quoted(dir),
                  dir + "/report.log"),
              0)
        << test::readFile(dir + "/report.log");
    return test::readFile(dir + "/table1.md");
}

TEST(BenchReport, CountsValidPlansWhenThePlanColumnsAreThere) {
    const std::string dir = test::makeTempDir();
    const std::string table = report(dir, makeDatabase(dir, ", plan_valid BOOLEAN",
                                                       "INSERT INTO runs VALUES (1, 1, 1, 0.5, 1, 1);\n"
                                                       "INSERT INTO runs VALUES (2, 1, 1, 0.6, 1, 0);\n"
                                                       "INSERT INTO runs VALUES (3, 1, 1, 0.7, 1, 1);\n"));
    EXPECT_NE(table.find("| move_and_pivot_block | 3/3 (2 valid), 0.600 s |"), std::string::npos) << table;
    EXPECT_NE(table.find("| Valid plans | 2/3 |"), std::string::npos) << table;
    EXPECT_EQ(table.find("not recorded"), std::string::npos) << table;
}

TEST(BenchReport, SaysNotRecordedWithoutThePlanColumns) {
    const std::string dir = test::makeTempDir();
    const std::string table = report(dir, makeDatabase(dir, "",
                                                       "INSERT INTO runs VALUES (1, 1, 1, 0.5, 1);\n"
                                                       "INSERT INTO runs VALUES (2, 1, 1, 0.6, 1);\n"
                                                       "INSERT INTO runs VALUES (3, 1, 1, 0.7, 1);\n"));
    EXPECT_NE(table.find("| move_and_pivot_block | 3/3 (valid: not recorded), 0.600 s |"), std::string::npos) << table;
    EXPECT_NE(table.find("| Valid plans | not recorded |"), std::string::npos) << table;
    EXPECT_EQ(table.find("valid)"), std::string::npos) << table;
}

}  // namespace
}  // namespace cmgp
