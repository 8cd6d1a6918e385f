#include "cmgp/io/PlanWriter.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"

namespace cmgp {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "cmgp-plan/1";
constexpr const char* kTreeFormat = "cmgp-tree/1";

// Compact JSON; invalid UTF-8 in a string (a planner parameter, say) becomes U+FFFD, never an error.
std::string compact(const Json& json) { return json.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

[[noreturn]] void fail(const std::string& path, const std::string& what, const char* writer = "planToJson") {
    throw Exception(std::string(writer) + ": " + path + ": " + what);
}

double finite(double value, const std::string& path, const char* writer = "planToJson") {
    if (!std::isfinite(value)) fail(path, "non-finite number", writer);
    return value;
}

Json vector2(const Vector2& v, const std::string& path) {
    return Json::array({finite(v.x(), path), finite(v.y(), path)});
}

Json optionalVector2(const std::optional<Vector2>& v, const std::string& path) {
    return v ? vector2(*v, path) : Json(nullptr);
}

Json qualityJson(const PlanQuality& quality, const std::string& path) {
    Json out = Json::object();
    out["relocations"] = quality.relocations;
    out["mode_switches"] = quality.modeSwitches;
    out["length"] = finite(quality.length, path + ".length");
    return out;
}

Json stepJson(const PlanStep& step, const std::string& path) {
    Json json = Json::object();
    const std::string posePath = path + ".pose";
    json["pose"] = Json::array(
        {finite(step.pose.x(), posePath), finite(step.pose.y(), posePath), finite(step.pose.theta, posePath)});

    Json fingers = Json::array();
    for (std::size_t i = 0; i < step.fingers.size(); ++i) {
        fingers.push_back(optionalVector2(step.fingers[i], indexed(path + ".fingers", i)));
    }
    json["fingers"] = std::move(fingers);

    if (!step.fingerForces.empty()) {
        const std::string forcesPath = path + ".finger_forces";
        if (step.fingerForces.size() != step.fingers.size()) {
            fail(forcesPath, std::to_string(step.fingerForces.size()) + " entries for " +
                                 std::to_string(step.fingers.size()) + " fingers");
        }
        Json forces = Json::array();
        for (std::size_t i = 0; i < step.fingerForces.size(); ++i) {
            const std::string forcePath = indexed(forcesPath, i);
            if (step.fingerForces[i] && !step.fingers[i])
                fail(forcePath, "a force for a finger that is off the object");
            forces.push_back(optionalVector2(step.fingerForces[i], forcePath));
        }
        json["finger_forces"] = std::move(forces);
    }

    Json contacts = Json::array();
    for (std::size_t i = 0; i < step.envContacts.size(); ++i) {
        const PlanContact& contact = step.envContacts[i];
        const std::string contactPath = indexed(path + ".env_contacts", i);
        Json entry = Json::object();
        entry["point"] = vector2(contact.point, contactPath + ".point");
        entry["normal"] = vector2(contact.normal, contactPath + ".normal");
        entry["mode"] = contactStateName(contact.mode);
        if (contact.force) entry["force"] = vector2(*contact.force, contactPath + ".force");
        contacts.push_back(std::move(entry));
    }
    json["env_contacts"] = std::move(contacts);
    json["event"] = planEventName(step.event);
    return json;
}

// `"valid": ..., "violations": [...]`, one violation per line.
std::string verdictJson(const PlanVerdict& verdict) {
    std::string out = " \"valid\": " + compact(Json(verdict.valid())) + ",\n \"violations\": [";
    for (std::size_t i = 0; i < verdict.violations.size(); ++i) {
        const PlanVerdictViolation& violation = verdict.violations[i];
        Json entry = Json::object();
        entry["step"] = violation.step;
        entry["rule"] = violation.rule;
        entry["what"] = violation.what;
        out += (i == 0 ? "\n  " : ",\n  ") + compact(entry);
    }
    out += verdict.violations.empty() ? "],\n" : "\n ],\n";
    return out;
}

}  // namespace

std::string planToJson(const Plan& plan) {
    if (plan.steps.empty()) fail("steps", "a plan has at least one step (the start)");

    Json parameters = Json::object();
    for (const auto& [key, value] : plan.planner.parameters) parameters[key] = value;
    Json planner = Json::object();
    planner["name"] = plan.planner.name;
    planner["seed"] = plan.planner.seed;
    planner["time_s"] = finite(plan.planner.timeSeconds, "planner.time_s");
    planner["tree_nodes"] = plan.planner.treeNodes;
    planner["parameters"] = std::move(parameters);
    if (const std::optional<PlanSimplification>& simplification = plan.planner.simplification) {
        Json report = Json::object();
        report["time_s"] = finite(simplification->timeSeconds, "planner.simplification.time_s");
        report["before"] = qualityJson(simplification->before, "planner.simplification.before");
        report["after"] = qualityJson(simplification->after, "planner.simplification.after");
        planner["simplification"] = std::move(report);
    }

    // One key per line at the top, one step per line: small files that still diff well.
    std::string out = "{\n";
    out += " \"format\": " + compact(Json(kFormat)) + ",\n";
    out += " \"problem\": " + compact(Json(plan.problemName)) + ",\n";
    out += " \"solved\": " + compact(Json(plan.solved)) + ",\n";
    if (plan.verdict) out += verdictJson(*plan.verdict);
    out += " \"planner\": " + compact(planner) + ",\n";
    out += " \"steps\": [\n";
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        out +=
            "  " + compact(stepJson(plan.steps[i], indexed("steps", i))) + (i + 1 < plan.steps.size() ? ",\n" : "\n");
    }
    out += " ]\n}\n";
    return out;
}

void writePlan(const std::string& path, const Plan& plan) { writeFileAtomically(path, planToJson(plan)); }

std::string treeToJson(const PlanningTree& tree, const std::string& problemName) {
    constexpr const char* kWriter = "treeToJson";
    std::string out = "{\n";
    out += " \"format\": " + compact(Json(kTreeFormat)) + ",\n";
    out += " \"problem\": " + compact(Json(problemName)) + ",\n";
    out += " \"nodes\": [\n";
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const Pose2& X = tree.nodes[i];
        const std::string path = indexed("nodes", i);
        out += "  " +
               compact(Json::array({finite(X.x(), path, kWriter), finite(X.y(), path, kWriter),
                                    finite(X.theta, path, kWriter)})) +
               (i + 1 < tree.nodes.size() ? ",\n" : "\n");
    }
    out += " ],\n \"edges\": [\n";
    for (std::size_t i = 0; i < tree.edges.size(); ++i) {
        const auto& [parent, child] = tree.edges[i];
        if (parent >= tree.nodes.size() || child >= tree.nodes.size()) {
            fail(indexed("edges", i), "index beyond the " + std::to_string(tree.nodes.size()) + " nodes", kWriter);
        }
        out += "  " + compact(Json::array({parent, child})) + (i + 1 < tree.edges.size() ? ",\n" : "\n");
    }
    out += " ]\n}\n";
    return out;
}

}  // namespace cmgp
