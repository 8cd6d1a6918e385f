// Hostile input through the cmgp executable:
// - every malformed plan file given to `cmgp check` exits 1 with exactly ONE line on stderr,
//   "cmgp: error: <plan file>: <field>: <what>", naming the field, and nothing on stdout
//   (docs/cli.md, docs/plan-format.md; the reader's contract is io/PlanReader.h);
// - extreme but valid problems (a 2 mm and a 2 km scene, mu = 0, 2000 obstacles, identical pieces,
//   collinear vertices, sliver polygons) are either handled (`contacts` answers with finite numbers,
//   `plan` writes a plan that `cmgp check` accepts) or rejected with one line naming the file; never
//   a crash (a signal or exit 3) or a hang;
// - output is never truncated: a failing write leaves no file (and no temporary file) behind, an
//   interrupted run leaves an existing plan as it was, and --out never overwrites the problem file,
//   however it is spelled.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

namespace fs = std::filesystem;

// A cmgp run still going after this long is hung (the runs below take seconds).
constexpr int kHangSeconds = 300;
// Runs cmgp under timeout(1); exitCode is -1 when it died from a signal, 124 when it hung.
test::CommandResult runCmgpBounded(const std::string& arguments) { return test::runCmgpBounded(arguments, kHangSeconds); }

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// stderr is exactly one line "cmgp: error: <file>: ..." containing `field`.
::testing::AssertionResult isOneLineError(const std::string& err, const std::string& file, const std::string& field) {
    const std::string prefix = "cmgp: error: " + file + ": ";
    if (err.empty() || err.back() != '\n' || err.find('\n') != err.size() - 1) {
        return ::testing::AssertionFailure() << "not exactly one line: \"" << err << "\"";
    }
    if (err.rfind(prefix, 0) != 0) return ::testing::AssertionFailure() << "does not start with " << prefix << ": " << err;
    if (err.find(field, prefix.size()) == std::string::npos) {
        return ::testing::AssertionFailure() << "does not name " << field << ": " << err;
    }
    return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// Malformed plans

constexpr const char* kHeader = R"("format": "cmgp-plan/1", "problem": "move_and_pivot_block", "solved": false)";
constexpr const char* kStartStep = R"({"pose": [2.0, 1.0, 0.0], "fingers": [null, null], "env_contacts": [], "event": "start"})";
constexpr const char* kPlanner =
    R"("planner": {"name": "ContactModeRRT", "seed": 7, "time_s": 0.5, "tree_nodes": 3, "parameters": {"goal_bias": "0.5"}})";

std::string planWithSteps(const std::string& steps) { return std::string("{") + kHeader + R"(, "steps": [)" + steps + "]}"; }
std::string planWithStep(const std::string& step) { return planWithSteps(step); }
std::string planWithPlanner(const std::string& planner) {
    return std::string("{") + kHeader + ", " + planner + R"(, "steps": [)" + kStartStep + "]}";
}
// The start step with `replacement` in place of `field`'s value ("pose", "fingers", ...).
std::string stepWith(const std::string& field, const std::string& replacement) {
    std::string step = kStartStep;
    const std::regex value("\"" + field + "\": (\\[[^\\]]*\\]|\"[a-z]*\")");
    return std::regex_replace(step, value, "\"" + field + "\": " + replacement, std::regex_constants::format_first_only);
}

struct MalformedPlan {
    std::string name;
    std::string json;
    std::string field;  ///< what the one-line message must name
};

std::vector<MalformedPlan> malformedPlans() {
    const std::string deep(100000, '[');
    return {
        {"empty file", "", "parse error"},
        {"truncated", "{\"format\": \"cmgp-plan/1\", \"steps\": [", "parse error at line 1"},
        {"binary garbage", std::string("\x00\xff\xfe{\x01", 5), "parse error"},
        {"invalid utf-8 in a string", std::string("{\"format\": \"cmgp-plan/1\xc3\x28\"}"), "parse error"},
        {"nan literal", planWithStep(stepWith("pose", "[NaN, 1.0, 0.0]")), "parse error"},
        {"top level list", "[]", "expected an object"},
        {"missing format", R"({"problem": "move_and_pivot_block", "solved": false, "steps": []})", "format: missing"},
        {"wrong format", R"({"format": "cmgp-plan/2", "problem": "p", "solved": false, "steps": []})", "format: "},
        {"format not a string", R"({"format": 1, "problem": "p", "solved": false, "steps": []})", "format: "},
        {"unknown top-level key", std::string("{") + kHeader + R"(, "stpes": [], "steps": [)" + kStartStep + "]}",
         "stpes: unknown key"},
        {"duplicate key", std::string("{") + kHeader + R"(, "solved": true, "steps": [)" + kStartStep + "]}",
         "solved: duplicate key"},
        {"missing problem", R"({"format": "cmgp-plan/1", "solved": false, "steps": []})", "problem: missing"},
        {"solved not a boolean",
         std::string(R"({"format": "cmgp-plan/1", "problem": "move_and_pivot_block", "solved": "yes", "steps": [)") +
             kStartStep + "]}",
         "solved: "},
        {"no steps", planWithSteps(""), "steps: "},
        {"steps not a list", std::string("{") + kHeader + R"(, "steps": {}})", "steps: "},
        {"null step", planWithSteps("null"), "steps[0]: "},
        {"pose of two numbers", planWithStep(stepWith("pose", "[2.0, 1.0]")), "steps[0].pose: "},
        {"pose with a string", planWithStep(stepWith("pose", "[2.0, \"1\", 0.0]")), "steps[0].pose: "},
        {"pose out of double range", planWithStep(stepWith("pose", "[1e400, 1.0, 0.0]")), "steps[0].pose"},
        {"second step bad", planWithSteps(std::string(kStartStep) + ", " + stepWith("event", "\"jump\"")),
         "steps[1].event: "},
        {"fingers not a list", planWithStep(stepWith("fingers", "3")), "steps[0].fingers: "},
        {"finger of one number", planWithStep(stepWith("fingers", "[[1.0], null]")), "steps[0].fingers[0]: "},
        {"finger_forces count",
         R"({)" + std::string(kHeader) +
             R"(, "steps": [{"pose": [2.0, 1.0, 0.0], "fingers": [[-1.0, 0.0], null], "finger_forces": [[1.0, 0.0]], "env_contacts": [], "event": "start"}]})",
         "steps[0].finger_forces: "},
        {"force on an absent finger",
         R"({)" + std::string(kHeader) +
             R"(, "steps": [{"pose": [2.0, 1.0, 0.0], "fingers": [[-1.0, 0.0], null], "finger_forces": [null, [1.0, 0.0]], "env_contacts": [], "event": "start"}]})",
         "steps[0].finger_forces[1]: "},
        {"missing env_contacts",
         planWithStep(R"({"pose": [2.0, 1.0, 0.0], "fingers": [null, null], "event": "start"})"),
         "steps[0].env_contacts: missing"},
        {"contact normal not unit",
         planWithStep(stepWith("env_contacts",
                               R"([{"point": [1.0, 0.0], "normal": [0.0, 2.0], "mode": "fixed"}])")),
         "steps[0].env_contacts[0].normal: "},
        {"contact mode unknown",
         planWithStep(stepWith("env_contacts",
                               R"([{"point": [1.0, 0.0], "normal": [0.0, 1.0], "mode": "sliding"}])")),
         "steps[0].env_contacts[0].mode: "},
        {"contact unknown key",
         planWithStep(stepWith("env_contacts",
                               R"([{"point": [1.0, 0.0], "normal": [0.0, 1.0], "mode": "fixed", "depth": 0}])")),
         "steps[0].env_contacts[0].depth: unknown key"},
        {"contact force of three numbers",
         planWithStep(stepWith("env_contacts",
                               R"([{"point": [1.0, 0.0], "normal": [0.0, 1.0], "mode": "fixed", "force": [1, 2, 3]}])")),
         "steps[0].env_contacts[0].force: "},
        {"unknown event", planWithStep(stepWith("event", "\"teleport\"")), "steps[0].event: "},
        {"missing event", planWithStep(R"({"pose": [2.0, 1.0, 0.0], "fingers": [null, null], "env_contacts": []})"),
         "steps[0].event: missing"},
        {"negative seed", planWithPlanner(std::regex_replace(kPlanner, std::regex("\"seed\": 7"), "\"seed\": -7")),
         "planner.seed: "},
        {"fractional tree_nodes",
         planWithPlanner(std::regex_replace(kPlanner, std::regex("\"tree_nodes\": 3"), "\"tree_nodes\": 1.5")),
         "planner.tree_nodes: "},
        {"negative time",
         planWithPlanner(std::regex_replace(kPlanner, std::regex("\"time_s\": 0.5"), "\"time_s\": -1")),
         "planner.time_s: "},
        {"parameter not a string",
         planWithPlanner(std::regex_replace(kPlanner, std::regex("\"0.5\""), "0.5")), "planner.parameters.goal_bias: "},
        {"planner without name", planWithPlanner(std::regex_replace(kPlanner, std::regex("\"name\": \"ContactModeRRT\", "), "")),
         "planner.name: missing"},
        {"newline in an unknown key", std::string("{") + kHeader + R"(, "a\nb": 1, "steps": [)" + kStartStep + "]}",
         "unknown key"},
        {"newline in an event", planWithStep(stepWith("event", R"("start\nmove")")), "steps[0].event: "},
        {"newline in the problem name",
         std::string(R"({"format": "cmgp-plan/1", "problem": "move\nand", "solved": false, "steps": [)") + kStartStep +
             "]}",
         "problem: "},
        {"deeply nested value", std::string(R"({"format": )") + deep + std::string(100000, ']') + "}", "format: "},
        {"valid not a boolean", std::string("{") + kHeader + R"(, "valid": "yes", "steps": [)" + kStartStep + "]}",
         "valid: "},
        {"violations not a list",
         std::string("{") + kHeader + R"(, "valid": false, "violations": {}, "steps": [)" + kStartStep + "]}",
         "violations: "},
    };
}

TEST(HostileInput, EveryMalformedPlanIsOneLineNamingFileAndField) {
    const std::string dir = test::makeTempDir();
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    const std::vector<MalformedPlan> cases = malformedPlans();
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string plan = test::writeFile(dir, "plan" + std::to_string(i) + ".json", cases[i].json);
        const test::CommandResult result = runCmgpBounded("check " + quoted(problem) + " " + quoted(plan));
        EXPECT_EQ(result.exitCode, 1) << cases[i].name << "\n" << result.out << result.err;
        EXPECT_TRUE(result.out.empty()) << cases[i].name << ": " << result.out;
        EXPECT_TRUE(isOneLineError(result.err, plan, cases[i].field)) << cases[i].name;
    }
}

