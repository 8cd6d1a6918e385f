#pragma once

/**
 * \file
 * \brief Independent re-verification of a plan (`cmgp-plan/1`) against the five validity rules of
 * the plan format ("What makes a plan valid").
 *
 * The checker trusts nothing the plan says about physics: at every pose it detects the
 * object-environment contacts itself (pairs within the pairing band), derives the body twist of
 * every move from the two poses (the true SE(2) logarithm), classifies each contact from that twist
 * and decides with its own feasibility QP whether forces exist that make the motion quasi-static.
 * Modes written in the plan are ignored; forces written in the plan are checked on top (they must
 * balance the object when present).
 *
 * Rules and their stable ids (PlanViolation::rule):
 * - 1 `start` (first pose is the problem's start), `event` ("start" on the first step and only
 *   there), `goal` (a solved plan ends in the goal region).
 * - 2 `penetration` (object), `finger-penetration` (finger disk), `finger-count` (one entry per
 *   finger), `finger-off-outline`, `finger-forbidden` (within the on-outline tolerance of a forbidden
 *   segment and farther than it from both ends: a corner shared with an allowed edge is allowed),
 *   `finger-workspace` (world-frame box, same slack).
 * - 3 `fingers-changed` (fingers held during a move), `quasistatic` (the move is feasible).
 * - 4 `relocate-pose` (the object does not move), `relocate-equilibrium` (static equilibrium with
 *   the kept fingers and the environment).
 * - 5 `dense` (step length), `finite` (every number finite).
 * - `forces`: forces written in the plan are in their cones (on the right edge for sliding
 *   contacts, zero for separating ones, within the finger limit) and balance the object.
 */

#include <cstddef>
#include <string>
#include <vector>

#include "cmgp/io/Plan.h"
#include "cmgp/io/Problem.h"

