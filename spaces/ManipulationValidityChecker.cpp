#include "cmgp/spaces/ManipulationValidityChecker.h"

#include <ompl/base/SpaceInformation.h>

namespace cmgp {

ManipulationValidityChecker::ManipulationValidityChecker(const ompl::base::SpaceInformationPtr& si)
    : ompl::base::StateValidityChecker(si),
      space_(ManipulationStateSpace::of(*si, "ManipulationValidityChecker")) {}

bool ManipulationValidityChecker::isValid(const ompl::base::State* state) const {
    const ManipulationModel& model = space_->model();
    const Pose2 X_WO = ManipulationStateSpace::pose(state);
    if (!model.poseValid(X_WO)) return false;
    for (unsigned int i = 0; i < space_->fingerCount(); ++i) {
        const std::optional<double> s = ManipulationStateSpace::fingerCoordinate(state, i);
        if (s && !model.fingerPlacementValid(i, *s, X_WO)) return false;
    }
    return true;
}

}  // namespace cmgp
