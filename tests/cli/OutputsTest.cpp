// Where cmgp writes (docs/cli.md, issue 18): output names are checked before any work (an empty
// name, two outputs naming one file), only regular files and new paths are replaced atomically
// (devices, pipes and /dev/stdout are written straight through, symbolic links are followed and stay
// links), a standard output that cannot be written is exit 1 with one line, a write cut short by a
// signal leaves no temporary file, and `plan` writes every plan with its verdict.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& path) { return "'" + path + "'"; }

std::string problem01() { return quoted(test::problemPath("01_move_and_pivot_block")); }

// A short, deterministic run of problem 01 (it writes a plan, solved or not).
std::string shortPlan() { return "plan " + problem01() + " --seed 1 --max-iterations 5 --quiet"; }

// Runs `shell` (which names the executable as $CMGP) with stderr captured; exitCode is the shell's
// status: 128 + N when cmgp died of signal N.
test::CommandResult runShell(const std::string& shell) {
    const std::string dir = test::makeTempDir();
    const std::string command = "CMGP='" + std::string(CMGP_EXECUTABLE) + "'; " + shell + " 2>'" + dir + "/err'";
    const int status = std::system(("sh -c " + quoted(command)).c_str());
    test::CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.err = test::readFile(dir + "/err");
    return result;
}

::testing::AssertionResult isOneErrorLine(const test::CommandResult& result, const std::string& part) {
    const std::string& err = result.err;
    if (result.exitCode != 1) return ::testing::AssertionFailure() << "exit " << result.exitCode << ": " << err;
    if (err.rfind("cmgp: error: ", 0) != 0 || std::count(err.begin(), err.end(), '\n') != 1 || err.back() != '\n') {
        return ::testing::AssertionFailure() << "not one error line: \"" << err << "\"";
    }
    if (err.find(part) == std::string::npos) return ::testing::AssertionFailure() << "no \"" << part << "\": " << err;
    return ::testing::AssertionSuccess();
}

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Outputs, EmptyOutputNamesAreUsageErrors) {
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "p.json", "{}");
    for (const std::string& arguments :
         {shortPlan() + " --out ''", shortPlan() + " --svg ''", shortPlan() + " --html ''",
          "render " + problem01() + " --svg ''", "render " + problem01() + " --html ''",
          "bench " + problem01() + " --runs 1 --log ''"}) {
        EXPECT_TRUE(isOneErrorLine(test::runCmgp(arguments), "empty file name")) << arguments;
    }
    EXPECT_EQ(entries(dir), std::vector<std::string>{"p.json"});
}

TEST(Outputs, TwoOutputsNamingOneFileAreRefused) {
    const std::string dir = test::makeTempDir();
    fs::create_directory(dir + "/sub");
    fs::create_symlink(dir + "/x.svg", dir + "/link.svg");
    for (const std::string& outputs : {"--out " + quoted(dir + "/x") + " --svg " + quoted(dir + "/x"),
                                       "--out " + quoted(dir + "/x") + " --html " + quoted(dir + "/sub/../x"),
                                       "--svg " + quoted(dir + "/x.svg") + " --html " + quoted(dir + "/link.svg")}) {
        const test::CommandResult result = test::runCmgp(shortPlan() + " " + outputs);
        EXPECT_TRUE(isOneErrorLine(result, "refusing to write both to one file")) << outputs;
    }
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"link.svg", "sub"}));
}

TEST(Outputs, DevicesStayDevicesAndStandardOutputIsWrittenThrough) {
    // /dev/null is written straight through, never replaced by a regular file.
    const test::CommandResult toNull = test::runCmgp(shortPlan() + " --out /dev/null");
    EXPECT_TRUE(toNull.exitCode == 0 || toNull.exitCode == 2) << toNull.err;
    struct stat status {};
    ASSERT_EQ(lstat("/dev/null", &status), 0);
    EXPECT_TRUE(S_ISCHR(status.st_mode));
    // --out /dev/stdout writes the plan onto the inherited standard output; the link stays a link.
    const test::CommandResult toStdout = test::runCmgp(shortPlan() + " --out /dev/stdout");
    EXPECT_TRUE(toStdout.exitCode == 0 || toStdout.exitCode == 2) << toStdout.err;
    EXPECT_EQ(nlohmann::json::parse(toStdout.out).at("format"), "cmgp-plan/1");
    EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST(Outputs, APipeIsWrittenStraightThrough) {
    const std::string dir = test::makeTempDir();
    const std::string fifo = dir + "/fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::string reader = "cat " + quoted(fifo) + " > " + quoted(dir + "/read") + " & ";
    const test::CommandResult result =
        runShell(reader + "\"$CMGP\" " + shortPlan() + " --out " + quoted(fifo) + "; code=$?; wait; exit $code");
    EXPECT_TRUE(result.exitCode == 0 || result.exitCode == 2) << result.err;
    EXPECT_EQ(nlohmann::json::parse(test::readFile(dir + "/read")).at("format"), "cmgp-plan/1");
    EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(Outputs, SymbolicLinksAreFollowedAndStayLinks) {
    const std::string dir = test::makeTempDir();
    const std::string target = test::writeFile(dir, "target.json", "old\n");
    fs::create_symlink("target.json", dir + "/link.json");
    fs::create_symlink("new.json", dir + "/dangling.json");
    for (const char* link : {"link.json", "dangling.json"}) {
        const test::CommandResult result = test::runCmgp(shortPlan() + " --out " + quoted(dir + "/" + link));
        EXPECT_TRUE(result.exitCode == 0 || result.exitCode == 2) << result.err;
        EXPECT_TRUE(fs::is_symlink(dir + "/" + link)) << link;
    }
    EXPECT_EQ(nlohmann::json::parse(test::readFile(target)).at("format"), "cmgp-plan/1");
    EXPECT_EQ(nlohmann::json::parse(test::readFile(dir + "/new.json")).at("format"), "cmgp-plan/1");
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"dangling.json", "link.json", "new.json", "target.json"}));
}

