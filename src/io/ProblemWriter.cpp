#include "cmgp/io/ProblemWriter.h"

#include "internal/YamlEmit.h"

#include <string>

#include "cmgp/io/AtomicFile.h"

namespace cmgp {

using internal::yamlNumber;
using internal::yamlPoint;
using internal::yamlPolygon;
using internal::yamlPose;
using internal::yamlQuoted;

std::string problemToYaml(const Problem& problem) {
    std::string out = "format: cmgp-problem/1\n";
    out += "name: " + yamlQuoted(problem.name) + "\n";
    if (!problem.description.empty()) out += "description: " + yamlQuoted(problem.description) + "\n";

    out += "world:\n";
    if (problem.worldType == WorldType::kVertical) {
        out += "  type: vertical\n";
        out += "  gravity: " + yamlPoint(problem.gravity) + "\n";
    } else {
        out += "  type: planar\n";
        if (problem.supportMaxForce == 0.0 && problem.supportMaxTorque == 0.0) {
            out += "  support: {friction: 0}\n";
        } else {
            out += "  support: {max_force: " + yamlNumber(problem.supportMaxForce) +
                   ", max_torque: " + yamlNumber(problem.supportMaxTorque) + "}\n";
        }
    }

    out += "object:\n  pieces:\n";
    for (const Polygon& piece : problem.objectPieces) out += "    - " + yamlPolygon(piece) + "\n";
    out += "  mass: " + yamlNumber(problem.mass) + "\n";
    out += "  center_of_mass: " + yamlPoint(problem.centerOfMass) + "\n";

    out += problem.environment.empty() ? "environment: []\n" : "environment:\n";
    for (const Obstacle& obstacle : problem.environment) {
        out += "  - {";
        if (!obstacle.name.empty()) out += "name: " + yamlQuoted(obstacle.name) + ", ";
        out += "polygon: " + yamlPolygon(obstacle.polygon) + "}\n";
    }

    out += "friction: {environment: " + yamlNumber(problem.muEnvironment) +
           ", manipulator: " + yamlNumber(problem.muManipulator) + "}\n";

    out += "fingers:\n";
    out += "  count: " + std::to_string(problem.fingerCount) + "\n";
    out += "  radius: " + yamlNumber(problem.fingerRadius) + "\n";
    if (problem.fingerMaxNormalForce) out += "  max_normal_force: " + yamlNumber(*problem.fingerMaxNormalForce) + "\n";
    if (!problem.forbiddenSegments.empty()) {
        out += "  forbidden_segments:\n";
        for (const Segment& s : problem.forbiddenSegments)
            out += "    - [" + yamlPoint(s.first) + ", " + yamlPoint(s.second) + "]\n";
    }
    if (!problem.fingerWorkspaces.empty()) {
        out += "  workspaces:\n";
        for (const Box2& box : problem.fingerWorkspaces)
            out += "    - [" + yamlPoint(box.min) + ", " + yamlPoint(box.max) + "]\n";
    }
    if (!problem.initialFingers.empty()) {
        out += "  initial:\n";
        for (const Vector2& p : problem.initialFingers) out += "    - " + yamlPoint(p) + "\n";
    }

    out += "start: " + yamlPose(problem.start) + "\n";
    out += "goal:\n  pose: " + yamlPose(problem.goal.pose) + "\n  tolerance: [";
    for (std::size_t axis = 0; axis < problem.goal.tolerance.size(); ++axis) {
        const std::optional<double>& radius = problem.goal.tolerance[axis];
        out += (axis > 0 ? ", " : "") + (radius ? yamlNumber(*radius) : std::string("null"));
    }
    out += "]\n";

    out += "bounds: [";
    for (std::size_t axis = 0; axis < problem.bounds.size(); ++axis) {
        out += (axis > 0 ? ", [" : "[") + yamlNumber(problem.bounds[axis].first) + ", " +
               yamlNumber(problem.bounds[axis].second) + "]";
    }
    out += "]\n";

    if (!problem.plannerParameters.empty()) {
        out += "planner:\n";
        for (const auto& [key, value] : problem.plannerParameters)
            out += "  " + yamlQuoted(key) + ": " + yamlQuoted(value) + "\n";
    }
    return out;
}

void writeProblem(const std::string& path, const Problem& problem) {
    writeFileAtomically(path, problemToYaml(problem));
}

}  // namespace cmgp
