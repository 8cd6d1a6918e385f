// The installed CMake package, end to end: `cmake --install` of the current build tree into a
// temporary prefix, the installed tree moved elsewhere (the package must be relocatable), then
// tests/package/ configured with find_package(cmgp) against the moved tree, built, and its two
// consumers run (cmgp::ompl: a few ContactModeRRT iterations; cmgp::core alone: problem loading),
// and the installed `cmgp bench` (default problems: the installed ones) and `cmgp-bench-report`.
// Expected: every command exits 0, and no installed CMake file names the staging prefix, the
// source tree or the build tree.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

namespace fs = std::filesystem;

// CMGP_PROBLEMS_DIR is <source>/examples/problems; the cmgp executable sits at the top of the build tree.
fs::path sourceDir() { return fs::path(CMGP_PROBLEMS_DIR).parent_path().parent_path(); }
fs::path buildDir() { return fs::path(CMGP_EXECUTABLE).parent_path(); }

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// Keeps failure output short: the last lines of a log.
constexpr std::size_t kLogTailCharacters = 4000;

// Runs a shell command with its output in `log`; returns the exit status (-1 if it did not exit).
int run(const std::string& command, const fs::path& log) {
    const int status = std::system((command + " >" + quoted(log) + " 2>&1 </dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string tail(const fs::path& log) {
    const std::string text = test::readFile(log.string());
    return text.size() <= kLogTailCharacters ? text : "..." + text.substr(text.size() - kLogTailCharacters);
}

TEST(Package, InstalledTreeIsRelocatableAndBuildsAConsumer) {
    ASSERT_TRUE(fs::exists(CMGP_EXECUTABLE)) << "build the whole tree before this test (cmake --build)";
    const fs::path work = test::makeTempDir();
    const fs::path staged = work / "staged";
    const fs::path moved = work / "moved";
    const fs::path consumer = work / "consumer";

    ASSERT_EQ(run("cmake --install " + quoted(buildDir()) + " --prefix " + quoted(staged), work / "install.log"), 0)
        << tail(work / "install.log");
    fs::rename(staged, moved);

    std::vector<fs::path> configFiles;
    for (const auto& entry : fs::recursive_directory_iterator(moved)) {
        if (entry.path().filename() == "cmgpConfig.cmake") configFiles.push_back(entry.path());
    }
    ASSERT_EQ(configFiles.size(), 1u);
    for (const auto& entry : fs::directory_iterator(configFiles[0].parent_path())) {
        const std::string text = test::readFile(entry.path().string());
        for (const fs::path& forbidden : {staged, sourceDir(), buildDir()}) {
            EXPECT_EQ(text.find(forbidden.string()), std::string::npos)
                << entry.path().filename() << " names " << forbidden << ": the package is not relocatable";
        }
    }
    EXPECT_TRUE(fs::exists(moved / "include/cmgp/planners/ContactModeRRT.h"));
    EXPECT_TRUE(fs::exists(moved / "include/cmgp/io/ProblemBuilder.h"));
    EXPECT_TRUE(fs::exists(moved / "bin/cmgp"));

    ASSERT_EQ(run("cmake -S " + quoted(sourceDir() / "tests/package") + " -B " + quoted(consumer) +
                      " -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON -DCMAKE_PREFIX_PATH=" +
                      quoted(moved),
                  work / "configure.log"),
              0)
        << tail(work / "configure.log");
    ASSERT_EQ(run("cmake --build " + quoted(consumer) + " -j 2", work / "build.log"), 0) << tail(work / "build.log");

    const fs::path problem = moved / "share/cmgp/problems/01_move_and_pivot_block.yaml";
    ASSERT_TRUE(fs::exists(problem));
    const fs::path planLog = work / "plan_consumer.log";
    ASSERT_EQ(run(quoted(consumer / "plan_consumer") + " " + quoted(problem) + " 20", planLog), 0) << tail(planLog);
    EXPECT_NE(test::readFile(planLog.string()).find("move_and_pivot_block: "), std::string::npos) << tail(planLog);
    EXPECT_NE(test::readFile(planLog.string()).find(" tree nodes, "), std::string::npos) << tail(planLog);

    const fs::path coreLog = work / "core_consumer.log";
    ASSERT_EQ(run(quoted(consumer / "core_consumer") + " " + quoted(problem), coreLog), 0) << tail(coreLog);
    // Problem 01's object is a 2 x 2 square of 1 kg under g = 10 m/s^2: 4 outline vertices, weight 10 N.
    EXPECT_NE(test::readFile(coreLog.string()).find("move_and_pivot_block: 4 outline vertices, weight 10 N"),
              std::string::npos)
        << tail(coreLog);

    const fs::path cliLog = work / "cli.log";
    EXPECT_EQ(run(quoted(moved / "bin/cmgp") + " contacts " + quoted(problem) + " --pose 2,1,0", cliLog), 0)
        << tail(cliLog);

    // The installed `cmgp bench` without problems, run where there is no examples/problems/,
    // benchmarks the installed problems; the installed report reads the database of its logs.
    const fs::path benchDir = work / "bench";
    fs::create_directories(benchDir);
    const fs::path benchLog = work / "bench.log";
    ASSERT_EQ(run("cd " + quoted(benchDir) + " && " + quoted(moved / "bin/cmgp") +
                      " bench --planners ContactModeRRT --runs 1 --max-iterations 1 --time-limit 60 --log b.log"
                      " && ompl_benchmark_statistics b.*.log -d b.db && " +
                      quoted(moved / "bin/cmgp-bench-report") + " b.db --no-plots --out .",
                  benchLog),
              0)
        << tail(benchLog);
    // One log per installed problem (its name is the problem's), problem 01's among them.
    std::size_t problems = 0;
    for (const auto& entry : fs::directory_iterator(moved / "share/cmgp/problems")) {
        problems += entry.path().extension() == ".yaml" ? 1 : 0;
    }
    std::size_t logs = 0;
    for (const auto& entry : fs::directory_iterator(benchDir)) logs += entry.path().extension() == ".log" ? 1 : 0;
    EXPECT_GE(problems, 7u);
    EXPECT_EQ(logs, problems) << tail(benchLog);
    EXPECT_TRUE(fs::exists(benchDir / "b.move_and_pivot_block.log")) << tail(benchLog);
    EXPECT_NE(test::readFile((benchDir / "table1.md").string()).find("| move_and_pivot_block |"), std::string::npos);
}

}  // namespace
}  // namespace cmgp
