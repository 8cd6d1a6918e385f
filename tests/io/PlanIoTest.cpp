#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cmgp/common/Exception.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/PlanWriter.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {


// A plan exercising every field: null fingers, steps with and without finger forces, contacts
// with and without forces, every mode and event, and doubles that are hard to print exactly.
Plan samplePlan() {
    Plan plan;
    plan.problemName = "move_and_pivot_block";
    plan.solved = true;
    plan.planner.name = "ContactModeRRT";
    plan.planner.seed = 18446744073709551615UL;
    plan.planner.timeSeconds = 0.1 + 0.2;
    plan.planner.treeNodes = 23;
    plan.planner.parameters = {{"goal_bias", "0.25"}, {"rotation_weight", "1"}, {"weird \"key\"", "a\nb"}};

    PlanStep start;
    start.pose = Pose2(2.0, 1.0, 0.0);
    start.fingers = {Vector2(-1.0, 0.3), std::nullopt};
    start.fingerForces = {Vector2(3.1, 0.2), std::nullopt};
    PlanContact fixedContact;
    fixedContact.point = Vector2(1.0, 0.0);
    fixedContact.normal = Vector2(0.0, 1.0);
    fixedContact.mode = ContactState::kFixed;
    fixedContact.force = Vector2(4.0, 1.2);
    start.envContacts = {fixedContact};
    start.event = PlanEvent::kStart;

    PlanStep move;
    move.pose = Pose2(2.0 + 1.0 / 3.0, 1e-300, -kPi / 2.0);
    move.fingers = {Vector2(-1.0, 0.3), std::nullopt};
    PlanContact left;
    left.point = Vector2(-0.0, 5e-324);
    left.normal = Vector2(std::sqrt(0.5), std::sqrt(0.5));
    left.mode = ContactState::kLeftSlide;
    PlanContact right = left;
    right.mode = ContactState::kRightSlide;
    right.force = Vector2(1e300, -2.5e-7);
    PlanContact separate = left;
    separate.mode = ContactState::kSeparate;
    move.envContacts = {left, right, separate};
    move.event = PlanEvent::kMove;

    PlanStep relocate = move;
    relocate.fingers = {Vector2(-1.0, 0.4), Vector2(1.0, 0.2)};
    relocate.fingerForces = {Vector2(1.0, 0.0), Vector2(2.0, -0.5)};
    relocate.envContacts.clear();
    relocate.event = PlanEvent::kRelocate;

    plan.steps = {start, move, relocate};
    return plan;
}

// Bitwise-exact comparison of two plans, field by field.
void expectPlansEqual(const Plan& a, const Plan& b) {
    EXPECT_EQ(a.problemName, b.problemName);
    EXPECT_EQ(a.solved, b.solved);
    EXPECT_EQ(a.planner.name, b.planner.name);
    EXPECT_EQ(a.planner.seed, b.planner.seed);
    EXPECT_EQ(a.planner.timeSeconds, b.planner.timeSeconds);
    EXPECT_EQ(a.planner.treeNodes, b.planner.treeNodes);
    EXPECT_EQ(a.planner.parameters, b.planner.parameters);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
        SCOPED_TRACE("step " + std::to_string(i));
        const PlanStep& s = a.steps[i];
        const PlanStep& t = b.steps[i];
        EXPECT_EQ(s.pose.translation, t.pose.translation);
        EXPECT_EQ(s.pose.theta, t.pose.theta);
        EXPECT_EQ(s.fingers, t.fingers);
        EXPECT_EQ(s.fingerForces, t.fingerForces);
        EXPECT_EQ(s.event, t.event);
        ASSERT_EQ(s.envContacts.size(), t.envContacts.size());
        for (std::size_t k = 0; k < s.envContacts.size(); ++k) {
            EXPECT_EQ(s.envContacts[k].point, t.envContacts[k].point);
            EXPECT_EQ(s.envContacts[k].normal, t.envContacts[k].normal);
            EXPECT_EQ(s.envContacts[k].mode, t.envContacts[k].mode);
            EXPECT_EQ(s.envContacts[k].force, t.envContacts[k].force);
        }
    }
}

TEST(PlanIo, EventNames) {
    EXPECT_STREQ(planEventName(PlanEvent::kStart), "start");
    EXPECT_STREQ(planEventName(PlanEvent::kMove), "move");
    EXPECT_STREQ(planEventName(PlanEvent::kRelocate), "relocate");
}

