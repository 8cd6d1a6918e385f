// ManipulationSetup keeps OMPL's contracts: the physics parameters stay in the SpaceInformation's
// ParamSet after setup() (and so in Benchmark logs), setParam() returns false with a warning for
// a rejected value instead of throwing, errors name no command-line option, every planner is known
// by name, and the problem's `planner:` block is applied by default.

#include <gtest/gtest.h>

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cmgp/common/Exception.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr double kBenchmarkTimeLimit = 0.1;       // [s] per run: the log's header is what is tested
constexpr double kBenchmarkMemoryLimit = 4096.0;  // [MB]
constexpr double kBenchmarkProgressPeriod = 0.05;  // [s]

Problem problem01() { return loadProblem(test::problemPath("01_move_and_pivot_block")); }

// Collects OMPL's warnings while alive, with the log level at LOG_WARN; restores both after.
class WarningCollector : public ompl::msg::OutputHandler {
public:
    WarningCollector() : previous_(ompl::msg::getOutputHandler()), previousLevel_(ompl::msg::getLogLevel()) {
        ompl::msg::useOutputHandler(this);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    }
    ~WarningCollector() override {
        ompl::msg::useOutputHandler(previous_);
        ompl::msg::setLogLevel(previousLevel_);
    }
    WarningCollector(const WarningCollector&) = delete;
    WarningCollector& operator=(const WarningCollector&) = delete;

    void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
        if (level == ompl::msg::LOG_WARN) warnings.push_back(text);
    }

    std::vector<std::string> warnings;

private:
    ompl::msg::OutputHandler* previous_;
    ompl::msg::LogLevel previousLevel_;
};

std::map<std::string, std::string> spaceInformationParams(const ManipulationSetup& setup) {
    std::map<std::string, std::string> values;
    setup.getSpaceInformation()->params().getParams(values);
    return values;
}

TEST(ManipulationSetup, PhysicsParametersStayInTheSpaceInformationAfterSetup) {
    ManipulationSetup setup(problem01(), {{"step_size", "0.05", "--set step_size"}});
    std::map<std::string, std::string> expected;
    for (const auto& [name, value] : setup.parameterValues()) expected[name] = value;
    const auto before = spaceInformationParams(setup);
    setup.setup();
    const auto after = spaceInformationParams(setup);
    for (const std::string& name : ManipulationSetup::physicsParameterNames()) {
        ASSERT_EQ(before.count(name), 1u) << name;
        ASSERT_EQ(after.count(name), 1u) << name << " vanished in setup()";
        EXPECT_EQ(after.at(name), expected.at(name)) << name;
    }
    EXPECT_EQ(after.at("step_size"), "0.050000000000000003");
}

TEST(ManipulationSetup, BenchmarkLogsListThePhysicsParameters) {
    ManipulationSetup setup(problem01(), {{"contact_band", "0.002", "--set contact_band"}});
    ompl::tools::Benchmark benchmark(setup, "physics");
    benchmark.addPlanner(setup.allocatePlanner("ContactModeRRT"));
    benchmark.benchmark(ompl::tools::Benchmark::Request(kBenchmarkTimeLimit, kBenchmarkMemoryLimit, 1, kBenchmarkProgressPeriod,
                                                        /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                                        /*simplify=*/false));
    std::ostringstream log;
    benchmark.saveResultsToStream(log);
    for (const auto& [name, value] : setup.parameterValues()) {
        const auto physics = ManipulationSetup::physicsParameterNames();
        if (std::find(physics.begin(), physics.end(), name) == physics.end()) continue;
        EXPECT_NE(log.str().find("\n" + name + " = " + value + "\n"), std::string::npos) << name << "\n" << log.str();
    }
    EXPECT_NE(log.str().find("\ncontact_band = 0.002\n"), std::string::npos) << log.str();
}

TEST(ManipulationSetup, SetParamReturnsFalseWithAWarningForRejectedValues) {
    ManipulationSetup setup(problem01());
    setup.setup();
    auto& planner = dynamic_cast<ContactModeRRT&>(*setup.getPlanner());
    const double goalBias = planner.getGoalBias();
    for (const char* value : {"2", "-0.5", "abc", "1e999", ""}) {
        WarningCollector collector;
        EXPECT_FALSE(planner.params().setParam("goal_bias", value)) << value;
        EXPECT_DOUBLE_EQ(planner.getGoalBias(), goalBias) << value;
        ASSERT_EQ(collector.warnings.size(), 1u) << value;
        EXPECT_NE(collector.warnings[0].find("goal_bias"), std::string::npos) << collector.warnings[0];
    }
    EXPECT_TRUE(planner.params().setParam("goal_bias", "0.25"));
    EXPECT_DOUBLE_EQ(planner.getGoalBias(), 0.25);

    ompl::base::ParamSet& physics = setup.getSpaceInformation()->params();
    const std::string stepSize = physics.getParam("step_size")->getValue();
    for (const char* value : {"0.1", "abc"}) {
        WarningCollector collector;
        EXPECT_FALSE(physics.setParam("step_size", value)) << value;
        EXPECT_EQ(physics.getParam("step_size")->getValue(), stepSize) << value;
        ASSERT_EQ(collector.warnings.size(), 1u) << value;
        EXPECT_NE(collector.warnings[0].find("physics parameters are fixed"), std::string::npos)
            << collector.warnings[0];
    }
}

