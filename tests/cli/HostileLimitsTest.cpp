// Limits through the cmgp executable (issue 18): endless or oversized inputs, numbers whose derived
// quantities overflow, and counts the program cannot hold are each refused with exit 1 and ONE
// line "cmgp: error: <file>: <field>: <what>" on stderr; none crashes (SIGSEGV, bad_alloc, exit 3)
// or runs until memory or patience runs out.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// A cmgp run still going after this long is hung (every run below takes well under a second).
constexpr int kHangSeconds = 120;
// The input limit the tests set where they do not test the default [bytes].
constexpr const char* kSmallLimit = "1048576";

// Runs cmgp under timeout(1), with CMGP_MAX_INPUT_BYTES set to `limit` (unset when empty);
// exitCode is -1 when it died from a signal, 124 when it hung.
test::CommandResult runBounded(const std::string& arguments, const std::string& limit = kSmallLimit) {
    const std::string environment =
        limit.empty() ? "env -u CMGP_MAX_INPUT_BYTES " : "env CMGP_MAX_INPUT_BYTES='" + limit + "' ";
    return test::runCmgpBounded(arguments, kHangSeconds, environment);
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// Exit 1 and stderr exactly one line starting "cmgp: error: <start>".
::testing::AssertionResult isOneLineError(const test::CommandResult& result, const std::string& start) {
    if (result.exitCode != 1) return ::testing::AssertionFailure() << "exit " << result.exitCode << ": " << result.err;
    const std::string& err = result.err;
    if (err.empty() || err.back() != '\n' || err.find('\n') != err.size() - 1) {
        return ::testing::AssertionFailure() << "not exactly one line: \"" << err << "\"";
    }
    if (err.rfind("cmgp: error: " + start, 0) != 0) {
        return ::testing::AssertionFailure() << "expected \"cmgp: error: " << start << "\": " << err;
    }
    return ::testing::AssertionSuccess();
}

std::string tooLarge(const std::string& path, const std::string& limit) {
    return path + ": cannot read: larger than the input limit of " + limit + " bytes (set CMGP_MAX_INPUT_BYTES";
}

// A reference problem with the single occurrence of `from` replaced by `to`, written to `dir`.
std::string mutatedProblem(const std::string& dir, const std::string& stem, const std::string& from,
                           const std::string& to) {
    std::string text = test::readFile(test::problemPath(stem));
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return test::writeFile(dir, stem + "_mutated.yaml", text);
}

const std::string kProblem01 = "01_move_and_pivot_block";
const std::string kPlan = R"({"format": "cmgp-plan/1", "problem": "move_and_pivot_block", "solved": false, "steps": [)"
                          R"({"pose": [2.0, 1.0, 0.0], "fingers": [null, null], "env_contacts": [], "event": "start"}]})";

TEST(HostileLimits, EndlessInputsStopAtTheDefaultLimit) {
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "plan.json", kPlan);
    const std::string limit = std::to_string(std::size_t{256} << 20);
    EXPECT_TRUE(isOneLineError(runBounded("check /dev/zero " + quoted(plan), ""), tooLarge("/dev/zero", limit)));
    EXPECT_TRUE(isOneLineError(runBounded("check " + quoted(test::problemPath(kProblem01)) + " /dev/zero", ""),
                               tooLarge("/dev/zero", limit)));
}

TEST(HostileLimits, EverySubcommandRefusesInputsOverTheLimit) {
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "plan.json", kPlan);
    const std::string svg = dir + "/scene.svg";
    for (const std::string& arguments : std::vector<std::string>{"contacts /dev/zero --pose 0,0,0", "modes /dev/zero --pose 0,0,0", "plan /dev/zero --quiet",
          "render /dev/zero --svg " + quoted(svg), "bench /dev/zero --runs 1 --time-limit 1",
          "check /dev/zero " + quoted(plan)}) {
        EXPECT_TRUE(isOneLineError(runBounded(arguments), tooLarge("/dev/zero", kSmallLimit))) << arguments;
    }
    const std::string problem = test::problemPath(kProblem01);
    EXPECT_TRUE(isOneLineError(runBounded("contacts " + quoted(problem) + " --pose 2,1,0", "100"), tooLarge(problem, "100")));
    // A plan padded past a limit the problem is within.
    const std::size_t problemBytes = test::readFile(problem).size();
    const std::string padded = test::writeFile(dir, "padded.json", kPlan + std::string(problemBytes, ' '));
    const std::string limit = std::to_string(problemBytes);
    EXPECT_TRUE(isOneLineError(runBounded("check " + quoted(problem) + " " + quoted(padded), limit), tooLarge(padded, limit)));
    EXPECT_EQ(runBounded("check " + quoted(problem) + " " + quoted(plan), limit).exitCode, 0);
}

TEST(HostileLimits, AMalformedLimitIsAnError) {
    const std::string problem = test::problemPath(kProblem01);
    for (const std::string limit : {"0", "-1", "lots", "1e6"}) {
        EXPECT_TRUE(isOneLineError(runBounded("contacts " + quoted(problem) + " --pose 2,1,0", limit),
                                   "CMGP_MAX_INPUT_BYTES: expected a whole number of bytes >= 1, got \"" + limit + "\""));
    }
}

// The cases of issue 18: SIGSEGV (1e308), no contacts (1e300), exit 3 with two lines (mass,
// gravity), bad_alloc (a billion fingers); zero gravity and a frictionless table were exit 3 too.
TEST(HostileLimits, NumbersBeyondTheirRangesAreOneLineErrors) {
    const std::string dir = test::makeTempDir();
    struct Case {
        std::string stem, from, to, field;
    };
    const std::vector<Case> cases{
        {"03_unpacking", "size: [1.0, 2.0]", "size: [1.0e+308, 2.0]", "environment[1].box.size[0]: out of range"},
        {"07_narrow_passage_pushing", "size: [1.5, 6.5]", "size: [1.0e+308, 6.5]", "environment[1].box.size[0]: out of range"},
        {kProblem01, "size: [20.0, 3.0]", "size: [1e300, 3.0]", "environment[0].box.size[0]: out of range"},
        {kProblem01, "mass: 1.0", "mass: 1e308", "object.mass: out of range"},
        {kProblem01, "gravity: [0.0, -10.0]", "gravity: [0, -1e308]", "world.gravity[1]: out of range"},
        {kProblem01, "gravity: [0.0, -10.0]", "gravity: [0, 0]", "world.gravity: the weight m |g| = 0 N"},
        {kProblem01, "count: 2", "count: 1000000000", "fingers.count: at most 100 fingers"},
        {kProblem01, "bounds: [[0.0, 4.0]", "bounds: [[-1e308, 1e308]", "bounds[0][0]: out of range"},
        {kProblem01, "start: [2.0, 1.0, 0.0]", "start: [2.0, 1.0, 1e300]", "start[2]: out of range"},
        {"07_narrow_passage_pushing", "support: {max_force: 1.0, max_torque: 2.23606797749979}", "support: {friction: 0}",
         "world.support.friction: the support's f_max"},
    };
    for (const Case& c : cases) {
        const std::string problem = mutatedProblem(dir, c.stem, c.from, c.to);
        for (const std::string& command : {"contacts " + quoted(problem) + " --pose 2,1,0",
                                           "plan " + quoted(problem) + " --quiet --max-nodes 50"}) {
            EXPECT_TRUE(isOneLineError(runBounded(command), problem + ": " + c.field)) << c.to << ": " << command;
        }
    }
}

}  // namespace
}  // namespace cmgp
