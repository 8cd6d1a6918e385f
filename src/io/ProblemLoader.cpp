#include "cmgp/io/ProblemLoader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "cmgp/common/Exception.h"
#include "cmgp/io/InputFile.h"
#include "internal/YamlTree.h"

namespace cmgp {

namespace {

using internal::YamlNode;

std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? clipForMessage(key) : path + "." + clipForMessage(key);
}

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

// How a node reads in a message: plain scalars as written, quoted ones in quotes.
std::string describe(const YamlNode& node) {
    switch (node.kind()) {
        case YamlNode::Kind::kNull:
            return "null";
        case YamlNode::Kind::kScalar:
            return node.isPlain() ? clipForMessage(node.scalar())
                                  : "the string \"" + clipForMessage(node.scalar()) + "\"";
        case YamlNode::Kind::kSequence:
            return "a list of " + std::to_string(node.size());
        case YamlNode::Kind::kMap:
            break;
    }
    return "a map";
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// YAML 1.2 core-schema decimal: [-+]? ( \.[0-9]+ | [0-9]+ ( \.[0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool isDecimal(const std::string& text) {
    std::size_t i = 0;
    const std::size_t n = text.size();
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < n && isDigit(text[i])) ++i, ++digits;
    if (i < n && text[i] == '.') {
        ++i;
        while (i < n && isDigit(text[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
        std::size_t exponentDigits = 0;
        while (i < n && isDigit(text[i])) ++i, ++exponentDigits;
        if (exponentDigits == 0) return false;
    }
    return i == n;
}

// YAML's spellings of infinity and not-a-number.
bool isYamlInfinityOrNan(const std::string& text) {
    static const std::set<std::string> kSpellings = {".inf",  ".Inf",  ".INF",  "+.inf", "+.Inf", "+.INF",
                                                     "-.inf", "-.Inf", "-.INF", ".nan",  ".NaN",  ".NAN"};
    return kSpellings.count(text) > 0;
}

// A node with the path that names it in messages.
struct Field {
    YamlNode node;
    std::string path;
};

// A field whose YAML is not of the type its place in the format wants: thrown while a field is
// read, and kept as the description's unreadable field (or, at the top level, thrown as the
// document's error).
struct YamlTypeError {
    std::string path;
    std::string what;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw YamlTypeError{path, what}; }

double readNumber(const Field& field) {
    const YamlNode& node = field.node;
    if (!node.isScalar() || !node.isPlain()) fail(field.path, "expected a number, got " + describe(node));
    const std::string& text = node.scalar();
    if (isYamlInfinityOrNan(text)) fail(field.path, "expected a finite number, got " + text);
    if (!isDecimal(text)) fail(field.path, "expected a number, got " + clipForMessage(text));
    const char* first = text.data() + (text.front() == '+' ? 1 : 0);
    const char* last = text.data() + text.size();
    double value = 0.0;
    const auto result = std::from_chars(first, last, value);
    if (result.ec == std::errc() && result.ptr != last) {
        fail(field.path, "expected a number, got " + clipForMessage(text));
    }
    if (result.ec != std::errc() || !std::isfinite(value)) {
        fail(field.path, "expected a finite number, got " + clipForMessage(text) + " (out of the range of a double)");
    }
    return value;
}

int readInteger(const Field& field) {
    const YamlNode& node = field.node;
    if (!node.isScalar() || !node.isPlain()) fail(field.path, "expected an integer, got " + describe(node));
    const std::string& text = node.scalar();
    const char* first = text.data() + (!text.empty() && text.front() == '+' ? 1 : 0);
    const char* last = text.data() + text.size();
    int value = 0;
    const auto result = std::from_chars(first, last, value);
    if (text.empty() || result.ec != std::errc() || result.ptr != last) {
        fail(field.path, "expected an integer, got " + clipForMessage(text));
    }
    return value;
}

std::string readString(const Field& field) {
    if (!field.node.isScalar()) fail(field.path, "expected a string, got " + describe(field.node));
    return field.node.scalar();
}

std::vector<Field> readSequence(const Field& field) {
    if (!field.node.isSequence()) fail(field.path, "expected a list, got " + describe(field.node));
    const std::vector<YamlNode> nodes = field.node.items();
    std::vector<Field> items;
    items.reserve(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) items.push_back({nodes[i], indexed(field.path, i)});
    return items;
}

// Each item of a list, read by read(item, args...).
template <typename Read, typename... Args>
auto readEach(const Field& field, Read read, const Args&... args) {
    std::vector<std::decay_t<std::invoke_result_t<Read, const Field&, const Args&...>>> values;
    for (const Field& item : readSequence(field)) values.push_back(std::invoke(read, item, args...));
    return values;
}

// Exactly `count` numbers; `shape` names them in messages, e.g. "[x, y]".
std::vector<double> readNumbers(const Field& field, std::size_t count, const std::string& shape) {
    if (!field.node.isSequence() || field.node.size() != count) {
        fail(field.path,
             "expected " + shape + " (" + std::to_string(count) + " finite numbers), got " + describe(field.node));
    }
    return readEach(field, readNumber);
}

Vector2 readVector2(const Field& field, const std::string& shape) {
    const std::vector<double> v = readNumbers(field, 2, shape);
    return Vector2(v[0], v[1]);
}

Vector2 readPoint(const Field& field) { return readVector2(field, "[x, y]"); }

Pose2 readPose(const Field& field) {
    const std::vector<double> v = readNumbers(field, 3, "[x, y, theta]");
    return Pose2(v[0], v[1], v[2]);
}

// Two points, e.g. a segment [[x, y], [x, y]] or a box [[xmin, ymin], [xmax, ymax]].
std::pair<Vector2, Vector2> readPointPair(const Field& field, const std::string& shape) {
    if (!field.node.isSequence() || field.node.size() != 2) {
        fail(field.path, "expected " + shape + ", got " + describe(field.node));
    }
    const std::vector<Field> items = readSequence(field);
    return {readPoint(items[0]), readPoint(items[1])};
}

Polygon readPolygon(const Field& field) { return readEach(field, readPoint); }

// A YAML map whose keys have been checked: no unknown, duplicate or non-string keys.
class Map {
public:
    // `allowed` empty with `anyKey` set accepts every key (the planner block).
    Map(const Field& field, const std::vector<std::string>& allowed, bool anyKey = false) : path_(field.path) {
        if (!field.node.isMap()) fail(field.path, "expected a map, got " + describe(field.node));
        std::set<std::string> seen;
        for (const auto& [keyNode, value] : field.node.pairs()) {
            if (!keyNode.isScalar()) fail(field.path, "keys must be names, got " + describe(keyNode));
            const std::string& key = keyNode.scalar();
            const std::string keyPath = join(path_, key);
            if (!anyKey && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                std::string expected;
                for (const std::string& name : allowed) expected += (expected.empty() ? "" : ", ") + name;
                fail(keyPath, "unknown key (expected one of: " + expected + ")");
            }
            if (!seen.insert(key).second) fail(keyPath, "duplicate key");
            entries_.emplace_back(key, value);
        }
    }

    std::optional<Field> optional(const std::string& key) const {
        for (const auto& [name, node] : entries_) {
            if (name == key) return Field{node, join(path_, key)};
        }
        return std::nullopt;
    }

    // The value of `key` read by read(field, args...), if the map has the key.
    template <typename Read, typename... Args>
    auto read(const std::string& key, Read read, const Args&... args) const
        -> std::optional<std::decay_t<std::invoke_result_t<Read, const Field&, const Args&...>>> {
        const std::optional<Field> field = optional(key);
        if (!field) return std::nullopt;
        return std::invoke(read, *field, args...);
    }

    const std::vector<std::pair<std::string, YamlNode>>& entries() const { return entries_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::vector<std::pair<std::string, YamlNode>> entries_;
};

SupportDescription readSupport(const Field& field) {
    const Map support(field, {"max_force", "max_torque", "friction"});
    return {support.read("max_force", readNumber), support.read("max_torque", readNumber),
            support.read("friction", readNumber)};
}

WorldDescription readWorld(const Field& field) {
    const Map world(field, {"type", "gravity", "support"});
    return {world.read("type", readString), world.read("gravity", readVector2, "[g_x, g_y]"),
            world.read("support", readSupport)};
}

ObjectDescription readObject(const Field& field) {
    const Map object(field, {"pieces", "mass", "center_of_mass"});
    ObjectDescription description;
    if (const auto pieces = object.optional("pieces")) description.pieces = readEach(*pieces, readPolygon);
    description.mass = object.read("mass", readNumber);
    description.centerOfMass = object.read("center_of_mass", readPoint);
    return description;
}

BoxDescription readBox(const Field& field) {
    const Map box(field, {"center", "size", "angle"});
    return {box.read("center", readPoint), box.read("size", readVector2, "[width, height]"),
            box.read("angle", readNumber)};
}

ObstacleDescription readObstacle(const Field& field) {
    const Map entry(field, {"name", "polygon", "box"});
    return {entry.read("name", readString).value_or(""), entry.read("polygon", readPolygon),
            entry.read("box", readBox)};
}

// The obstacles of the top-level `environment` list, read while the parser streams its entries
// (so that a million boxes are never held as a parse tree). The first entry that cannot be read
// ends the list; it is reported when the environment's turn comes.
class StreamedEnvironment {
public:
    void add(const YamlNode& entry, std::size_t index) {
        if (error_) return;
        try {
            obstacles_.push_back(readObstacle(Field{entry, indexed(kKey, index)}));
        } catch (const YamlTypeError& error) {
            error_ = error;
        }
    }

    // The obstacles, or the first entry's error.
    std::vector<ObstacleDescription> take() {
        if (error_) throw *error_;
        return std::move(obstacles_);
    }

    static constexpr const char* kKey = "environment";

private:
    std::vector<ObstacleDescription> obstacles_;
    std::optional<YamlTypeError> error_;
};

std::vector<ObstacleDescription> readEnvironment(const Field& field, StreamedEnvironment& streamed) {
    return field.node.streamed() ? streamed.take() : readEach(field, readObstacle);
}

FrictionDescription readFriction(const Field& field) {
    const Map friction(field, {"environment", "manipulator"});
    return {friction.read("environment", readNumber), friction.read("manipulator", readNumber)};
}

Box2 readWorkspace(const Field& field) {
    const auto [min, max] = readPointPair(field, "[[xmin, ymin], [xmax, ymax]] (a box)");
    return {min, max};
}

FingersDescription readFingers(const Field& field) {
    const Map fingers(field, {"count", "radius", "max_normal_force", "forbidden_segments", "workspaces", "initial"});
    FingersDescription description;
    description.count = fingers.read("count", readInteger);
    description.radius = fingers.read("radius", readNumber);
    if (const auto force = fingers.optional("max_normal_force"); force && !force->node.isNull()) {
        description.maxNormalForce = readNumber(*force);
    }
    if (const auto segments = fingers.optional("forbidden_segments")) {
        description.forbiddenSegments = readEach(*segments, readPointPair, "[[x, y], [x, y]] (a segment)");
    }
    if (const auto workspaces = fingers.optional("workspaces")) {
        description.workspaces = readEach(*workspaces, readWorkspace);
    }
    if (const auto initial = fingers.optional("initial")) description.initial = readEach(*initial, readPoint);
    return description;
}

std::array<std::optional<double>, 3> readTolerance(const Field& field) {
    if (!field.node.isSequence() || field.node.size() != 3) {
        fail(field.path, "expected [r_x, r_y, r_theta] (3 radii, each > 0 or null), got " + describe(field.node));
    }
    const std::vector<Field> radii = readSequence(field);
    std::array<std::optional<double>, 3> tolerance;
    for (std::size_t axis = 0; axis < radii.size(); ++axis) {
        if (!radii[axis].node.isNull()) tolerance[axis] = readNumber(radii[axis]);
    }
    return tolerance;
}

GoalDescription readGoal(const Field& field) {
    const Map goal(field, {"pose", "tolerance"});
    return {goal.read("pose", readPose), goal.read("tolerance", readTolerance)};
}

std::array<std::pair<double, double>, 3> readBounds(const Field& field) {
    if (!field.node.isSequence() || field.node.size() != 3) {
        fail(field.path, "expected [[xmin, xmax], [ymin, ymax], [thetamin, thetamax]], got " + describe(field.node));
    }
    const std::vector<Field> pairs = readSequence(field);
    std::array<std::pair<double, double>, 3> bounds;
    for (std::size_t axis = 0; axis < pairs.size(); ++axis) {
        const std::vector<double> range = readNumbers(pairs[axis], 2, "[min, max]");
        bounds[axis] = {range[0], range[1]};
    }
    return bounds;
}

std::vector<std::pair<std::string, std::string>> readPlanner(const Field& field) {
    const Map planner(field, {}, /*anyKey=*/true);
    std::vector<std::pair<std::string, std::string>> parameters;
    for (const auto& [key, node] : planner.entries()) {
        if (!node.isScalar()) {
            fail(join(planner.path(), key), "expected a single value (a number or a word), got " + describe(node));
        }
        parameters.emplace_back(key, node.scalar());
    }
    return parameters;
}

// The top-level map, field by field in ProblemField order, until a field cannot be read.
ProblemDescription readDescription(const YamlNode& root, StreamedEnvironment& environment) {
    ProblemDescription d;
    const std::vector<std::tuple<ProblemField, std::string, std::function<void(const Field&)>>> fields = {
        {ProblemField::kFormat, "format", [&](const Field& f) { d.format = readString(f); }},
        {ProblemField::kName, "name", [&](const Field& f) { d.name = readString(f); }},
        {ProblemField::kDescription, "description", [&](const Field& f) { d.description = readString(f); }},
        {ProblemField::kWorld, "world", [&](const Field& f) { d.world = readWorld(f); }},
        {ProblemField::kObject, "object", [&](const Field& f) { d.object = readObject(f); }},
        {ProblemField::kEnvironment, StreamedEnvironment::kKey,
         [&](const Field& f) { d.environment = readEnvironment(f, environment); }},
        {ProblemField::kFriction, "friction", [&](const Field& f) { d.friction = readFriction(f); }},
        {ProblemField::kFingers, "fingers", [&](const Field& f) { d.fingers = readFingers(f); }},
        {ProblemField::kStart, "start", [&](const Field& f) { d.start = readPose(f); }},
        {ProblemField::kGoal, "goal", [&](const Field& f) { d.goal = readGoal(f); }},
        {ProblemField::kBounds, "bounds", [&](const Field& f) { d.bounds = readBounds(f); }},
        {ProblemField::kPlanner, "planner", [&](const Field& f) { d.planner = readPlanner(f); }},
    };
    std::vector<std::string> keys;
    for (const auto& entry : fields) keys.push_back(std::get<std::string>(entry));
    const Map document(Field{root, ""}, keys);
    for (const auto& [field, key, read] : fields) {
        const std::optional<Field> node = document.optional(key);
        if (!node) continue;
        try {
            read(*node);
        } catch (const YamlTypeError& error) {
            d.unreadable = UnreadableField{field, error.path, error.what};
            break;
        }
    }
    return d;
}

// A document without aliases has fewer nodes per byte of its text than this (the densest, "[?,?]",
// has 3 nodes per '?': a one-pair map, its null key and null value).
constexpr std::size_t kMaxNodesPerByte = 4;
// Nodes that aliases may add to a document beyond kMaxNodesPerByte per byte of the file: ample for
// reusing shapes, and bounded work and memory for reading it.
constexpr std::size_t kAliasAllowanceNodes = 1000000;

}  // namespace

ProblemDescription parseProblemDescription(const std::string& yamlText, const std::string& sourceName) {
    StreamedEnvironment environment;
    const internal::YamlStreamedList streamed{
        StreamedEnvironment::kKey,
        [&environment](const YamlNode& entry, std::size_t index) { environment.add(entry, index); }};
    const internal::YamlDocument document =
        internal::parseYaml(yamlText, sourceName, kMaxNodesPerByte * yamlText.size() + kAliasAllowanceNodes, streamed);
    if (document.documents == 0 || document.tree.empty() || document.tree.root().isNull()) {
        throw Exception(sourceName + ": the file is empty; expected a " + kProblemFormat + " map");
    }
    if (document.documents > 1) {
        throw Exception(sourceName + ": expected one YAML document, found " + std::to_string(document.documents));
    }
    const YamlNode root = document.tree.root();
    if (!root.isMap()) {
        throw Exception(sourceName + ": expected a " + kProblemFormat + " map at the top level, got " + describe(root));
    }
    try {
        return readDescription(root, environment);
    } catch (const YamlTypeError& error) {
        throw Exception(sourceName + ": " + (error.path.empty() ? "" : error.path + ": ") + error.what);
    }
}

Problem parseProblem(const std::string& yamlText, const std::string& sourceName, const ProblemLoadOptions& options) {
    return validateProblem(parseProblemDescription(yamlText, sourceName), sourceName, options);
}

Problem loadProblem(const std::string& path, const ProblemLoadOptions& options) {
    return parseProblem(readInputFile(path), path, options);
}

}  // namespace cmgp
