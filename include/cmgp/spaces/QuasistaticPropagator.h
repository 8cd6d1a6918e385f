#pragma once

/// \file
/// \brief The StatePropagator of the manipulation problem: one FORWARD-INTEGRATE step per call.

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include "cmgp/spaces/ContactModeControlSpace.h"

namespace cmgp {

/// \brief Propagates a control by one step (durations count steps): a move is one
/// ForwardIntegrator::step(), a relocation sets the fingers. Thread-safe (ManipulationModel::threadData())
/// and deterministic, with theta returned in [-pi, pi) as the state stores it, so OMPL's
/// re-propagation check of a PathControl reproduces the planner's edges bit for bit.
class QuasistaticPropagator : public ompl::control::StatePropagator {
public:
    /// \brief For a ManipulationStateSpace and a ContactModeControlSpace.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit QuasistaticPropagator(const ompl::control::SpaceInformationPtr& si);

    /// \brief One step of `control` from `state` (`duration` ignored; `result` may be `state`); a move
    /// that cannot go on holds the state, a deterministic fixed point.
    /// @throws cmgp::Exception as ForwardIntegrator::step()
    void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                   ompl::base::State* result) const override;
    /// \brief False: quasi-static motion is not propagated backward.
    bool canPropagateBackward() const override { return false; }

private:
    const ManipulationStateSpace* space_;
};

}  // namespace cmgp
