#include "cmgp/planners/ModeGuidedControlSampler.h"

#include <limits>
#include <vector>

#include "cmgp/geometry/Contact.h"

namespace cmgp {

namespace {
using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;
}  // namespace

ModeGuidedControlSampler::ModeGuidedControlSampler(const ompl::control::SpaceInformation* si,
                                                   unsigned int relocationAttempts)
    : ompl::control::DirectedControlSampler(si),
      siC_(si),
      space_(ManipulationStateSpace::of(*si, "ModeGuidedControlSampler")),
      relocationAttempts_(relocationAttempts) {
    extension_ = std::make_unique<ModeGuidedExtension>(si);
    relocated_ = si->allocState();
}

ModeGuidedControlSampler::~ModeGuidedControlSampler() { siC_->freeState(relocated_); }

unsigned int ModeGuidedControlSampler::sampleTo(ompl::control::Control* control, const ompl::base::State* source,
                                                ompl::base::State* dest) {
    unsigned int steps = bestMove(control, source, dest);
    if (steps == 0 && relocate(control, source)) steps = 1;
    if (steps == 0) {
        siC_->nullControl(control);
        siC_->copyState(dest, source);
        return 0;
    }
    // The reached state exactly as the propagator replays the control.
    siC_->propagate(source, control, steps, dest);
    if (!siC_->isValid(dest)) {
        siC_->copyState(dest, source);
        return 0;
    }
    return steps;
}

unsigned int ModeGuidedControlSampler::sampleTo(ompl::control::Control* control,
                                                const ompl::control::Control* /*previous*/,
                                                const ompl::base::State* source, ompl::base::State* dest) {
    return sampleTo(control, source, dest);
}

unsigned int ModeGuidedControlSampler::bestMove(ompl::control::Control* control, const ompl::base::State* source,
                                                const ompl::base::State* dest) {
    // Nothing moves the object without a finger on it.
    if (placedContacts(space_->fingerContacts(source)).empty()) return 0;
    const ManipulationModel& model = space_->model();
    const Pose2 start = ManipulationStateSpace::pose(source);
    const Pose2 target = ManipulationStateSpace::pose(dest);
    const std::vector<EnumeratedMode> modes = model.modes(model.contacts(start), start);
    ompl::base::State* reached = siC_->allocState();
    auto* best = control->as<ControlType>();
    unsigned int bestSteps = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const EnumeratedMode& mode : modes) {
        const MoveCommand command = model.integrator().moveCommand(start, mode.mode, target);
        IntegrationResult result = extension_->integrate(start, command, source, siC_->getMaxControlDuration(), {});
        if (result.steps() == 0) continue;
        siC_->copyState(reached, source);
        ManipulationStateSpace::setPose(reached, result.path.back().pose);
        const double distance = siC_->distance(reached, dest);
        if (distance < bestDistance) {
            bestDistance = distance;
            bestSteps = static_cast<unsigned int>(result.steps());
            best->kind = Kind::kMove;
            best->move = command;
            best->fingers.clear();
        }
    }
    siC_->freeState(reached);
    return bestSteps;
}

bool ModeGuidedControlSampler::relocate(ompl::control::Control* control, const ompl::base::State* source) {
    const ManipulationModel& model = space_->model();
    const unsigned int n = space_->fingerCount();
    const int allSubsets = (1 << n) - 1;
    const Pose2 pose = ManipulationStateSpace::pose(source);
    const std::vector<Contact> environment_O = toObjectFrame(model.contacts(pose), pose);
    for (unsigned int attempt = 0; attempt < relocationAttempts_; ++attempt) {
        siC_->copyState(relocated_, source);
        if (!extension_->relocateFingers(pose, environment_O, rng_.uniformInt(1, allSubsets), relocated_, rng_)) {
            continue;
        }
        auto* c = control->as<ControlType>();
        c->kind = Kind::kRelocate;
        c->move = MoveCommand{};
        c->fingers = space_->fingers(relocated_);
        return true;
    }
    return false;
}

ModeGuidedRRT::ModeGuidedRRT(const ompl::control::SpaceInformationPtr& si) : ompl::control::RRT(si) {
    setName("ModeGuidedRRT");
}

ompl::base::PlannerStatus ModeGuidedRRT::solve(const ompl::base::PlannerTerminationCondition& ptc) {
    if (!controlSampler_) controlSampler_ = std::make_shared<ModeGuidedControlSampler>(siC_);
    return ompl::control::RRT::solve(ptc);
}

}  // namespace cmgp
