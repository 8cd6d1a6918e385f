// Regression tests for hostile documents found by fuzzing (fuzz/, scripts/fuzz.sh) and by the
// hostile-input tests: each input once crashed the reader or broke the one-line message contract
// ("<file>: <field>: <what>" on one line, which the CLI prints as "cmgp: error: ..."). Each must now
// be rejected with a cmgp::Exception whose message is one line naming the source and the field.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cmgp/common/Exception.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/ProblemLoader.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// Deep enough to overflow an 8 MiB stack in a recursive walk (each level is one call).
constexpr std::size_t kDeepNesting = 100000;

// The message of the cmgp::Exception `parse` throws (empty if it throws none).
template <typename Parse>
std::string rejection(Parse parse) {
    try {
        parse();
    } catch (const Exception& error) {
        return error.what();
    }
    return "";
}

::testing::AssertionResult isOneLineNaming(const std::string& message, const std::string& prefix) {
    if (message.empty()) return ::testing::AssertionFailure() << "accepted";
    if (message.find('\n') != std::string::npos || message.find('\r') != std::string::npos) {
        return ::testing::AssertionFailure() << "more than one line: " << message;
    }
    if (message.rfind(prefix, 0) != 0) return ::testing::AssertionFailure() << "expected prefix " << prefix << ": " << message;
    return ::testing::AssertionSuccess();
}

const std::string kStep = R"({"pose": [2.0, 1.0, 0.0], "fingers": [null, null], "env_contacts": [], "event": "start"})";

std::string plan(const std::string& problem, const std::string& step) {
    return R"({"format": "cmgp-plan/1", "problem": ")" + problem + R"(", "solved": false, "steps": [)" + step + "]}";
}

// A value nested 100000 levels deep where a string is expected: quoting it in the message walked
// it recursively (nlohmann's dump) and overflowed the stack (SIGSEGV in `cmgp check`).
TEST(PlanReaderRegression, DeeplyNestedValueIsRejectedWithoutOverflowingTheStack) {
    const std::string deep = std::string(kDeepNesting, '[') + std::string(kDeepNesting, ']');
    const std::string json = R"({"format": )" + deep + "}";
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(json, "deep.json"); }), "deep.json: format"));
    const std::string inStep = plan("p", R"({"pose": )" + deep + "}");
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(inStep, "deep.json"); }), "deep.json: steps[0]"));
}

// Keys and strings are quoted in messages; a JSON escape "\n" in them made the message two lines.
TEST(PlanReaderRegression, ControlCharactersInKeysAndValuesStayOnOneLine) {
    const std::string unknownKey = R"({"format": "cmgp-plan/1", "a\nb": 1})";
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(unknownKey, "p.json"); }), "p.json: a"));
    std::string badEvent = kStep;
    badEvent.replace(badEvent.find("\"start\""), 7, R"("start\r\nmove")");
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(plan("p", badEvent), "p.json"); }), "p.json: steps[0].event"));
    const std::string badFormat = R"({"format": "cmgp-plan/1\n"})";
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(badFormat, "p.json"); }), "p.json: format"));
}

// An object with 100,000 keys: nlohmann's ordered_json parser looked each key up in a vector (80,000
// keys took 8 s, 500,000 over 2 minutes); the reader now appends members in file order.
TEST(PlanReaderRegression, ObjectsWithManyKeysParseInFileOrder) {
    constexpr std::size_t kKeys = 100000;
    std::string parameters;
    for (std::size_t i = 0; i < kKeys; ++i) parameters += (i > 0 ? ", \"k" : "\"k") + std::to_string(i) + "\": \"" + std::to_string(i) + "\"";
    const std::string json = R"({"format": "cmgp-plan/1", "problem": "p", "solved": false, "planner": {"name": "x", )"
                             R"("seed": 1, "time_s": 0, "tree_nodes": 0, "parameters": {)" +
                             parameters + "}}, \"steps\": [" + kStep + "]}";
    const Plan parsed = parsePlan(json, "keys.json");
    ASSERT_EQ(parsed.planner.parameters.size(), kKeys);
    EXPECT_EQ(parsed.planner.parameters.front(), std::make_pair(std::string("k0"), std::string("0")));
    EXPECT_EQ(parsed.planner.parameters.back(), std::make_pair("k" + std::to_string(kKeys - 1), std::to_string(kKeys - 1)));
    const std::string duplicate = json.substr(0, json.size() - 1) + R"(, "steps": []})";
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(duplicate, "keys.json"); }), "keys.json: steps: duplicate key"));
}

