#include "cmgp/io/PlanReader.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cmgp/common/Exception.h"
#include "cmgp/io/InputFile.h"

namespace cmgp {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "cmgp-plan/1";
constexpr const char* kTreeFormat = "cmgp-tree/1";

// A contact normal must have unit length within this tolerance.
constexpr double kUnitTolerance = 1e-6;

// Values and keys quoted in messages are cut (clipForMessage()), and nlohmann's syntax error
// messages (which quote the last token read, a whole string or number) to this many characters.
constexpr std::size_t kMaxParserMessageLength = 200;

// Arrays and objects may nest this deep (a valid plan nests 6 levels: steps[i].env_contacts[j].point).
// Deeper documents are rejected while parsing, before any recursive walk (quoting a value in a
// message dumps it recursively) could overflow the stack.
constexpr std::size_t kMaxNesting = 64;

std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? clipForMessage(key) : path + "." + clipForMessage(key);
}

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

// How a value reads in a message: its compact JSON, shortened.
std::string describe(const Json& value) {
    return clipForMessage(value.dump(-1, ' ', false, Json::error_handler_t::replace));
}

// The top-level key whose list is streamed: each element goes to a callback as soon as it is
// parsed, and out of the document.
constexpr const char* kStepsKey = "steps";

// Builds the document from nlohmann's SAX events, appending each object member in file order
// without a lookup (ordered_json's own parser looks every key up in a vector: quadratic, 80,000
// keys took 8 s), and tracks where the parser is, so that a duplicate key, a number out of range
// or nesting deeper than kMaxNesting is reported with its field path. The elements of the
// top-level "steps" list are handed to `onStep` as each is complete and not kept: a 98 MB plan
// held as a JSON tree took 970 MB.
class PlanDocumentBuilder {
public:
    using StepHandler = std::function<void(const Json& step, std::size_t index)>;

    PlanDocumentBuilder(const std::string& source, Json& root, StepHandler onStep)
        : source_(source), root_(root), onStep_(std::move(onStep)) {}

    /// Whether the top-level "steps" value was a list, its elements handed to onStep.
    bool streamedSteps() const { return streamedSteps_; }