TEST(HostileInput, APlansOwnVerdictIsNeverTrusted) {
    // The start step 0.5 m inside the table, in a plan that claims to be valid: check rejects it
    // (exit 2, penetration at step 0) and render marks it.
    const std::string dir = test::makeTempDir();
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    const std::string sunk = std::regex_replace(std::string(kStartStep), std::regex("\\[2\\.0, 1\\.0, 0\\.0\\]"),
                                                "[2.0, 0.5, 0.0]");
    const std::string lying =
        std::string("{") + kHeader + R"(, "valid": true, "violations": [], "steps": [)" + sunk + "]}";
    const std::string plan = test::writeFile(dir, "lying.json", lying);
    const test::CommandResult checked = runCmgpBounded("check " + quoted(problem) + " " + quoted(plan));
    EXPECT_EQ(checked.exitCode, 2) << checked.out << checked.err;
    EXPECT_NE(checked.out.find("step 0: penetration: "), std::string::npos) << checked.out;
    const std::string svg = dir + "/lying.svg";
    const test::CommandResult rendered =
        runCmgpBounded("render " + quoted(problem) + " " + quoted(plan) + " --svg " + quoted(svg));
    EXPECT_EQ(rendered.exitCode, 0) << rendered.err;
    EXPECT_NE(test::readFile(svg).find("<polygon class=\"violation\" data-step=\"0\""), std::string::npos);
}

