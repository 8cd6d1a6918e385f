#pragma once

// Helpers shared by cmgp's tests: matrix comparison with a readable failure, error-message
// assertions (no death tests), temporary files and running the cmgp executable.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace cmgp::test {

/// Compares two matrices entrywise within an absolute tolerance; prints both on failure.
::testing::AssertionResult matricesNear(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                                        double tolerance);

/// Path of a reference problem in examples/problems, e.g. problemPath("01_move_and_pivot_block").
std::string problemPath(const std::string& stem);

/// All seven reference problem files, sorted.
std::vector<std::string> referenceProblemPaths();

/// A problem file's text: a unit block resting on a 30 degree slope with friction `mu` against it
/// and no finger holding it (tan 30 deg = 0.577: mu = 0.3 lets it slide away, 0.7 holds it).
std::string blockOnSlopeProblem(const std::string& mu);

/// A fresh, empty, per-test temporary directory (removed at exit).
std::string makeTempDir();

/// Writes `text` to `dir/name` and returns the path.
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text);

/// Reads a whole file.
std::string readFile(const std::string& path);

/// Result of running a command through the shell.
struct CommandResult {
    int exitCode{-1};
    std::string out;
    std::string err;
};

/// Runs the built cmgp executable with the given argument string (shell-quoted by the caller).
CommandResult runCmgp(const std::string& arguments);

/// Runs `environment` cmgp `arguments` under timeout(1) (killed after `hangSeconds`), standard
/// input closed; `environment` is a command prefix such as "env CMGP_MAX_INPUT_BYTES=1 " or empty.
/// exitCode is -1 when cmgp died from a signal, 124 when it hung.
CommandResult runCmgpBounded(const std::string& arguments, int hangSeconds, const std::string& environment = "");

}  // namespace cmgp::test

/// Expects `statement` to throw an exception derived from std::exception whose what() contains
/// `substring`.
#define CMGP_EXPECT_THROW_WITH(statement, substring)                                                \
    do {                                                                                            \
        bool cmgpThrew = false;                                                                     \
        try {                                                                                       \
            statement;                                                                              \
        } catch (const std::exception& cmgpError) {                                                 \
            cmgpThrew = true;                                                                       \
            EXPECT_NE(std::string(cmgpError.what()).find(substring), std::string::npos)             \
                << "message: " << cmgpError.what() << "\nexpected to contain: " << (substring);     \
        }                                                                                           \
        EXPECT_TRUE(cmgpThrew) << "expected an exception containing: " << (substring);              \
    } while (false)