TEST(PlanIo, RoundTripIsExact) {
    const Plan plan = samplePlan();
    expectPlansEqual(parsePlan(planToJson(plan), "plan.json"), plan);
}

TEST(PlanIo, SamePlanGivesSameBytes) {
    const std::string first = planToJson(samplePlan());
    EXPECT_EQ(planToJson(samplePlan()), first);
    EXPECT_EQ(planToJson(parsePlan(first, "plan.json")), first);
}

TEST(PlanIo, OutputMatchesThePlanFormat) {
    // Expected bytes: the example of plan-format.md, one key per line at the top, one step per
    // line, keys in the format's order; finger_forces and force present because they are set.
    Plan plan;
    plan.problemName = "move_and_pivot_block";
    plan.solved = true;
    plan.planner = {"ContactModeRRT", 7, 0.012, 23, {{"goal_bias", "0.25"}}, std::nullopt};
    PlanStep step;
    step.pose = Pose2(2.0, 1.0, 0.0);
    step.fingers = {Vector2(-1.0, 0.3), Vector2(1.0, 0.4)};
    step.fingerForces = {Vector2(3.1, 0.2), Vector2(2.9, -0.1)};
    step.envContacts = {PlanContact{Vector2(1.0, 0.0), Vector2(0.0, 1.0), ContactState::kLeftSlide, Vector2(4.0, 1.2)}};
    step.event = PlanEvent::kStart;
    plan.steps = {step};
    const std::string expected =
        "{\n"
        " \"format\": \"cmgp-plan/1\",\n"
        " \"problem\": \"move_and_pivot_block\",\n"
        " \"solved\": true,\n"
        " \"planner\": {\"name\":\"ContactModeRRT\",\"seed\":7,\"time_s\":0.012,\"tree_nodes\":23,"
        "\"parameters\":{\"goal_bias\":\"0.25\"}},\n"
        " \"steps\": [\n"
        "  {\"pose\":[2.0,1.0,0.0],\"fingers\":[[-1.0,0.3],[1.0,0.4]],\"finger_forces\":[[3.1,0.2],[2.9,-0.1]],"
        "\"env_contacts\":[{\"point\":[1.0,0.0],\"normal\":[0.0,1.0],\"mode\":\"left-slide\",\"force\":[4.0,1.2]}],"
        "\"event\":\"start\"}\n"
        " ]\n"
        "}\n";
    EXPECT_EQ(planToJson(plan), expected);
}

TEST(PlanIo, OptionalFieldsAreOmittedAndNullFingersWritten) {
    Plan plan = samplePlan();
    const std::string json = planToJson(plan);
    // Step 1 (move) has no finger forces and its contacts no force except right-slide's.
    const std::size_t line = json.find("\"event\":\"move\"");
    ASSERT_NE(line, std::string::npos);
    const std::size_t lineStart = json.rfind('\n', line);
    const std::string moveLine = json.substr(lineStart, line - lineStart);
    EXPECT_EQ(moveLine.find("finger_forces"), std::string::npos);
    EXPECT_NE(moveLine.find("\"fingers\":[[-1.0,0.3],null]"), std::string::npos) << moveLine;
    EXPECT_NE(moveLine.find("\"mode\":\"left-slide\"}"), std::string::npos) << moveLine;
    EXPECT_NE(json.find("\"finger_forces\":[[3.1,0.2],null]"), std::string::npos);
}

TEST(PlanIo, ReadPlanFileAndWritePlanFile) {
    const std::string dir = test::makeTempDir();
    const std::string path = dir + "/plan.json";
    writePlan(path, samplePlan());
    EXPECT_EQ(test::readFile(path), planToJson(samplePlan()));
    expectPlansEqual(readPlan(path), samplePlan());
    CMGP_EXPECT_THROW_WITH(readPlan(dir + "/absent.json"), dir + "/absent.json: cannot read: ");
    const std::string bad = test::writeFile(dir, "bad.json", "{\"format\": 1}");
    CMGP_EXPECT_THROW_WITH(readPlan(bad), bad + ": format: expected a string, got 1");
}