TEST(Outputs, StandardOutputThatCannotBeWrittenIsExitOneWithOneLine) {
    const std::string p = problem01();
    const std::string dir = test::makeTempDir();
    const std::string plan = dir + "/p.json";
    const test::CommandResult planned = test::runCmgp(shortPlan() + " --out " + quoted(plan));
    ASSERT_TRUE(planned.exitCode == 0 || planned.exitCode == 2) << planned.err;
    for (const std::string& arguments :
         {shortPlan(), "check " + p + " " + quoted(plan), "contacts " + p + " --pose 2,1,0",
          "modes " + p + " --pose 2,1,0", std::string("plan --help")}) {
        for (const char* redirection : {" > /dev/full", " >&-"}) {
            const test::CommandResult result = runShell("\"$CMGP\" " + arguments + redirection);
            EXPECT_TRUE(isOneErrorLine(result, "standard output: cannot write: ")) << arguments << redirection;
        }
    }
}

TEST(Outputs, AWriteCutShortBySignalLeavesNoTemporaryFile) {
    // Under a file-size limit of 512 bytes (ulimit -f 1) the plan's write raises SIGXFSZ half way:
    // cmgp removes its temporary file and dies of the signal (the same handler as SIGINT, SIGTERM
    // and SIGHUP); the previous plan is kept.
    const std::string dir = test::makeTempDir();
    const std::string out = test::writeFile(dir, "plan.json", "previous plan\n");
    const test::CommandResult result =
        runShell("ulimit -f 1; exec \"$CMGP\" " + shortPlan() + " --out " + quoted(out) + " 2>/dev/null");
    EXPECT_EQ(result.exitCode, 128 + SIGXFSZ) << result.err;
    EXPECT_EQ(test::readFile(out), "previous plan\n");
    EXPECT_EQ(entries(dir), std::vector<std::string>{"plan.json"});
}

TEST(Outputs, HugeTimeLimitsAreHonoured) {
    // 1e10 s and 1e308 s once overflowed the deadline and stopped the planner before its first
    // iteration; now they mean "until another limit": 50 iterations grow the tree.
    for (const char* limit : {"1e10", "1e308"}) {
        const test::CommandResult result =
            test::runCmgp("plan " + problem01() + " --seed 1 --max-iterations 50 --quiet --time-limit " + limit);
        ASSERT_TRUE(result.exitCode == 0 || result.exitCode == 2) << limit << ": " << result.err;
        EXPECT_GT(nlohmann::json::parse(result.out).at("planner").at("tree_nodes").get<unsigned long>(), 1u) << limit;
    }
}

TEST(Outputs, AStockPlannersPlanIsWrittenWithItsVerdict) {
    // RRT samples contact modes at random; whatever it returns is written, with "valid" and one
    // {"step", "rule", "what"} per violation, and the exit code says whether it is solved and valid.
    const std::string dir = test::makeTempDir();
    const std::string out = dir + "/rrt.json";
    const std::string arguments = " --planner RRT --seed 1 --time-limit 2 --out " + quoted(out);
    const test::CommandResult result = test::runCmgp("plan " + problem01() + arguments);
    ASSERT_TRUE(result.exitCode == 0 || result.exitCode == 2) << result.err;
    const nlohmann::json plan = nlohmann::json::parse(test::readFile(out));
    const bool valid = plan.at("valid").get<bool>();
    EXPECT_EQ(valid, plan.at("violations").empty());
    for (const nlohmann::json& violation : plan.at("violations")) {
        EXPECT_LT(violation.at("step").get<std::size_t>(), plan.at("steps").size());
        EXPECT_FALSE(violation.at("rule").get<std::string>().empty());
        EXPECT_FALSE(violation.at("what").get<std::string>().empty());
    }
    EXPECT_EQ(result.exitCode, plan.at("solved").get<bool>() && valid ? 0 : 2);
    // The summary line says which, and names the first violation.
    const std::string verdict = valid ? "the plan is valid" : "the plan is invalid: ";
    EXPECT_NE(result.err.find(verdict), std::string::npos) << result.err;
    if (!valid) {
        const std::string first = "the first at step " + std::to_string(plan["violations"][0]["step"].get<int>()) +
                                  ": " + plan["violations"][0]["rule"].get<std::string>();
        EXPECT_NE(result.err.find(first), std::string::npos) << result.err;
    }
    // `cmgp check` agrees with the verdict the plan carries, and render draws it.
    const test::CommandResult checked = test::runCmgp("check " + problem01() + " " + quoted(out));
    EXPECT_EQ(checked.exitCode, valid ? 0 : 2) << checked.out;
    const test::CommandResult rendered =
        test::runCmgp("render " + problem01() + " " + quoted(out) + " --svg " + quoted(dir + "/rrt.svg"));
    EXPECT_EQ(rendered.exitCode, 0) << rendered.err;
    EXPECT_EQ(test::readFile(dir + "/rrt.svg").find("class=\"violation\"") != std::string::npos, !valid);
}

}  // namespace
}  // namespace cmgp
