#pragma once

/// \file
/// \brief Reading `cmgp-problem/1` YAML: the parser gives the fields as written (a
/// ProblemDescription), validateProblem() checks the format's rules and derives the Problem.

#include <string>

#include "cmgp/checker/ProblemValidation.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/domain/ProblemDescription.h"

namespace cmgp {

/// \brief The fields of one YAML document, read by type only; `sourceName` stands for the file in
/// messages. The first field whose YAML is not of its type (a word where a number belongs, a map
/// where a list does, an unknown or duplicate key) is kept as `unreadable` and ends the reading.
/// @throws cmgp::Exception "<sourceName>: ..." for a YAML syntax error, a recursive alias, aliases
///         that expand the document beyond 4 nodes per byte of text plus 10^6, and a document that
///         is empty, not one map, or has an unknown, duplicate or non-string top-level key
ProblemDescription parseProblemDescription(const std::string& yamlText, const std::string& sourceName);

/// \brief validateProblem(parseProblemDescription(yamlText, sourceName), sourceName, options).
/// @throws cmgp::Exception "<sourceName>: <field path>: <what is wrong>", as those two
Problem parseProblem(const std::string& yamlText, const std::string& sourceName,
                     const ProblemLoadOptions& options = {});

/// \brief parseProblem() of the file at `path`, which names it in messages and becomes sourcePath.
/// @throws cmgp::Exception as parseProblem(), or "<path>: cannot read: <reason>" (also for a file
///         larger than the input limit, readInputFile())
Problem loadProblem(const std::string& path, const ProblemLoadOptions& options = {});

}  // namespace cmgp
