#include "cmgp/io/ProblemBuilder.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace cmgp {

namespace {

// Enough for the shortest round-trip form of any double ("-1.2345678901234567e-308").
constexpr std::size_t kNumberBuffer = 32;

// The shortest decimal that reads back as exactly `value`; YAML's spelling for non-finite values.
std::string number(double value) {
    if (std::isnan(value)) return ".nan";
    if (std::isinf(value)) return value > 0.0 ? ".inf" : "-.inf";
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

ProblemBuilder::ProblemBuilder(std::string name) : name_(std::move(name)) {}

ProblemBuilder& ProblemBuilder::description(std::string text) {
    description_ = std::move(text);
    return *this;
}

ProblemBuilder& ProblemBuilder::verticalWorld(const Vector2& gravity_W) {
    world_ = "{type: vertical, gravity: " + point(gravity_W) + "}";
    return *this;
}

ProblemBuilder& ProblemBuilder::planarWorld(double maxForce, double maxTorque) {
    world_ = "{type: planar, support: {max_force: " + number(maxForce) + ", max_torque: " + number(maxTorque) + "}}";
    return *this;
}

ProblemBuilder& ProblemBuilder::planarWorldWithFriction(double mu) {
    world_ = "{type: planar, support: {friction: " + number(mu) + "}}";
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
    environment_.push_back({std::move(name), "polygon: " + polygon(polygon_W)});
    return *this;
}

ProblemBuilder& ProblemBuilder::addBoxObstacle(std::string name, const Vector2& center_W, const Vector2& size,
                                               double angle) {
    environment_.push_back({std::move(name), "box: {center: " + point(center_W) + ", size: " + point(size) +
                                                 ", angle: " + number(angle) + "}"});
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
    out += "name: " + quoted(name_) + "\n";
    if (description_) out += "description: " + quoted(*description_) + "\n";
    if (world_) out += "world: " + *world_ + "\n";

    if (!pieces_.empty() || mass_ || centerOfMass_) {
        out += "object:\n";
        if (!pieces_.empty()) out += "  pieces:\n";
        for (const Polygon& piece : pieces_) out += "    - " + polygon(piece) + "\n";
        if (mass_) out += "  mass: " + number(*mass_) + "\n";
        if (centerOfMass_) out += "  center_of_mass: " + point(*centerOfMass_) + "\n";
    }

    out += environment_.empty() ? "environment: []\n" : "environment:\n";
    for (const ObstacleEntry& obstacle : environment_) {
        out += "  - {";
        if (!obstacle.name.empty()) out += "name: " + quoted(obstacle.name) + ", ";
        out += obstacle.shape + "}\n";
    }

    if (friction_) {
        out += "friction: {environment: " + number(friction_->first) + ", manipulator: " + number(friction_->second) +
               "}\n";
    }

    if (fingers_ || maxFingerNormalForce_ || !forbiddenSegments_.empty() || !fingerWorkspaces_.empty() ||
        initialFingers_) {
        out += "fingers:\n";
        if (fingers_) {
            out += "  count: " + std::to_string(fingers_->first) + "\n";
            out += "  radius: " + number(fingers_->second) + "\n";
        }
        if (maxFingerNormalForce_) out += "  max_normal_force: " + number(*maxFingerNormalForce_) + "\n";
        if (!forbiddenSegments_.empty()) out += "  forbidden_segments:\n";
        for (const Segment& s : forbiddenSegments_) out += "    - [" + point(s.first) + ", " + point(s.second) + "]\n";
        if (!fingerWorkspaces_.empty()) out += "  workspaces:\n";
        for (const Box2& box : fingerWorkspaces_) out += "    - [" + point(box.min) + ", " + point(box.max) + "]\n";
        if (initialFingers_) {
            out += initialFingers_->empty() ? "  initial: []\n" : "  initial:\n";
            for (const Vector2& p : *initialFingers_) out += "    - " + point(p) + "\n";
        }
    }

    if (start_) out += "start: " + pose(*start_) + "\n";
    if (goal_) {
        out += "goal:\n  pose: " + pose(goal_->first) + "\n  tolerance: [";
        for (std::size_t axis = 0; axis < goal_->second.size(); ++axis) {
            const std::optional<double>& radius = goal_->second[axis];
            out += (axis > 0 ? ", " : "") + (radius ? number(*radius) : std::string("null"));
        }
        out += "]\n";
    }
    if (bounds_) {
        out += "bounds: [";
        for (std::size_t axis = 0; axis < bounds_->size(); ++axis) {
            out += (axis > 0 ? ", [" : "[") + number((*bounds_)[axis].first) + ", " + number((*bounds_)[axis].second) +
                   "]";
        }
        out += "]\n";
    }

    if (!plannerParameters_.empty()) out += "planner:\n";
    for (const auto& [key, value] : plannerParameters_) out += "  " + quoted(key) + ": " + quoted(value) + "\n";
    return out;
}

Problem ProblemBuilder::build(const ProblemLoadOptions& options) const {
    return parseProblem(toYaml(), name_ + " (ProblemBuilder)", options);
}

}  // namespace cmgp
