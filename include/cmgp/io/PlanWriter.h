#pragma once

/// \file
/// \brief Writing plans as `cmgp-plan/1` JSON and planning trees as `cmgp-tree/1`.

#include <string>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief The plan as JSON, keys in the plan format's order, one step a line, numbers in their
/// shortest exact form (they read back bit for bit), the same bytes for the same plan. `valid` and
/// `violations` follow `solved` when the plan has a verdict; `finger_forces` and `force` are
/// written only where there are forces.
/// @throws cmgp::Exception "planToJson: <field path>: <what>" for a plan that could not be read
///         back: no steps, a non-finite number, finger_forces not one per finger, or a force for a
///         finger off the object
std::string planToJson(const Plan& plan);

/// \brief Writes planToJson(plan) to `path` with writeFileAtomically().
/// @throws cmgp::Exception as planToJson(), or "<path>: cannot write: <reason>"
void writePlan(const std::string& path, const Plan& plan);

/// \brief The planning tree of a run on `problemName` as `cmgp-tree/1` JSON (docs/plan-format.md,
/// "Planning trees"), one node or edge a line.
/// @throws cmgp::Exception "treeToJson: <field path>: <what>" for a non-finite pose or an edge
///         index that is not a node
std::string treeToJson(const PlanningTree& tree, const std::string& problemName);

}  // namespace cmgp
