#pragma once

/// \file
/// \brief The numbers of the plan-validity rules (docs/plan-format.md, "What makes a plan valid"), in
/// one place: the checker enforces them and the planner's integrator stays inside them.

#include <algorithm>
#include <cmath>

namespace cmgp {

/// Rule 1: the first pose equals the problem's start within this, per component [m, m, rad].
inline constexpr double kPlanStartTolerance = 1e-6;
/// Rule 3: object-environment pairs closer than this at the first pose of a step are candidates [m].
inline constexpr double kPlanPairingBand = 1e-2;
/// Rule 2: a finger point lies within this of the object outline [m].
inline constexpr double kPlanOnOutlineTolerance = 1e-6;
/// Rule 6: consecutive poses differ by at most this in |dx| + |dy| + |dtheta| (dtheta wrapped).
inline constexpr double kPlanMaxStepLength = 0.25;
/// Rule 7: poses at most this far apart (per component) count as "unchanged" [m, rad].
inline constexpr double kPlanUnchangedPose = 1e-9;
/// Rule 7: a plan whose numbers are rounded to this stays valid [m, rad].
inline constexpr double kPlanRounding = 1e-6;

/// \brief The tolerances that scale with the object (rules 2, 3 and 5), from L = sqrt(object area):
/// eps_pen = min(2e-3, 0.02 L), eps_gap = min(1e-3, 0.01 L), eps_slip = eps_gap / 10 [m].
struct ObjectTolerances {
    double penetration{2e-3};  ///< eps_pen: deepest allowed penetration of object or finger disk [m]
    double gap{1e-3};          ///< eps_gap: a pair carries force only within this gap at both poses [m]
    double slip{1e-4};         ///< eps_slip: a pair moving farther along the surface is sliding [m]

    /// `area` [m^2] > 0.
    static ObjectTolerances forArea(double area) {
        const double L = std::sqrt(area);
        ObjectTolerances tolerances;
        tolerances.penetration = std::min(2e-3, 0.02 * L);
        tolerances.gap = std::min(1e-3, 0.01 * L);
        tolerances.slip = tolerances.gap / 10.0;
        return tolerances;
    }
};

}  // namespace cmgp
