#pragma once

/// \file
/// \brief The StatePropagator of the manipulation problem: one FORWARD-INTEGRATE step per call.

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include "cmgp/spaces/ContactModeControlSpace.h"

namespace cmgp {

/// \brief Propagates a ContactModeControlSpace control by one step (the propagation step size is 1
/// and durations count steps): a move is one ForwardIntegrator::step() with the fingers held, a
/// relocation sets the fingers, a hold does nothing. Deterministic and thread-safe: a step depends
/// only on the state and the control, solves in ManipulationModel::threadData(), and returns theta
/// in [-pi, pi), which the state stores unchanged, so OMPL's re-propagation check of a PathControl
/// reproduces the planner's edges bit for bit.
class QuasistaticPropagator : public ompl::control::StatePropagator {
public:
    /// \brief The propagator for the spaces of `si` (a ManipulationStateSpace and a
    /// ContactModeControlSpace).
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit QuasistaticPropagator(const ompl::control::SpaceInformationPtr& si);

    /// \brief Applies one step of `control` to `state` (`duration` is ignored; `result` may be
    /// `state`). A move that cannot go on holds the state, a deterministic fixed point.
    /// @throws cmgp::Exception as ForwardIntegrator::step()
    void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                   ompl::base::State* result) const override;
    /// \brief False: quasi-static motion is not propagated backward.
    bool canPropagateBackward() const override { return false; }

private:
    const ManipulationStateSpace* space_;
};

}  // namespace cmgp
