#include "cmgp/io/ProblemLoader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <locale>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/Exception.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/io/InputFile.h"
#include "cmgp/checker/PlanChecker.h"
#include "internal/YamlTree.h"

namespace cmgp {

namespace {

using internal::YamlNode;

constexpr const char* kFormat = "cmgp-problem/1";

// Finger points and forbidden segments must lie this close to the object outline [m].
constexpr double kOnOutlineTolerance = 1e-6;

// A polygon whose |area| is at most this fraction of its squared extent has zero area, and two
// vertices closer than this fraction of the extent coincide.
constexpr double kDegenerateRelative = 1e-12;

// Significant digits of numbers quoted in messages.
constexpr int kMessageDigits = 6;

// A closed interval a kind of number must lie in (the ranges of ProblemLoader.h), and its name.
struct Interval {
    double lo;
    double hi;
    const char* what;
};

// Any finite number, for values whose sign is checked (with its own message) before their range.
constexpr Interval kFinite{-std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), "finite numbers"};
constexpr Interval kCoordinates{-kMaxProblemCoordinate, kMaxProblemCoordinate, "the range of coordinates, m or rad"};
constexpr Interval kGravityComponents{-kMaxProblemScale, kMaxProblemScale, "the range of gravity, m/s^2"};
// The longest side spans the whole range of coordinates.
constexpr Interval kBoxSides{kMinProblemLength, 2.0 * kMaxProblemCoordinate, "the range of box sides, m"};
constexpr Interval kScales{kMinProblemScale, kMaxProblemScale, "the range of physical scales, SI units"};
constexpr Interval kFrictionCoefficients{0.0, kMaxProblemScale, "the range of friction coefficients"};
constexpr Interval kFingerRadii{0.0, kMaxProblemCoordinate, "the range of finger radii, m"};
// The largest radius spans the whole range of coordinates; the smallest keeps (d / r)^2 finite.
constexpr Interval kToleranceRadii{kMinProblemScale, 2.0 * kMaxProblemCoordinate,
                                   "the range of goal tolerances, m or rad"};

const char* const kAxisNames[3] = {"x", "y", "theta"};

std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? clipForMessage(key) : path + "." + clipForMessage(key);
}

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string show(double value) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(kMessageDigits);
    out << value;
    return out.str();
}

std::string showPair(double a, double b) { return "[" + show(a) + ", " + show(b) + "]"; }