TEST(PlanIo, VerdictIsWrittenAfterSolvedOneViolationPerLine) {
    // The layout of cli.md: "valid" and "violations" follow "solved"; a valid plan has an empty list.
    Plan plan = samplePlan();
    plan.verdict = PlanVerdict{};
    const std::string valid = planToJson(plan);
    const std::string header = " \"solved\": true,\n \"valid\": true,\n \"violations\": [],\n \"planner\": ";
    EXPECT_NE(valid.find(header), std::string::npos) << valid;
    plan.verdict->violations = {{3, "penetration", "object penetrates by 0.5 m"}, {4, "dense", "\"quoted\""}};
    const std::string invalid = planToJson(plan);
    EXPECT_NE(invalid.find(" \"valid\": false,\n \"violations\": [\n"
                           "  {\"step\":3,\"rule\":\"penetration\",\"what\":\"object penetrates by 0.5 m\"},\n"
                           "  {\"step\":4,\"rule\":\"dense\",\"what\":\"\\\"quoted\\\"\"}\n ],\n"),
              std::string::npos)
        << invalid;
}

TEST(PlanIo, ReaderAcceptsAVerdictAndNeverTrustsIt) {
    // Plans with and without the verdict read the same; the verdict read is always empty, so only a
    // check made by this program can fill it.
    Plan plan = samplePlan();
    plan.verdict = PlanVerdict{{{0, "start", "made up"}}};
    const Plan read = parsePlan(planToJson(plan), "plan.json");
    EXPECT_FALSE(read.verdict.has_value());
    expectPlansEqual(read, samplePlan());
    EXPECT_EQ(planToJson(read), planToJson(samplePlan()));
}

TEST(PlanIo, PlannerBlockIsOptional) {
    const Plan plan = parsePlan(
        R"({"format": "cmgp-plan/1", "problem": "p", "solved": false,
            "steps": [{"pose": [0, 0, 0], "fingers": [], "env_contacts": [], "event": "start"}]})",
        "plan.json");
    EXPECT_FALSE(plan.solved);
    EXPECT_EQ(plan.planner.name, "");
    ASSERT_EQ(plan.steps.size(), 1u);
    EXPECT_TRUE(plan.steps[0].fingers.empty());
    EXPECT_TRUE(plan.steps[0].fingerForces.empty());
}

TEST(PlanIo, WriterRejectsPlansThatCannotBeReadBack) {
    Plan plan = samplePlan();
    plan.steps[1].pose.theta = std::numeric_limits<double>::quiet_NaN();
    CMGP_EXPECT_THROW_WITH(planToJson(plan), "planToJson: steps[1].pose: non-finite number");

    plan = samplePlan();
    plan.steps[0].envContacts[0].force = Vector2(std::numeric_limits<double>::infinity(), 0.0);
    CMGP_EXPECT_THROW_WITH(planToJson(plan), "planToJson: steps[0].env_contacts[0].force: non-finite number");

    plan = samplePlan();
    plan.planner.timeSeconds = std::numeric_limits<double>::infinity();
    CMGP_EXPECT_THROW_WITH(planToJson(plan), "planToJson: planner.time_s: non-finite number");

    plan = samplePlan();
    plan.steps[0].fingerForces.pop_back();
    CMGP_EXPECT_THROW_WITH(planToJson(plan), "planToJson: steps[0].finger_forces: 1 entries for 2 fingers");

    plan = samplePlan();
    plan.steps[0].fingerForces[1] = Vector2(1.0, 0.0);
    CMGP_EXPECT_THROW_WITH(planToJson(plan), "planToJson: steps[0].finger_forces[1]: a force for a finger");

    plan = samplePlan();
    plan.steps.clear();
    CMGP_EXPECT_THROW_WITH(planToJson(plan), "planToJson: steps: a plan has at least one step");
}

// A valid plan; each malformed variant below changes exactly one thing in it.
const std::string kBase = R"({
 "format": "cmgp-plan/1",
 "problem": "demo",
 "solved": true,
 "planner": {"name": "ContactModeRRT", "seed": 7, "time_s": 0.5, "tree_nodes": 12, "parameters": {"goal_bias": "0.25"}},
 "steps": [
  {"pose": [2, 1, 0], "fingers": [[-1, 0.3], null], "finger_forces": [[3.1, 0.2], null],
   "env_contacts": [{"point": [1, 0], "normal": [0, 1], "mode": "fixed", "force": [4, 1.2]}], "event": "start"},
  {"pose": [2.25, 1, 0], "fingers": [[-1, 0.3], null],
   "env_contacts": [{"point": [1.25, 0], "normal": [0, 1], "mode": "left-slide"},
                    {"point": [3.25, 0], "normal": [0, 1], "mode": "separate"}], "event": "move"},
  {"pose": [2.5, 1, 0], "fingers": [[-1, 0.4], [1, 0.2]], "env_contacts": [], "event": "relocate"}
 ]
})";

