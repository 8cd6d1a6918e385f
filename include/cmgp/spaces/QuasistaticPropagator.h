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
 * Deterministic and thread-safe (each call leases its own integrator), so OMPL's re-propagation
 * check of a PathControl reproduces the planner's edges exactly.
 */
class QuasistaticPropagator : public ompl::control::StatePropagator {
public:
    explicit QuasistaticPropagator(const ompl::control::SpaceInformationPtr& si);

    void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                   ompl::base::State* result) const override;
    bool canPropagateBackward() const override { return false; }

private:
    const ManipulationStateSpace* space_;
};

}  // namespace cmgp