    bool null() { return value(Json(nullptr)); }
    bool boolean(bool b) { return value(Json(b)); }
    bool number_integer(Json::number_integer_t n) { return value(Json(n)); }
    bool number_unsigned(Json::number_unsigned_t n) { return value(Json(n)); }
    bool number_float(Json::number_float_t x, const Json::string_t& /*text*/) { return value(Json(x)); }
    bool string(Json::string_t& text) { return value(Json(std::move(text))); }
    bool binary(Json::binary_t& bytes) { return value(Json(std::move(bytes))); }
    bool start_object(std::size_t /*elements*/) { return open(Json::object()); }
    bool start_array(std::size_t /*elements*/) { return open(Json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(Json::string_t& name) {
        Frame& frame = frames_.back();
        frame.key = std::move(name);
        if (!frame.keys.insert(frame.key).second) throw Exception(source_ + ": " + path() + ": duplicate key");
        return true;
    }

    // A syntax error or a number too large for a double. what() reads "[json.exception.parse_error.101]
    // parse error at line 1, column 2: ..."; keep the part after the bracketed id. A number out of
    // range has no position in nlohmann's message: name its field instead.
    template <typename Error>
    bool parse_error(std::size_t /*position*/, const std::string& /*token*/, const Error& error) {
        const std::string what = error.what();
        const std::size_t start = what.find("] ");
        std::string message = start == std::string::npos ? what : what.substr(start + 2);
        if (message.size() > kMaxParserMessageLength) message = message.substr(0, kMaxParserMessageLength) + "...";
        const std::string field = std::is_same_v<Error, Json::parse_error> ? "" : path();
        throw Exception(field.empty() ? source_ + ": " + message : source_ + ": " + field + ": " + message);
    }

private:
    struct Frame {
        Json* container{nullptr};
        std::size_t index{0};  // elements of an array completed so far
        std::string key;       // the current key of an object
        std::set<std::string> keys;
        bool streamed{false};  // the top-level "steps" list
    };

    // Path of the value being parsed, e.g. "steps[1].pose[2]".
    std::string path() const { return path(frames_.size()); }

    // Path of the value inside the outermost `depth` frames.
    std::string path(std::size_t depth) const {
        std::string result;
        for (std::size_t i = 0; i < depth; ++i) {
            const Frame& frame = frames_[i];
            result = frame.container->is_array() ? indexed(result, frame.index) : join(result, frame.key);
        }
        return result;
    }

    // Puts `item` where the parser is (the root, the end of an array, or under the current key)
    // and returns where it now lives.
    Json* place(Json item) {
        if (frames_.empty()) {
            root_ = std::move(item);
            return &root_;
        }
        Frame& frame = frames_.back();
        if (frame.container->is_array()) {
            Json::array_t& array = frame.container->get_ref<Json::array_t&>();
            array.push_back(std::move(item));
            return &array.back();
        }
        Json::object_t& object = frame.container->get_ref<Json::object_t&>();
        object.Container::emplace_back(frame.key, std::move(item));
        return &object.back().second;
    }

    bool value(Json item) {
        place(std::move(item));
        handOverStep();
        elementDone();
        return true;
    }

    // Whether a list opened now is the value of the top-level "steps" key.
    bool opensSteps() const {
        return frames_.size() == 1 && frames_.front().container->is_object() && frames_.front().key == kStepsKey;
    }

    // A complete element of the streamed list goes to onStep and out of the document.
    void handOverStep() {
        if (frames_.empty() || !frames_.back().streamed) return;
        Frame& steps = frames_.back();
        Json::array_t& elements = steps.container->get_ref<Json::array_t&>();
        onStep_(elements.back(), steps.index);
        elements.pop_back();
    }

    // Enters an object or an array, refusing the level past kMaxNesting. The message names the
    // field whose value nests too deeply (the innermost key, e.g. "steps[0].pose"), not the list
    // indexes below it.
    bool open(Json container) {
        if (frames_.size() == kMaxNesting) {
            const auto object = std::find_if(frames_.rbegin(), frames_.rend(),
                                             [](const Frame& f) { return f.container->is_object(); });
            const std::string field = path(static_cast<std::size_t>(frames_.rend() - object));
            const std::string prefix = field.empty() ? source_ + ": " : source_ + ": " + field + ": ";
            throw Exception(prefix + "nested deeper than " + std::to_string(kMaxNesting) + " levels of lists and objects");
        }
        const bool steps = container.is_array() && opensSteps();
        Json* placed = place(std::move(container));
        frames_.emplace_back();
        frames_.back().container = placed;
        frames_.back().streamed = steps;
        streamedSteps_ = streamedSteps_ || steps;
        return true;
    }

    bool close() {
        frames_.pop_back();
        handOverStep();
        elementDone();
        return true;
    }

    void elementDone() {
        if (!frames_.empty() && frames_.back().container->is_array()) ++frames_.back().index;
    }

    const std::string& source_;
    Json& root_;
    StepHandler onStep_;
    bool streamedSteps_{false};
    std::vector<Frame> frames_;
};

// Reads typed values from parsed JSON; every failure names the file and the field path.
class JsonReader {
public:
    explicit JsonReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw Exception(path.empty() ? source_ + ": " + what : source_ + ": " + path + ": " + what);
    }

    // Checks that `value` is an object with only `allowed` keys.
    void object(const Json& value, const std::string& path, const std::vector<std::string>& allowed) const {
        if (!value.is_object()) fail(path, "expected an object, got " + describe(value));
        for (const auto& item : value.items()) {
            if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
                std::string expected;
                for (const std::string& name : allowed) expected += (expected.empty() ? "" : ", ") + name;
                fail(join(path, item.key()), "unknown key (expected one of: " + expected + ")");
            }
        }
    }

    const Json& required(const Json& object, const std::string& path, const std::string& key) const {
        const auto it = object.find(key);
        if (it == object.end()) fail(join(path, key), "missing required field");
        return *it;
    }

    std::string string(const Json& value, const std::string& path) const {
        if (!value.is_string()) fail(path, "expected a string, got " + describe(value));
        return value.get<std::string>();
    }

    bool boolean(const Json& value, const std::string& path) const {
        if (!value.is_boolean()) fail(path, "expected true or false, got " + describe(value));
        return value.get<bool>();
    }

