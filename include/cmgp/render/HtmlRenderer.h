#pragma once

/// \file
/// \brief A self-contained HTML page that animates a plan (inline CSS, JavaScript and SVG; no network
/// access), as `cmgp render --html` writes it (docs/cli.md, with its URL options).
///
/// Element ids a test can read: `#plan-data` (the plan as JSON, its `cmgp-plan/1` layout plus the
/// scene), the controls `#play`, `#step-back`, `#step-forward`, `#slider`, `#speed`, `#show-path`,
/// `#show-poses`, `#show-tree` and `#show-violations` (only when they apply), and in `#panel`
/// `#step-number` (from 1), `#step-count`, `#step-index` (0-based, as `cmgp check`), `#event`,
/// `#pose`, `#env-contacts`, `#fingers`, `#step-violations`. The body's `data-step`, `data-playing`,
/// `data-speed` and `data-violations` follow every frame. Speed 1 plays 10 steps per second.

#include <string>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief The HTML document (UTF-8); without a plan only the scene, with the controls disabled.
/// @throws cmgp::Exception under the same conditions as renderSvg()
std::string renderHtml(const Problem& problem, const Plan* plan, const PlanningTree* tree = nullptr);

}  // namespace cmgp
