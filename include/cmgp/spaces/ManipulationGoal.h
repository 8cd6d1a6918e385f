#pragma once

/**
 * \file
 * \brief The problem's goal region as an OMPL goal.
 */

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "cmgp/io/Problem.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/**
 * \brief The ellipsoid of GoalRegion in (x, y, theta): distanceGoal() = sqrt(sum (d_i / r_i)^2), so
 * the threshold is 1. Sampling yields the goal pose with fingers drawn by the state sampler.
 */
class ManipulationGoal : public ompl::base::GoalSampleableRegion {
public:
    ManipulationGoal(const ompl::base::SpaceInformationPtr& si, cmgp::GoalRegion region);

    const cmgp::GoalRegion& region() const { return region_; }
    double distanceGoal(const ompl::base::State* state) const override;
    void sampleGoal(ompl::base::State* state) const override;
    unsigned int maxSampleCount() const override;

private:
    cmgp::GoalRegion region_;
    ompl::base::StateSamplerPtr sampler_;
};

}  // namespace cmgp
