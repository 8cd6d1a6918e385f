#pragma once

/// \file
/// \brief A self-contained HTML page that animates a plan (inline CSS, JavaScript and SVG; no
/// network access, no external scripts or fonts).
///
/// The page embeds the plan as JSON (`<script type="application/json" id="plan-data">`, the plan in
/// its `cmgp-plan/1` layout plus the scene and drawing sizes) and draws the scene of renderSvg() with
/// the object (with its orientation marker, `#object-orientation`), fingers, contacts (coloured by
/// mode) and force arrows (finger forces ending on the disk's edge) of the current step on top.
///
/// Controls and state a test can read, by element id: `#play` (play / pause), `#step-back`,
/// `#step-forward`, `#slider` (scrub), `#speed` (playback speed), `#show-path`, `#show-poses`,
/// `#show-tree` (only when a tree is given), `#show-violations` (only when a step breaks a rule);
/// the side panel `#panel` shows `#step-number` (counted from 1) of `#step-count`, `#step-index`
/// (the 0-based index of `cmgp check` and `step=K`), `#event`, `#pose`, one row per environment
/// contact with its point, normal, mode name and force (`#env-contacts`) and one row per finger with its point and force (`#fingers`); at a step that
/// breaks a rule (the plan's verdict, Plan::verdict) `#step-violations` lists each rule and what is
/// wrong, the object is outlined red, and the scene outlines every violating step red. The body's
/// `data-step` attribute holds the index of the step shown, `data-playing` is "true" while playing and
/// `data-speed` is the playback speed, `data-violations` the number of violations at the step shown;
/// they are updated on every frame. A URL hash or query with the token `autoplay`
/// starts playing on load; `step=K` and `speed=S` (e.g. `page.html#autoplay&speed=2`) set the first step and the speed.
/// At speed 1 the page plays 10 steps per second and stops at the last step.

#include <string>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief The complete HTML document (UTF-8). Without a plan the scene alone is drawn and the
/// controls are disabled; a tree is an optional faint layer toggled by `#show-tree`.
/// @throws cmgp::Exception under the same conditions as renderSvg()
std::string renderHtml(const Problem& problem, const Plan* plan, const PlanningTree* tree = nullptr);

}  // namespace cmgp