    unsigned long count(const Json& value, const std::string& path) const {
        if (!value.is_number_unsigned()) fail(path, "expected a non-negative integer, got " + describe(value));
        return value.get<unsigned long>();
    }

    double nonNegative(const Json& value, const std::string& path) const {
        if (!isFinite(value) || value.get<double>() < 0.0) {
            fail(path, "expected a finite number >= 0, got " + describe(value));
        }
        return value.get<double>();
    }

    // Exactly `size` finite numbers; `shape` names them in messages, e.g. "[x, y]".
    std::vector<double> numbers(const Json& value, const std::string& path, std::size_t size,
                                const std::string& shape) const {
        const bool ok = value.is_array() && value.size() == size &&
                        std::all_of(value.begin(), value.end(), [](const Json& v) { return isFinite(v); });
        if (!ok) {
            fail(path, "expected " + shape + " (" + std::to_string(size) + " finite numbers), got " + describe(value));
        }
        std::vector<double> result;
        for (const Json& v : value) result.push_back(v.get<double>());
        return result;
    }

    Vector2 vector2(const Json& value, const std::string& path, const std::string& shape) const {
        const std::vector<double> v = numbers(value, path, 2, shape);
        return Vector2(v[0], v[1]);
    }

    // null, or two finite numbers.
    std::optional<Vector2> optionalVector2(const Json& value, const std::string& path, const std::string& shape) const {
        if (value.is_null()) return std::nullopt;
        const bool ok = value.is_array() && value.size() == 2 &&
                        std::all_of(value.begin(), value.end(), [](const Json& v) { return isFinite(v); });
        if (!ok) fail(path, "expected null or " + shape + " (2 finite numbers), got " + describe(value));
        return Vector2(value[0].get<double>(), value[1].get<double>());
    }

    const Json& array(const Json& value, const std::string& path) const {
        if (!value.is_array()) fail(path, "expected a list, got " + describe(value));
        return value;
    }

private:
    static bool isFinite(const Json& value) { return value.is_number() && std::isfinite(value.get<double>()); }

    std::string source_;
};

PlanEvent planEvent(const JsonReader& reader, const Json& value, const std::string& path) {
    const std::string name = reader.string(value, path);
    for (const PlanEvent event : {PlanEvent::kStart, PlanEvent::kMove, PlanEvent::kRelocate}) {
        if (name == planEventName(event)) return event;
    }
    reader.fail(path, "unknown event \"" + clipForMessage(name) + "\" (expected \"start\", \"move\" or \"relocate\")");
}

ContactState contactMode(const JsonReader& reader, const Json& value, const std::string& path) {
    const std::string name = reader.string(value, path);
    for (const ContactState state :
         {ContactState::kFixed, ContactState::kLeftSlide, ContactState::kRightSlide, ContactState::kSeparate}) {
        if (name == contactStateName(state)) return state;
    }
    reader.fail(path,
                "unknown mode \"" + clipForMessage(name) + "\" (expected \"fixed\", \"left-slide\", \"right-slide\" or \"separate\")");
}

PlanQuality readQuality(const JsonReader& reader, const Json& value, const std::string& path) {
    reader.object(value, path, {"relocations", "mode_switches", "length"});
    PlanQuality quality;
    quality.relocations = reader.count(reader.required(value, path, "relocations"), join(path, "relocations"));
    quality.modeSwitches = reader.count(reader.required(value, path, "mode_switches"), join(path, "mode_switches"));
    quality.length = reader.nonNegative(reader.required(value, path, "length"), join(path, "length"));
    return quality;
}

PlanSimplification readSimplification(const JsonReader& reader, const Json& value, const std::string& path) {
    reader.object(value, path, {"time_s", "before", "after"});
    PlanSimplification simplification;
    simplification.timeSeconds = reader.nonNegative(reader.required(value, path, "time_s"), join(path, "time_s"));
    simplification.before = readQuality(reader, reader.required(value, path, "before"), join(path, "before"));
    simplification.after = readQuality(reader, reader.required(value, path, "after"), join(path, "after"));
    return simplification;
}

