// The input size limit (io/InputFile.h): problems and plans larger than the limit, or endless
// (/dev/zero), are refused with one line naming the file; CMGP_MAX_INPUT_BYTES overrides the limit.

#include "cmgp/io/InputFile.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cmgp/common/Exception.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/ProblemLoader.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr std::size_t kSmallLimit = std::size_t{1} << 20;

// Sets CMGP_MAX_INPUT_BYTES for the lifetime of the object, then unsets it.
class ScopedLimit {
public:
    explicit ScopedLimit(const std::string& value) { ::setenv(kMaxInputBytesVariable, value.c_str(), 1); }
    ~ScopedLimit() { ::unsetenv(kMaxInputBytesVariable); }
    ScopedLimit(const ScopedLimit&) = delete;
    ScopedLimit& operator=(const ScopedLimit&) = delete;
};

std::string tooLarge(const std::string& path, std::size_t limit) {
    return path + ": cannot read: larger than the input limit of " + std::to_string(limit) +
           " bytes (set CMGP_MAX_INPUT_BYTES to raise it)";
}

TEST(InputFile, ReadsAFileUpToTheLimitAndRefusesOneByteMore) {
    const std::string dir = test::makeTempDir();
    const std::string path = test::writeFile(dir, "f.txt", std::string(100, 'x'));
    EXPECT_EQ(readInputFile(path, 100), std::string(100, 'x'));
    CMGP_EXPECT_THROW_WITH(readInputFile(path, 99), tooLarge(path, 99));
}

TEST(InputFile, EndlessInputStopsAtTheLimit) {
    CMGP_EXPECT_THROW_WITH(readInputFile("/dev/zero", kSmallLimit), tooLarge("/dev/zero", kSmallLimit));
}

TEST(InputFile, MissingFilesAndDirectoriesAreReadErrors) {
    const std::string dir = test::makeTempDir();
    CMGP_EXPECT_THROW_WITH(readInputFile(dir + "/absent", kSmallLimit), dir + "/absent: cannot read: No such file");
    CMGP_EXPECT_THROW_WITH(readInputFile(dir, kSmallLimit), dir + ": cannot read: Is a directory");
    CMGP_EXPECT_THROW_WITH(readInputFile("", kSmallLimit), ": cannot read: empty file name");
    // A path whose parent is a regular file cannot be opened (ENOTDIR), whoever runs the test.
    const std::string child = test::writeFile(dir, "plain.txt", "x") + "/child";
    CMGP_EXPECT_THROW_WITH(readInputFile(child, kSmallLimit), child + ": cannot read: Not a directory");
}

TEST(InputFile, TheLimitDefaultsTo256MiBAndTheEnvironmentOverridesIt) {
    ::unsetenv(kMaxInputBytesVariable);
    EXPECT_EQ(maxInputBytes(), std::size_t{268435456});
    const ScopedLimit limit("12345");
    EXPECT_EQ(maxInputBytes(), 12345u);
}

TEST(InputFile, AMalformedLimitIsAnError) {
    for (const std::string value : {"", "0", "-1", "1e6", "12 ", " 12", "abc", "99999999999999999999999"}) {
        const ScopedLimit limit(value);
        CMGP_EXPECT_THROW_WITH(maxInputBytes(), "CMGP_MAX_INPUT_BYTES: expected a whole number of bytes >= 1, got \"" +
                                                    value + "\"");
    }
}

TEST(InputFile, ProblemsAndPlansObeyTheLimit) {
    const std::string dir = test::makeTempDir();
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    const std::string plan = test::writeFile(dir, "plan.json", std::string(200, ' '));
    const ScopedLimit limit("100");
    CMGP_EXPECT_THROW_WITH(loadProblem(problem), tooLarge(problem, 100));
    CMGP_EXPECT_THROW_WITH(readPlan(plan), tooLarge(plan, 100));
    CMGP_EXPECT_THROW_WITH(loadProblem("/dev/zero"), tooLarge("/dev/zero", 100));
}

}  // namespace
}  // namespace cmgp
