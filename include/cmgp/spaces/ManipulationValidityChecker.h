#pragma once

/// \file
/// \brief Geometric validity of a manipulation state.

#include <ompl/base/StateValidityChecker.h>

#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief Geometric validity: the object penetrates by at most the detector's tolerance, every finger
/// disk is clear and in its workspace. Thread-safe.
class ManipulationValidityChecker : public ompl::base::StateValidityChecker {
public:
    /// \brief The checker for the space of `si`.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit ManipulationValidityChecker(const ompl::base::SpaceInformationPtr& si);
    /// \brief ManipulationModel::poseValid() and fingerPlacementValid() of every finger on the object.
    bool isValid(const ompl::base::State* state) const override;

private:
    const ManipulationStateSpace* space_;
};

}  // namespace cmgp
