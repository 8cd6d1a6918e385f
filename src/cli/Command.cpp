#include "Command.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cmgp::cli {

namespace {
std::map<std::string, Command>& registry() {
    static std::map<std::string, Command> instance;
    return instance;
}
}  // namespace

const std::map<std::string, Command>& commands() { return registry(); }

CommandRegistration::CommandRegistration(Command command) { registry()[command.name] = std::move(command); }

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
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
        throw UsageError(option + ": \"" + text + "\" is not a finite number");
    }
    return value;
}

unsigned long parseCount(const std::string& text, const std::string& option) {
    errno = 0;
    char* end = nullptr;
    const unsigned long value = std::strtoul(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno == ERANGE) {
        throw UsageError(option + ": \"" + text + "\" is not a non-negative integer");
    }
    return value;
}

Pose2 parsePose(const std::string& text, const std::string& option) {
    std::vector<double> numbers;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) numbers.push_back(parseNumber(item, option));
    if (numbers.size() != 3 || text.back() == ',') {
        throw UsageError(option + ": expected X,Y,THETA (three comma-separated numbers), got \"" + text + "\"");
    }
    return Pose2(numbers[0], numbers[1], numbers[2]);
}

}  // namespace cmgp::cli