// How a node reads in a message: plain scalars as written, quoted ones in quotes.
std::string describe(const YamlNode& node) {
    switch (node.kind()) {
        case YamlNode::Kind::kNull:
            return "null";
        case YamlNode::Kind::kScalar:
            return node.isPlain() ? clipForMessage(node.scalar()) : "the string \"" + clipForMessage(node.scalar()) + "\"";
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

// Reads typed values from YAML nodes; every failure names the file and the field path.
class YamlReader {
public:
    explicit YamlReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw Exception(path.empty() ? source_ + ": " + what : source_ + ": " + path + ": " + what);
    }

    double number(const Field& field) const {
        const YamlNode& node = field.node;
        if (!node.isScalar() || !node.isPlain()) fail(field.path, "expected a number, got " + describe(node));
        const std::string& text = node.scalar();
        if (isYamlInfinityOrNan(text)) fail(field.path, "expected a finite number, got " + text);
        if (!isDecimal(text)) fail(field.path, "expected a number, got " + clipForMessage(text));
        const char* first = text.data() + (text.front() == '+' ? 1 : 0);
        const char* last = text.data() + text.size();
        double value = 0.0;
        const auto result = std::from_chars(first, last, value);
        if (result.ec == std::errc() && result.ptr != last) fail(field.path, "expected a number, got " + clipForMessage(text));
        if (result.ec != std::errc() || !std::isfinite(value)) {
            fail(field.path, "expected a finite number, got " + clipForMessage(text) + " (out of the range of a double)");
        }
        return value;
    }

    // `value`, read from `field`, if it lies in `range`.
    double inRange(const Field& field, double value, const Interval& range) const {
        if (!(value >= range.lo && value <= range.hi)) {
            fail(field.path, "out of range: expected a number in [" + show(range.lo) + ", " + show(range.hi) + "] (" +
                                 range.what + "), got " + show(value));
        }
        return value;
    }

    double numberIn(const Field& field, const Interval& range) const { return inRange(field, number(field), range); }

    double numberAtLeast(const Field& field, double minimum) const {
        const double value = number(field);
        if (!(value >= minimum)) fail(field.path, "must be >= " + show(minimum) + ", got " + show(value));
        return value;
    }

    double positiveNumber(const Field& field) const {
        const double value = number(field);
        if (!(value > 0.0)) fail(field.path, "must be > 0, got " + show(value));
        return value;
    }

    // A positive physical scale (mass, force, torque) in the range of scales.
    double scale(const Field& field) const { return inRange(field, positiveNumber(field), kScales); }

    // A number >= 0 in `range`.
    double nonNegativeIn(const Field& field, const Interval& range) const {
        return inRange(field, numberAtLeast(field, 0.0), range);
    }

    int integer(const Field& field) const {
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

    std::string string(const Field& field) const {
        if (!field.node.isScalar()) fail(field.path, "expected a string, got " + describe(field.node));
        return field.node.scalar();
    }

    std::vector<Field> sequence(const Field& field) const {
        if (!field.node.isSequence()) fail(field.path, "expected a list, got " + describe(field.node));
        const std::vector<YamlNode> nodes = field.node.items();
        std::vector<Field> items;
        items.reserve(nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) items.push_back({nodes[i], indexed(field.path, i)});
        return items;
    }

    // Exactly `count` numbers, each in `range`; `shape` names them in messages, e.g. "[x, y]".
    std::vector<double> numbers(const Field& field, std::size_t count, const std::string& shape,
                                const Interval& range) const {
        if (!field.node.isSequence() || field.node.size() != count) {
            fail(field.path,
                 "expected " + shape + " (" + std::to_string(count) + " finite numbers), got " + describe(field.node));
        }
        std::vector<double> values;
        for (const Field& item : sequence(field)) values.push_back(numberIn(item, range));
        return values;
    }

    Vector2 vector2(const Field& field, const std::string& shape, const Interval& range) const {
        const std::vector<double> v = numbers(field, 2, shape, range);
        return Vector2(v[0], v[1]);
    }

    // A point [x, y] in the range of coordinates.
    Vector2 point(const Field& field) const { return vector2(field, "[x, y]", kCoordinates); }

    Pose2 pose(const Field& field) const {
        const std::vector<double> v = numbers(field, 3, "[x, y, theta]", kCoordinates);
        return Pose2(v[0], v[1], v[2]);
    }

    // Two points, e.g. a segment [[x, y], [x, y]] or a box [[xmin, ymin], [xmax, ymax]].
    std::pair<Vector2, Vector2> pointPair(const Field& field, const std::string& shape) const {
        if (!field.node.isSequence() || field.node.size() != 2) {
            fail(field.path, "expected " + shape + ", got " + describe(field.node));
        }
        const std::vector<Field> items = sequence(field);
        return {point(items[0]), point(items[1])};
    }

    // A convex counter-clockwise polygon with at least 3 distinct vertices and non-zero area.
    Polygon polygon(const Field& field) const {
        const std::vector<Field> items = sequence(field);
        if (items.size() < 3) {
            fail(field.path, "a polygon needs at least 3 vertices, got " + std::to_string(items.size()));
        }
        Polygon polygon;
        for (const Field& item : items) polygon.push_back(point(item));
        checkShape(field.path, polygon);
        return polygon;
    }

    // A polygon (vertices in the range of coordinates) with distinct vertices, at least
    // kMinProblemLength across, non-zero area, convex and counter-clockwise.
    void checkShape(const std::string& path, const Polygon& polygon) const {
        const std::size_t n = polygon.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vector2& v = polygon[i];
            if (!(std::abs(v.x()) <= kMaxProblemCoordinate && std::abs(v.y()) <= kMaxProblemCoordinate)) {
                fail(path, "vertex " + std::to_string(i) + " = " + showPair(v.x(), v.y()) +
                               " lies outside [-" + show(kMaxProblemCoordinate) + ", " + show(kMaxProblemCoordinate) +
                               "] (" + kCoordinates.what + ")");
            }
        }
        Vector2 lo = polygon.front();
        Vector2 hi = polygon.front();
        for (const Vector2& v : polygon) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        const double extent = (hi - lo).norm();
        if (!(extent >= kMinProblemLength)) {
            fail(path, "the polygon is " + show(extent) + " m across, smaller than " + show(kMinProblemLength) + " m");
        }
        for (std::size_t i = 0; i < n; ++i) {
            if ((polygon[(i + 1) % n] - polygon[i]).norm() <= kDegenerateRelative * extent) {
                fail(path, "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide");
            }
        }
        const double area = signedArea(polygon);
        if (std::abs(area) <= kDegenerateRelative * extent * extent) fail(path, "polygon has zero area");
        if (area < 0.0) fail(path, "polygon is clockwise; list its vertices counter-clockwise");
        if (!isConvexCounterClockwise(polygon)) {
            fail(path, "polygon is not convex; split a non-convex shape into convex pieces");
        }
    }

private:
    std::string source_;
};

// A YAML map whose keys have been checked: no unknown, duplicate or non-string keys.
class Map {
public:
    // `allowed` empty with `anyKey` set accepts every key (the planner block).
    Map(const YamlReader& reader, const Field& field, std::vector<std::string> allowed, bool anyKey = false)
        : reader_(reader), path_(field.path) {
        if (!field.node.isMap()) reader.fail(field.path, "expected a map, got " + describe(field.node));
        std::set<std::string> seen;
        for (const auto& [keyNode, value] : field.node.pairs()) {
            if (!keyNode.isScalar()) reader.fail(field.path, "keys must be names, got " + describe(keyNode));
            const std::string& key = keyNode.scalar();
            const std::string keyPath = join(path_, key);
            if (!anyKey && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                std::string expected;
                for (const std::string& name : allowed) expected += (expected.empty() ? "" : ", ") + name;
                reader.fail(keyPath, "unknown key (expected one of: " + expected + ")");
            }
            if (!seen.insert(key).second) reader.fail(keyPath, "duplicate key");
            entries_.emplace_back(key, value);
        }
    }

    bool has(const std::string& key) const { return find(key) != nullptr; }

    std::optional<Field> optional(const std::string& key) const {
        const YamlNode* node = find(key);
        if (node == nullptr) return std::nullopt;
        return Field{*node, join(path_, key)};
    }

    Field required(const std::string& key) const {
        std::optional<Field> field = optional(key);
        if (!field) reader_.fail(join(path_, key), "missing required field");
        return *field;
    }

    const std::vector<std::pair<std::string, YamlNode>>& entries() const { return entries_; }
    const std::string& path() const { return path_; }

private:
    const YamlNode* find(const std::string& key) const {
        for (const auto& entry : entries_) {
            if (entry.first == key) return &entry.second;
        }
        return nullptr;
    }

    const YamlReader& reader_;
    std::string path_;
    std::vector<std::pair<std::string, YamlNode>> entries_;
};

bool isValidName(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(),
                                        [](char c) { return (c >= 'a' && c <= 'z') || isDigit(c) || c == '_'; });
}

