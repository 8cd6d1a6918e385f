#pragma once

/// \file
/// \brief OMPL parameters whose setters validate: ParamSet::setParam() returns false with an OMPL
/// warning for a rejected value (OMPL's contract), while cmgp's own callers can ask for the reason.

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>

#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace cmgp {

/// A parameter that can be set strictly: a rejected value throws, naming what is wrong.
class StrictParam {
public:
    virtual ~StrictParam() = default;
    /// @throws std::exception (std::invalid_argument for malformed text, std::out_of_range for a
    /// number beyond the type, cmgp::Exception for a value the setter rejects)
    virtual void setValueOrThrow(const std::string& value) = 0;
};

/// \brief An ompl::base::SpecificParam<T> whose setter may throw to reject a value: setValue()
/// then returns false and logs an OMPL warning, as OMPL does for malformed text; nothing escapes
/// ParamSet::setParam().
template <typename T>
class CheckedParam : public ompl::base::SpecificParam<T>, public StrictParam {
public:
    using ompl::base::SpecificParam<T>::SpecificParam;

    /// Warns and returns false when the value is malformed or rejected.
    bool setValue(const std::string& value) override {
        try {
            setValueOrThrow(value);
        } catch (const std::exception& error) {
            OMPL_WARN("Invalid value '%s' for parameter '%s': %s", value.c_str(), this->getName().c_str(),
                      error.what());
            return false;
        }
        return true;
    }

    /// @throws std::exception what the conversion to T or the setter throws
    void setValueOrThrow(const std::string& value) override {
        if (this->setter_) this->setter_(this->lexical_cast(value));
    }
};

/// Declares a CheckedParam in `params`; `setter` throws to reject a value, `rangeSuggestion` is
/// OMPL's range string ("low:step:high", "a,b,c") or empty.
template <typename T>
void declareCheckedParam(ompl::base::ParamSet& params, const std::string& name, std::function<void(T)> setter,
                         std::function<T()> getter, const std::string& rangeSuggestion = "") {
    auto param = std::make_shared<CheckedParam<T>>(name, std::move(setter), std::move(getter));
    param->setRangeSuggestion(rangeSuggestion);
    params.add(param);
}

}  // namespace cmgp
