#pragma once

// Planner settings from the command line (`--set KEY=VALUE`) and the range check of every setting's
// value against the type of the parameter the planner declares.

#include <ompl/base/GenericParam.h>

#include <string>
#include <vector>

#include "cmgp/planners/ManipulationSetup.h"

namespace cmgp::cli {

/// Parses `--set KEY=VALUE` arguments; origin "--set KEY". @throws UsageError for a missing '=' or key
std::vector<ParameterSetting> commandLineSettings(const std::vector<std::string>& sets);

/**
 * Refuses a setting whose value does not fit the parameter `params` declares under its key: an
 * integer parameter takes a decimal integer within its type (no fraction, no sign for an unsigned
 * one, nothing that would wrap), a floating-point one a finite number. Keys `params` does not declare
 * are left to ManipulationSetup. @throws cmgp::Exception "<origin>: "<value>" is not ..."
 */
void checkSettingValues(const ompl::base::ParamSet& params, const std::vector<ParameterSetting>& settings);

}  // namespace cmgp::cli
