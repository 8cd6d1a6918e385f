#include "cmgp/io/ProblemWriter.h"

#include "internal/YamlEmit.h"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/io/AtomicFile.h"

namespace cmgp {

using internal::yamlNumber;
using internal::yamlPoint;
using internal::yamlPolygon;
using internal::yamlPose;
using internal::yamlQuoted;

namespace {

// `value` spelled by `write`, if it is given.
template <typename T, typename Write>
auto written(const std::optional<T>& value, Write write) -> std::optional<decltype(write(*value))> {
    if (!value) return std::nullopt;
    return write(*value);
}

// A flow map of the members that are given, in order: "{a: 1, b: 2}".
std::string flowMap(const std::vector<std::pair<std::string, std::optional<std::string>>>& members) {
    std::string out;
    for (const auto& [key, value] : members) {
        if (value) out += (out.empty() ? "" : ", ") + key + ": " + *value;
    }
    return "{" + out + "}";
}

std::string yamlPair(const Vector2& a, const Vector2& b) { return "[" + yamlPoint(a) + ", " + yamlPoint(b) + "]"; }

// The lines of a block map whose keys are indented by `indent`; members not given are left out.
class BlockMap {
public:
    explicit BlockMap(std::string indent) : indent_(std::move(indent)) {}

    void add(const std::string& key, const std::optional<std::string>& value) {
        if (value) lines_ += indent_ + key + ": " + *value + "\n";
    }

    // One item a line; "key: []" when empty.
    template <typename T, typename Write>
    void addList(const std::string& key, const std::optional<std::vector<T>>& items, Write write) {
        if (!items) return;
        lines_ += indent_ + key + (items->empty() ? ": []\n" : ":\n");
        for (const T& item : *items) lines_ += indent_ + "  - " + write(item) + "\n";
    }

    // A nested block map; "key: {}" when it has no member.
    void addMap(const std::string& key, const std::optional<BlockMap>& map) {
        if (map) lines_ += indent_ + key + (map->lines_.empty() ? ": {}\n" : ":\n" + map->lines_);
    }

