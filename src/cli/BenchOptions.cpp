#include "BenchOptions.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <set>

#include "Command.h"
#include "cmgp/common/Exception.h"
#include "cmgp/io/InputFile.h"

namespace cmgp::cli {

namespace {

const char* const kBenchFormat = "cmgp-bench/1";

/// A field of the file being read: its name in messages is "<file>: <field>".
class FileFields {
public:
    explicit FileFields(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw UsageError(path_ + ": " + (field.empty() ? "" : field + ": ") + what);
    }
    std::string origin(const std::string& field) const { return path_ + ": " + field; }

    std::string scalar(const YAML::Node& node, const std::string& field) const {
        if (!node.IsScalar()) fail(field, "expected a value");
        return node.Scalar();
    }
    /// A path in the file, relative to the file's directory.
    std::string path(const YAML::Node& node, const std::string& field) const {
        const std::string text = scalar(node, field);
        if (text.empty()) fail(field, "empty file name");
        const std::filesystem::path given(text);
        return given.is_absolute() ? text : (std::filesystem::path(path_).parent_path() / given).string();
    }
    void onlyKeys(const YAML::Node& map, const std::string& field, const std::set<std::string>& keys) const {
        if (!map.IsMap()) fail(field, "expected a map");
        for (const auto& entry : map) {
            const std::string key = entry.first.as<std::string>();
            if (keys.count(key) == 0) fail(field.empty() ? key : field + "." + key, "unknown key");
        }
    }
    std::vector<ParameterSetting> settings(const YAML::Node& map, const std::string& field) const {
        if (!map.IsMap()) fail(field, "expected a map KEY: VALUE");
        std::vector<ParameterSetting> settings;
        for (const auto& entry : map) {
            const std::string key = entry.first.as<std::string>();
            settings.push_back({key, scalar(entry.second, field + "." + key), origin(field + "." + key)});
        }
        return settings;
    }

private:
    std::string path_;
};

PlannerConfiguration configurationFrom(const YAML::Node& node, const std::string& field, const FileFields& fields) {
    fields.onlyKeys(node, field, {"name", "planner", "set"});
    if (!node["planner"]) fields.fail(field, "missing key \"planner\"");
    PlannerConfiguration configuration;
    configuration.planner = fields.scalar(node["planner"], field + ".planner");
    checkBenchPlanner(configuration.planner, fields.origin(field + ".planner"));
    configuration.named = static_cast<bool>(node["name"]);
    configuration.name = configuration.named ? fields.scalar(node["name"], field + ".name") : configuration.planner;
    checkConfigurationName(configuration.name, fields.origin(field + ".name"));
    if (node["set"]) configuration.settings = fields.settings(node["set"], field + ".set");
    return configuration;
}

}  // namespace

void readBenchFile(const std::string& path, BenchOptions& options) {
    const FileFields fields(path);
    YAML::Node root;
    try {
        root = YAML::Load(readInputFile(path));
    } catch (const YAML::Exception& error) {
        throw UsageError(path + ": line " + std::to_string(error.mark.line + 1) + ": " + error.msg);
    }
    fields.onlyKeys(root, "", {"format", "problems", "runs", "time_limit", "max_iterations", "seed", "jobs", "log",
                               "set", "planners"});
    if (!root["format"] || fields.scalar(root["format"], "format") != kBenchFormat) {
        fields.fail("format", std::string("expected ") + kBenchFormat);
    }
    if (const YAML::Node problems = root["problems"]) {
        if (!problems.IsSequence() || problems.size() == 0) fields.fail("problems", "expected a list of problem files");
        for (std::size_t i = 0; i < problems.size(); ++i) {
            options.problems.push_back(fields.path(problems[i], "problems[" + std::to_string(i) + "]"));
        }
    }
    if (const YAML::Node runs = root["runs"]) {
        options.runs = parseInteger(fields.scalar(runs, "runs"), fields.origin("runs"), 1, kMaxRuns);
    }
    if (const YAML::Node limit = root["time_limit"]) {
        options.timeLimit = parseTimeLimit(fields.scalar(limit, "time_limit"), fields.origin("time_limit"));
    }
    if (const YAML::Node iterations = root["max_iterations"]) {
        options.settings.maxIterations = parseInteger(fields.scalar(iterations, "max_iterations"),
                                                      fields.origin("max_iterations"), 1,
                                                      std::numeric_limits<std::uint64_t>::max());
    }
    if (const YAML::Node seed = root["seed"]) options.seed = parseSeed(fields.scalar(seed, "seed"), fields.origin("seed"));
    if (const YAML::Node jobs = root["jobs"]) {
        options.jobs = static_cast<unsigned>(parseInteger(fields.scalar(jobs, "jobs"), fields.origin("jobs"), 1, kMaxJobs));
    }
    if (const YAML::Node log = root["log"]) options.log = fields.path(log, "log");
    if (const YAML::Node set = root["set"]) options.settings.common = fields.settings(set, "set");
    if (const YAML::Node planners = root["planners"]) {
        if (!planners.IsSequence() || planners.size() == 0) {
            fields.fail("planners", "expected a list of {name, planner, set}");
        }
        for (std::size_t i = 0; i < planners.size(); ++i) {
            options.configurations.push_back(
                configurationFrom(planners[i], "planners[" + std::to_string(i) + "]", fields));
        }
        checkDistinctNames(options.configurations, fields.origin("planners"));
    }
}

}  // namespace cmgp::cli