PlanPlannerInfo readPlanner(const JsonReader& reader, const Json& value, const std::string& path) {
    reader.object(value, path, {"name", "seed", "time_s", "tree_nodes", "parameters", "simplification"});
    PlanPlannerInfo planner;
    planner.name = reader.string(reader.required(value, path, "name"), join(path, "name"));
    planner.seed = reader.count(reader.required(value, path, "seed"), join(path, "seed"));
    planner.timeSeconds = reader.nonNegative(reader.required(value, path, "time_s"), join(path, "time_s"));
    planner.treeNodes = reader.count(reader.required(value, path, "tree_nodes"), join(path, "tree_nodes"));
    const std::string parametersPath = join(path, "parameters");
    const Json& parameters = reader.required(value, path, "parameters");
    if (!parameters.is_object())
        reader.fail(parametersPath, "expected an object of strings, got " + describe(parameters));
    for (const auto& item : parameters.items()) {
        planner.parameters.emplace_back(item.key(), reader.string(item.value(), join(parametersPath, item.key())));
    }
    const auto simplification = value.find("simplification");
    if (simplification != value.end()) {
        planner.simplification = readSimplification(reader, *simplification, join(path, "simplification"));
    }
    return planner;
}

PlanContact readContact(const JsonReader& reader, const Json& value, const std::string& path) {
    reader.object(value, path, {"point", "normal", "mode", "force"});
    PlanContact contact;
    contact.point = reader.vector2(reader.required(value, path, "point"), join(path, "point"), "[x, y]");
    const std::string normalPath = join(path, "normal");
    contact.normal = reader.vector2(reader.required(value, path, "normal"), normalPath, "[n_x, n_y]");
    if (!(std::abs(contact.normal.norm() - 1.0) <= kUnitTolerance)) {
        reader.fail(normalPath, "expected a unit vector, got length " + showNumber(contact.normal.norm()));
    }
    contact.mode = contactMode(reader, reader.required(value, path, "mode"), join(path, "mode"));
    const auto force = value.find("force");
    if (force != value.end()) contact.force = reader.vector2(*force, join(path, "force"), "[normal, tangential]");
    return contact;
}

PlanStep readStep(const JsonReader& reader, const Json& value, const std::string& path) {
    reader.object(value, path, {"pose", "fingers", "finger_forces", "env_contacts", "event"});
    PlanStep step;
    const std::vector<double> pose =
        reader.numbers(reader.required(value, path, "pose"), join(path, "pose"), 3, "[x, y, theta]");
    step.pose = Pose2(pose[0], pose[1], pose[2]);

    const std::string fingersPath = join(path, "fingers");
    const Json& fingers = reader.array(reader.required(value, path, "fingers"), fingersPath);
    for (std::size_t i = 0; i < fingers.size(); ++i) {
        step.fingers.push_back(reader.optionalVector2(fingers[i], indexed(fingersPath, i), "[x, y]"));
    }

    const auto forcesIt = value.find("finger_forces");
    if (forcesIt != value.end()) {
        const std::string forcesPath = join(path, "finger_forces");
        const Json& forces = reader.array(*forcesIt, forcesPath);
        if (forces.size() != fingers.size()) {
            reader.fail(forcesPath, "expected " + std::to_string(fingers.size()) + " entries (one per finger), got " +
                                        std::to_string(forces.size()));
        }
        for (std::size_t i = 0; i < forces.size(); ++i) {
            const std::string forcePath = indexed(forcesPath, i);
            std::optional<Vector2> force = reader.optionalVector2(forces[i], forcePath, "[normal, tangential]");
            if (force && !step.fingers[i]) {
                reader.fail(forcePath,
                            "finger " + std::to_string(i) + " is off the object (null), so its force must be null");
            }
            step.fingerForces.push_back(force);
        }
    }

    const std::string contactsPath = join(path, "env_contacts");
    const Json& contacts = reader.array(reader.required(value, path, "env_contacts"), contactsPath);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        step.envContacts.push_back(readContact(reader, contacts[i], indexed(contactsPath, i)));
    }
    step.event = planEvent(reader, reader.required(value, path, "event"), join(path, "event"));
    return step;
}

// The steps of the plan, read as the parser completes each. The first step that breaks a rule is
// kept and reported in its turn, after the fields before it (the messages come in the same order
// as when the whole document was read first).
class StreamedSteps {
public:
    explicit StreamedSteps(const JsonReader& reader) : reader_(reader) {}