    const std::string& text() const { return lines_; }

private:
    std::string indent_;
    std::string lines_;
};

BlockMap worldMap(const WorldDescription& world) {
    BlockMap map("  ");
    map.add("type", written(world.type, yamlQuoted));
    map.add("gravity", written(world.gravity, yamlPoint));
    map.add("support", written(world.support, [](const SupportDescription& support) {
                return flowMap({{"max_force", written(support.maxForce, yamlNumber)},
                                {"max_torque", written(support.maxTorque, yamlNumber)},
                                {"friction", written(support.friction, yamlNumber)}});
            }));
    return map;
}

BlockMap objectMap(const ObjectDescription& object) {
    BlockMap map("  ");
    map.addList("pieces", object.pieces, yamlPolygon);
    map.add("mass", written(object.mass, yamlNumber));
    map.add("center_of_mass", written(object.centerOfMass, yamlPoint));
    return map;
}

std::string obstacleFlow(const ObstacleDescription& obstacle) {
    const auto box = [](const BoxDescription& b) {
        return flowMap({{"center", written(b.center, yamlPoint)},
                        {"size", written(b.size, yamlPoint)},
                        {"angle", written(b.angle, yamlNumber)}});
    };
    return flowMap({{"name", obstacle.name.empty() ? std::nullopt : std::optional(yamlQuoted(obstacle.name))},
                    {"polygon", written(obstacle.polygon, yamlPolygon)},
                    {"box", written(obstacle.box, box)}});
}

BlockMap fingersMap(const FingersDescription& fingers) {
    BlockMap map("  ");
    map.add("count", written(fingers.count, [](int count) { return std::to_string(count); }));
    map.add("radius", written(fingers.radius, yamlNumber));
    map.add("max_normal_force", written(fingers.maxNormalForce, yamlNumber));
    map.addList("forbidden_segments", fingers.forbiddenSegments,
                [](const Segment& s) { return yamlPair(s.first, s.second); });
    map.addList("workspaces", fingers.workspaces, [](const Box2& box) { return yamlPair(box.min, box.max); });
    map.addList("initial", fingers.initial, yamlPoint);
    return map;
}

BlockMap goalMap(const GoalDescription& goal) {
    BlockMap map("  ");
    map.add("pose", written(goal.pose, yamlPose));
    map.add("tolerance", written(goal.tolerance, [](const std::array<std::optional<double>, 3>& radii) {
                std::string out;
                for (const std::optional<double>& radius : radii) {
                    out += (out.empty() ? "" : ", ") + written(radius, yamlNumber).value_or("null");
                }
                return "[" + out + "]";
            }));
    return map;
}

std::string yamlBounds(const std::array<std::pair<double, double>, 3>& bounds) {
    std::string out;
    for (const auto& [lo, hi] : bounds) {
        out += (out.empty() ? "[" : ", [") + yamlNumber(lo) + ", " + yamlNumber(hi) + "]";
    }
    return "[" + out + "]";
}

BlockMap plannerMap(const std::vector<std::pair<std::string, std::string>>& planner) {
    BlockMap map("  ");
    for (const auto& [key, value] : planner) map.add(yamlQuoted(key), yamlQuoted(value));
    return map;
}

template <typename T>
std::optional<std::vector<T>> unlessEmpty(const std::vector<T>& items) {
    if (items.empty()) return std::nullopt;
    return items;
}

// The fields a problem file needs to read back as `problem`: obstacles as polygons, the centre of
// mass and the planar support as derived, optional fields when set.
ProblemDescription described(const Problem& problem) {
    ProblemDescription description;
    description.format = kProblemFormat;
    description.name = problem.name;
    if (!problem.description.empty()) description.description = problem.description;
    WorldDescription& world = description.world.emplace();
    if (problem.worldType == WorldType::kVertical) {
        world.type = "vertical";
        world.gravity = problem.gravity;
    } else if (problem.supportMaxForce == 0.0 && problem.supportMaxTorque == 0.0) {
        world.type = "planar";
        world.support = SupportDescription{std::nullopt, std::nullopt, 0.0};
    } else {
        world.type = "planar";
        world.support = SupportDescription{problem.supportMaxForce, problem.supportMaxTorque, std::nullopt};
    }
    description.object = ObjectDescription{problem.objectPieces, problem.mass, problem.centerOfMass};
    std::vector<ObstacleDescription>& environment = description.environment.emplace();
    for (const Obstacle& obstacle : problem.environment) {
        environment.push_back({obstacle.name, obstacle.polygon, std::nullopt});
    }
    description.friction = FrictionDescription{problem.muEnvironment, problem.muManipulator};
    description.fingers = FingersDescription{problem.fingerCount,
                                             problem.fingerRadius,
                                             problem.fingerMaxNormalForce,
                                             unlessEmpty(problem.forbiddenSegments),
                                             unlessEmpty(problem.fingerWorkspaces),
                                             unlessEmpty(problem.initialFingers)};
    description.start = problem.start;
    description.goal = GoalDescription{problem.goal.pose, problem.goal.tolerance};
    description.bounds = problem.bounds;
    description.planner = unlessEmpty(problem.plannerParameters);
    return description;
}

}  // namespace

std::string problemToYaml(const ProblemDescription& description) {
    BlockMap top("");
    top.add("format", written(description.format, yamlQuoted));
    top.add("name", written(description.name, yamlQuoted));
    top.add("description", written(description.description, yamlQuoted));
    top.addMap("world", written(description.world, worldMap));
    top.addMap("object", written(description.object, objectMap));
    top.addList("environment", description.environment, obstacleFlow);
    top.add("friction", written(description.friction, [](const FrictionDescription& friction) {
                return flowMap({{"environment", written(friction.environment, yamlNumber)},
                                {"manipulator", written(friction.manipulator, yamlNumber)}});
            }));
    top.addMap("fingers", written(description.fingers, fingersMap));
    top.add("start", written(description.start, yamlPose));
    top.addMap("goal", written(description.goal, goalMap));
    top.add("bounds", written(description.bounds, yamlBounds));
    top.addMap("planner", written(description.planner, plannerMap));
    return top.text();
}

std::string problemToYaml(const Problem& problem) { return problemToYaml(described(problem)); }

void writeProblem(const std::string& path, const Problem& problem) {
    writeFileAtomically(path, problemToYaml(problem));
}

}  // namespace cmgp
