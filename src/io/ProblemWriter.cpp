#include "cmgp/io/ProblemWriter.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <string>

#include "cmgp/io/AtomicFile.h"

namespace cmgp {

namespace {

// Enough for the shortest round-trip form of any double ("-1.2345678901234567e-308").
constexpr std::size_t kNumberBuffer = 32;

// The shortest decimal that reads back as exactly `value`.
std::string number(double value) {
    std::array<char, kNumberBuffer> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

// A YAML double-quoted scalar.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (byte < 0x20 || byte == 0x7f) {
            std::array<char, 8> escape{};
            std::snprintf(escape.data(), escape.size(), "\\x%02x", static_cast<unsigned>(byte));
            out += escape.data();
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string point(const Vector2& p) { return "[" + number(p.x()) + ", " + number(p.y()) + "]"; }

std::string pose(const Pose2& X) { return "[" + number(X.x()) + ", " + number(X.y()) + ", " + number(X.theta) + "]"; }

std::string polygon(const Polygon& vertices) {
    std::string out = "[";
    for (std::size_t i = 0; i < vertices.size(); ++i) out += (i > 0 ? ", " : "") + point(vertices[i]);
    return out + "]";
}

}  // namespace

std::string problemToYaml(const Problem& problem) {
    std::string out = "format: cmgp-problem/1\n";
    out += "name: " + quoted(problem.name) + "\n";
    if (!problem.description.empty()) out += "description: " + quoted(problem.description) + "\n";

    out += "world:\n";
    if (problem.worldType == WorldType::kVertical) {
        out += "  type: vertical\n";
        out += "  gravity: " + point(problem.gravity) + "\n";
    } else {
        out += "  type: planar\n";
        if (problem.supportMaxForce == 0.0 && problem.supportMaxTorque == 0.0) {
            out += "  support: {friction: 0}\n";
        } else {
            out += "  support: {max_force: " + number(problem.supportMaxForce) +
                   ", max_torque: " + number(problem.supportMaxTorque) + "}\n";
        }
    }

    out += "object:\n  pieces:\n";
    for (const Polygon& piece : problem.objectPieces) out += "    - " + polygon(piece) + "\n";
    out += "  mass: " + number(problem.mass) + "\n";
    out += "  center_of_mass: " + point(problem.centerOfMass) + "\n";

    out += problem.environment.empty() ? "environment: []\n" : "environment:\n";
    for (const Obstacle& obstacle : problem.environment) {
        out += "  - {";
        if (!obstacle.name.empty()) out += "name: " + quoted(obstacle.name) + ", ";
        out += "polygon: " + polygon(obstacle.polygon) + "}\n";
    }

    out += "friction: {environment: " + number(problem.muEnvironment) +
           ", manipulator: " + number(problem.muManipulator) + "}\n";

    out += "fingers:\n";
    out += "  count: " + std::to_string(problem.fingerCount) + "\n";
    out += "  radius: " + number(problem.fingerRadius) + "\n";
    if (problem.fingerMaxNormalForce) out += "  max_normal_force: " + number(*problem.fingerMaxNormalForce) + "\n";
    if (!problem.forbiddenSegments.empty()) {
        out += "  forbidden_segments:\n";
        for (const Segment& s : problem.forbiddenSegments)
            out += "    - [" + point(s.first) + ", " + point(s.second) + "]\n";
    }
    if (!problem.fingerWorkspaces.empty()) {
        out += "  workspaces:\n";
        for (const Box2& box : problem.fingerWorkspaces)
            out += "    - [" + point(box.min) + ", " + point(box.max) + "]\n";
    }
    if (!problem.initialFingers.empty()) {
        out += "  initial:\n";
        for (const Vector2& p : problem.initialFingers) out += "    - " + point(p) + "\n";
    }

    out += "start: " + pose(problem.start) + "\n";
    out += "goal:\n  pose: " + pose(problem.goal.pose) + "\n  tolerance: [";
    for (std::size_t axis = 0; axis < problem.goal.tolerance.size(); ++axis) {
        const std::optional<double>& radius = problem.goal.tolerance[axis];
        out += (axis > 0 ? ", " : "") + (radius ? number(*radius) : std::string("null"));
    }
    out += "]\n";

    out += "bounds: [";
    for (std::size_t axis = 0; axis < problem.bounds.size(); ++axis) {
        out += (axis > 0 ? ", [" : "[") + number(problem.bounds[axis].first) + ", " +
               number(problem.bounds[axis].second) + "]";
    }
    out += "]\n";

    if (!problem.plannerParameters.empty()) {
        out += "planner:\n";
        for (const auto& [key, value] : problem.plannerParameters)
            out += "  " + quoted(key) + ": " + quoted(value) + "\n";
    }
    return out;
}

void writeProblem(const std::string& path, const Problem& problem) {
    writeFileAtomically(path, problemToYaml(problem));
}

}  // namespace cmgp
