// The cmgp executable end to end: `contacts`, `modes` and `plan` answers, exit codes and the
// one-line error format of docs/cli.md, determinism across processes, and that every plan
// `cmgp plan` writes passes `cmgp check`.

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <regex>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using test::problemPath;
using test::runCmgp;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The plan without its wall-clock time, the one field that differs between identical runs.
std::string withoutTime(std::string json) {
    return std::regex_replace(json, std::regex("\"time_s\": *[-0-9.eE+]+"), "\"time_s\":0");
}

TEST(CmgpContacts, Problem01StartHasTheTwoBottomCorners) {
    // contacts.md section 4, CLI: the block's two bottom corners (1, 0) and (3, 0), n = (0, 1), d = 0.
    const auto r = runCmgp("contacts " + quoted(problemPath("01_move_and_pivot_block")) + " --pose 2,1,0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    ASSERT_EQ(json.at("contacts").size(), 2u);
    std::vector<double> xs;
    for (const auto& c : json["contacts"]) {
        EXPECT_NEAR(c["point"][1].get<double>(), 0.0, 1e-12);
        EXPECT_NEAR(c["normal"][0].get<double>(), 0.0, 1e-12);
        EXPECT_NEAR(c["normal"][1].get<double>(), 1.0, 1e-12);
        EXPECT_NEAR(c["distance"].get<double>(), 0.0, 1e-12);
        xs.push_back(c["point"][0].get<double>());
    }
    std::sort(xs.begin(), xs.end());
    EXPECT_NEAR(xs[0], 1.0, 1e-12);
    EXPECT_NEAR(xs[1], 3.0, 1e-12);
}

TEST(CmgpContacts, AnswersForEveryReferenceProblemStart) {
    for (const std::string& path : test::referenceProblemPaths()) {
        const std::string yaml = test::readFile(path);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(yaml, m, std::regex("start: \\[([^\\]]*)\\]"))) << path;
        const std::string pose = std::regex_replace(m[1].str(), std::regex(" "), "");
        const auto r = runCmgp("contacts " + quoted(path) + " --pose " + pose);
        EXPECT_EQ(r.exitCode, 0) << path << ": " << r.err;
        EXPECT_NO_THROW((void)nlohmann::json::parse(r.out).at("contacts")) << path;
    }
}

TEST(CmgpModes, BlockOnTheTableHasTheTenModesOfE2) {
    // mechanics.md E2: ff fs ll ls rr rs sf sl sr ss (contact order may differ; count and
    // membership of the symmetric ones are order-independent).
    const auto r = runCmgp("modes " + quoted(problemPath("01_move_and_pivot_block")) + " --pose 2,1,0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json.at("contacts").size(), 2u);
    std::set<std::vector<std::string>> modes;
    for (const auto& mode : json.at("modes")) modes.insert(mode.get<std::vector<std::string>>());
    EXPECT_EQ(modes.size(), 10u);
    for (const auto& expected : std::vector<std::vector<std::string>>{{"fixed", "fixed"},
                                                                      {"left-slide", "left-slide"},
                                                                      {"right-slide", "right-slide"},
                                                                      {"separate", "separate"}}) {
        EXPECT_EQ(modes.count(expected), 1u);
    }
    EXPECT_EQ(modes.count({"right-slide", "left-slide"}), 0u);  // the face slides rigidly
}

TEST(CmgpCli, BadUsageIsOneErrorLineAndExitOne) {
    const std::string p = quoted(problemPath("01_move_and_pivot_block"));
    struct Case {
        std::string arguments;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"contacts " + p + " --pose 1,2", "cmgp: error: --pose: expected X,Y,THETA"},
        {"contacts " + p + " --pose 1,2,x", "cmgp: error: --pose: \"x\" is not a finite number"},
        {"contacts " + p, "cmgp: error: --pose: required"},
        {"contacts /nonexistent.yaml --pose 0,0,0", "cmgp: error: /nonexistent.yaml: "},
        {"modes " + p + " --pose 0,0,0 --bogus", "cmgp: error: --bogus: unknown option"},
        {"frobnicate", "cmgp: error: frobnicate: unknown subcommand"},
        {"plan " + p + " --set goal_bais=0.1", "cmgp: error: --set goal_bais: ContactModeRRT has no parameter"},
        {"plan " + p + " --set goal_bias", "cmgp: error: --set: expected KEY=VALUE"},
        {"plan " + p + " --set goal_bias=2", "cmgp: error: --set goal_bias: goal_bias: must be in [0, 1], got 2"},
        {"plan " + p + " --planner Nope", "cmgp: error: --planner: unknown planner \"Nope\""},
        {"plan " + p + " --out " + p, "refusing to overwrite an input"},
        {"plan " + p + " --seed 0", "cmgp: error: --seed: \"0\" is not an integer in [1, 18446744073709551615]"},
        {"plan " + p + " --simplify-time -1", "cmgp: error: --simplify-time: must be >= 0 seconds, got -1"},
        {"plan " + p + " --simplify-time x", "cmgp: error: --simplify-time: \"x\" is not a finite number"},
        {"plan " + p + " --objective shortest", "cmgp: error: --objective: unknown objective \"shortest\""},
        {"plan " + p + " --optimize --time-limit 1e9", "cmgp: error: --optimize: needs a time limit"},
        {"plan " + p + " --optimize --threads 2", "cmgp: error: --threads: not with --optimize"},
        {"plan " + p + " --simplify-time inf", "cmgp: error: --simplify-time: \"inf\" is not a finite number"},
    };
    for (const Case& c : cases) {
        const auto r = runCmgp(c.arguments);
        EXPECT_EQ(r.exitCode, 1) << c.arguments << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\nstderr: " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.arguments << "\nstderr: " << r.err;
    }
}