// The four corners of a box {center, size, angle}, counter-clockwise.
Polygon boxPolygon(const YamlReader& reader, const Field& field) {
    const Map box(reader, field, {"center", "size", "angle"});
    const Vector2 center = reader.point(box.required("center"));
    const Field sizeField = box.required("size");
    const Vector2 size = reader.vector2(sizeField, "[width, height]", kFinite);
    if (!(size.x() > 0.0 && size.y() > 0.0)) {
        reader.fail(sizeField.path, "both sides must be > 0, got " + showPair(size.x(), size.y()));
    }
    const std::vector<Field> sides = reader.sequence(sizeField);
    for (std::size_t i = 0; i < sides.size(); ++i) reader.inRange(sides[i], size[static_cast<Eigen::Index>(i)], kBoxSides);
    const std::optional<Field> angleField = box.optional("angle");
    const double angle = angleField ? reader.numberIn(*angleField, kCoordinates) : 0.0;
    const Pose2 X(center, angle);
    const Vector2 half = 0.5 * size;
    const Polygon corners{X.transformPoint(Vector2(-half.x(), -half.y())), X.transformPoint(Vector2(half.x(), -half.y())),
                          X.transformPoint(Vector2(half.x(), half.y())), X.transformPoint(Vector2(-half.x(), half.y()))};
    reader.checkShape(field.path, corners);
    return corners;
}