    void add(const Json& step, std::size_t index) {
        if (error_) return;
        try {
            steps_.push_back(readStep(reader_, step, indexed(kStepsKey, index)));
        } catch (const Exception&) {
            error_ = std::current_exception();
        }
    }

    /// The steps, or the first step's error.
    std::vector<PlanStep> take() {
        if (error_) std::rethrow_exception(error_);
        return std::move(steps_);
    }

private:
    const JsonReader& reader_;
    std::vector<PlanStep> steps_;
    std::exception_ptr error_;
};

}  // namespace

Plan parsePlan(const std::string& json, const std::string& sourceName) {
    const JsonReader reader(sourceName);
    Json root;
    StreamedSteps streamed(reader);
    PlanDocumentBuilder builder(sourceName, root,
                                [&streamed](const Json& step, std::size_t index) { streamed.add(step, index); });
    Json::sax_parse(json, &builder);

    reader.object(root, "", {"format", "problem", "solved", "valid", "violations", "planner", "steps"});
    const std::string format = reader.string(reader.required(root, "", "format"), "format");
    if (format != kFormat) reader.fail("format", std::string("expected \"") + kFormat + "\", got \"" + clipForMessage(format) + "\"");

    Plan plan;
    plan.problemName = reader.string(reader.required(root, "", "problem"), "problem");
    plan.solved = reader.boolean(reader.required(root, "", "solved"), "solved");
    // The writer's verdict is type-checked and never trusted: Plan::verdict stays empty.
    if (const auto valid = root.find("valid"); valid != root.end()) reader.boolean(*valid, "valid");
    if (const auto violations = root.find("violations"); violations != root.end()) {
        reader.array(*violations, "violations");
    }
    const auto planner = root.find("planner");
    if (planner != root.end()) plan.planner = readPlanner(reader, *planner, "planner");

    reader.array(reader.required(root, "", kStepsKey), kStepsKey);
    if (builder.streamedSteps()) plan.steps = streamed.take();
    if (plan.steps.empty()) reader.fail(kStepsKey, "a plan has at least one step (the start)");
    return plan;
}

Plan readPlan(const std::string& path) { return parsePlan(readInputFile(path), path); }

TreeFile parseTree(const std::string& json, const std::string& sourceName) {
    const JsonReader reader(sourceName);
    Json root;
    // A tree has no "steps": streamed elements of one are dropped, and the key is refused below.
    PlanDocumentBuilder builder(sourceName, root, [](const Json&, std::size_t) {});
    Json::sax_parse(json, &builder);

    reader.object(root, "", {"format", "problem", "nodes", "edges"});
    const std::string format = reader.string(reader.required(root, "", "format"), "format");
    if (format != kTreeFormat) {
        reader.fail("format", std::string("expected \"") + kTreeFormat + "\", got \"" + clipForMessage(format) + "\"");
    }
    TreeFile file;
    file.problemName = reader.string(reader.required(root, "", "problem"), "problem");
    const Json& nodes = reader.array(reader.required(root, "", "nodes"), "nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::vector<double> X = reader.numbers(nodes[i], indexed("nodes", i), 3, "[x, y, theta]");
        file.tree.nodes.emplace_back(X[0], X[1], X[2]);
    }
    const Json& edges = reader.array(reader.required(root, "", "edges"), "edges");
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const std::string path = indexed("edges", i);
        const Json& edge = edges[i];
        if (!edge.is_array() || edge.size() != 2) reader.fail(path, "expected [parent, child], got " + describe(edge));
        const unsigned long parent = reader.count(edge[0], indexed(path, 0));
        const unsigned long child = reader.count(edge[1], indexed(path, 1));
        if (parent >= nodes.size() || child >= nodes.size()) {
            reader.fail(path, "index beyond the " + std::to_string(nodes.size()) + " nodes");
        }
        if (parent == child) reader.fail(path, "an edge joins two different nodes");
        file.tree.edges.emplace_back(parent, child);
    }
    return file;
}

TreeFile readTree(const std::string& path) { return parseTree(readInputFile(path), path); }

}  // namespace cmgp
