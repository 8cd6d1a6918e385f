#pragma once

/// \file
/// \brief Independent re-verification of a plan (`cmgp-plan/1`) against the validity rules of
/// docs/plan-format.md, "What makes a plan valid" (rules 1-7).
///
/// A controller executes what the plan says, so the checker trusts nothing in it: it rebuilds the
/// physics from the poses alone (which pairs can push, and whether they stick or slide, from the
/// exact motion of the followed pair) and then holds the plan's labels and forces to that. The
/// balance tolerances are what lets a plan rounded to 1e-6 stay valid.
///
/// Stable rule ids (PlanViolation::rule), by rule: 1 `start`, `event`, `goal`; 2 `penetration`,
/// `finger-penetration`, `finger-count`, `finger-off-outline`, `finger-forbidden` (a corner shared
/// with an allowed edge is allowed), `finger-workspace`; 3 `fingers-changed`, `quasistatic`;
/// 4 `relocate-pose`, `relocate-equilibrium`; 5 `rest`; 6 `dense`, `finite`; 7 `labels`, `forces`.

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

/// \brief The checker's tolerances, the plan format's numbers by default (eps_* from
/// ObjectTolerances::forArea); torque limits are the force limits times L = sqrt(object area).
struct PlanCheckerTolerances {
    double startTolerance{kPlanStartTolerance};          ///< [m, m, rad], per component
    /// [m] candidate pairs lie within this of their edge segment at a step's first pose, either side.
    double pairingBand{kPlanPairingBand};
    double onOutlineTolerance{kPlanOnOutlineTolerance};  ///< [m]; also the forbidden-segment and workspace slack
    double maxStepLength{kPlanMaxStepLength};            ///< [m + rad]
    /// Slack on maxStepLength: rounding both poses to kPlanRounding moves each component by that [m + rad].
    double stepLengthSlack{3.0 * kPlanRounding};
    /// "Unchanged" [m, rad]: held fingers, kept fingers and the pose of a relocation, a motion at rest.
    double holdTolerance{kPlanUnchangedPose};
    double verticalBalance{kPlanVerticalBalance};  ///< fraction of the weight
    double planarBalance{kPlanPlanarBalance};      ///< fraction of the support's max_force
    double declaredForceTolerance{kPlanDeclaredForceTolerance};  ///< fraction of the force scale
    /// A declared environment contact matches a pair within the pairing band with at least this normal dot.
    double normalMatchCosine{0.98};
};

/// One broken rule at one step.
struct PlanViolation {
    /// Index into Plan::steps: the later step of a transition (rules 3, 4, 6), the declaring one (rule 7).
    std::size_t step{0};
    std::string rule;     ///< stable id, see the file comment
    std::string message;  ///< what is wrong, with the numbers and their limits
};

/// \brief The outcome of checkPlan(): at most one violation per (step, rule), ordered by step.
struct PlanCheckReport {
    std::vector<PlanViolation> violations;  ///< every broken rule, ordered by step
    std::size_t steps{0};  ///< number of steps checked
    /// The largest gap [m], at either pose of its motion, of a contact the plan loads with a force
    /// (empty when it declares none): what rule 3 holds to eps_gap.
    std::optional<double> largestLoadedGap;
    double gapLimit{0.0};  ///< eps_gap of the problem [m]
    bool valid() const { return violations.empty(); }  ///< no violations
    /// How many steps break `rule`, a stable id such as "penetration".
    std::size_t count(const std::string& rule) const;
};

/// \brief Checks a plan against every rule; `problem`'s name is not compared, and bad plan content is
/// reported, never thrown. A move's pairs are followed with ContactDetector::followPair() and judged
/// by pairSlip(); the planar support is the limit surface (docs/mechanics.md 5.4) of log(X_k^-1 X_k+1).
/// @throws cmgp::Exception only if ContactDetector rejects the problem's geometry or
///         tolerances.pairingBand (never for a loaded problem and the default tolerances)
PlanCheckReport checkPlan(const Problem& problem, const Plan& plan, const PlanCheckerTolerances& tolerances = {});

/// \brief Rule 5 (and the loader's at-rest rule) at X_WO with finger points p_OF [m] (nullopt or no
/// entry: not touching); `problem` must be loaded (outline, centre of mass, environment derived).
/// @return nothing when at rest; else one clause with the unbalanced force and torque and their limits
std::optional<std::string> restViolation(const Problem& problem, const Pose2& X_WO,
                                         const std::vector<std::optional<Vector2>>& fingers_O);

/// "step <k>: <rule>: <message>", e.g. "step 12: penetration: the object penetrates the environment
/// by 3.1 mm (limit 2 mm)".
std::string formatViolation(const PlanViolation& violation);

/// "valid: 234 steps, 0 violations" or "invalid: 3 violations in 234 steps".
std::string formatSummary(const PlanCheckReport& report);

}  // namespace cmgp