// How the planar support was given: explicit limits or a Coulomb coefficient.
struct SupportSpec {
    std::optional<double> friction;
    double maxForce{0.0};
    double maxTorque{0.0};
};

void readWorld(const YamlReader& reader, const Field& field, Problem& problem, SupportSpec& support) {
    const Map world(reader, field, {"type", "gravity", "support"});
    const Field typeField = world.required("type");
    const std::string type = reader.string(typeField);
    if (type == "vertical") {
        problem.worldType = WorldType::kVertical;
        problem.gravity = reader.vector2(world.required("gravity"), "[g_x, g_y]", kGravityComponents);
        if (const auto supportField = world.optional("support")) {
            reader.fail(supportField->path, "only a planar world has a support (a vertical world has gravity)");
        }
        return;
    }
    if (type != "planar") reader.fail(typeField.path, "expected \"vertical\" or \"planar\", got \"" + clipForMessage(type) + "\"");
    problem.worldType = WorldType::kPlanar;
    if (const auto gravityField = world.optional("gravity")) {
        reader.fail(gravityField->path, "only a vertical world has gravity (a planar world has a support)");
    }
    const Map supportMap(reader, world.required("support"), {"max_force", "max_torque", "friction"});
    const bool hasLimits = supportMap.has("max_force") || supportMap.has("max_torque");
    if (const auto frictionField = supportMap.optional("friction")) {
        if (hasLimits) {
            reader.fail(supportMap.path(), "give either friction or max_force and max_torque, not both");
        }
        support.friction = reader.nonNegativeIn(*frictionField, kFrictionCoefficients);
        return;
    }
    if (!hasLimits) reader.fail(supportMap.path(), "expected {max_force, max_torque} or {friction}");
    support.maxForce = reader.scale(supportMap.required("max_force"));
    support.maxTorque = reader.scale(supportMap.required("max_torque"));
}

void readObject(const YamlReader& reader, const Field& field, Problem& problem) {
    const Map object(reader, field, {"pieces", "mass", "center_of_mass"});
    const Field piecesField = object.required("pieces");
    const std::vector<Field> pieces = reader.sequence(piecesField);
    if (pieces.empty()) reader.fail(piecesField.path, "the object needs at least one piece");
    for (const Field& piece : pieces) problem.objectPieces.push_back(reader.polygon(piece));

    const std::vector<Polygon> rings = unionRings(problem.objectPieces);
    const auto holes = std::count_if(rings.begin(), rings.end(), [](const Polygon& r) { return signedArea(r) < 0.0; });
    const auto parts = static_cast<std::ptrdiff_t>(rings.size()) - holes;
    if (parts != 1) {
        reader.fail(piecesField.path, "the pieces do not form one connected object (their union has " +
                                          std::to_string(parts) + " separate parts)");
    }
    if (holes > 0) {
        reader.fail(piecesField.path, "the union of the pieces has " + std::to_string(holes) +
                                          " hole(s); the object outline the fingers move on must be one boundary");
    }
    const auto outer = std::find_if(rings.begin(), rings.end(), [](const Polygon& r) { return signedArea(r) > 0.0; });
    problem.objectOutline = Outline(*outer);

    problem.mass = reader.scale(object.required("mass"));
    const std::optional<Field> comField = object.optional("center_of_mass");
    problem.centerOfMass = comField ? reader.point(*comField) : problem.objectOutline.centroid();
}

