#pragma once

/// \file
/// \brief Strict reading of `cmgp-plan/1` JSON plans and `cmgp-tree/1` trees (for `cmgp check` and
/// `cmgp render`).

#include <string>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief Parses a plan, checking its form against docs/plan-format.md (fields, types, unit
/// normals within 1e-6, finite numbers, planner parameters kept in file order), not its physics:
/// that is the plan checker's job. `sourceName` stands for the file in messages.
/// @throws cmgp::Exception "<file>: <field path>: <what is wrong>", one line, e.g. "plan.json:
///         steps[3].pose: expected [x, y, theta] (3 finite numbers), got [1,2]"; also for nesting
///         deeper than 64 levels and for syntax errors ("<file>: parse error at line L, column C: ...")
Plan parsePlan(const std::string& json, const std::string& sourceName);

/// \brief parsePlan() of the file at `path`.
/// @throws cmgp::Exception as parsePlan(), or "<path>: cannot read: <reason>" (readInputFile())
Plan readPlan(const std::string& path);

/// A `cmgp-tree/1` file: the planning tree of a run and the problem it was planned on.
struct TreeFile {
    std::string problemName;  ///< `problem`
    PlanningTree tree;        ///< `nodes` and `edges`
};

/// \brief Parses a `cmgp-tree/1` document (docs/plan-format.md, "Planning trees"): edges are pairs
/// of distinct indices into the nodes.
/// @throws cmgp::Exception "<file>: <field path>: <what is wrong>", as parsePlan()
TreeFile parseTree(const std::string& json, const std::string& sourceName);

/// \brief parseTree() of the file at `path`.
/// @throws cmgp::Exception as readPlan() and parseTree()
TreeFile readTree(const std::string& path);

}  // namespace cmgp
