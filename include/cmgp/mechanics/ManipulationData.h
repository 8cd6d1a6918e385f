#pragma once

/// \file
/// \brief The mutable half of a planning setup (Pinocchio's model / data split): the scratch that a
/// mode QP writes, one per thread, so the shared ManipulationModel needs no lock.

#include <utility>

#include "cmgp/mechanics/MechanicsModel.h"
#include "cmgp/mechanics/ModeQp.h"

namespace cmgp {

/// One thread's workspace: not thread-safe, cheap to make, never shared. It refers to nothing, so
/// it may outlive the model that made it.
class ManipulationData {
public:
    /// \brief Use the data only with the model (or integrator) of the problem `mechanics` is from.
    /// @throws cmgp::Exception as ModeQp's constructor
    explicit ManipulationData(MechanicsModel mechanics, ModeQpParameters modeQpParameters = {})
        : modeQp_(std::move(mechanics), modeQpParameters) {}

    /// \brief The mode QP with its solver workspace, sized on first use and reused after.
    ModeQp& modeQp() { return modeQp_; }

private:
    ModeQp modeQp_;
};

}  // namespace cmgp
