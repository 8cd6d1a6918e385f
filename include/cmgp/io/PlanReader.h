#pragma once

/// \file
/// \brief Strict reading of `cmgp-plan/1` JSON plans (for `cmgp check` and `cmgp render`).

#include <string>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief Parses a plan, checking its form (not its physics: that is the plan checker's job).
///
/// Required: `format` (exactly "cmgp-plan/1"), `problem` (string), `solved` (boolean) and a
/// non-empty `steps` list; each step has `pose` [x, y, theta], `fingers` (one null or [x, y] per
/// finger), `env_contacts` (a list of {point, normal (unit, within 1e-6), mode, optional force})
/// and `event` ("start", "move" or "relocate"), and optionally `finger_forces` (one null or
/// [normal, tangential] per finger; null where the finger is null). `planner` is optional; when
/// present it has `name`, `seed` and `tree_nodes` (non-negative integers), `time_s` (>= 0) and
/// `parameters` (an object of strings, kept in file order). Every number must be finite.
/// `sourceName` stands for the file in messages.
/// @throws cmgp::Exception "<file>: <field path>: <what is wrong>" for anything else, e.g.
///         "plan.json: steps[3].pose: expected [x, y, theta] (3 finite numbers), got [1,2]",
///         unknown or duplicate keys, wrong types, missing fields, lists and objects nested
///         deeper than 64 levels, and JSON syntax errors ("<file>: parse error at line L, column
///         C: ..."); the message is one line (control characters escaped, see singleLine()).
Plan parsePlan(const std::string& json, const std::string& sourceName);

/// \brief Reads and parses a `cmgp-plan/1` JSON file.
/// @throws cmgp::Exception "<path>: cannot read: <reason>" (also for a file larger than the input
///         limit, see readInputFile()) or as parsePlan()
Plan readPlan(const std::string& path);

/// A `cmgp-tree/1` file: the planning tree of a run and the problem it was planned on.
struct TreeFile {
    std::string problemName;  ///< `problem`
    PlanningTree tree;        ///< `nodes` and `edges`
};

/// \brief Parses a `cmgp-tree/1` document (docs/plan-format.md, "Planning trees"): `format`,
/// `problem` (a string), `nodes` (a list of [x, y, theta], finite) and `edges` (a list of
/// [parent, child] pairs of distinct indices into `nodes`), and nothing else.
/// @throws cmgp::Exception "<file>: <field path>: <what is wrong>", as parsePlan()
TreeFile parseTree(const std::string& json, const std::string& sourceName);

/// \brief Reads and parses a `cmgp-tree/1` JSON file.
/// @throws cmgp::Exception as readPlan() and parseTree()
TreeFile readTree(const std::string& path);

}  // namespace cmgp
