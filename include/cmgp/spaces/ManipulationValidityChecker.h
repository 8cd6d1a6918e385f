#pragma once

/// \file
/// \brief Geometric validity of a manipulation state.

#include <ompl/base/StateValidityChecker.h>

#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief A state is valid when the object penetrates the environment by at most the contact
/// detector's tolerance and every finger on the object is clear of the environment (its disk) and
/// inside its workspace. Thread-safe.
class ManipulationValidityChecker : public ompl::base::StateValidityChecker {
public:
    /// \brief The checker for the space of `si`.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit ManipulationValidityChecker(const ompl::base::SpaceInformationPtr& si);
    /// \brief ManipulationModel::poseValid() of the pose and fingerPlacementValid() of every
    /// on-object finger.
    bool isValid(const ompl::base::State* state) const override;

private:
    const ManipulationStateSpace* space_;
};

}  // namespace cmgp
