#include "cmgp/spaces/QuasistaticPropagator.h"

#include "cmgp/common/Exception.h"

namespace cmgp {

QuasistaticPropagator::QuasistaticPropagator(const ompl::control::SpaceInformationPtr& si)
    : ompl::control::StatePropagator(si),
      space_(dynamic_cast<const ManipulationStateSpace*>(si->getStateSpace().get())) {
    CMGP_THROW_UNLESS(space_ != nullptr, "QuasistaticPropagator: the state space must be a ManipulationStateSpace");
}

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
            const std::vector<Contact> fingers = space_->fingerContacts(result);
            const StepResult step =
                space_->model().leaseIntegrator()->step(ManipulationStateSpace::pose(result), fingers, c->move);
            if (step.moved) ManipulationStateSpace::setPose(result, step.next);
            return;
        }
    }
}

}  // namespace cmgp
