// Regression tests through the cmgp executable: error messages that quote hostile text stay ONE
// line (control characters escaped by cmgp::singleLine), and a deeply nested plan value no longer
// crashes `cmgp check` (it was a SIGSEGV: PlanReader's describe() dumped the value recursively).
// Expected: exit 1, stderr exactly "cmgp: error: <file>: <field>: ..." on one line.

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

::testing::AssertionResult isOneLineError(const std::string& err, const std::string& file, const std::string& field) {
    const std::string prefix = "cmgp: error: " + file + ": ";
    if (err.empty() || err.back() != '\n' || err.find('\n') != err.size() - 1) {
        return ::testing::AssertionFailure() << "not exactly one line: \"" << err << "\"";
    }
    if (err.rfind(prefix + field, 0) != 0) return ::testing::AssertionFailure() << "expected " << prefix + field << ": " << err;
    return ::testing::AssertionSuccess();
}

const std::string kStep = R"({"pose": [2.0, 1.0, 0.0], "fingers": [null, null], "env_contacts": [], "event": "start"})";

std::string plan(const std::string& problem, const std::string& step) {
    return R"({"format": "cmgp-plan/1", "problem": ")" + problem + R"(", "solved": false, "steps": [)" + step + "]}";
}

TEST(HostileMessage, PlansQuotingLineBreaksOrNestingDeeplyAreOneLineErrors) {
    const std::string dir = test::makeTempDir();
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    std::string badEvent = kStep;
    badEvent.replace(badEvent.find("\"start\""), 7, R"("start\nmove")");
    const std::vector<std::pair<std::string, std::string>> cases{
        {R"({"format": "cmgp-plan/1", "a\nb": 1})", "a"},
        {plan("move_and_pivot_block", badEvent), "steps[0].event: "},
        {plan(R"(move\nand)", kStep), "problem: "},
        {R"({"format": )" + std::string(100000, '[') + std::string(100000, ']') + "}", "format: "},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string path = test::writeFile(dir, "plan" + std::to_string(i) + ".json", cases[i].first);
        const test::CommandResult result = test::runCmgp("check '" + problem + "' '" + path + "'");
        EXPECT_EQ(result.exitCode, 1) << i << ": " << result.err;
        EXPECT_TRUE(isOneLineError(result.err, path, cases[i].second)) << "case " << i;
    }
}

TEST(HostileMessage, ProblemsQuotingLineBreaksAreOneLineErrors) {
    const std::string dir = test::makeTempDir();
    std::string renamed = test::readFile(test::problemPath("01_move_and_pivot_block"));
    renamed.replace(renamed.find("name: move_and_pivot_block"), 26, "name: \"two\\nlines\"");
    const std::vector<std::pair<std::string, std::string>> cases{
        {"format: cmgp-problem/1\n\"a\\nb\": 1\n", "a"},
        {"format: \"cmgp-problem/1\\r\\n\"\n", "format: "},
        {renamed, "name: "},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string path = test::writeFile(dir, "p" + std::to_string(i) + ".yaml", cases[i].first);
        const test::CommandResult result = test::runCmgp("contacts '" + path + "' --pose 0,0,0");
        EXPECT_EQ(result.exitCode, 1) << i << ": " << result.err;
        EXPECT_TRUE(isOneLineError(result.err, path, cases[i].second)) << "case " << i;
    }
}

}  // namespace
}  // namespace cmgp
