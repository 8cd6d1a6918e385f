#pragma once

/**
 * \file
 * \brief The StatePropagator of the manipulation problem: one FORWARD-INTEGRATE step per call.
 */

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include "cmgp/spaces/ContactModeControlSpace.h"

namespace cmgp {

/**
 * \brief Propagates a ContactModeControlSpace control by one step (the propagation step size is 1
 * and durations count steps): a move is one ForwardIntegrator::step() with the fingers held (it
 * holds the state, a deterministic fixed point, when the contact set changes under it, the QP has
 * no motion or a finger would collide); a relocation sets the fingers; a hold does nothing.
 * Deterministic and thread-safe (each thread solves in its own ManipulationData,
 * ManipulationModel::threadData(); a step depends on nothing but the state and the control). A step returns theta in [-pi, pi), which the state stores unchanged,
 * so every step of a replay starts from the very pose ForwardIntegrator::integrate() stepped from,
 * and OMPL's re-propagation check of a PathControl reproduces the planner's edges bit for bit.
 */
class QuasistaticPropagator : public ompl::control::StatePropagator {
public:
    /// \brief The propagator for the spaces of `si`.
    /// @param[in] si control space information whose state space is a ManipulationStateSpace and
    /// whose control space is a ContactModeControlSpace
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit QuasistaticPropagator(const ompl::control::SpaceInformationPtr& si);

    /**
     * \brief Applies one step of the control to a state.
     * @param[in] state the start state
     * @param[in] control a ContactModeControlSpace control
     * @param[in] duration ignored: every call is one step
     * @param[out] result the state after the step (may be `state`)
     * @throws cmgp::Exception as ForwardIntegrator::step()
     */
    void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                   ompl::base::State* result) const override;
    /// \brief Quasi-static motion is not propagated backward.
    /// @return false
    bool canPropagateBackward() const override { return false; }

private:
    const ManipulationStateSpace* space_;
};

}  // namespace cmgp
