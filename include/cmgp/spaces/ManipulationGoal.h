#pragma once

/**
 * \file
 * \brief The problem's goal region as an OMPL goal.
 */

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "cmgp/domain/Problem.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/**
 * \brief The ellipsoid of GoalRegion in (x, y, theta): distanceGoal() = sqrt(sum (d_i / r_i)^2), so
 * the threshold is 1. Sampling yields the goal pose with fingers drawn by the state sampler.
 */
class ManipulationGoal : public ompl::base::GoalSampleableRegion {
public:
    /// \brief The goal of `region` in the space of `si`; the threshold is set to 1.
    /// @param[in] si space information whose state space is a ManipulationStateSpace
    /// @param[in] region the goal ellipsoid (world frame)
    ManipulationGoal(const ompl::base::SpaceInformationPtr& si, cmgp::GoalRegion region);

    /// \brief The goal ellipsoid.
    /// @return the region given at construction
    const cmgp::GoalRegion& region() const { return region_; }
    /// \brief The ellipsoidal distance of the state's object pose (fingers ignored).
    /// @param[in] state a ManipulationStateSpace state
    /// @return sqrt(GoalRegion::normalizedDistance()), dimensionless; <= 1 inside
    double distanceGoal(const ompl::base::State* state) const override;
    /// \brief A goal state: fingers drawn by the space's default sampler, pose the goal pose.
    /// @param[out] state a ManipulationStateSpace state
    void sampleGoal(ompl::base::State* state) const override;
    /// \brief Unlimited samples.
    /// @return the largest unsigned int
    unsigned int maxSampleCount() const override;

private:
    cmgp::GoalRegion region_;
    ompl::base::StateSamplerPtr sampler_;
};

}  // namespace cmgp
