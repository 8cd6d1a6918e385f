#pragma once

/// \file
/// \brief Writing problems as `cmgp-problem/1` YAML, so that problems built in code can be saved.

#include <string>

#include "cmgp/domain/Problem.h"

namespace cmgp {

/// \brief The problem as a `cmgp-problem/1` YAML document that parseProblem() reads back to the
/// same Problem (every field except sourcePath).
///
/// Numbers are written in their shortest exact form, so they round-trip bit for bit. Obstacles are
/// written as polygons (boxes are not recovered), the centre of mass and the planar support limits
/// explicitly (`support: {max_force, max_torque}`, or `{friction: 0}` for a support without
/// friction), and optional fields only when set. The problem is not validated here: a problem that
/// breaks a rule of the format is written as it is and rejected when read. The text ends with a newline.
std::string problemToYaml(const Problem& problem);

/// \brief Writes problemToYaml(problem) to `path` (whose directory must exist) with writeFileAtomically().
/// @throws cmgp::Exception "<path>: cannot write: <reason>"
void writeProblem(const std::string& path, const Problem& problem);

}  // namespace cmgp
