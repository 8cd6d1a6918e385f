#pragma once

/// \file
/// \brief Writing problems as `cmgp-problem/1` YAML, so that problems built in code can be saved.

#include <string>

#include "cmgp/domain/Problem.h"
#include "cmgp/domain/ProblemDescription.h"

namespace cmgp {

/// \brief The fields of `description` as YAML, each given one and nothing else, unchecked (a field
/// that breaks a rule is rejected when read). Numbers are in their shortest exact form, so they
/// read back bit for bit; strings whole. The text ends with a newline.
std::string problemToYaml(const ProblemDescription& description);

/// \brief The problem as YAML that parseProblem() reads back to the same Problem (sourcePath
/// aside): obstacles as polygons (boxes are not recovered), the centre of mass and the planar
/// support limits explicit (`{friction: 0}` for a support without friction).
std::string problemToYaml(const Problem& problem);

/// \brief Writes problemToYaml(problem) to `path` (whose directory must exist) with writeFileAtomically().
/// @throws cmgp::Exception "<path>: cannot write: <reason>"
void writeProblem(const std::string& path, const Problem& problem);

}  // namespace cmgp
