#include "cmgp/spaces/ManipulationGoal.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <limits>

namespace cmgp {

ManipulationGoal::ManipulationGoal(const ompl::base::SpaceInformationPtr& si, cmgp::GoalRegion region)
    : ompl::base::GoalSampleableRegion(si), region_(std::move(region)), sampler_(si->allocStateSampler()) {
    setThreshold(1.0);
}

double ManipulationGoal::distanceGoal(const ompl::base::State* state) const {
    return std::sqrt(region_.normalizedDistance(ManipulationStateSpace::pose(state)));
}

void ManipulationGoal::sampleGoal(ompl::base::State* state) const {
    sampler_->sampleUniform(state);
    ManipulationStateSpace::setPose(state, region_.pose);
}

unsigned int ManipulationGoal::maxSampleCount() const { return std::numeric_limits<unsigned int>::max(); }

}  // namespace cmgp
