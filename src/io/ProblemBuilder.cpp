#include "cmgp/io/ProblemBuilder.h"

#include "internal/YamlEmit.h"

#include <cmath>
#include <string>
#include <utility>

namespace cmgp {

using internal::yamlNumber;
using internal::yamlPoint;
using internal::yamlPolygon;
using internal::yamlPose;
using internal::yamlQuoted;

ProblemBuilder::ProblemBuilder(std::string name) : name_(std::move(name)) {}

ProblemBuilder& ProblemBuilder::description(std::string text) {
    description_ = std::move(text);
    return *this;
}

ProblemBuilder& ProblemBuilder::verticalWorld(const Vector2& gravity_W) {
    world_ = "{type: vertical, gravity: " + yamlPoint(gravity_W) + "}";
    return *this;
}

ProblemBuilder& ProblemBuilder::planarWorld(double maxForce, double maxTorque) {
    world_ = "{type: planar, support: {max_force: " + yamlNumber(maxForce) + ", max_torque: " + yamlNumber(maxTorque) + "}}";
    return *this;
}

ProblemBuilder& ProblemBuilder::planarWorldWithFriction(double mu) {
    world_ = "{type: planar, support: {friction: " + yamlNumber(mu) + "}}";
    return *this;
}

ProblemBuilder& ProblemBuilder::addObjectPiece(Polygon piece_O) {
    pieces_.push_back(std::move(piece_O));
    return *this;
}

ProblemBuilder& ProblemBuilder::mass(double mass) {
    mass_ = mass;
    return *this;
}

ProblemBuilder& ProblemBuilder::centerOfMass(const Vector2& p_OCm) {
    centerOfMass_ = p_OCm;
    return *this;
}

ProblemBuilder& ProblemBuilder::addObstacle(std::string name, Polygon polygon_W) {
    environment_.push_back({std::move(name), "polygon: " + yamlPolygon(polygon_W)});
    return *this;
}

ProblemBuilder& ProblemBuilder::addBoxObstacle(std::string name, const Vector2& center_W, const Vector2& size,
                                               double angle) {
    environment_.push_back({std::move(name), "box: {center: " + yamlPoint(center_W) + ", size: " + yamlPoint(size) +
                                                 ", angle: " + yamlNumber(angle) + "}"});
    return *this;
}

ProblemBuilder& ProblemBuilder::friction(double muEnvironment, double muManipulator) {
    friction_ = std::make_pair(muEnvironment, muManipulator);
    return *this;
}

ProblemBuilder& ProblemBuilder::fingers(int count, double radius) {
    fingers_ = std::make_pair(count, radius);
    return *this;
}

ProblemBuilder& ProblemBuilder::maxFingerNormalForce(double force) {
    maxFingerNormalForce_ = force;
    return *this;
}

ProblemBuilder& ProblemBuilder::addForbiddenSegment(const Segment& segment_O) {
    forbiddenSegments_.push_back(segment_O);
    return *this;
}

ProblemBuilder& ProblemBuilder::addFingerWorkspace(const Box2& box_W) {
    fingerWorkspaces_.push_back(box_W);
    return *this;
}

ProblemBuilder& ProblemBuilder::initialFingers(std::vector<Vector2> p_OF) {
    initialFingers_ = std::move(p_OF);
    return *this;
}

ProblemBuilder& ProblemBuilder::start(const Pose2& X_WO) {
    start_ = X_WO;
    return *this;
}

ProblemBuilder& ProblemBuilder::goal(const Pose2& X_WO, const std::array<std::optional<double>, 3>& tolerance) {
    goal_ = std::make_pair(X_WO, tolerance);
    return *this;
}

ProblemBuilder& ProblemBuilder::bounds(const std::array<Range, 3>& xyTheta) {
    bounds_ = xyTheta;
    return *this;
}

ProblemBuilder& ProblemBuilder::plannerParameter(std::string key, std::string value) {
    plannerParameters_.emplace_back(std::move(key), std::move(value));
    return *this;
}

std::string ProblemBuilder::toYaml() const {
    std::string out = "format: cmgp-problem/1\n";
    out += "name: " + yamlQuoted(name_) + "\n";
    if (description_) out += "description: " + yamlQuoted(*description_) + "\n";
    if (world_) out += "world: " + *world_ + "\n";

    if (!pieces_.empty() || mass_ || centerOfMass_) {
        out += "object:\n";
        if (!pieces_.empty()) out += "  pieces:\n";
        for (const Polygon& piece : pieces_) out += "    - " + yamlPolygon(piece) + "\n";
        if (mass_) out += "  mass: " + yamlNumber(*mass_) + "\n";
        if (centerOfMass_) out += "  center_of_mass: " + yamlPoint(*centerOfMass_) + "\n";
    }

    out += environment_.empty() ? "environment: []\n" : "environment:\n";
    for (const ObstacleEntry& obstacle : environment_) {
        out += "  - {";
        if (!obstacle.name.empty()) out += "name: " + yamlQuoted(obstacle.name) + ", ";
        out += obstacle.shape + "}\n";
    }

    if (friction_) {
        out += "friction: {environment: " + yamlNumber(friction_->first) + ", manipulator: " + yamlNumber(friction_->second) +
               "}\n";
    }

    if (fingers_ || maxFingerNormalForce_ || !forbiddenSegments_.empty() || !fingerWorkspaces_.empty() ||
        initialFingers_) {
        out += "fingers:\n";
        if (fingers_) {
            out += "  count: " + std::to_string(fingers_->first) + "\n";
            out += "  radius: " + yamlNumber(fingers_->second) + "\n";
        }
        if (maxFingerNormalForce_) out += "  max_normal_force: " + yamlNumber(*maxFingerNormalForce_) + "\n";
        if (!forbiddenSegments_.empty()) out += "  forbidden_segments:\n";
        for (const Segment& s : forbiddenSegments_) out += "    - [" + yamlPoint(s.first) + ", " + yamlPoint(s.second) + "]\n";
        if (!fingerWorkspaces_.empty()) out += "  workspaces:\n";
        for (const Box2& box : fingerWorkspaces_) out += "    - [" + yamlPoint(box.min) + ", " + yamlPoint(box.max) + "]\n";
        if (initialFingers_) {
            out += initialFingers_->empty() ? "  initial: []\n" : "  initial:\n";
            for (const Vector2& p : *initialFingers_) out += "    - " + yamlPoint(p) + "\n";
        }
    }

    if (start_) out += "start: " + yamlPose(*start_) + "\n";
    if (goal_) {
        out += "goal:\n  pose: " + yamlPose(goal_->first) + "\n  tolerance: [";
        for (std::size_t axis = 0; axis < goal_->second.size(); ++axis) {
            const std::optional<double>& radius = goal_->second[axis];
            out += (axis > 0 ? ", " : "") + (radius ? yamlNumber(*radius) : std::string("null"));
        }
        out += "]\n";
    }
    if (bounds_) {
        out += "bounds: [";
        for (std::size_t axis = 0; axis < bounds_->size(); ++axis) {
            out += (axis > 0 ? ", [" : "[") + yamlNumber((*bounds_)[axis].first) + ", " + yamlNumber((*bounds_)[axis].second) +
                   "]";
        }
        out += "]\n";
    }

    if (!plannerParameters_.empty()) out += "planner:\n";
    for (const auto& [key, value] : plannerParameters_) out += "  " + yamlQuoted(key) + ": " + yamlQuoted(value) + "\n";
    return out;
}

Problem ProblemBuilder::build(const ProblemLoadOptions& options) const {
    return parseProblem(toYaml(), name_ + " (ProblemBuilder)", options);
}

}  // namespace cmgp
