#include "PlannerSettings.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <type_traits>

#include "Command.h"
#include "cmgp/common/Exception.h"

namespace cmgp::cli {

namespace {

constexpr const char* kDigits = "0123456789";

// Whether `text` is a decimal integer representable in T (a sign only for a signed T).
template <typename T>
bool fitsInteger(const std::string& text) {
    const std::size_t first = std::is_signed_v<T> && !text.empty() && text[0] == '-' ? 1 : 0;
    if (text.size() <= first || text.find_first_not_of(kDigits, first) != std::string::npos) return false;
    errno = 0;
    if constexpr (std::is_signed_v<T>) {
        const long long value = std::strtoll(text.c_str(), nullptr, 10);
        return errno != ERANGE && value >= std::numeric_limits<T>::min() && value <= std::numeric_limits<T>::max();
    } else {
        const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
        return errno != ERANGE && value <= std::numeric_limits<T>::max();
    }
}

// The complaint about `text` for an integer parameter of type T, if it does not fit.
template <typename T>
std::optional<std::string> integerComplaint(const std::string& text) {
    if (fitsInteger<T>(text)) return std::nullopt;
    return "is not an integer in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
           std::to_string(std::numeric_limits<T>::max()) + "]";
}

std::optional<std::string> numberComplaint(const std::string& text) {
    try {
        parseNumber(text, "");
    } catch (const UsageError&) {
        return std::string("is not a finite number");
    }
    return std::nullopt;
}

template <typename T>
bool declaredAs(const ompl::base::GenericParam& param) {
    return dynamic_cast<const ompl::base::SpecificParam<T>*>(&param) != nullptr;
}

// What is wrong with `text` as a value of `param`, judged by the parameter's declared type.
std::optional<std::string> valueComplaint(const ompl::base::GenericParam& param, const std::string& text) {
    if (declaredAs<unsigned int>(param)) return integerComplaint<unsigned int>(text);
    if (declaredAs<int>(param)) return integerComplaint<int>(text);
    if (declaredAs<unsigned long>(param)) return integerComplaint<unsigned long>(text);
    if (declaredAs<long>(param)) return integerComplaint<long>(text);
    if (declaredAs<unsigned long long>(param)) return integerComplaint<unsigned long long>(text);
    if (declaredAs<long long>(param)) return integerComplaint<long long>(text);
    if (declaredAs<double>(param) || declaredAs<float>(param)) return numberComplaint(text);
    return std::nullopt;
}

}  // namespace

std::vector<ParameterSetting> commandLineSettings(const std::vector<std::string>& sets) {
    std::vector<ParameterSetting> settings;
    for (const std::string& set : sets) {
        const auto eq = set.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError("--set: expected KEY=VALUE, got \"" + set + "\"");
        const std::string key = set.substr(0, eq);
        settings.push_back({key, set.substr(eq + 1), "--set " + key});
    }
    return settings;
}

void checkSettingValues(const ompl::base::ParamSet& params, const std::vector<ParameterSetting>& settings) {
    for (const ParameterSetting& setting : settings) {
        if (!params.hasParam(setting.key)) continue;
        if (const auto complaint = valueComplaint(*params.getParam(setting.key), setting.value)) {
            throw Exception(setting.origin + ": \"" + setting.value + "\" " + *complaint);
        }
    }
}

}  // namespace cmgp::cli