namespace cmgp {

/// \brief Rule 1: the first pose equals the problem's start within this, per component [m, m, rad].
inline constexpr double kPlanStartTolerance = 1e-6;
/// \brief Rule 2: the object and every finger disk may penetrate the environment by at most this [m].
inline constexpr double kPlanMaxPenetration = 2e-3;
/// \brief Rule 3: object-environment pairs closer than this are contacts [m].
inline constexpr double kPlanPairingBand = 1e-2;
/// \brief Rule 2: a finger point lies within this of the object outline [m].
inline constexpr double kPlanOnOutlineTolerance = 1e-6;
/// \brief Rule 5: consecutive poses differ by at most this in |dx| + |dy| + |dtheta| (dtheta wrapped).
inline constexpr double kPlanMaxStepLength = 0.25;

/**
 * \brief The checker's tolerances. The first five are the plan format's numbers; the others are the
 * checker's own numerical choices, relative to the problem's scales: the characteristic length l
 * (Problem::characteristicLength()) and the force scale W (the weight in the vertical world, the
 * support's f_max in the planar world).
 */
struct PlanCheckerTolerances {
    double startTolerance{kPlanStartTolerance};          ///< [m, m, rad], per component
    double maxPenetration{kPlanMaxPenetration};          ///< [m]
    double pairingBand{kPlanPairingBand};                ///< [m]
    double onOutlineTolerance{kPlanOnOutlineTolerance};  ///< [m]; also the forbidden-segment and workspace slack
    double maxStepLength{kPlanMaxStepLength};            ///< [m + rad]
    /// Slack on the step-length limit for rounding in written poses [m + rad].
    double stepLengthSlack{1e-9};
    /// "Unchanged": fingers held during a move, kept fingers and the pose of a relocation [m, rad].
    double holdTolerance{1e-9};
    /**
     * Contact classification from the twist xi of a move, relative to |xi|_W = |(v_x, v_y, l omega)|:
     * a contact separates when a.xi > tol and slides when |b.xi| > tol, with
     * tol = velocityTolerance |xi|_W + max(0, -d) + absoluteVelocityTolerance l (d the signed distance:
     * closing a penetration of depth -d in one step still counts as contacting).
     */
    double velocityTolerance{1e-3};
    double absoluteVelocityTolerance{1e-9};  ///< the absolute part of that tolerance, times l
    /// The checker's own QP may leave a net wrench of this times W (forces) and W l (torques).
    double equilibriumTolerance{1e-6};
    /// Forces written in the plan: cone, edge and balance slack, times W (and W l for torques).
    double forceTolerance{1e-4};
    /// A written environment force is matched to a detected contact whose normal has at least this
    /// dot product with the written one (and whose point is within the pairing band).
    double normalMatchCosine{0.98};
};

/// \brief One broken rule at one step.
struct PlanViolation {
    std::size_t step{0};  ///< index into Plan::steps (the later step of a transition)
    std::string rule;     ///< stable id, see the file comment
    std::string message;  ///< what is wrong, with the numbers and their limits
};

/// \brief The outcome of checkPlan(): at most one violation per (step, rule), ordered by step.
struct PlanCheckReport {
    std::vector<PlanViolation> violations;  ///< every broken rule, ordered by step
    std::size_t steps{0};  ///< number of steps checked
    /// \brief Whether the plan passed.
    /// @return true when there are no violations
    bool valid() const { return violations.empty(); }
    /// \brief The number of violations of one rule.
    /// @param[in] rule a stable rule id, e.g. "penetration"
    /// @return how many steps break it
    std::size_t count(const std::string& rule) const;
};

/**
 * \brief Checks a plan against every validity rule of the plan format.
 *
 * Move steps (rule 3): contacts detected at the first pose (world frame, within the pairing band),
 * twist xi = log(X_k, X_k+1); per environment contact with rows a = (n; p x n), b = (t; p x t)
 * (object frame): separating -> no force; sticking -> any force in the cone of mu_environment;
 * sliding -> a force on the cone edge opposing the slip. Fingers are always sticking with
 * mu_manipulator and normal force <= max_normal_force. The move is feasible when cone-generator
 * magnitudes alpha >= 0 exist with sum alpha_j w_j + F = 0 (within equilibriumTolerance), F the
 * gravity wrench m g at the centre of mass at pose k (vertical world) or the exact limit-surface
 * support wrench w_s = -f_max D xi_G / sqrt(xi_G' D xi_G), D = diag(1, 1, (m_max / f_max)^2), about the
 * centre of mass, moved to the object origin (planar world).
 *
 * Relocations (rule 4): static equilibrium at the pose with only the kept fingers (non-null and
 * unchanged in both steps) and every environment contact sticking. In the planar world a resting
 * object is held by the support, which supplies any wrench inside its limit surface; with all
 * contact forces zero the object is in equilibrium, so the condition always holds there.
 *
 * Forces written in the plan at step k belong to the motion k -> k+1: they must balance the object
 * for that twist when step k+1 is a move, and statically otherwise (a relocation or the last step).
 * Environment forces are applied at the detected contact they match.
 *
 * @param[in] problem the loaded problem the plan claims to solve (its name is not compared)
 * @param[in] plan the plan; any content is accepted (bad content is reported, never thrown)
 * @param[in] tolerances the rule limits and the checker's numerical tolerances
 * @return the violations found and the number of steps checked
 * @throws cmgp::Exception only if the problem's geometry or tolerances.pairingBand /
 *         tolerances.maxPenetration are rejected by ContactDetector (never for a loaded problem and
 *         the default tolerances)
 */
PlanCheckReport checkPlan(const Problem& problem, const Plan& plan, const PlanCheckerTolerances& tolerances = {});

/// \brief One line for a violation.
/// @param[in] violation a violation from checkPlan()
/// @return "step <k>: <rule>: <message>", e.g. "step 12: penetration: object penetrates the
/// environment by 0.0031 m (limit 0.002 m)"
std::string formatViolation(const PlanViolation& violation);

/// \brief One line for a report.
/// @param[in] report a report from checkPlan()
/// @return "valid: 234 steps, 0 violations" or "invalid: 3 violations in 234 steps"
std::string formatSummary(const PlanCheckReport& report);

}  // namespace cmgp
