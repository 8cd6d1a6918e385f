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

/// \brief The weights of c = w_length length / l + w_relocations relocations + w_switches switches
/// (PlanQuality), l the characteristic length, so that scaling a problem leaves the cost unchanged.
struct PlanObjective {
    double lengthWeight{1.0};      ///< per object length l of path (|dx| + |dy| + |dtheta|)
    double relocationWeight{1.0};  ///< per finger relocation
    double modeSwitchWeight{1.0};  ///< per switch of the environment contact mode

    /// \brief "length", "relocations", "mode-switches" (that weight 1, the others 0) or "weighted" (all 1).
    /// @throws cmgp::Exception naming the accepted names for any other name
    static PlanObjective named(const std::string& name);
    static const std::vector<std::string>& names();  ///< "weighted", "length", "relocations", "mode-switches"

    /// c (dimensionless) of a plan of `quality`, with l = `characteristicLength` [m] > 0.
    double cost(const PlanQuality& quality, double characteristicLength) const;
};

/// \brief The length and relocation terms as an OMPL objective; mode switches belong to controls,
/// which OMPL 1.5's objectives do not see, so the full cost is PlanObjective::cost() of the plan.
class ContactPlanObjective : public ompl::base::OptimizationObjective {
public:
    /// @throws cmgp::Exception if the state space of `si` is not a ManipulationStateSpace
    ContactPlanObjective(const ompl::base::SpaceInformationPtr& si, PlanObjective objective);

    /// The identity cost: states cost nothing by themselves.
    ompl::base::Cost stateCost(const ompl::base::State* s) const override;
    /// w_length (|dx| + |dy| + |dtheta|) / l + w_relocations [fingers differ].
    ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;

    const PlanObjective& objective() const { return objective_; }  ///< as given at construction

private:
    const ManipulationStateSpace* space_;
    PlanObjective objective_;
};

}  // namespace cmgp
