#pragma once

/**
 * \file
 * \brief Loading and validating `cmgp-problem/1` YAML files.
 */

#include <string>

#include "cmgp/io/Problem.h"

namespace cmgp {

/// \brief Options of the loader that come from the planner rather than the file.
struct ProblemLoadOptions {
    /// The start pose may penetrate the environment by at most this much [m].
    double maxPenetration{1e-3};
};

/**
 * \brief Loads and validates a problem file, enforcing every rule of the problem format.
 * @param[in] path the `cmgp-problem/1` YAML file
 * @param[in] options the tolerated start penetration [m]
 * @return the problem with its derived quantities; sourcePath = path
 * @throws cmgp::Exception with the message "<file>: <field path>: <what is wrong>", e.g.
 *         "p.yaml: environment[2].polygon: polygon is clockwise; list its vertices counter-clockwise",
 *         or "<file>: cannot read: <reason>" (also for a file larger than the input limit, see
 *         readInputFile()); also if options.maxPenetration is negative or not finite
 */
Problem loadProblem(const std::string& path, const ProblemLoadOptions& options = {});

/**
 * \brief Parses and validates a problem from YAML text, exactly as loadProblem().
 * @param[in] yamlText one `cmgp-problem/1` YAML document
 * @param[in] sourceName stands for the file in messages; becomes sourcePath
 * @param[in] options the tolerated start penetration [m]
 * @return the problem with its derived quantities
 * @throws cmgp::Exception "<sourceName>: <field path>: <what is wrong>" for any broken rule or YAML
 *         syntax error; also if options.maxPenetration is negative or not finite
 */
Problem parseProblem(const std::string& yamlText, const std::string& sourceName,
                     const ProblemLoadOptions& options = {});

}  // namespace cmgp