TEST(HostileInput, UnreadablePlanPathsAreOneLineErrors) {
    const std::string dir = test::makeTempDir();
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    fs::create_directory(dir + "/a_directory.json");
    for (const std::string& plan : {dir + "/a_directory.json", dir + "/missing.json"}) {
        const test::CommandResult result = runCmgpBounded("check " + quoted(problem) + " " + quoted(plan));
        EXPECT_EQ(result.exitCode, 1) << plan << "\n" << result.err;
        EXPECT_TRUE(isOneLineError(result.err, plan, "cannot read")) << plan;
    }
}

// Problem files whose keys or values hold line breaks, or that nest past yaml-cpp's depth limit:
// still one line naming the file.
TEST(HostileInput, HostileProblemFilesAreOneLineErrors) {
    const std::string dir = test::makeTempDir();
    const std::string problem01 = test::readFile(test::problemPath("01_move_and_pivot_block"));
    const std::vector<std::pair<std::string, std::string>> cases{
        {"format: cmgp-problem/1\n\"a\\nb\": 1\n", "a"},
        {"format: \"cmgp-problem/1\\r\\n\"\n", "format: "},
        {std::regex_replace(problem01, std::regex("name: move_and_pivot_block"), "name: \"two\\nlines\""), "name: "},
        {"format: " + std::string(5000, '[') + std::string(5000, ']') + "\n", ""},
        {std::string("\xef\xbb\xbf\x00\x01garbage", 12), ""},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string problem = test::writeFile(dir, "p" + std::to_string(i) + ".yaml", cases[i].first);
        const test::CommandResult result = runCmgpBounded("contacts " + quoted(problem) + " --pose 0,0,0");
        EXPECT_EQ(result.exitCode, 1) << i << ": " << result.err;
        EXPECT_TRUE(result.out.empty()) << i;
        EXPECT_TRUE(isOneLineError(result.err, problem, cases[i].second)) << "case " << i;
    }
}

