#pragma once

/// \file
/// \brief Static figures of a problem and its plan as standalone SVG, in the style of the paper's
/// solution figures (`cmgp render --svg`, docs/cli.md).
///
/// One SVG user unit is one metre; the scene sits in a `<g transform="scale(1,-1)">` so that +y points
/// up, and the legend (`#legend`) outside it so that text is not mirrored. Numbers have a fixed number
/// of decimals chosen from the scene size, so the output is deterministic. Classes a test can select
/// on: `environment`, `environment-outline`, `workspace`, `goal-region`, `start`, `goal`, `tree`,
/// `center-path`, `key-pose`, `orientation`, `violation`, `finger` (plus `new` after a relocation),
/// `env-contact` (plus the mode name, e.g. `left-slide`), `normal`, `force env-force`, `force finger-force`.

#include <cstddef>
#include <string>
#include <vector>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief The steps drawn as solid outlines, ascending: the first, every `relocate` step, every step
/// whose environment-contact modes differ from the previous step's, and the last.
std::vector<std::size_t> planKeySteps(const Plan& plan);

/// \brief The scene, and when given the plan and the tree, as one standalone UTF-8 SVG document. The
/// plan's object is drawn at its key steps only; force arrows are scaled so that the weight, or the
/// largest force if larger, is Problem::characteristicLength() long (forces below 1e-3 of it are
/// omitted); a plan's verdict (Plan::verdict) outlines each violating step red.
/// @throws cmgp::Exception "plan: steps[k].<field>: ..." if a plan number is not finite, or
///         "tree: ..." if a tree number is not finite or an edge refers to a missing node
std::string renderSvg(const Problem& problem, const Plan* plan, const PlanningTree* tree = nullptr);

}  // namespace cmgp
