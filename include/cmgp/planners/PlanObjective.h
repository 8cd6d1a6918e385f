#pragma once

/// \file
/// \brief What a plan costs a robot: path length, finger relocations and contact-mode switches, as
/// a weighted sum that users choose, and the same cost as an OMPL optimization objective.

#include <ompl/base/OptimizationObjective.h>

#include <string>
#include <vector>

#include "cmgp/domain/Plan.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief The weights of the plan cost
/// c = w_length length / l + w_relocations relocations + w_switches mode switches,
/// with l the object's characteristic length (so the cost does not change when a problem is scaled)
/// and the terms of PlanQuality.
struct PlanObjective {
    double lengthWeight{1.0};      ///< per object length l of path (|dx| + |dy| + |dtheta|)
    double relocationWeight{1.0};  ///< per finger relocation
    double modeSwitchWeight{1.0};  ///< per switch of the environment contact mode

    /// \brief "length", "relocations", "mode-switches" (one weight 1, the others 0) or "weighted"
    /// (all 1, the default).
    /// @throws cmgp::Exception naming the accepted names for any other name
    static PlanObjective named(const std::string& name);
    /// "weighted", "length", "relocations", "mode-switches".
    static const std::vector<std::string>& names();

    /// c (dimensionless) of a plan of `quality`, with l = `characteristicLength` [m] > 0.
    double cost(const PlanQuality& quality, double characteristicLength) const;
};

/// \brief The plan cost's length and relocation terms as an ompl::base::OptimizationObjective over
/// a ManipulationStateSpace, for code that compares states or geometric paths: a motion between two
/// states costs w_length (|dx| + |dy| + |dtheta|) / l, plus w_relocations when the fingers differ.
/// Mode switches belong to controls, which OMPL 1.5's objectives do not see: PlanObjective::cost()
/// of the built plan is the full cost (what the path simplifier and the anytime loop minimise).
class ContactPlanObjective : public ompl::base::OptimizationObjective {
public:
    /// @throws cmgp::Exception if the state space of `si` is not a ManipulationStateSpace
    ContactPlanObjective(const ompl::base::SpaceInformationPtr& si, PlanObjective objective);

    /// The identity cost: states cost nothing by themselves.
    ompl::base::Cost stateCost(const ompl::base::State* s) const override;
    /// w_length (|dx| + |dy| + |dtheta|) / l + w_relocations [fingers differ].
    ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;

    /// As given at construction.
    const PlanObjective& objective() const { return objective_; }

private:
    const ManipulationStateSpace* space_;
    PlanObjective objective_;
};

}  // namespace cmgp