// ---------------------------------------------------------------------------------------------
// Extreme but valid problems

// Problem 01 with every length multiplied by `s` (the block is 2 s wide, the table 20 s).
std::string scaledBlockProblem(double s, const std::string& name) {
    std::ostringstream y;
    y.precision(17);
    y << "format: cmgp-problem/1\nname: " << name << "\nworld: {type: vertical, gravity: [0.0, -10.0]}\n"
      << "object:\n  pieces:\n    - [[" << -s << ", " << -s << "], [" << s << ", " << -s << "], [" << s << ", " << s
      << "], [" << -s << ", " << s << "]]\n  mass: 1.0\n"
      << "environment:\n  - {name: table, box: {center: [0.0, " << -1.5 * s << "], size: [" << 20 * s << ", " << 3 * s
      << "], angle: 0.0}}\n"
      << "friction: {environment: 0.3, manipulator: 0.8}\n"
      << "fingers: {count: 2, radius: " << 0.15 * s << ", max_normal_force: 6.0}\n"
      << "start: [" << 2 * s << ", " << s << ", 0.0]\n"
      << "goal: {pose: [" << 2 * s << ", " << s << ", -1.5707963267948966], tolerance: [" << 0.632 * s << ", "
      << 0.632 * s << ", 0.0632]}\n"
      << "bounds: [[0.0, " << 4 * s << "], [0.0, " << 4 * s << "], [-6.283185307179586, 6.283185307179586]]\n";
    return y.str();
}

// Problem 01's file with one line replaced (by its leading text).
std::string problem01With(const std::string& linePrefix, const std::string& replacement) {
    std::istringstream in(test::readFile(test::problemPath("01_move_and_pivot_block")));
    std::string line, out;
    bool replaced = false;
    while (std::getline(in, line)) {
        if (!replaced && line.rfind(linePrefix, 0) == 0) {
            out += replacement + "\n";
            replaced = true;
        } else {
            out += line + "\n";
        }
    }
    EXPECT_TRUE(replaced) << linePrefix;
    return out;
}

std::string manyObstaclesProblem(int count) {
    // Small boxes in rows of 50 above the start, clear of the block ([1, 3] x [0, 2]) and of its
    // rotation toward the goal (radius sqrt(2) about (2, 1)), beside the table.
    std::ostringstream boxes;
    boxes << "  - {name: table, box: {center: [0.0, -1.5], size: [20.0, 3.0], angle: 0.0}}";
    for (int k = 0; k < count; ++k) {
        const double x = -10.0 + 0.4 * (k % 50);
        const double y = 3.0 + 0.4 * (k / 50);
        boxes << "\n  - {box: {center: [" << x << ", " << y << "], size: [0.1, 0.1], angle: " << 0.01 * k << "}}";
    }
    return problem01With("  - {name: table", boxes.str());
}

struct ExtremeProblem {
    std::string name;
    std::string yaml;
};

std::vector<ExtremeProblem> extremeProblems() {
    return {
        {"tiny", scaledBlockProblem(1e-3, "tiny_block")},
        {"huge", scaledBlockProblem(1e3, "huge_block")},
        {"frictionless", problem01With("friction:", "friction: {environment: 0.0, manipulator: 0.0}")},
        {"frictionless_environment", problem01With("friction:", "friction: {environment: 0.0, manipulator: 0.8}")},
        {"many_obstacles", manyObstaclesProblem(2000)},
        {"identical_pieces", problem01With("    - [[-1.0, -1.0]",
                                           "    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]\n"
                                           "    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]")},
        {"identical_obstacles", problem01With("  - {name: table",
                                              "  - {name: table, box: {center: [0.0, -1.5], size: [20.0, 3.0], angle: 0.0}}\n"
                                              "  - {name: table2, box: {center: [0.0, -1.5], size: [20.0, 3.0], angle: 0.0}}")},
        {"touching_pieces", problem01With("    - [[-1.0, -1.0]",
                                          "    - [[-1.0, -1.0], [0.0, -1.0], [0.0, 1.0], [-1.0, 1.0]]\n"
                                          "    - [[0.0, -1.0], [1.0, -1.0], [1.0, 1.0], [0.0, 1.0]]")},
        {"collinear_vertices",
         problem01With("    - [[-1.0, -1.0]", "    - [[-1.0, -1.0], [0.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]")},
        {"repeated_vertex",
         problem01With("    - [[-1.0, -1.0]", "    - [[-1.0, -1.0], [1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]")},
        {"sliver_obstacle", problem01With("  - {name: table",
                                          "  - {name: table, box: {center: [0.0, -1.5], size: [20.0, 3.0], angle: 0.0}}\n"
                                          "  - {name: sliver, polygon: [[3.5, 0.0], [6.0, 0.0], [6.0, 1e-9]]}")},
        {"sliver_object", problem01With("    - [[-1.0, -1.0]", "    - [[-1.0, -1.0], [1.0, -1.0], [1.0, -0.999999999]]")},
    };
}