TEST(CmgpCli, EverySubcommandHasHelp) {
    for (const char* command : {"plan", "check", "contacts", "modes", "render", "bench"}) {
        const auto r = runCmgp(std::string(command) + " --help");
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_NE(r.out.find(std::string("usage: cmgp ") + command), std::string::npos) << command;
    }
    EXPECT_EQ(runCmgp("--help").exitCode, 0);
    EXPECT_EQ(runCmgp("").exitCode, 1);
}

TEST(CmgpCli, TopLevelHelpDescribesEverySubcommandInOneLine) {
    const auto r = runCmgp("--help");
    ASSERT_EQ(r.exitCode, 0);
    for (const char* command : {"plan", "check", "contacts", "modes", "render", "bench"}) {
        EXPECT_TRUE(std::regex_search(r.out, std::regex(std::string("\n  ") + command + " +[a-z][^\n]{10,}\n")))
            << command << "\n" << r.out;
    }
}

TEST(CmgpCli, PlanHelpListsTheSetKeysWithTheirRanges) {
    const auto r = runCmgp("plan --help");
    ASSERT_EQ(r.exitCode, 0);
    for (const char* line : {"goal_bias +\\[0, 1\\]", "rotation_weight +\\(0, inf\\)",
                             "relocation_attempts +\\[0, 4294967295\\]", "duplicate_distance +\\[0, inf\\)",
                             "stability_margin_threshold +\\(-inf, inf\\)", "contact_band +\\[1e-06, 0.01\\]",
                             "max_penetration +\\[1e-07, 0.0019\\]", "force_regularization +\\[1e-09, 0.1\\]"}) {
        EXPECT_TRUE(std::regex_search(r.out, std::regex(std::string("\n  ") + line + "\n"))) << line << "\n" << r.out;
    }
}

TEST(CmgpCli, VersionNamesCmgpAndOmpl) {
    const auto r = runCmgp("--version");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::regex_match(r.out, std::regex("cmgp [0-9]+\\.[0-9]+\\.[0-9]+ \\(OMPL 1\\.5\\.2\\)\n"))) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(CmgpPlan, SolvesProblem01DeterministicallyAndThePlanPassesCheck) {
    const std::string dir = test::makeTempDir();
    const std::string problem = quoted(problemPath("01_move_and_pivot_block"));
    const std::string args = "plan " + problem + " --seed 7 --max-iterations 400 --quiet --out ";
    const auto first = runCmgp(args + quoted(dir + "/a.json"));
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const auto second = runCmgp(args + quoted(dir + "/b.json"));
    ASSERT_EQ(second.exitCode, 0) << second.err;
    const std::string a = test::readFile(dir + "/a.json");
    EXPECT_EQ(withoutTime(a), withoutTime(test::readFile(dir + "/b.json")));
    const auto json = nlohmann::json::parse(a);
    EXPECT_EQ(json.at("format"), "cmgp-plan/1");
    EXPECT_EQ(json.at("problem"), "move_and_pivot_block");
    EXPECT_TRUE(json.at("solved").get<bool>());
    EXPECT_EQ(json.at("planner").at("seed"), 7);
    EXPECT_EQ(json.at("steps").front().at("event"), "start");
    const auto check = runCmgp("check " + problem + " " + quoted(dir + "/a.json"));
    EXPECT_EQ(check.exitCode, 0) << check.out << check.err;
}