// kBase with the single occurrence of `from` replaced by `to`.
std::string mutated(const std::string& from, const std::string& to) {
    const std::size_t at = kBase.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(kBase.find(from, at + 1), std::string::npos) << "not unique: " << from;
    std::string text = kBase;
    return text.replace(at, from.size(), to);
}

void expectRejected(const std::string& json, const std::string& message) {
    CMGP_EXPECT_THROW_WITH(parsePlan(json, "plan.json"), "plan.json: " + message);
}

TEST(PlanIo, BaseDocumentIsValid) {
    const Plan plan = parsePlan(kBase, "plan.json");
    EXPECT_EQ(plan.problemName, "demo");
    EXPECT_EQ(plan.planner.seed, 7u);
    EXPECT_EQ(plan.planner.parameters, (std::vector<std::pair<std::string, std::string>>{{"goal_bias", "0.25"}}));
    ASSERT_EQ(plan.steps.size(), 3u);
    EXPECT_EQ(plan.steps[0].fingers[0], Vector2(-1.0, 0.3));
    EXPECT_FALSE(plan.steps[0].fingers[1].has_value());
    EXPECT_EQ(plan.steps[0].fingerForces.size(), 2u);
    EXPECT_TRUE(plan.steps[1].fingerForces.empty());
    EXPECT_EQ(plan.steps[1].envContacts[0].mode, ContactState::kLeftSlide);
    EXPECT_FALSE(plan.steps[1].envContacts[0].force.has_value());
    EXPECT_EQ(plan.steps[2].event, PlanEvent::kRelocate);
}

TEST(PlanIo, RejectsJsonSyntaxErrorsWithPosition) {
    expectRejected(mutated("\"solved\": true,", "\"solved\": true"),
                   "parse error at line 5, column 10: syntax error while parsing object");
    expectRejected(kBase + " x", "parse error at line 14");
    expectRejected("", "parse error at line 1, column 1");
    expectRejected(mutated("\"problem\": \"demo\"", "\"problem\": demo"), "parse error at line 3");
}

TEST(PlanIo, RejectsWrongTopLevel) {
    expectRejected("[]", "expected an object, got []");
    expectRejected(mutated("cmgp-plan/1", "cmgp-plan/2"), "format: expected \"cmgp-plan/1\", got \"cmgp-plan/2\"");
    expectRejected(mutated(" \"format\": \"cmgp-plan/1\",\n", ""), "format: missing required field");
    expectRejected(mutated("\"solved\": true,", "\"solved\": true, \"extra\": 1,"), "extra: unknown key");
    expectRejected(mutated("\"problem\": \"demo\"", "\"problem\": 3"), "problem: expected a string, got 3");
    expectRejected(mutated("\"solved\": true", "\"solved\": \"yes\""), "solved: expected true or false, got \"yes\"");
    expectRejected(mutated("\"solved\": true,", "\"solved\": true, \"solved\": false,"), "solved: duplicate key");
}

TEST(PlanIo, RejectsMalformedPlannerBlock) {
    expectRejected(mutated("\"seed\": 7", "\"seed\": -1"), "planner.seed: expected a non-negative integer, got -1");
    expectRejected(mutated("\"seed\": 7", "\"seed\": 7.5"), "planner.seed: expected a non-negative integer, got 7.5");
    expectRejected(mutated("\"tree_nodes\": 12", "\"tree_nodes\": \"12\""),
                   "planner.tree_nodes: expected a non-negative");
    expectRejected(mutated("\"time_s\": 0.5", "\"time_s\": -0.5"), "planner.time_s: expected a finite number >= 0");
    expectRejected(mutated("\"name\": \"ContactModeRRT\", ", ""), "planner.name: missing required field");
    expectRejected(mutated("\"tree_nodes\": 12", "\"tree_nodes\": 12, \"threads\": 2"), "planner.threads: unknown key");
    expectRejected(mutated("\"goal_bias\": \"0.25\"", "\"goal_bias\": 0.25"),
                   "planner.parameters.goal_bias: expected a string, got 0.25");
    expectRejected(mutated("\"goal_bias\": \"0.25\"", "\"goal_bias\": \"0.25\", \"goal_bias\": \"0.5\""),
                   "planner.parameters.goal_bias: duplicate key");
    expectRejected(mutated("\"parameters\": {\"goal_bias\": \"0.25\"}", "\"parameters\": []"),
                   "planner.parameters: expected an object of strings");
}