// Every number in a JSON value is finite (nlohmann writes non-finite doubles as null).
bool allFinite(const nlohmann::json& value) {
    if (value.is_null()) return false;
    if (value.is_number()) return std::isfinite(value.get<double>());
    if (value.is_array() || value.is_object()) {
        for (const auto& item : value) {
            if (!allFinite(item)) return false;
        }
    }
    return true;
}

TEST(HostileInput, ExtremeProblemsAreHandledOrRejectedWithAReason) {
    const std::string dir = test::makeTempDir();
    int handled = 0;
    for (const ExtremeProblem& extreme : extremeProblems()) {
        SCOPED_TRACE(extreme.name);
        const std::string problem = test::writeFile(dir, extreme.name + ".yaml", extreme.yaml);
        // contacts at the start pose (read back from the file's start line).
        std::smatch start;
        ASSERT_TRUE(std::regex_search(extreme.yaml, start, std::regex("\nstart: \\[([^,]+), ([^,]+), ([^\\]]+)\\]")));
        const std::string pose = std::string(start[1]) + "," + std::string(start[2]) + "," + std::string(start[3]);
        const test::CommandResult contacts = runCmgpBounded("contacts " + quoted(problem) + " --pose " + pose);
        ASSERT_TRUE(contacts.exitCode == 0 || contacts.exitCode == 1) << contacts.exitCode << ": " << contacts.err;
        if (contacts.exitCode == 1) {
            EXPECT_TRUE(isOneLineError(contacts.err, problem, "")) << contacts.err;
            std::cout << extreme.name << ": rejected: " << contacts.err;
            continue;
        }
        const nlohmann::json answer = nlohmann::json::parse(contacts.out);
        ASSERT_TRUE(answer.contains("contacts")) << contacts.out;
        EXPECT_TRUE(allFinite(answer)) << contacts.out;

        const std::string plan = dir + "/" + extreme.name + ".json";
        const test::CommandResult planned = runCmgpBounded(
            "plan " + quoted(problem) + " --seed 3 --max-iterations 10 --time-limit 120 --quiet --out " + quoted(plan));
        ASSERT_TRUE(planned.exitCode == 0 || planned.exitCode == 1 || planned.exitCode == 2)
            << planned.exitCode << ": " << planned.err;
        if (planned.exitCode == 1) {
            EXPECT_TRUE(isOneLineError(planned.err, problem, "")) << planned.err;
            EXPECT_FALSE(fs::exists(plan));
            std::cout << extreme.name << ": contacts answered (" << answer["contacts"].size()
                      << "), plan rejected: " << planned.err;
            continue;
        }
        const test::CommandResult checked = runCmgpBounded("check " + quoted(problem) + " " + quoted(plan));
        EXPECT_EQ(checked.exitCode, 0) << checked.out << checked.err;
        ++handled;
        std::cout << extreme.name << ": contacts answered (" << answer["contacts"].size() << "), plan "
                  << (planned.exitCode == 0 ? "solved" : "written unsolved") << ", check " << checked.exitCode << "\n";
    }
    EXPECT_GT(handled, 0);
}

// ---------------------------------------------------------------------------------------------
// Atomic output

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string planArguments(const std::string& problem, const std::string& out) {
    return "plan " + quoted(problem) + " --seed 1 --max-iterations 5 --time-limit 120 --quiet --out " + quoted(out);
}

TEST(HostileInput, FailingWritesLeaveNoFileBehind) {
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    // The destination's name is too long for the file system (the temporary file cannot be made),
    // or is an existing directory (the final rename fails): exit 1, one line naming the path, and
    // the directory holds what it held before.
    const std::string dir = test::makeTempDir();
    fs::create_directory(dir + "/taken.json");
    for (const std::string& out : {dir + "/" + std::string(300, 'p') + ".json", dir + "/taken.json"}) {
        const std::vector<std::string> before = entries(dir);
        const test::CommandResult result = runCmgpBounded(planArguments(problem, out));
        EXPECT_EQ(result.exitCode, 1) << result.err;
        EXPECT_TRUE(isOneLineError(result.err, out, "")) << result.err;
        EXPECT_EQ(entries(dir), before) << "a file was left behind";
        EXPECT_TRUE(fs::is_directory(dir + "/taken.json"));
    }
    // A directory that does not exist: refused before planning.
    const std::string missing = dir + "/no/such/dir/plan.json";
    const test::CommandResult result = runCmgpBounded(planArguments(problem, missing));
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_NE(result.err.find("does not exist"), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(dir + "/no"));
}

