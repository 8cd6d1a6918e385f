// libFuzzer target for the problem loader (cmgp-problem/1 YAML). Any input must either load or be
// rejected with a cmgp::Exception whose message is one line starting with the source name (the
// CLI prints it as "cmgp: error: <file>: <field>: <what>"); any other exception, a crash, a hang or
// a sanitizer report is a bug. A problem that loads must also survive what `cmgp modes` does with
// it: contact detection and mode enumeration at the start pose.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cmgp/common/Exception.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/modes/ModeEnumeration.h"

namespace {

constexpr const char* kSourceName = "fuzz.yaml";

// Aborts (a crash libFuzzer records) when a loader message breaks the one-line contract.
void checkMessage(const std::string& message) {
    const std::string prefix = std::string(kSourceName) + ": ";
    if (message.compare(0, prefix.size(), prefix) != 0 || message.find('\n') != std::string::npos) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const cmgp::Problem problem = cmgp::parseProblem(text, kSourceName);
        std::vector<cmgp::Polygon> obstacles;
        for (const cmgp::Obstacle& obstacle : problem.environment) obstacles.push_back(obstacle.polygon);
        const cmgp::ContactDetector detector(problem.objectPieces, obstacles);
        const std::vector<cmgp::Contact> contacts_O = cmgp::toObjectFrame(detector.contacts(problem.start), problem.start);
        cmgp::ModeEnumerationParameters parameters;
        parameters.characteristicLength = problem.characteristicLength();
        (void)cmgp::enumerateContactModes(contacts_O, parameters);
    } catch (const cmgp::Exception& error) {
        checkMessage(error.what());
    }
    return 0;
}
