#include "cmgp/spaces/QuasistaticPropagator.h"

namespace cmgp {

QuasistaticPropagator::QuasistaticPropagator(const ompl::control::SpaceInformationPtr& si)
    : ompl::control::StatePropagator(si),
      space_(ManipulationStateSpace::of(*si, "QuasistaticPropagator")) {}

void QuasistaticPropagator::propagate(const ompl::base::State* state, const ompl::control::Control* control,
                                      double /*duration*/, ompl::base::State* result) const {
    using Kind = ContactModeControlSpace::Kind;
    const auto* c = control->as<ContactModeControlSpace::ControlType>();
    if (result != state) space_->copyState(result, state);
    switch (c->kind) {
        case Kind::kHold:
            return;
        case Kind::kRelocate:
            ManipulationStateSpace::setFingers(result, c->fingers);
            return;
        case Kind::kMove: {
            const FingerContacts fingers = space_->fingerContacts(result);
            // OMPL shares one propagator between all planners of a SpaceInformation (ParallelPlan)
            // and calls it const: each thread steps in its own data.
            const ManipulationModel& model = space_->model();
            const StepResult step =
                model.integrator().step(model.threadData(), ManipulationStateSpace::pose(result), fingers, c->move);
            if (step.moved) ManipulationStateSpace::setPose(result, step.next);
            return;
        }
    }
}

}  // namespace cmgp
