#include "Command.h"

#include <cerrno>
#include <cmath>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <ompl/config.h>

#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"

namespace cmgp::cli {

namespace {
std::map<std::string, Command>& registry() {
    static std::map<std::string, Command> instance;
    return instance;
}
}  // namespace

const std::map<std::string, Command>& commands() { return registry(); }

CommandRegistration::CommandRegistration(Command command) { registry()[command.name] = std::move(command); }

std::string omplVersion() {
    return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
           std::to_string(OMPL_PATCH_VERSION);
}

ArgumentParser::ArgumentParser(std::vector<std::string> valueOptions, std::vector<std::string> flagOptions,
                               std::vector<std::string> repeatableOptions)
    : valueOptions_(valueOptions.begin(), valueOptions.end()),
      flagOptions_(flagOptions.begin(), flagOptions.end()),
      repeatableOptions_(repeatableOptions.begin(), repeatableOptions.end()) {}

void ArgumentParser::parse(const std::vector<std::string>& arguments, std::size_t minPositional,
                           std::size_t maxPositional) {
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.size() > 1 && argument[0] == '-' && !std::isdigit(static_cast<unsigned char>(argument[1]))) {
            std::string name = argument;
            std::optional<std::string> inlineValue;
            if (const auto eq = argument.find('='); eq != std::string::npos && argument.rfind("--", 0) == 0) {
                name = argument.substr(0, eq);
                inlineValue = argument.substr(eq + 1);
            }
            if (flagOptions_.count(name) && !inlineValue) {
                flags_.insert(name);
            } else if (valueOptions_.count(name) || repeatableOptions_.count(name)) {
                if (!inlineValue && i + 1 >= arguments.size()) throw UsageError(name + ": missing value");
                if (!repeatableOptions_.count(name) && values_.count(name)) {
                    throw UsageError(name + ": given more than once");
                }
                values_.emplace(name, inlineValue ? *inlineValue : arguments[++i]);
            } else {
                throw UsageError(name + ": unknown option (see --help)");
            }
        } else {
            positional_.push_back(argument);
        }
    }
    if (positional_.size() < minPositional) throw UsageError("missing arguments (see --help)");
    if (positional_.size() > maxPositional) throw UsageError(positional_[maxPositional] + ": unexpected argument");
}

std::optional<std::string> ArgumentParser::value(const std::string& option) const {
    const auto it = values_.find(option);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> ArgumentParser::values(const std::string& option) const {
    std::vector<std::string> result;
    const auto range = values_.equal_range(option);
    for (auto it = range.first; it != range.second; ++it) result.push_back(it->second);
    return result;
}

double parseNumber(const std::string& text, const std::string& option) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || end != text.c_str() + text.size() ||
        errno == ERANGE || !std::isfinite(value)) {
        throw UsageError(option + ": \"" + text + "\" is not a finite number");
    }
    return value;
}

std::uint64_t parseInteger(const std::string& text, const std::string& option, std::uint64_t min, std::uint64_t max) {
    const auto fail = [&] {
        throw UsageError(option + ": \"" + text + "\" is not an integer in [" + std::to_string(min) + ", " +
                         std::to_string(max) + "]");
    };
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) fail();
    errno = 0;
    const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
    if (errno == ERANGE || value < min || value > max) fail();
    return value;
}

std::uint64_t parseSeed(const std::string& text, const std::string& option) {
    return parseInteger(text, option, kMinSeed, kMaxSeed);
}

double parseTimeLimit(const std::string& text, const std::string& option) {
    const double seconds = parseNumber(text, option);
    if (!(seconds > 0.0)) throw UsageError(option + ": must be > 0 seconds, got " + text);
    return std::min(seconds, kUnlimitedTimeSeconds);
}

double parseSimplifyTime(const std::string& text, const std::string& option) {
    const double seconds = parseNumber(text, option);
    if (!(seconds >= 0.0)) throw UsageError(option + ": must be >= 0 seconds, got " + text);
    return std::min(seconds, kUnlimitedTimeSeconds);
}

void printToStandardOutput(const std::string& text) {
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout) {
        const int error = errno;
        throw Exception(std::string("standard output: cannot write: ") +
                        (error != 0 ? std::strerror(error) : "the stream failed"));
    }
}

namespace {

namespace fs = std::filesystem;

// True when both paths name the same file: an existing one (hard links included), or the same path
// once symbolic links (dangling ones too, as the writer follows them) and relative parts are resolved.
bool sameFile(const std::string& a, const std::string& b) {
    std::error_code error;
    if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
    const fs::path resolvedA = fs::weakly_canonical(fs::absolute(writeTarget(a), error), error);
    if (error) return false;
    const fs::path resolvedB = fs::weakly_canonical(fs::absolute(writeTarget(b), error), error);
    return !error && resolvedA == resolvedB;
}

void checkDirectoryExists(const OutputFile& output) {
    std::error_code error;
    const fs::path parent = fs::absolute(output.path, error).parent_path();
    if (error || !fs::is_directory(parent, error)) {
        throw UsageError(output.option + ": " + output.path + ": directory " + parent.string() + " does not exist");
    }
}

}  // namespace

void checkOutputFiles(const std::vector<OutputFile>& outputs, const std::vector<InputFile>& inputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const OutputFile& output = outputs[i];
        if (output.path.empty()) throw UsageError(output.option + ": empty file name");
        for (const InputFile& input : inputs) {
            if (sameFile(output.path, input.path)) {
                throw UsageError(output.option + ": " + output.path + " is " + input.what +
                                 "; refusing to overwrite an input");
            }
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (sameFile(output.path, outputs[j].path)) {
                throw UsageError(output.option + ": " + output.path + " is the " + outputs[j].option +
                                 " output too; refusing to write both to one file");
            }
        }
        checkDirectoryExists(output);
    }
}

Pose2 parsePose(const std::string& text, const std::string& option) {
    std::vector<double> numbers;
    std::stringstream stream(text);
    std::string item;
    // Spaces around the commas are allowed ("2, 1, 0"); each number itself is strict.
    constexpr const char* kSpaces = " ";
    while (std::getline(stream, item, ',')) {
        const std::size_t first = item.find_first_not_of(kSpaces);
        const std::size_t last = item.find_last_not_of(kSpaces);
        numbers.push_back(parseNumber(first == std::string::npos ? "" : item.substr(first, last - first + 1), option));
    }
    if (numbers.size() != 3 || text.back() == ',') {
        throw UsageError(option + ": expected X,Y,THETA (three comma-separated numbers), got \"" + text + "\"");
    }
    return Pose2(numbers[0], numbers[1], numbers[2]);
}

}  // namespace cmgp::cli