TEST(ManipulationSetup, ContactModeRRTDeclaresExactlyTheParametersOfItsRangeTable) {
    ManipulationSetup setup(problem01());
    std::map<std::string, std::string> declared;
    setup.getPlanner()->params().getParams(declared);
    std::map<std::string, std::string> tabled;
    for (const ContactModeRRT::ParameterRange& parameter : ContactModeRRT::parameterRanges()) {
        tabled[parameter.name] = declared.count(parameter.name) > 0 ? declared.at(parameter.name) : "missing";
        EXPECT_EQ(setup.getPlanner()->params()[parameter.name].getRangeSuggestion(), parameter.rangeSuggestion);
    }
    EXPECT_EQ(tabled, declared);
    // The setters reject what the table excludes, and setParam reports it.
    EXPECT_FALSE(setup.getPlanner()->params().setParam("rotation_weight", "0"));
    EXPECT_FALSE(setup.getPlanner()->params().setParam("duplicate_distance", "-0.001"));
    EXPECT_FALSE(setup.getPlanner()->params().setParam("grasp_candidates", "0"));
    EXPECT_FALSE(setup.getPlanner()->params().setParam("stability_margin_threshold", "inf"));
    EXPECT_TRUE(setup.getPlanner()->params().setParam("stability_margin_threshold", "-1"));
}

TEST(ManipulationSetup, SettingsAreStillAppliedStrictly) {
    CMGP_EXPECT_THROW_WITH(ManipulationSetup(problem01(), {{"goal_bias", "2", "--set goal_bias"}}),
                           "--set goal_bias: goal_bias: must be in [0, 1], got 2");
    CMGP_EXPECT_THROW_WITH(ManipulationSetup(problem01(), {{"goal_bias", "abc", "p.yaml: planner.goal_bias"}}),
                           "p.yaml: planner.goal_bias: ");
}

TEST(ManipulationSetup, AnUnknownPlannerIsReportedWithoutACommandLineOption) {
    try {
        ManipulationSetup setup(problem01(), {}, "Foo");
        FAIL() << "no exception";
    } catch (const Exception& error) {
        EXPECT_EQ(std::string(error.what()).rfind("unknown planner \"Foo\" (known: ContactModeRRT, ", 0), 0u)
            << error.what();
    }
    const ManipulationSetup setup(problem01());
    CMGP_EXPECT_THROW_WITH(setup.allocatePlanner("Foo"), "unknown planner \"Foo\" (known: ContactModeRRT, ");
}

TEST(ManipulationSetup, EveryPlannerIsKnownByName) {
    const std::vector<std::string>& names = ManipulationSetup::plannerNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "ModeGuidedRRT"), names.end());
    const ManipulationSetup allocator(problem01());
    for (const std::string& name : names) {
        const ManipulationSetup setup(problem01(), {}, name);
        EXPECT_EQ(setup.getPlanner()->getName(), name);
        EXPECT_EQ(allocator.allocatePlanner(name)->getName(), name);
    }
}

TEST(ManipulationSetup, AppliesTheProblemsPlannerBlockBeforeExplicitSettings) {
    Problem problem = problem01();
    problem.plannerParameters = {{"goal_bias", "0.35"}, {"step_size", "0.05"}};
    const ManipulationSetup byDefault(problem);
    EXPECT_DOUBLE_EQ(dynamic_cast<const ContactModeRRT&>(*byDefault.getPlanner()).getGoalBias(), 0.35);
    EXPECT_DOUBLE_EQ(byDefault.model().parameters().integrator.stepLength, 0.05);

    const ManipulationSetup overridden(problem, {{"goal_bias", "0.6", "--set goal_bias"},
                                                 {"step_size", "0.02", "--set step_size"}});
    EXPECT_DOUBLE_EQ(dynamic_cast<const ContactModeRRT&>(*overridden.getPlanner()).getGoalBias(), 0.6);
    EXPECT_DOUBLE_EQ(overridden.model().parameters().integrator.stepLength, 0.02);

    problem.plannerParameters = {{"goal_bias", "7"}};
    problem.sourcePath = "p.yaml";
    CMGP_EXPECT_THROW_WITH(ManipulationSetup{problem}, "p.yaml: planner.goal_bias: goal_bias: must be in [0, 1]");
}

}  // namespace
}  // namespace cmgp
