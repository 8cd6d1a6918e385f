// The scripts of issue 17's measurements: scripts/compare-plans.sh (the plans of two executables,
// byte for byte apart from planner.time_s) and benchmarks/scaling-plot (the SVG of the scaling CSVs).

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string repository() { return std::string(CMGP_PROBLEMS_DIR) + "/../.."; }

// Runs a shell command; returns its exit status and standard output.
std::pair<int, std::string> run(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    EXPECT_NE(pipe, nullptr) << command;
    if (pipe == nullptr) return {-1, out};
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) out += buffer.data();
    const int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string comparePlans(const std::string& environment) {
    return environment + " " + quoted(repository() + "/scripts/compare-plans.sh") + " " + quoted(CMGP_EXECUTABLE) +
           " " + quoted(CMGP_EXECUTABLE) + " 1 300 " + quoted(test::problemPath("03_unpacking"));
}

TEST(ComparePlans, TwoRunsOfOneExecutableDoNotDiffer) {
    const auto [status, out] = run(comparePlans(""));
    EXPECT_EQ(status, 0) << out;
    EXPECT_NE(out.find("1 runs, 0 differing"), std::string::npos) << out;
}

TEST(ComparePlans, ADifferentPlanIsReported) {
    // Another seed for the second executable only: another plan.
    const auto [status, out] = run(comparePlans("NEW_ARGS='--seed 9'"));
    EXPECT_EQ(status, 1) << out;
    EXPECT_NE(out.find("differs: 03_unpacking.yaml --seed 1"), std::string::npos) << out;
    EXPECT_NE(out.find("1 runs, 1 differing"), std::string::npos) << out;
}

TEST(ScalingPlot, DrawsEveryCurveOfTheCommittedMeasurements) {
    const std::string dir = test::makeTempDir();
    const std::string benchmarks = repository() + "/docs/benchmarks/";
    const auto [status, out] =
        run(quoted(repository() + "/benchmarks/scaling-plot") + " " + quoted(benchmarks + "scaling.csv") + " " +
            quoted(benchmarks + "scaling-contacts.csv") + " --before " + quoted(benchmarks + "before/scaling.csv") +
            " " + quoted(benchmarks + "before/scaling-contacts.csv") + " --out " + quoted(dir + "/scaling.svg"));
    ASSERT_EQ(status, 0) << out;
    const std::string svg = test::readFile(dir + "/scaling.svg");
    // Three panels, three objects, before and after: 18 curves of 4 points (10 to 10000 obstacles).
    std::size_t curves = 0;
    for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++curves;
    EXPECT_EQ(curves, 18u);
    EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

}  // namespace
}  // namespace cmgp