TEST(PlanIo, RejectsMalformedSteps) {
    expectRejected(R"({"format": "cmgp-plan/1", "problem": "p", "solved": false, "steps": []})",
                   "steps: a plan has at least one step (the start)");
    expectRejected(R"({"format": "cmgp-plan/1", "problem": "p", "solved": false, "steps": {}})",
                   "steps: expected a list, got {}");
    expectRejected(mutated("[2.25, 1, 0]", "[2.25, 1]"), "steps[1].pose: expected [x, y, theta] (3 finite numbers)");
    expectRejected(mutated("[2.25, 1, 0]", "[2.25, \"1\", 0]"),
                   "steps[1].pose: expected [x, y, theta] (3 finite numbers), got [2.25,\"1\",0]");
    expectRejected(mutated("[2.25, 1, 0]", "[2.25, 1e999, 0]"), "steps[1].pose[1]: number overflow parsing '1e999'");
    expectRejected(mutated("\"pose\": [2.5, 1, 0], ", ""), "steps[2].pose: missing required field");
    expectRejected(mutated("\"event\": \"relocate\"", "\"event\": \"jump\""),
                   "steps[2].event: unknown event \"jump\" (expected \"start\", \"move\" or \"relocate\")");
    expectRejected(mutated(", \"event\": \"relocate\"", ""), "steps[2].event: missing required field");
    expectRejected(mutated("\"event\": \"relocate\"", "\"event\": \"relocate\", \"time\": 1"),
                   "steps[2].time: unknown key");
    expectRejected(mutated("\"pose\": [2.25, 1, 0],", "\"pose\": [2.25, 1, 0], \"pose\": [0, 0, 0],"),
                   "steps[1].pose: duplicate key");
    expectRejected(mutated("[[-1, 0.4], [1, 0.2]]", "[[-1, 0.4], \"x\"]"),
                   "steps[2].fingers[1]: expected null or [x, y] (2 finite numbers), got \"x\"");
    expectRejected(mutated("[[-1, 0.4], [1, 0.2]]", "{}"), "steps[2].fingers: expected a list, got {}");
    expectRejected(mutated("\"env_contacts\": [],", "\"env_contacts\": null,"),
                   "steps[2].env_contacts: expected a list");
}

TEST(PlanIo, RejectsMalformedFingerForces) {
    expectRejected(mutated("[[3.1, 0.2], null]", "[[3.1, 0.2]]"),
                   "steps[0].finger_forces: expected 2 entries (one per finger), got 1");
    expectRejected(mutated("[[3.1, 0.2], null]", "[[3.1, 0.2], [1, 0]]"),
                   "steps[0].finger_forces[1]: finger 1 is off the object (null), so its force must be null");
    expectRejected(mutated("[[3.1, 0.2], null]", "[[3.1], null]"),
                   "steps[0].finger_forces[0]: expected null or [normal, tangential] (2 finite numbers)");
}

TEST(PlanIo, RejectsMalformedContacts) {
    expectRejected(mutated("\"mode\": \"separate\"", "\"mode\": \"sliding\""),
                   "steps[1].env_contacts[1].mode: unknown mode \"sliding\"");
    expectRejected(mutated("\"mode\": \"fixed\"", "\"mode\": 1"), "steps[0].env_contacts[0].mode: expected a string");
    expectRejected(mutated("\"point\": [1, 0], \"normal\": [0, 1]", "\"point\": [1, 0], \"normal\": [0, 2]"),
                   "steps[0].env_contacts[0].normal: expected a unit vector, got length 2");
    expectRejected(mutated("\"point\": [1.25, 0], ", ""), "steps[1].env_contacts[0].point: missing required field");
    expectRejected(mutated("\"mode\": \"fixed\"", "\"mode\": \"fixed\", \"distance\": 0"),
                   "steps[0].env_contacts[0].distance: unknown key");
    expectRejected(mutated("\"force\": [4, 1.2]", "\"force\": [4]"),
                   "steps[0].env_contacts[0].force: expected [normal, tangential] (2 finite numbers), got [4]");
    expectRejected(mutated("{\"point\": [3.25, 0], \"normal\": [0, 1], \"mode\": \"separate\"}", "[3.25, 0]"),
                   "steps[1].env_contacts[1]: expected an object, got [3.25,0]");
}

