#pragma once

// The cmgp executable's subcommands. Each subcommand lives in its own file and registers itself
// with a static CommandRegistration; Main.cpp dispatches on the first argument.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cmgp/math/Pose2.h"

namespace cmgp::cli {

/// Exit codes of every subcommand (spec/cli.md).
enum ExitCode : int { kSuccess = 0, kBadInput = 1, kNegativeAnswer = 2, kInternalError = 3 };

/// A subcommand: its name, one-line synopsis, full help text and entry point.
struct Command {
    std::string name;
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

/// Parses "X,Y,THETA" (three finite numbers) for `option`. @throws UsageError
Pose2 parsePose(const std::string& text, const std::string& option);
/// Parses a finite number / a non-negative integer for `option`. @throws UsageError
double parseNumber(const std::string& text, const std::string& option);
unsigned long parseCount(const std::string& text, const std::string& option);

}  // namespace cmgp::cli