Obstacle readObstacle(const YamlReader& reader, const Field& entryField) {
    const Map entry(reader, entryField, {"name", "polygon", "box"});
    Obstacle obstacle;
    if (const auto nameField = entry.optional("name")) obstacle.name = reader.string(*nameField);
    const std::optional<Field> polygonField = entry.optional("polygon");
    const std::optional<Field> boxField = entry.optional("box");
    if (polygonField.has_value() == boxField.has_value()) {
        reader.fail(entryField.path, "give exactly one of polygon or box");
    }
    obstacle.polygon = polygonField ? reader.polygon(*polygonField) : boxPolygon(reader, *boxField);
    return obstacle;
}

// The obstacles of the top-level `environment` list, read while the parser streams its entries
// (so that a million boxes are never held as a parse tree). The first entry that breaks a rule is
// kept and reported when the environment's turn comes: fields are checked in a fixed order.
class StreamedEnvironment {
public:
    explicit StreamedEnvironment(const YamlReader& reader) : reader_(reader) {}

    void add(const YamlNode& entry, std::size_t index) {
        if (error_) return;
        try {
            obstacles_.push_back(readObstacle(reader_, Field{entry, indexed(kKey, index)}));
        } catch (const Exception&) {
            error_ = std::current_exception();
        }
    }

    /// The obstacles, or the first entry's error.
    std::vector<Obstacle> take() {
        if (error_) std::rethrow_exception(error_);
        return std::move(obstacles_);
    }

    static constexpr const char* kKey = "environment";

private:
    const YamlReader& reader_;
    std::vector<Obstacle> obstacles_;
    std::exception_ptr error_;
};

void readEnvironment(const YamlReader& reader, const Field& field, StreamedEnvironment& streamed, Problem& problem) {
    if (field.node.streamed()) {
        problem.environment = streamed.take();
        return;
    }
    for (const Field& entryField : reader.sequence(field)) problem.environment.push_back(readObstacle(reader, entryField));
}

void readFriction(const YamlReader& reader, const Field& field, Problem& problem) {
    const Map friction(reader, field, {"environment", "manipulator"});
    problem.muEnvironment = reader.nonNegativeIn(friction.required("environment"), kFrictionCoefficients);
    problem.muManipulator = reader.nonNegativeIn(friction.required("manipulator"), kFrictionCoefficients);
}

// A list that must hold exactly one entry per finger.
std::vector<Field> perFinger(const YamlReader& reader, const Field& field, int count, const std::string& what) {
    std::vector<Field> items = reader.sequence(field);
    if (items.size() != static_cast<std::size_t>(count)) {
        reader.fail(field.path, "expected " + std::to_string(count) + " " + what + " (one per finger), got " +
                                    std::to_string(items.size()));
    }
    return items;
}

