#pragma once

// The cmgp executable's subcommands. Each subcommand lives in its own file and registers itself
// with a static CommandRegistration; Main.cpp dispatches on the first argument.

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cmgp/math/Pose2.h"

namespace cmgp::cli {

/// Exit codes of every subcommand (docs/cli.md).
enum ExitCode : int { kSuccess = 0, kBadInput = 1, kNegativeAnswer = 2, kInternalError = 3 };

/// A subcommand: its name, one-line description, synopsis, full help text and entry point.
struct Command {
    std::string name;
    std::string summary;   ///< what it does, one line for the top-level help
    std::string synopsis;  ///< e.g. "PROBLEM.yaml --pose X,Y,THETA"
    std::string help;      ///< what it does and its options
    int (*run)(const std::vector<std::string>& arguments){nullptr};
};

/// All registered subcommands, sorted by name.
const std::map<std::string, Command>& commands();

/// Registers a subcommand at static-initialisation time.
struct CommandRegistration {
    explicit CommandRegistration(Command command);
};

/// Bad usage or input: printed as "cmgp: error: <message>", exit code 1.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

/**
 * Parses "positional... --option value --flag" argument lists. Options may repeat when declared
 * repeatable; unknown options, missing values and extra positionals are UsageErrors.
 */
class ArgumentParser {
public:
    ArgumentParser(std::vector<std::string> valueOptions, std::vector<std::string> flagOptions,
                   std::vector<std::string> repeatableOptions = {});

    /// Parses; positional arguments must number between minPositional and maxPositional.
    void parse(const std::vector<std::string>& arguments, std::size_t minPositional, std::size_t maxPositional);

    const std::vector<std::string>& positional() const { return positional_; }
    std::optional<std::string> value(const std::string& option) const;
    std::vector<std::string> values(const std::string& option) const;
    bool flag(const std::string& option) const { return flags_.count(option) > 0; }

private:
    std::set<std::string> valueOptions_, flagOptions_, repeatableOptions_;
    std::vector<std::string> positional_;
    std::multimap<std::string, std::string> values_;
    std::set<std::string> flags_;
};

/// Parses "X,Y,THETA" (three finite numbers, spaces allowed around the commas) for `option`.
/// @throws UsageError
Pose2 parsePose(const std::string& text, const std::string& option);
/// Parses a finite number for `option` (no leading spaces). @throws UsageError
double parseNumber(const std::string& text, const std::string& option);
/// Parses a decimal integer in [min, max] for `option`: digits only, no sign, spaces or trailing
/// text. @throws UsageError "<option>: "<text>" is not an integer in [min, max]"
std::uint64_t parseInteger(const std::string& text, const std::string& option, std::uint64_t min, std::uint64_t max);

/// The seeds `plan` and `bench` accept: 1 .. 2^64 - 1 (ompl::RNG::setSeed() takes a 64-bit seed).
inline constexpr std::uint64_t kMinSeed = 1;
inline constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
/// Parses a seed in [kMinSeed, kMaxSeed]. @throws UsageError
std::uint64_t parseSeed(const std::string& text, const std::string& option);

/// Time limits at or above this many seconds (about 30 years) plan until solved or another limit:
/// the deadline is clamped here, so that now + limit cannot overflow the clock.
inline constexpr double kUnlimitedTimeSeconds = 1e9;
/// Parses a time limit in seconds (a number > 0) for `option`; limits above kUnlimitedTimeSeconds
/// are clamped to it. @throws UsageError
double parseTimeLimit(const std::string& text, const std::string& option);
/// Parses the path simplifier's budget in seconds (a number >= 0; 0 turns it off) for `option`;
/// budgets above kUnlimitedTimeSeconds are clamped to it. @throws UsageError
double parseSimplifyTime(const std::string& text, const std::string& option);

/// The version of the OMPL cmgp was built with, "major.minor.patch" (Debian's OMPL_VERSION is empty).
std::string omplVersion();

/// Writes `text` to standard output and flushes it. @throws cmgp::Exception "standard output: cannot
/// write: <reason>" when the stream fails (a full disk, a closed descriptor, a reader that went away)
void printToStandardOutput(const std::string& text);

/// An output file of a subcommand: the option naming it and its path.
struct OutputFile {
    std::string option;  ///< e.g. "--svg"
    std::string path;
};

/// An input file of a subcommand: what it is and its path.
struct InputFile {
    std::string what;  ///< e.g. "the problem file"
    std::string path;
};

/**
 * Refuses, before any work is done, an output with an empty name, an output that is one of the
 * inputs or another output (the same file after resolving symbolic links and relative paths), and
 * an output whose directory does not exist. @throws UsageError naming the option
 */
void checkOutputFiles(const std::vector<OutputFile>& outputs, const std::vector<InputFile>& inputs);

}  // namespace cmgp::cli