TEST(HostileInput, UnwritableDirectoryLeavesNoFile) {
    if (geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
    const std::string dir = test::makeTempDir();
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string out = dir + "/plan.json";
    const test::CommandResult result = runCmgpBounded(planArguments(test::problemPath("01_move_and_pivot_block"), out));
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_TRUE(isOneLineError(result.err, out, "cannot write")) << result.err;
    EXPECT_TRUE(entries(dir).empty());
}

TEST(HostileInput, OutNeverOverwritesTheProblemFile) {
    const std::string dir = test::makeTempDir();
    const std::string original = test::readFile(test::problemPath("01_move_and_pivot_block"));
    const std::string problem = test::writeFile(dir, "problem.yaml", original);
    fs::create_directory(dir + "/sub");
    fs::create_symlink(problem, dir + "/link.yaml");
    fs::create_hard_link(problem, dir + "/hard.yaml");
    // Spellings of the problem file itself are refused before planning.
    for (const std::string& out : {problem, dir + "/sub/../problem.yaml", dir + "/./problem.yaml"}) {
        for (const char* option : {"--out", "--svg", "--html"}) {
            const test::CommandResult result = runCmgpBounded(
                "plan " + quoted(problem) + " --seed 1 --max-iterations 5 --quiet " + option + " " + quoted(out));
            EXPECT_EQ(result.exitCode, 1) << option << " " << out << ": " << result.err;
            EXPECT_NE(result.err.find("problem file"), std::string::npos) << result.err;
            EXPECT_EQ(test::readFile(problem), original) << option << " " << out;
        }
    }
    // Links to it: refused, or (an atomic rename replaces the link, not its target) written
    // without touching the problem.
    for (const std::string& out : {dir + "/link.yaml", dir + "/hard.yaml"}) {
        const test::CommandResult result = runCmgpBounded(
            "plan " + quoted(problem) + " --seed 1 --max-iterations 5 --quiet --out " + quoted(out));
        EXPECT_TRUE(result.exitCode == 1 || result.exitCode == 0 || result.exitCode == 2) << result.err;
        EXPECT_EQ(test::readFile(problem), original) << out;
    }
}

// Problem 01 with the goal moved to x = 10, beyond a wall 100 m high at x = 6 that stands on the
// table. The y bounds [0, 4] keep the block (half-diagonal sqrt(2)) far below the wall's top, so
// no path exists and a planner runs until its time limit.
std::string walledOffProblem() {
    std::string yaml =
        problem01With("  - {name: table", "  - {name: table, box: {center: [0.0, -1.5], size: [20.0, 3.0], angle: 0.0}}\n"
                                          "  - {name: wall, box: {center: [6.0, 50.0], size: [0.2, 100.0], angle: 0.0}}");
    yaml = std::regex_replace(yaml, std::regex("  pose: \\[2\\.0, 1\\.0,"), "  pose: [10.0, 1.0,");
    return std::regex_replace(yaml, std::regex("bounds: \\[\\[0\\.0, 4\\.0\\]"), "bounds: [[0.0, 12.0]");
}

// Runs `cmgp plan problem --out out` (no --quiet), reads its standard error until the first
// progress line, which is printed while solve() runs, sends it `earlier` (unless 0; the run must
// then print its next progress line) and then `signal`, and returns its wait status. The run cannot end by itself first: the problem has no solution and the time limit is
// far away. Fails the test (and returns -1) when the run ends without reporting progress.
int interruptWhilePlanning(const std::string& problem, const std::string& out, int signal, int earlier = 0) {
    int errPipe[2];
    if (pipe(errPipe) != 0) {
        ADD_FAILURE() << "pipe: " << std::strerror(errno);
        return -1;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, errPipe[0]);
    posix_spawn_file_actions_addclose(&actions, errPipe[1]);
    // The run starts with SIGINT and SIGTERM at their defaults, whatever this test inherited: a test
    // runner started in the background of a non-interactive shell ignores SIGINT, and cmgp keeps a
    // signal ignored at its start ignored (SignalsIgnoredAtStartStayIgnored).
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    const std::string executable = CMGP_EXECUTABLE;
    const std::string timeLimit = std::to_string(kHangSeconds);
    std::vector<std::string> arguments{executable, "plan", problem, "--seed", "1", "--time-limit", timeLimit, "--out", out};
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int spawned = posix_spawn(&pid, executable.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    close(errPipe[1]);
    if (spawned != 0) {
        close(errPipe[0]);
        ADD_FAILURE() << "posix_spawn: " << std::strerror(spawned);
        return -1;
    }
    std::string err;
    std::array<char, 256> buffer{};
    // Reads standard error until it holds `lines` progress lines (false when the run ended first).
    const auto awaitProgress = [&](std::size_t lines) {
        const std::regex progress("cmgp: planning[^\n]*\n");
        const auto count = [&] {
            return static_cast<std::size_t>(
                std::distance(std::sregex_iterator(err.begin(), err.end(), progress), std::sregex_iterator()));
        };
        while (count() < lines) {
            const ssize_t n = read(errPipe[0], buffer.data(), buffer.size());
            if (n <= 0) return false;
            err.append(buffer.data(), static_cast<std::size_t>(n));
        }
        return true;
    };
    bool planning = awaitProgress(1);
    // After `earlier`, the run must still be planning: it prints the next progress line.
    if (planning && earlier != 0) {
        kill(pid, earlier);
        planning = awaitProgress(2);
    }
    kill(pid, planning ? signal : SIGKILL);
    close(errPipe[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!planning) {
        ADD_FAILURE() << "the run ended without reporting progress (or died of the earlier signal): " << err;
        return -1;
    }
    return status;
}

TEST(HostileInput, AnUnsolvableRunReportsItsTimeLimitAndHowCloseItCame) {
    // The walled-off problem cannot be solved, so the run lasts its 1.5 s and prints a progress
    // line after 1 s; its summary says how close (ManipulationGoal's distance) the plan got.
    const std::string dir = test::makeTempDir();
    const std::string walled = test::writeFile(dir, "walled.yaml", walledOffProblem());
    const test::CommandResult result =
        test::runCmgp("plan " + quoted(walled) + " --seed 1 --time-limit 1.5 --out " + quoted(dir + "/plan.json"));
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_TRUE(std::regex_search(result.err, std::regex("cmgp: planning move_and_pivot_block: [0-9]+ s of 1.5 s, "
                                                         "[0-9]+ nodes, [0-9]+ iterations, closest goal distance "
                                                         "[0-9]+\\.[0-9]{2}\n")))
        << result.err;
    EXPECT_TRUE(std::regex_search(result.err, std::regex("cmgp: not solved move_and_pivot_block with ContactModeRRT "
                                                         "in [^;]*; closest goal distance [0-9]+\\.[0-9]{2}, 1 at "
                                                         "the goal region's boundary\\); the plan is ")))
        << result.err;
}

TEST(HostileInput, SignalsIgnoredAtStartStayIgnored) {
    // As under nohup: SIGHUP ignored when cmgp starts (the child inherits the disposition). A
    // hang-up while planning changes nothing; the SIGTERM sent after it ends the run.
    const std::string dir = test::makeTempDir();
    const std::string walled = test::writeFile(dir, "walled.yaml", walledOffProblem());
    const auto previous = std::signal(SIGHUP, SIG_IGN);
    const int status = interruptWhilePlanning(walled, dir + "/plan.json", SIGTERM, SIGHUP);
    std::signal(SIGHUP, previous);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
}

TEST(HostileInput, FailedOrInterruptedRunsKeepTheExistingPlan) {
    const std::string dir = test::makeTempDir();
    const std::string out = test::writeFile(dir, "plan.json", "previous plan\n");
    // A bad problem: nothing is planned, the old file stays.
    const std::string bad = test::writeFile(dir, "bad.yaml", "format: cmgp-problem/1\nname: bad\n");
    const test::CommandResult rejected = runCmgpBounded(planArguments(bad, out));
    EXPECT_EQ(rejected.exitCode, 1);
    EXPECT_EQ(test::readFile(out), "previous plan\n");
    // Interrupted by SIGTERM and by SIGINT while planning: the run dies of the signal, the old file
    // stays and no temporary file is left.
    const std::string walled = test::writeFile(dir, "walled.yaml", walledOffProblem());
    for (const int signal : {SIGTERM, SIGINT}) {
        const int status = interruptWhilePlanning(walled, out, signal);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "signal " << signal << ", status " << status;
        EXPECT_EQ(test::readFile(out), "previous plan\n") << signal;
        EXPECT_EQ(entries(dir), (std::vector<std::string>{"bad.yaml", "plan.json", "walled.yaml"})) << signal;
    }
}

// ---------------------------------------------------------------------------------------------
// Numbers on the command line

struct BadNumber {
    std::string arguments;  ///< appended to a short `plan` run
    std::string option;     ///< the message starts "cmgp: error: <option>: "
};

TEST(HostileInput, EveryNumberOnTheCommandLineIsRangeChecked) {
    // Parsed strictly (digits only for integers: no spaces, signs or fractions) and within the type
    // of what it sets: nothing wraps (-1 as 2^32 - 1) or is truncated (1.5 as 1).
    const std::vector<BadNumber> cases = {
        {"--seed ' -1'", "--seed"},
        {"--seed -1", "--seed"},
        {"--seed +1", "--seed"},
        {"--seed '1 '", "--seed"},
        {"--seed 18446744073709551616", "--seed"},
        {"--seed 1e3", "--seed"},
        {"--max-nodes ' -1'", "--max-nodes"},
        {"--max-nodes 0", "--max-nodes"},
        {"--max-iterations 1.5", "--max-iterations"},
        {"--max-iterations 0x10", "--max-iterations"},
        {"--time-limit ' 1'", "--time-limit"},
        {"--time-limit nan", "--time-limit"},
        {"--time-limit -inf", "--time-limit"},
        {"--time-limit 1e400", "--time-limit"},
        {"--set relocation_attempts=-1", "--set relocation_attempts"},
        {"--set relocation_attempts=99999999999", "--set relocation_attempts"},
        {"--set relocation_attempts=1.5", "--set relocation_attempts"},
        {"--set relocation_attempts=", "--set relocation_attempts"},
        {"--set goal_bias=1e999", "--set goal_bias"},
    };
    const std::string dir = test::makeTempDir();
    const std::string out = dir + "/plan.json";
    for (const BadNumber& c : cases) {
        const test::CommandResult result =
            runCmgpBounded("plan " + quoted(test::problemPath("01_move_and_pivot_block")) +
                           " --max-iterations 5 --quiet --out " + quoted(out) + " " + c.arguments);
        EXPECT_EQ(result.exitCode, 1) << c.arguments << ": " << result.err;
        EXPECT_EQ(result.err.rfind("cmgp: error: " + c.option + ": ", 0), 0u) << c.arguments << ": " << result.err;
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
        EXPECT_FALSE(fs::exists(out)) << c.arguments;
    }
}

TEST(HostileInput, PosesAllowSpacesAroundCommasOnly) {
    const std::string problem = quoted(test::problemPath("01_move_and_pivot_block"));
    const test::CommandResult plain = runCmgpBounded("contacts " + problem + " --pose 2,1,0");
    const test::CommandResult spaced = runCmgpBounded("contacts " + problem + " --pose '2, 1 , 0'");
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_EQ(spaced.exitCode, 0) << spaced.err;
    EXPECT_EQ(spaced.out, plain.out);
    const test::CommandResult inner = runCmgpBounded("contacts " + problem + " --pose '2,1 5,0'");
    EXPECT_EQ(inner.exitCode, 1);
    EXPECT_EQ(inner.err.rfind("cmgp: error: --pose: \"1 5\" is not a finite number", 0), 0u) << inner.err;
}

TEST(HostileInput, TheLargestSeedIsAcceptedAndRecorded) {
    const test::CommandResult result = runCmgpBounded("plan " + quoted(test::problemPath("01_move_and_pivot_block")) +
                                                      " --seed 18446744073709551615 --max-iterations 5 --quiet");
    ASSERT_TRUE(result.exitCode == 0 || result.exitCode == 2) << result.err;
    EXPECT_EQ(nlohmann::json::parse(result.out).at("planner").at("seed").get<std::uint64_t>(),
              std::uint64_t{18446744073709551615u});
}

TEST(HostileInput, MessagesQuoteAtMost200BytesOfUserText) {
    // A 400-digit seed and a 100 kB planner name come back cut to 200 bytes and "… (N more bytes)".
    const std::string digits(400, '7');
    const test::CommandResult seed = runCmgpBounded("plan " + quoted(test::problemPath("01_move_and_pivot_block")) +
                                                    " --seed " + digits);
    EXPECT_EQ(seed.exitCode, 1);
    EXPECT_NE(seed.err.find("\"" + std::string(200, '7') + "\u2026 (200 more bytes)\""), std::string::npos) << seed.err;
    EXPECT_EQ(seed.err.find(std::string(201, '7')), std::string::npos);

    const test::CommandResult name = runCmgpBounded("plan " + quoted(test::problemPath("01_move_and_pivot_block")) +
                                                    " --planner " + std::string(100000, 'N'));
    EXPECT_EQ(name.exitCode, 1);
    EXPECT_EQ(std::count(name.err.begin(), name.err.end(), '\n'), 1);
    EXPECT_LT(name.err.size(), 2100u) << name.err.size();
    EXPECT_NE(name.err.find("more bytes)"), std::string::npos) << name.err.substr(0, 300);
}

}  // namespace
}  // namespace cmgp