// The steps are read as the parser completes each, not held as a JSON tree (a 98 MB plan took
// 970 MB, now 420 MB); every step is read, in order, and the messages keep their order: the
// fields before "steps" first, then the first bad step, and a syntax error before either.
TEST(PlanReaderRegression, StreamedStepsKeepTheirOrderAndTheOrderOfMessages) {
    constexpr std::size_t kSteps = 100000;
    std::string steps = kStep;
    for (std::size_t i = 1; i < kSteps; ++i) {
        steps += R"(, {"pose": [)" + std::to_string(i) + R"(, 1.0, 0.0], "fingers": [null, null], "env_contacts": [], "event": "move"})";
    }
    const Plan parsed = parsePlan(plan("p", steps), "long.json");
    ASSERT_EQ(parsed.steps.size(), kSteps);
    EXPECT_EQ(parsed.steps.back().pose.x(), static_cast<double>(kSteps - 1));

    const std::string badStep = std::string(kStep).replace(std::string(kStep).find("\"start\""), 7, "\"jump\"");
    const std::string badSteps = kStep + std::string(", ") + badStep + ", " + badStep;
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(plan("p", badSteps), "p.json"); }), "p.json: steps[1].event"));
    std::string badFormat = plan("p", badSteps);
    badFormat.replace(badFormat.find("cmgp-plan/1"), 11, "cmgp-plan/2");
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(badFormat, "p.json"); }), "p.json: format"));
    const std::string unknownKey = plan("p", badSteps).insert(1, R"("colour": "red", )");
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(unknownKey, "p.json"); }), "p.json: colour: unknown key"));
    const std::string truncated = plan("p", badSteps).substr(0, plan("p", badSteps).size() - 2);
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(truncated, "p.json"); }), "p.json: parse error"));
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parsePlan(plan("p", ""), "p.json"); }),
                                "p.json: steps: a plan has at least one step"));
}

// Quoted text is cut: a 10 MB name (here 1 MB) or key, or a 400-digit number, came back whole in the message.
TEST(ReaderRegression, QuotedTextInMessagesIsCut) {
    constexpr std::size_t kLongText = 1000000;
    constexpr std::size_t kMaxMessage = 400;
    const std::string longName(kLongText, 'N');
    const std::string digits(400, '9');
    std::string problem = test::readFile(test::problemPath("01_move_and_pivot_block"));
    const std::string renamed = std::string(problem).replace(problem.find("name: move_and_pivot_block"), 26,
                                                             "name: " + longName);
    const std::string remassed = std::string(problem).replace(problem.find("mass: 1.0"), 9, "mass: 1" + digits);
    const std::string rekeyed = problem + longName + ": 1\n";
    for (const std::string& text : {renamed, remassed, rekeyed}) {
        const std::string message = rejection([&] { parseProblem(text, "long.yaml"); });
        EXPECT_TRUE(isOneLineNaming(message, "long.yaml: "));
        EXPECT_LT(message.size(), kMaxMessage) << message.substr(0, kMaxMessage);
    }
    const std::string longEvent = std::string(kStep).replace(std::string(kStep).find("start"), 5, longName);
    for (const std::string& json :
         {plan("p", longEvent), plan("p", std::string(kStep).replace(10, 3, "1" + digits)),
          R"({"format": ")" + longName + R"("})", "{\"" + longName + "\": 1}", R"({"format": ")" + longName + "\\q\"}"}) {
        const std::string message = rejection([&] { parsePlan(json, "long.json"); });
        EXPECT_TRUE(isOneLineNaming(message, "long.json: "));
        EXPECT_LT(message.size(), kMaxMessage) << message.substr(0, kMaxMessage);
    }
}

// The same for the problem loader: YAML keys and values with line breaks are quoted on one line.
TEST(ProblemLoaderRegression, ControlCharactersInKeysAndValuesStayOnOneLine) {
    EXPECT_TRUE(isOneLineNaming(rejection([] { parseProblem("format: cmgp-problem/1\n\"a\\nb\": 1\n", "p.yaml"); }),
                                "p.yaml: a"));
    EXPECT_TRUE(isOneLineNaming(rejection([] { parseProblem("format: \"cmgp-problem/1\\n2\"\n", "p.yaml"); }),
                                "p.yaml: format"));
    std::string text = test::readFile(test::problemPath("01_move_and_pivot_block"));
    text.replace(text.find("name: move_and_pivot_block"), 26, "name: \"bad\\nname\"");
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parseProblem(text, "p.yaml"); }), "p.yaml: name"));
}

