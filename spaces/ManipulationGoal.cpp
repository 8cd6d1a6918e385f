#include "cmgp/spaces/ManipulationGoal.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <limits>

namespace cmgp {

ManipulationGoal::ManipulationGoal(const ompl::base::SpaceInformationPtr& si, cmgp::GoalRegion region)
    : ompl::base::GoalSampleableRegion(si),
      region_(std::move(region)),
      sampler_(si->allocStateSampler()),
      closest_(std::numeric_limits<double>::infinity()) {
    setThreshold(1.0);
}

double ManipulationGoal::distanceGoal(const ompl::base::State* state) const {
    const double distance = std::sqrt(region_.normalizedDistance(ManipulationStateSpace::pose(state)));
    double closest = closest_.load(std::memory_order_relaxed);
    while (distance < closest && !closest_.compare_exchange_weak(closest, distance, std::memory_order_relaxed)) {
    }
    return distance;
}

void ManipulationGoal::resetClosestDistance() {
    closest_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
}

void ManipulationGoal::sampleGoal(ompl::base::State* state) const {
    sampler_->sampleUniform(state);
    ManipulationStateSpace::setPose(state, region_.pose);
}

unsigned int ManipulationGoal::maxSampleCount() const { return std::numeric_limits<unsigned int>::max(); }

}  // namespace cmgp