TEST(PlanIo, ErrorsAreOneLine) {
    // A syntax error inside a multi-line document: nlohmann quotes the text it read, which may
    // hold newlines; the message must still be a single line for the CLI.
    try {
        parsePlan("{\n \"format\":\n x", "plan.json");
        FAIL() << "expected an exception";
    } catch (const Exception& error) {
        EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
    }
}

// ---------------------------------------------------------------- planning trees (cmgp-tree/1)

PlanningTree smallTree() {
    PlanningTree tree;
    tree.nodes = {Pose2(2.0, 1.0, 0.0), Pose2(2.5, 1.0, 0.1), Pose2(0.1, 0.2, -3.0)};
    tree.edges = {{0, 1}, {1, 2}};
    return tree;
}

TEST(TreeIo, RoundTripIsExactAndOneEntryPerLine) {
    const std::string json = treeToJson(smallTree(), "move_and_pivot_block");
    EXPECT_EQ(json,
              "{\n \"format\": \"cmgp-tree/1\",\n \"problem\": \"move_and_pivot_block\",\n \"nodes\": [\n"
              "  [2.0,1.0,0.0],\n  [2.5,1.0,0.1],\n  [0.1,0.2,-3.0]\n ],\n \"edges\": [\n  [0,1],\n  [1,2]\n ]\n}\n");
    const TreeFile read = parseTree(json, "t.json");
    EXPECT_EQ(read.problemName, "move_and_pivot_block");
    ASSERT_EQ(read.tree.nodes.size(), 3u);
    EXPECT_EQ(read.tree.nodes[2].theta, -3.0);
    EXPECT_EQ(read.tree.edges, smallTree().edges);
    EXPECT_EQ(treeToJson(read.tree, read.problemName), json);
}

TEST(TreeIo, WriterRejectsWhatCannotBeReadBack) {
    PlanningTree tree = smallTree();
    tree.nodes[1].translation.x() = std::numeric_limits<double>::quiet_NaN();
    CMGP_EXPECT_THROW_WITH(treeToJson(tree, "p"), "treeToJson: nodes[1]: non-finite number");
    tree = smallTree();
    tree.edges.emplace_back(2, 3);
    CMGP_EXPECT_THROW_WITH(treeToJson(tree, "p"), "treeToJson: edges[2]: index beyond the 3 nodes");
}

TEST(TreeIo, ReaderNamesTheFileAndTheField) {
    const auto rejected = [](const std::string& body, const std::string& message) {
        CMGP_EXPECT_THROW_WITH(parseTree("{\"format\": \"cmgp-tree/1\", \"problem\": \"p\", " + body + "}", "t.json"),
                               "t.json: " + message);
    };
    rejected("\"nodes\": [[0, 0]], \"edges\": []", "nodes[0]: expected [x, y, theta] (3 finite numbers), got [0,0]");
    rejected("\"nodes\": [[0, 0, 0]], \"edges\": [[0, 1]]", "edges[0]: index beyond the 1 nodes");
    rejected("\"nodes\": [[0, 0, 0], [1, 0, 0]], \"edges\": [[1, 1]]", "edges[0]: an edge joins two different nodes");
    rejected("\"nodes\": [[0, 0, 0]], \"edges\": [[0]]", "edges[0]: expected [parent, child], got [0]");
    rejected("\"nodes\": [[0, 0, 0]], \"edges\": [[-1, 0]]", "edges[0][0]: expected a non-negative integer, got -1");
    rejected("\"nodes\": [], \"edges\": [], \"steps\": []", "steps: unknown key (expected one of: format, problem, nodes, edges)");
    rejected("\"nodes\": []", "edges: missing required field");
    CMGP_EXPECT_THROW_WITH(parseTree("{\"format\": \"cmgp-plan/1\"}", "t.json"),
                           "t.json: format: expected \"cmgp-tree/1\", got \"cmgp-plan/1\"");
    CMGP_EXPECT_THROW_WITH(parseTree("{\"format\": ", "t.json"), "t.json: parse error");
}

}  // namespace
}  // namespace cmgp