void readFingers(const YamlReader& reader, const Field& field, Problem& problem) {
    const Map fingers(reader, field,
                      {"count", "radius", "max_normal_force", "forbidden_segments", "workspaces", "initial"});
    const Field countField = fingers.required("count");
    problem.fingerCount = reader.integer(countField);
    if (problem.fingerCount < 1) {
        reader.fail(countField.path, "must be >= 1, got " + std::to_string(problem.fingerCount));
    }
    if (problem.fingerCount > kMaxFingerCount) {
        reader.fail(countField.path, "at most " + std::to_string(kMaxFingerCount) + " fingers, got " +
                                         std::to_string(problem.fingerCount));
    }
    problem.fingerRadius = reader.nonNegativeIn(fingers.required("radius"), kFingerRadii);
    if (const auto forceField = fingers.optional("max_normal_force")) {
        if (!forceField->node.isNull()) problem.fingerMaxNormalForce = reader.scale(*forceField);
    }

    if (const auto segmentsField = fingers.optional("forbidden_segments")) {
        for (const Field& segmentField : reader.sequence(*segmentsField)) {
            const Segment segment = reader.pointPair(segmentField, "[[x, y], [x, y]] (a segment)");
            if (!problem.objectOutline.arcInterval(segment, kOnOutlineTolerance)) {
                reader.fail(segmentField.path, "the segment does not lie on the object outline (within " +
                                                   show(kOnOutlineTolerance) + " m)");
            }
            problem.forbiddenSegments.push_back(segment);
        }
    }
    if (const auto workspacesField = fingers.optional("workspaces")) {
        for (const Field& boxField : perFinger(reader, *workspacesField, problem.fingerCount, "boxes")) {
            const auto corners = reader.pointPair(boxField, "[[xmin, ymin], [xmax, ymax]] (a box)");
            const Box2 box{corners.first, corners.second};
            if (!(box.min.x() < box.max.x() && box.min.y() < box.max.y())) {
                reader.fail(boxField.path, "expected min < max in x and y, got [" + showPair(box.min.x(), box.min.y()) +
                                               ", " + showPair(box.max.x(), box.max.y()) + "]");
            }
            problem.fingerWorkspaces.push_back(box);
        }
    }
    if (const auto initialField = fingers.optional("initial")) {
        for (const Field& pointField : perFinger(reader, *initialField, problem.fingerCount, "points")) {
            const Vector2 p_O = reader.point(pointField);
            const double distance = problem.objectOutline.distance(p_O);
            if (distance > kOnOutlineTolerance) {
                reader.fail(pointField.path, "the point is " + show(distance) +
                                                 " m from the object outline (it must lie on it, within " +
                                                 show(kOnOutlineTolerance) + " m)");
            }
            problem.initialFingers.push_back(p_O);
        }
    }
}

void readGoal(const YamlReader& reader, const Field& field, Problem& problem) {
    const Map goal(reader, field, {"pose", "tolerance"});
    problem.goal.pose = reader.pose(goal.required("pose"));
    const Field toleranceField = goal.required("tolerance");
    if (!toleranceField.node.isSequence() || toleranceField.node.size() != 3) {
        reader.fail(toleranceField.path,
                    "expected [r_x, r_y, r_theta] (3 radii, each > 0 or null), got " + describe(toleranceField.node));
    }
    const std::vector<Field> radii = reader.sequence(toleranceField);
    for (std::size_t axis = 0; axis < radii.size(); ++axis) {
        if (radii[axis].node.isNull()) continue;
        const double radius = reader.number(radii[axis]);
        if (!(radius > 0.0)) {
            reader.fail(radii[axis].path, "a radius must be > 0 (or null to ignore the axis), got " + show(radius));
        }
        problem.goal.tolerance[axis] = reader.inRange(radii[axis], radius, kToleranceRadii);
    }
}

void readBounds(const YamlReader& reader, const Field& field, Problem& problem) {
    if (!field.node.isSequence() || field.node.size() != 3) {
        reader.fail(field.path,
                    "expected [[xmin, xmax], [ymin, ymax], [thetamin, thetamax]], got " + describe(field.node));
    }
    const std::vector<Field> pairs = reader.sequence(field);
    for (std::size_t axis = 0; axis < pairs.size(); ++axis) {
        const std::vector<double> range = reader.numbers(pairs[axis], 2, "[min, max]", kCoordinates);
        if (!(range[0] < range[1])) {
            reader.fail(pairs[axis].path, "expected min < max, got " + showPair(range[0], range[1]));
        }
        problem.bounds[axis] = {range[0], range[1]};
    }
}

void readPlanner(const YamlReader& reader, const Field& field, Problem& problem) {
    const Map planner(reader, field, {}, /*anyKey=*/true);
    for (const auto& [key, node] : planner.entries()) {
        if (!node.isScalar()) {
            reader.fail(join(planner.path(), key),
                        "expected a single value (a number or a word), got " + describe(node));
        }
        problem.plannerParameters.emplace_back(key, node.scalar());
    }
}

