// libFuzzer target for the plan reader (cmgp-plan/1 JSON; the same input is also read as a
// cmgp-tree/1 planning tree) and, behind it, the plan checker: any
// input must either parse or be rejected with a cmgp::Exception whose message is one line starting
// with the source name; a plan that parses is re-verified against reference problem 01, which must
// report violations as values and never throw. Any other exception, a crash, a hang or a sanitizer
// report is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cmgp/common/Exception.h"
#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/ProblemLoader.h"

namespace {

constexpr const char* kSourceName = "fuzz.json";

// Plans longer than this are parsed but not checked (checking is linear in the steps; the fuzzer
// should spend its time on the parser's and checker's branches, not on long inputs).
constexpr std::size_t kMaxCheckedSteps = 64;

const cmgp::Problem& problem() {
    static const cmgp::Problem loaded = cmgp::loadProblem(CMGP_PROBLEMS_DIR "/01_move_and_pivot_block.yaml");
    return loaded;
}

void checkMessage(const std::string& message) {
    const std::string prefix = std::string(kSourceName) + ": ";
    if (message.compare(0, prefix.size(), prefix) != 0 || message.find('\n') != std::string::npos) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const cmgp::TreeFile tree = cmgp::parseTree(text, kSourceName);
        for (const auto& [parent, child] : tree.tree.edges) {
            if (parent >= tree.tree.nodes.size() || child >= tree.tree.nodes.size() || parent == child) std::abort();
        }
    } catch (const cmgp::Exception& error) {
        checkMessage(error.what());
    }
    cmgp::Plan plan;
    try {
        plan = cmgp::parsePlan(text, kSourceName);
    } catch (const cmgp::Exception& error) {
        checkMessage(error.what());
        return 0;
    }
    if (plan.steps.size() <= kMaxCheckedSteps) {
        const cmgp::PlanCheckReport report = cmgp::checkPlan(problem(), plan);
        if (report.steps != plan.steps.size()) std::abort();
        for (const cmgp::PlanViolation& violation : report.violations) {
            if (violation.step >= plan.steps.size() || violation.rule.empty()) std::abort();
        }
    }
    return 0;
}
