#pragma once

/// \file
/// \brief The mutable half of a planning setup (Pinocchio's model / data split): the scratch that
/// solving a mode QP writes. A ManipulationModel never changes while planning and is shared by every
/// thread; each thread (each planner, extension engine, simplifier) owns a ManipulationData of its
/// own and passes it to the calls that solve QPs, so no lock is taken on the hot path.

#include <utility>

#include "cmgp/mechanics/MechanicsModel.h"
#include "cmgp/mechanics/ModeQp.h"

namespace cmgp {

/// One thread's workspace: not thread-safe, cheap to make, never shared. It refers to nothing, so
/// it may outlive the model that made it.
class ManipulationData {
public:
    /// @param[in] mechanics the constants of the problem whose QPs this data solves; use the data
    /// only with the model (or integrator) of the same problem
    /// @param[in] modeQpParameters regularisation, margins and depth gain of the mode QP
    /// @throws cmgp::Exception as ModeQp's constructor
    explicit ManipulationData(MechanicsModel mechanics, ModeQpParameters modeQpParameters = {})
        : modeQp_(std::move(mechanics), modeQpParameters) {}

    /// @return the mode QP with its solver workspace, resized on first use and reused after
    ModeQp& modeQp() { return modeQp_; }

private:
    ModeQp modeQp_;
};

}  // namespace cmgp
