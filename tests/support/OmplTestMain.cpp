// Test main for tests that use OMPL: seeds ompl::RNG once, before any RNG instance exists, so
// every run of a test binary draws the same numbers; and keeps OMPL's log to warnings.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace {
constexpr std::uint_fast32_t kTestSeed = 20210530;
}

int main(int argc, char** argv) {
    ompl::RNG::setSeed(kTestSeed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