// The force scale the planner divides every force by (the weight, or the planar support's f_max)
// lies in the range of scales; the field named is the one that sets it.
void checkForceScale(const YamlReader& reader, const Problem& problem, const SupportSpec& support) {
    const bool planar = problem.worldType == WorldType::kPlanar;
    const double scale = planar ? problem.supportMaxForce : problem.weight();
    if (scale >= kMinProblemScale && scale <= kMaxProblemScale) return;
    const std::string quantity = !planar          ? "the weight m |g| = "
                                 : support.friction ? "the support's f_max = mu m g = "
                                                    : "the support's f_max = ";
    reader.fail(!planar ? "world.gravity" : support.friction ? "world.support.friction" : "world.support.max_force",
                quantity + show(scale) + " N is outside [" + show(kMinProblemScale) + ", " + show(kMaxProblemScale) +
                    "] (the force scale of the planner)");
}

// The corners (lower, upper) of the axis-aligned box around `points`.
std::pair<Vector2, Vector2> boundingBox(const std::vector<Vector2>& points) {
    Vector2 lo = points.front();
    Vector2 hi = lo;
    for (const Vector2& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return {lo, hi};
}

// The obstacles whose bounding box comes within `margin` of the object's at pose X_WO: the only
// ones the object can touch or penetrate there, so a contact detector over them answers every
// query at that pose within `margin` as one over the whole environment would, without building
// the whole environment's union and index (a third of the load time of 10^5 boxes).
std::vector<Polygon> obstaclesNear(const Problem& problem, const Pose2& X_WO, double margin) {
    std::vector<Vector2> objectPoints;
    for (const Polygon& piece : problem.objectPieces) {
        for (const Vector2& v : piece) objectPoints.push_back(X_WO.transformPoint(v));
    }
    const auto [lo, hi] = boundingBox(objectPoints);
    const Vector2 grownLo = lo - Vector2::Constant(margin);
    const Vector2 grownHi = hi + Vector2::Constant(margin);
    std::vector<Polygon> nearby;
    for (const Obstacle& obstacle : problem.environment) {
        const auto [obstacleLo, obstacleHi] = boundingBox(obstacle.polygon);
        if ((obstacleLo.array() <= grownHi.array()).all() && (obstacleHi.array() >= grownLo.array()).all()) {
            nearby.push_back(obstacle.polygon);
        }
    }
    return nearby;
}

// The rules that involve several fields: the start lies inside the bounds and clear of the environment.
void checkStart(const YamlReader& reader, const Problem& problem, const ProblemLoadOptions& options) {
    const Vector3 start = problem.start.vector();
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const auto& [lo, hi] = problem.bounds[axis];
        const double value = start[static_cast<Eigen::Index>(axis)];
        if (value < lo || value > hi) {
            reader.fail("start", std::string(kAxisNames[axis]) + " = " + show(value) + " lies outside bounds[" +
                                     std::to_string(axis) + "] = " + showPair(lo, hi));
        }
    }
    const ContactDetectorParameters parameters;
    const std::vector<Polygon> obstacles = obstaclesNear(problem, problem.start, parameters.contactBand);
    if (obstacles.empty()) return;
    const ContactDetector detector(problem.objectPieces, obstacles, parameters);
    const double depth = detector.penetrationDepth(problem.start);
    if (depth > options.maxPenetration) {
        reader.fail("start", "the object penetrates the environment by " + show(depth) +
                                 " m at the start pose (at most " + show(options.maxPenetration) + " m is allowed)");
    }
}

