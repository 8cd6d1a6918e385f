#pragma once

/// \file
/// \brief Independent re-verification of a plan (`cmgp-plan/1`) against the validity rules of the
/// plan format ("What makes a plan valid", rules 1-7).
///
/// A controller executes what the plan says, so the checker trusts nothing in it and rebuilds the
/// physics from the poses alone: which pairs can push (a pair carries force only if its gap is at
/// most eps_gap at both poses of a motion, so nothing is held across a gap), and how (sticking or
/// sliding from the exact slip of the followed pair, not from a linearised twist). Tolerances scale
/// with the object (ObjectTolerances, L = sqrt(area)), so a small block is held to gaps of its own size.
/// Balances allow the plan format's 0.5 % of the weight (vertical) or 3 % of the support's max_force
/// (planar), which is what lets a plan rounded to 1e-6 stay valid; what the plan declares (labels,
/// forces) must then agree with that reconstruction, within 1e-4 of the same force scale.
///
/// Rules and their stable ids (PlanViolation::rule):
/// - 1 `start`, `event` ("start" on the first step and only there), `goal`.
/// - 2 `penetration` (object, eps_pen), `finger-penetration` (finger disk, eps_pen), `finger-count`,
///   `finger-off-outline`, `finger-forbidden` (a corner shared with an allowed edge is allowed),
///   `finger-workspace`.
/// - 3 `fingers-changed`, `quasistatic` (forces exist in the cones of the pairs that may carry force
///   and of the held fingers that balance gravity or the limit-surface support wrench).
/// - 4 `relocate-pose` (unchanged within kPlanUnchangedPose), `relocate-equilibrium` (kept fingers
///   and pairs within eps_gap, all sticking).
/// - 5 `rest` (the start with the problem's initial fingers, the last step with its own).
/// - 6 `dense`, `finite`.
/// - 7 `labels` (a declared mode agrees with the slip of the motion to the next step) and `forces`
///   (declared forces in their cones, on the edge opposing a slip, zero across a gap or when
///   separating, and balancing the object).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cmgp/common/PlanTolerances.h"
#include "cmgp/common/Types.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// \brief Rules 3-5 and 7, vertical world: forces balance gravity within this fraction of the weight.
inline constexpr double kPlanVerticalBalance = 5e-3;
/// \brief Rules 3 and 7, planar world: forces balance the support within this fraction of max_force.
inline constexpr double kPlanPlanarBalance = 3e-2;
/// \brief Rule 7: cone, edge and zero-force conditions hold within this fraction of the force scale.
inline constexpr double kPlanDeclaredForceTolerance = 1e-4;

/// \brief The checker's tolerances: the plan format's numbers by default (the eps_* that scale with
/// the object come from ObjectTolerances::forArea of the problem's outline), and the checker's own
/// numerical choices. Torque limits are the force limits times L = sqrt(object area).
struct PlanCheckerTolerances {
    double startTolerance{kPlanStartTolerance};          ///< [m, m, rad], per component
    /// Candidate pairs lie within this of their edge segment at the first pose of a step; pairs
    /// penetrating up to this deep are still listed (rule 2 reports beyond eps_pen) [m].
    double pairingBand{kPlanPairingBand};
    double onOutlineTolerance{kPlanOnOutlineTolerance};  ///< [m]; also the forbidden-segment and workspace slack
    double maxStepLength{kPlanMaxStepLength};            ///< [m + rad]
    /// Slack on the step-length limit: both poses rounded to kPlanRounding move each of the three
    /// components by up to kPlanRounding [m + rad].
    double stepLengthSlack{3.0 * kPlanRounding};
    /// "Unchanged": fingers held during a move, kept fingers and the pose of a relocation, and a
    /// motion counted as at rest [m, rad].
    double holdTolerance{kPlanUnchangedPose};
    double verticalBalance{kPlanVerticalBalance};  ///< fraction of the weight
    double planarBalance{kPlanPlanarBalance};      ///< fraction of the support's max_force
    double declaredForceTolerance{kPlanDeclaredForceTolerance};  ///< fraction of the force scale
    /// A declared environment contact is matched to a pair at its step whose normal has at least
    /// this dot product with the declared one (and whose point is within the pairing band).
    double normalMatchCosine{0.98};
};

/// One broken rule at one step.
struct PlanViolation {
    /// Index into Plan::steps: the later step of a transition (rules 3, 4, 6), the step that
    /// declares them (rule 7: its labels and forces belong to the motion to the next step).
    std::size_t step{0};
    std::string rule;     ///< stable id, see the file comment
    std::string message;  ///< what is wrong, with the numbers and their limits
};

/// \brief The outcome of checkPlan(): at most one violation per (step, rule), ordered by step.
struct PlanCheckReport {
    std::vector<PlanViolation> violations;  ///< every broken rule, ordered by step
    std::size_t steps{0};  ///< number of steps checked
    /// The largest gap [m], at either pose of its motion, of an environment contact the plan loads
    /// with a force (empty when it declares none): what rule 3 holds to eps_gap.
    std::optional<double> largestLoadedGap;
    double gapLimit{0.0};  ///< eps_gap of the problem [m]
    /// No violations.
    bool valid() const { return violations.empty(); }
    /// How many steps break `rule`, a stable id such as "penetration".
    std::size_t count(const std::string& rule) const;
};

/// \brief Checks a plan against every validity rule of docs/plan-format.md. `problem`'s name is not
/// compared; any plan content is accepted (bad content is reported, never thrown).
///
/// The pairs of a move k -> k+1 (rule 3) are ContactDetector::contacts() at X_k within the pairing
/// band, followed to X_k+1 with followPair() and judged sticking or sliding by pairSlip(). The planar
/// support wrench is w_s = -f_max D xi_G / sqrt(xi_G' D xi_G), D = diag(1, 1, (m_max / f_max)^2), for
/// the body twist xi = log(X_k^-1 X_k+1); a resting object in the planar world is held by the
/// support. Declared environment contacts (rule 7) are matched to the pairs of their step by point
/// and normal, and their forces applied there.
///
/// @throws cmgp::Exception only if the problem's geometry or tolerances.pairingBand are rejected by
///         ContactDetector (never for a loaded problem and the default tolerances)
PlanCheckReport checkPlan(const Problem& problem, const Plan& plan, const PlanCheckerTolerances& tolerances = {});

/// \brief Rule 5, and the loader's at-rest rule: whether the object is in static equilibrium at X_WO
/// with the fingers `fingers_O` and the environment pairs whose gap is at most eps_gap, all sticking
/// (vertical world; in the planar world the support holds a resting object).
/// `problem` must be loaded (outline, centre of mass and environment derived). `fingers_O` are the
/// finger contact points p_OF [m] in the object frame; nullopt (or no entry) = not touching.
/// @return nothing when at rest; else one clause with the unbalanced force and torque and their limits
std::optional<std::string> restViolation(const Problem& problem, const Pose2& X_WO,
                                         const std::vector<std::optional<Vector2>>& fingers_O);

/// "step <k>: <rule>: <message>", e.g. "step 12: penetration: the object penetrates the environment
/// by 3.1 mm (limit 2 mm)".
std::string formatViolation(const PlanViolation& violation);

/// "valid: 234 steps, 0 violations" or "invalid: 3 violations in 234 steps".
std::string formatSummary(const PlanCheckReport& report);

}  // namespace cmgp
