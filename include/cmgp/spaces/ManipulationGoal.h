#pragma once

/// \file
/// \brief The problem's goal region as an OMPL goal.

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <atomic>

#include "cmgp/domain/Problem.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief The ellipsoid of GoalRegion in (x, y, theta): distanceGoal() = sqrt(sum (d_i / r_i)^2), so
/// the threshold is 1. Sampling yields the goal pose with fingers drawn by the state sampler.
class ManipulationGoal : public ompl::base::GoalSampleableRegion {
public:
    /// \brief The goal `region` (world frame) in the space of `si`, a ManipulationStateSpace.
    ManipulationGoal(const ompl::base::SpaceInformationPtr& si, cmgp::GoalRegion region);

    const cmgp::GoalRegion& region() const { return region_; }  ///< the region given at construction
    /// \brief sqrt(GoalRegion::normalizedDistance()) of the state's object pose, fingers ignored
    /// (dimensionless, <= 1 inside); also lowers closestDistance().
    double distanceGoal(const ompl::base::State* state) const override;
    /// \brief The smallest distanceGoal() since construction or resetClosestDistance() (+infinity before):
    /// how close planning came, since every planner tests its new states. Safe to read while they run.
    double closestDistance() const { return closest_.load(std::memory_order_relaxed); }
    void resetClosestDistance();  ///< forgets the distances so far (before another solve, for instance)
    /// \brief The goal pose with fingers drawn by the space's default sampler.
    void sampleGoal(ompl::base::State* state) const override;
    unsigned int maxSampleCount() const override;  ///< unlimited: the largest unsigned int

private:
    cmgp::GoalRegion region_;
    ompl::base::StateSamplerPtr sampler_;
    mutable std::atomic<double> closest_;  ///< closestDistance(), lowered by the const distanceGoal()
};

}  // namespace cmgp
