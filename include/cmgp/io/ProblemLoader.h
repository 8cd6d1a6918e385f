#pragma once

/**
 * \file
 * \brief Loading and validating `cmgp-problem/1` YAML files.
 */

#include <string>

#include "cmgp/io/Problem.h"

namespace cmgp {

/// Options of the loader that come from the planner rather than the file.
struct ProblemLoadOptions {
    /// The start pose may penetrate the environment by at most this much [m].
    double maxPenetration{1e-3};
};

/**
 * \brief Loads and validates a problem file, enforcing every rule of the problem format.
 * @throws cmgp::Exception with the message "<file>: <field path>: <what is wrong>", e.g.
 *         "p.yaml: environment[2].polygon: polygon is clockwise; list its vertices counter-clockwise".
 */
Problem loadProblem(const std::string& path, const ProblemLoadOptions& options = {});

/// The same from YAML text; `sourceName` stands for the file in messages.
Problem parseProblem(const std::string& yamlText, const std::string& sourceName,
                     const ProblemLoadOptions& options = {});

}  // namespace cmgp