// yaml-cpp 0.7 guards its recursion depth (500 levels, the top-level map included); the loader
// turns that into a one-line error. Just below the limit, quoting the value in a message must not
// overflow either.
TEST(ProblemLoaderRegression, DeeplyNestedYamlIsASyntaxError) {
    const std::string flow = "format: " + std::string(kDeepNesting, '[') + std::string(kDeepNesting, ']') + "\n";
    const std::string flowMessage = rejection([&] { parseProblem(flow, "deep.yaml"); });
    EXPECT_TRUE(isOneLineNaming(flowMessage, "deep.yaml: "));
    EXPECT_NE(flowMessage.find("nested deeper than"), std::string::npos) << flowMessage;
    std::string block = "format: cmgp-problem/1\n";
    for (std::size_t i = 0; i < 2100; ++i) block += std::string(i, ' ') + "k" + std::to_string(i) + ":\n";
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parseProblem(block, "deep.yaml"); }), "deep.yaml: "));
    const std::string belowLimit = "format: " + std::string(490, '[') + std::string(490, ']') + "\n";
    EXPECT_TRUE(isOneLineNaming(rejection([&] { parseProblem(belowLimit, "deep.yaml"); }), "deep.yaml: format"));
}

// yaml-cpp shares an aliased node, but the loader visits and stores every copy: 20,000 aliases of a
// 2,000-vertex polygon (a 190 KB file) took over a minute and 3 GB. Now a one-line error, while a
// few aliases of a shape still load.
TEST(ProblemLoaderRegression, AliasesThatMultiplyTheDocumentAreRejected) {
    constexpr int kVertices = 2000;
    constexpr int kAliases = 20000;
    constexpr double kTwoPi = 6.283185307179586;
    std::string polygon;
    for (int i = 0; i < kVertices; ++i) {
        const double angle = kTwoPi * i / kVertices;
        polygon += (i > 0 ? ", [" : "[") + std::to_string(100.0 + std::cos(angle)) + ", " +
                   std::to_string(100.0 + std::sin(angle)) + "]";
    }
    const std::string problem = test::readFile(test::problemPath("01_move_and_pivot_block"));
    const std::string table = "angle: 0.0}}\n";
    const std::size_t at = problem.find(table) + table.size();
    std::string aliases = "  - &ring {polygon: [" + polygon + "]}\n";
    for (int i = 0; i < kAliases; ++i) aliases += "  - *ring\n";
    const std::string bomb = std::string(problem).insert(at, aliases);
    const std::string message = rejection([&] { parseProblem(bomb, "alias.yaml"); });
    EXPECT_TRUE(isOneLineNaming(message, "alias.yaml: line ")) << message;
    EXPECT_NE(message.find("with its aliases expanded the document has more than"), std::string::npos) << message;

    const std::string reuse = std::string(problem).insert(at, "  - &box {box: {center: [9, 1], size: [1, 1]}}\n  - *box\n  - *box\n");
    EXPECT_EQ(parseProblem(reuse, "alias.yaml").environment.size(), 4u);

    // An alias inside the node it names (yaml-cpp builds a cycle) is refused where it stands.
    const std::string piece = "  pieces:\n    - [[-1.0";
    const std::string selfContaining =
        std::string(problem).replace(problem.find(piece), piece.size(), "  pieces: &p\n    - *p\n    - [[-1.0");
    for (const std::string& text : {std::string("&a [*a]"), std::string("&a {x: *a}"), selfContaining}) {
        const std::string recursive = rejection([&] { parseProblem(text, "alias.yaml"); });
        EXPECT_TRUE(isOneLineNaming(recursive, "alias.yaml: line ")) << recursive;
        EXPECT_NE(recursive.find("recursive alias"), std::string::npos) << recursive;
    }
}

// Found by scripts/fuzz.sh (a libFuzzer timeout): on a ',' that starts no node, yaml-cpp 0.7's
// LoadAll() returns empty documents forever without consuming the token (yaml-cpp issue #1040), so
// `cmgp contacts` on a 2-byte file hung and grew without bound. Now a one-line syntax error.
TEST(ProblemLoaderRegression, StrayCommaIsASyntaxErrorNotAHang) {
    for (const std::string& text : {std::string(",maT}-.inff"), std::string(","), std::string(",}"),
                                    std::string("format: cmgp-problem/1\n---\n,\n")}) {
        const std::string message = rejection([&] { parseProblem(text, "comma.yaml"); });
        EXPECT_TRUE(isOneLineNaming(message, "comma.yaml: line ")) << text;
        EXPECT_NE(message.find("unexpected token \",\""), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace cmgp
