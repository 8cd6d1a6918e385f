#pragma once

/// \file
/// \brief A plan (`cmgp-plan/1`): the dense trajectory with the full contact state of every step.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/math/Pose2.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// How a step was reached from the previous one.
enum class PlanEvent {
    kStart,    ///< the first step
    kMove,     ///< the object moved with the fingers held on it
    kRelocate  ///< the object at rest while the fingers change
};

/// The plan format's name: "start", "move" or "relocate" (a static string).
const char* planEventName(PlanEvent event);

/// An object-environment contact of a step, world frame.
struct PlanContact {
    Vector2 point{Vector2::Zero()};   ///< [m]
    Vector2 normal{Vector2::UnitY()}; ///< unit, from the environment into the object
    ContactState mode{ContactState::kSeparate};  ///< mode of the motion from this step to the next
    std::optional<Vector2> force;     ///< [normal, tangential] [N] in the contact frame (t = (n_y, -n_x))
};

/// One step of the dense trajectory.
struct PlanStep {
    Pose2 pose;                                   ///< X_WO
    /// One entry per finger: its contact point p_OF, body frame [m]; nullopt = not touching.
    std::vector<std::optional<Vector2>> fingers;
    /// [normal, tangential] [N] per finger in its contact frame; an empty vector when the step has
    /// no finger forces, nullopt for a finger that is not touching.
    std::vector<std::optional<Vector2>> fingerForces;
    std::vector<PlanContact> envContacts;  ///< object-environment contacts at this pose, world frame
    PlanEvent event{PlanEvent::kMove};     ///< how this step was reached from the previous one
};

/// \brief What a plan costs a robot: relocations (each a regrasp, risking a drop), mode switches (each
/// a controller switch) and the path length.
struct PlanQuality {
    std::size_t relocations{0};   ///< steps whose event is "relocate"
    /// consecutive "move" steps whose environment contact modes differ: the labels of the
    /// contacts that are not separating, in order, compared as lists
    std::size_t modeSwitches{0};
    double length{0.0};           ///< sum over steps of |dx| + |dy| + |dtheta| [m, m, rad]
};

/// What the path simplifier did to a plan.
struct PlanSimplification {
    double timeSeconds{0.0};  ///< wall time of the simplification [s]
    PlanQuality before;       ///< the planner's own path
    PlanQuality after;        ///< the path written
};

/// What the planner reports about itself (the plan's `planner` object).
struct PlanPlannerInfo {
    std::string name;            ///< planner name, e.g. "ContactModeRRT"
    unsigned long seed{0};       ///< OMPL's random seed of the run
    double timeSeconds{0.0};     ///< planning wall time [s]
    unsigned long treeNodes{0};  ///< number of nodes in the planner's tree
    std::vector<std::pair<std::string, std::string>> parameters;  ///< sorted by name
    std::optional<PlanSimplification> simplification;  ///< when the path was simplified
};

/// One broken validity rule, as a plan file records it (`{"step": k, "rule": ..., "what": ...}`).
struct PlanVerdictViolation {
    std::size_t step{0};  ///< index into Plan::steps
    std::string rule;     ///< the checker's stable rule id, e.g. "quasistatic"
    std::string what;     ///< what is wrong, with the numbers
};

/// The writer's own verdict on a plan (the plan's `valid` and `violations` fields).
struct PlanVerdict {
    std::vector<PlanVerdictViolation> violations;  ///< every broken rule, ordered by step
    bool valid() const { return violations.empty(); }  ///< no violations
};

/// A whole `cmgp-plan/1` plan.
struct Plan {
    std::string problemName;      ///< the problem's `name`
    bool solved{false};           ///< the planner's claim that the last step is in the goal region
    PlanPlannerInfo planner;      ///< who made the plan
    std::vector<PlanStep> steps;  ///< the dense trajectory; steps.front() is the start
    /// The verdict of checkPlan() when the plan was checked (see planVerdict()); never read from a
    /// file: a reader leaves it empty, so only a check made by this program fills it.
    std::optional<PlanVerdict> verdict;
};

PlanQuality planQuality(const Plan& plan);  ///< relocations, mode switches and length of a plan's steps

}  // namespace cmgp
