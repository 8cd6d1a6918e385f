#pragma once

/// \file
/// \brief Writing plans as `cmgp-plan/1` JSON (see the plan format).

#include <string>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief The plan as a `cmgp-plan/1` JSON document: keys in the order of the plan format, one
/// step per line, numbers in their shortest exact form (they read back bit for bit). The same plan
/// always gives the same bytes. `valid` and `violations` follow `solved` when the plan carries a
/// verdict (Plan::verdict), one violation per line. `finger_forces` is written only for steps that have forces;
/// `force` only for contacts that have one; a finger off the object is `null`.
/// @throws cmgp::Exception "planToJson: <field path>: <what>" for a plan that could not be read
///         back: no steps, a non-finite number, a finger_forces list whose length differs from
///         fingers, or a force for a finger that is off the object.
std::string planToJson(const Plan& plan);

/// \brief Writes planToJson(plan) to `path` (whose directory must exist) with writeFileAtomically().
/// @throws cmgp::Exception as planToJson(), or "<path>: cannot write: <reason>"
void writePlan(const std::string& path, const Plan& plan);

/// \brief The planning tree of a run on problem `problemName` as a `cmgp-tree/1` JSON document
/// (docs/plan-format.md, "Planning trees"): `nodes`, one `[x, y, theta]` per vertex, and `edges`,
/// one `[parent, child]` index pair per edge, one per line.
/// @throws cmgp::Exception "treeToJson: <field path>: <what>" for a non-finite pose or an edge
///         index that is not a node
std::string treeToJson(const PlanningTree& tree, const std::string& problemName);

}  // namespace cmgp