// The simplifier runs by default and reports before and after in the planner block; the plan it
// writes is the simplified one (never longer) and passes check; --simplify-time 0 writes the
// planner's own path, which is the "before" of the simplified run.
TEST(CmgpPlan, SimplifiesByDefaultAndReportsBeforeAndAfter) {
    const std::string dir = test::makeTempDir();
    const std::string problem = quoted(problemPath("01_move_and_pivot_block"));
    const std::string args = "plan " + problem + " --seed 3 --max-iterations 400 --quiet --out ";
    const auto simplified = runCmgp(args + quoted(dir + "/s.json"));
    ASSERT_EQ(simplified.exitCode, 0) << simplified.err;
    const auto raw = runCmgp(args + quoted(dir + "/r.json") + " --simplify-time 0");
    ASSERT_EQ(raw.exitCode, 0) << raw.err;
    const auto s = nlohmann::json::parse(test::readFile(dir + "/s.json"));
    const auto r = nlohmann::json::parse(test::readFile(dir + "/r.json"));
    EXPECT_FALSE(r.at("planner").contains("simplification"));
    const auto& report = s.at("planner").at("simplification");
    const auto length = [](const nlohmann::json& plan) {
        double total = 0.0;
        const auto& steps = plan.at("steps");
        for (std::size_t k = 1; k < steps.size(); ++k) {
            for (int i = 0; i < 3; ++i) {
                total += std::abs(steps[k].at("pose")[i].get<double>() - steps[k - 1].at("pose")[i].get<double>());
            }
        }
        return total;
    };
    EXPECT_NEAR(report.at("before").at("length").get<double>(), length(r), 1e-9);
    EXPECT_NEAR(report.at("after").at("length").get<double>(), length(s), 1e-9);
    EXPECT_LE(length(s), length(r) + 1e-9);
    EXPECT_LE(report.at("after").at("relocations").get<int>(), report.at("before").at("relocations").get<int>());
    EXPECT_TRUE(s.at("valid").get<bool>());
    const auto check = runCmgp("check " + problem + " " + quoted(dir + "/s.json"));
    EXPECT_EQ(check.exitCode, 0) << check.out << check.err;
}

TEST(CmgpPlan, PlansWithModeGuidedRRTByName) {
    const std::string dir = test::makeTempDir();
    const auto r = runCmgp("plan " + quoted(problemPath("01_move_and_pivot_block")) +
                           " --planner ModeGuidedRRT --seed 1 --time-limit 0.5 --quiet --out " + quoted(dir + "/p.json"));
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 2) << r.err;
    const auto json = nlohmann::json::parse(test::readFile(dir + "/p.json"));
    EXPECT_EQ(json.at("planner").at("name"), "ModeGuidedRRT");
}

TEST(CmgpPlan, UnsolvedRunsWriteAPartialPlanAndExitTwo) {
    const std::string dir = test::makeTempDir();
    const std::string problem = quoted(problemPath("06_inhand_t_shape"));
    const auto r = runCmgp("plan " + problem + " --seed 3 --max-iterations 1 --quiet --out " + quoted(dir + "/p.json"));
    ASSERT_EQ(r.exitCode, 2) << r.err;
    const auto json = nlohmann::json::parse(test::readFile(dir + "/p.json"));
    EXPECT_FALSE(json.at("solved").get<bool>());
    EXPECT_GE(json.at("steps").size(), 1u);
    const auto check = runCmgp("check " + problem + " " + quoted(dir + "/p.json"));
    EXPECT_EQ(check.exitCode, 0) << check.out << check.err;
}

TEST(CmgpPlan, WritesTheFigureAndTheViewer) {
    const std::string dir = test::makeTempDir();
    const auto r = runCmgp("plan " + quoted(problemPath("01_move_and_pivot_block")) +
                           " --seed 3 --max-iterations 400 --quiet --out " + quoted(dir + "/p.json") + " --svg " +
                           quoted(dir + "/p.svg") + " --html " + quoted(dir + "/p.html"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(test::readFile(dir + "/p.json")).at("valid").get<bool>());
    const std::string svg = test::readFile(dir + "/p.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find(">valid</text>"), std::string::npos);
    const std::string html = test::readFile(dir + "/p.html");
    EXPECT_NE(html.find("<html"), std::string::npos);
    EXPECT_NE(html.find("; valid</p>"), std::string::npos);
}

}  // namespace
}  // namespace cmgp
