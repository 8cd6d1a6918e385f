#pragma once

/**
 * \file
 * \brief A plan (`cmgp-plan/1`): the dense trajectory with the full contact state of every step.
 */

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/math/Pose2.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// How a step was reached from the previous one.
enum class PlanEvent { kStart, kMove, kRelocate };

/// "start", "move" or "relocate".
const char* planEventName(PlanEvent event);

/// An object-environment contact of a step, world frame.
struct PlanContact {
    Vector2 point{Vector2::Zero()};   ///< [m]
    Vector2 normal{Vector2::UnitY()}; ///< unit, from the environment into the object
    ContactState mode{ContactState::kSeparate};  ///< mode of the motion from this step to the next
    std::optional<Vector2> force;     ///< [normal, tangential] [N] in the contact frame (t = (n_y, -n_x))
};

/// One step of the trajectory.
struct PlanStep {
    Pose2 pose;                                   ///< X_WO
    std::vector<std::optional<Vector2>> fingers;  ///< body-frame contact points; empty = not touching
    std::vector<std::optional<Vector2>> fingerForces;  ///< [normal, tangential] [N]; empty when absent
    std::vector<PlanContact> envContacts;
    PlanEvent event{PlanEvent::kMove};
};

/// What the planner reports about itself.
struct PlanPlannerInfo {
    std::string name;
    unsigned long seed{0};
    double timeSeconds{0.0};
    unsigned long treeNodes{0};
    std::vector<std::pair<std::string, std::string>> parameters;  ///< sorted by name
};

/// A whole plan.
struct Plan {
    std::string problemName;
    bool solved{false};
    PlanPlannerInfo planner;
    std::vector<PlanStep> steps;
};

}  // namespace cmgp
