#pragma once

/// \file
/// \brief Static figures of a problem and its plan as standalone SVG (in the style of the paper's
/// solution figures).
///
/// The figure is in world units: the SVG user unit is one metre, the scene is drawn inside a
/// `<g transform="scale(1,-1)">` so that +y points up, and all text (the legend) lives outside that
/// group so it is not mirrored. The view is fitted around everything drawn (object poses, goal region,
/// fingers, contacts, force arrows, finger workspaces, tree nodes, and the environment cut to the
/// problem's x-y sampling bounds grown by half the object's characteristic length) with a margin, and
/// the scene is clipped to it; stroke widths, dot sizes and the font scale with the scene. Numbers are
/// printed with a fixed number of decimals chosen from the scene size, so the output is deterministic.
///
/// Elements carry classes a reader (or a test) can select on: `environment`, `environment-outline`,
/// `workspace`, `goal-region`, `start`, `goal`, `tree`, `center-path`, `key-pose`, `orientation`
/// (a pose's body x axis), `violation` (a step that breaks a rule), `finger` (plus `new` right after a relocation),
/// `env-contact` (plus the mode name, e.g. `env-contact left-slide`), `normal`, `force env-force` and
/// `force finger-force`; the legend is the group `#legend`.

#include <cstddef>
#include <string>
#include <vector>

#include "cmgp/domain/Plan.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp {

/// \brief The steps drawn as solid "node" outlines: the first step, every `relocate` step, every step
/// whose list of environment-contact modes differs from the previous step's (a new contact-mode
/// segment starts there), and the last step: indices into plan.steps, ascending, without repeats.
std::vector<std::size_t> planKeySteps(const Plan& plan);

/// \brief Draws the scene and, when given, the plan and the planning tree, as one standalone SVG
/// document.
///
/// Always drawn: the environment (pieces filled grey, their union outlined), finger workspaces, the
/// goal region's x-y ellipse, the object at the start (green) and at the goal (red, dashed), each
/// with an orientation marker (a line from the body origin along the body x axis, half
/// Problem::characteristicLength() long, so a symmetric object's turn shows), a legend. With a plan:
/// the path of the object's centre and, at every key step (planKeySteps()) and only there, a solid
/// outline with its orientation marker, the fingers as disks of the finger radius (the ones that
/// changed at a relocation highlighted), every environment contact as a dot coloured by its mode,
/// its normal, and the contact forces as arrows (environment forces start at the contact, finger
/// forces end on the finger disk's edge; the object's weight, or the plan's largest force if that is
/// larger, is drawn Problem::characteristicLength() long, so no arrow is longer; forces below 1e-3 of
/// that force are not drawn; the legend states the scale). With a plan that carries a verdict (Plan::verdict, e.g. from checkedPlan()):
/// a red outline at every step that breaks a rule, with the rules and messages as its `<title>`, a
/// legend entry "violates a rule" and a legend line "valid" or "invalid: N violations at M steps".
/// With a tree: its edges as faint segments between node centres. The document is UTF-8, with an
/// XML declaration.
///
/// @throws cmgp::Exception "plan: steps[k].<field>: ..." if a plan number is not finite, or
///         "tree: ..." if a tree number is not finite or an edge refers to a missing node
std::string renderSvg(const Problem& problem, const Plan* plan, const PlanningTree* tree = nullptr);

}  // namespace cmgp