Problem readProblem(const YamlReader& reader, const YamlNode& root, StreamedEnvironment& environment,
                    const ProblemLoadOptions& options) {
    const Map document(reader, Field{root, ""},
                       {"format", "name", "description", "world", "object", "environment", "friction", "fingers",
                        "start", "goal", "bounds", "planner"});
    Problem problem;

    const Field formatField = document.required("format");
    const std::string format = reader.string(formatField);
    if (format != kFormat) {
        reader.fail(formatField.path, std::string("expected \"") + kFormat + "\", got \"" + clipForMessage(format) + "\"");
    }
    const Field nameField = document.required("name");
    problem.name = reader.string(nameField);
    if (!isValidName(problem.name)) {
        reader.fail(nameField.path, "\"" + clipForMessage(problem.name) + "\" is not a valid name (use only a-z, 0-9 and _)");
    }
    if (const auto descriptionField = document.optional("description")) {
        problem.description = reader.string(*descriptionField);
    }

    SupportSpec support;
    readWorld(reader, document.required("world"), problem, support);
    readObject(reader, document.required("object"), problem);
    if (problem.worldType == WorldType::kPlanar) {
        if (support.friction) {
            // Uniform pressure under the object: f_max = mu m g, m_max = mu m g c (problem format).
            const double frictionForce = *support.friction * problem.mass * kStandardGravity;
            problem.supportMaxForce = frictionForce;
            problem.supportMaxTorque = frictionForce * problem.objectOutline.meanDistanceFrom(problem.centerOfMass);
        } else {
            problem.supportMaxForce = support.maxForce;
            problem.supportMaxTorque = support.maxTorque;
        }
    }
    checkForceScale(reader, problem, support);
    readEnvironment(reader, document.required("environment"), environment, problem);
    readFriction(reader, document.required("friction"), problem);
    readFingers(reader, document.required("fingers"), problem);
    problem.start = reader.pose(document.required("start"));
    readGoal(reader, document.required("goal"), problem);
    readBounds(reader, document.required("bounds"), problem);
    if (const auto plannerField = document.optional("planner")) readPlanner(reader, *plannerField, problem);

    checkStart(reader, problem, options);
    // plan-format.md rule 5: at rest at the start with the initial fingers (none: the environment
    // alone), so that no plan starts with an object that is already falling or sliding.
    const std::vector<std::optional<Vector2>> initialFingers(problem.initialFingers.begin(),
                                                             problem.initialFingers.end());
    if (const std::optional<std::string> reason = restViolation(problem, problem.start, initialFingers)) {
        reader.fail("start", "the object is not at rest at the start pose: " + *reason);
    }
    return problem;
}

// A document without aliases has fewer nodes per byte of its text than this (the densest, "[?,?]",
// has 3 nodes per '?': a one-pair map, its null key and null value).
constexpr std::size_t kMaxNodesPerByte = 4;
// Nodes that aliases may add to a document beyond kMaxNodesPerByte per byte of the file: ample for
// reusing shapes, and bounded work and memory for reading it.
constexpr std::size_t kAliasAllowanceNodes = 1000000;

}  // namespace

Problem parseProblem(const std::string& yamlText, const std::string& sourceName, const ProblemLoadOptions& options) {
    CMGP_THROW_UNLESS(std::isfinite(options.maxPenetration) && options.maxPenetration >= 0.0,
                      "ProblemLoadOptions: maxPenetration must be finite and >= 0, got " << options.maxPenetration);
    const YamlReader reader(sourceName);
    StreamedEnvironment environment(reader);
    const internal::YamlStreamedList streamed{
        StreamedEnvironment::kKey, [&environment](const YamlNode& entry, std::size_t index) { environment.add(entry, index); }};
    const internal::YamlDocument document =
        internal::parseYaml(yamlText, sourceName, kMaxNodesPerByte * yamlText.size() + kAliasAllowanceNodes, streamed);
    if (document.documents == 0 || document.tree.empty() || document.tree.root().isNull()) {
        reader.fail("", std::string("the file is empty; expected a ") + kFormat + " map");
    }
    if (document.documents > 1) reader.fail("", "expected one YAML document, found " + std::to_string(document.documents));
    const YamlNode root = document.tree.root();
    if (!root.isMap()) {
        reader.fail("", std::string("expected a ") + kFormat + " map at the top level, got " + describe(root));
    }
    Problem problem = readProblem(reader, root, environment, options);
    problem.sourcePath = sourceName;
    return problem;
}

Problem loadProblem(const std::string& path, const ProblemLoadOptions& options) {
    return parseProblem(readInputFile(path), path, options);
}

}  // namespace cmgp
