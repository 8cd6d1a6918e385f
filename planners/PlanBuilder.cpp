#include "cmgp/planners/PlanBuilder.h"

#include <ompl/control/PlannerData.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <map>
#include <optional>

#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/spaces/ContactModeControlSpace.h"

namespace cmgp {

namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

// What the motion from a step to the next looks like: contacts at the step, their modes, forces.
struct Outgoing {
    std::vector<Contact> contacts_W;
    ContactMode mode;
    FingerForces fingerForces;               // one per finger, empty while it is off the object
    std::vector<Vector2> environmentForces;  // one per contact
};

// A step being assembled: internal pose (as integrated), finger coordinates, event, outgoing motion.
struct Draft {
    Pose2 pose;
    FingerCoordinates fingers;
    PlanEvent event{PlanEvent::kMove};
    std::optional<Outgoing> outgoing;
};

// The object at rest at a pose held by `fingers` (plan rules 4 and 5), or its contacts with zero
// forces when nothing holds it there.
Outgoing staticOutgoing(const ManipulationModel& model, ManipulationData& data, const Pose2& pose,
                        const FingerCoordinates& fingers) {
    const FingerContacts fingers_O = model.fingerContacts(fingers);
    const ForwardIntegrator& integrator = model.integrator();
    // unsupportedState() only when nothing holds the object: it detects the contacts again.
    std::optional<IntegrationState> held = integrator.restState(data, pose, fingers_O);
    const IntegrationState rest = held ? std::move(*held) : integrator.unsupportedState(pose, fingers_O);
    return Outgoing{rest.contacts_W, rest.mode, rest.fingerForces, rest.environmentForces};
}

PlanStep toPlanStep(const ManipulationModel& model, const Draft& draft, const Pose2& outputPose) {
    PlanStep step;
    step.pose = outputPose;
    step.event = draft.event;
    const Outgoing& out = *draft.outgoing;
    // Forces are optional in a plan: written when the motion came with a complete set, one per
    // finger on the object (and none for a finger off it) and one per contact.
    bool fingerForcesMatch = out.fingerForces.size() == draft.fingers.size();
    std::size_t fingersOn = 0;
    for (std::size_t i = 0; i < draft.fingers.size(); ++i) {
        if (draft.fingers[i]) ++fingersOn;
        if (fingerForcesMatch && out.fingerForces[i].has_value() != draft.fingers[i].has_value()) {
            fingerForcesMatch = false;
        }
    }
    const bool withForces = fingerForcesMatch && out.environmentForces.size() == out.contacts_W.size() &&
                            fingersOn + out.contacts_W.size() > 0;
    for (const std::optional<double>& s : draft.fingers) {
        step.fingers.push_back(s ? std::optional<Vector2>(model.problem().objectOutline.at(*s).point) : std::nullopt);
    }
    if (withForces) step.fingerForces = out.fingerForces;
    for (std::size_t i = 0; i < out.contacts_W.size(); ++i) {
        PlanContact contact;
        contact.point = out.contacts_W[i].point;
        contact.normal = out.contacts_W[i].normal;
        contact.mode = out.mode[i];
        if (withForces) contact.force = out.environmentForces.at(i);
        step.envContacts.push_back(contact);
    }
    return step;
}

}  // namespace

Plan buildPlan(const ManipulationStateSpace& space, const ompl::control::PathControl* path, PlanPlannerInfo info,
               const std::function<const IntegrationResult*(std::size_t control)>& integrated) {
    const ManipulationModel& model = space.model();
    const Problem& problem = model.problem();
    std::vector<Draft> drafts;
    ManipulationData data = model.createData();

    if (path == nullptr || path->getStateCount() == 0) {
        Draft start;
        start.pose = problem.start;
        start.event = PlanEvent::kStart;
        start.fingers = model.initialFingers();
        drafts.push_back(start);
    } else {
        Draft start;
        start.pose = ManipulationStateSpace::pose(path->getState(0));
        start.fingers = space.fingers(path->getState(0));
        start.event = PlanEvent::kStart;
        drafts.push_back(start);
        for (std::size_t i = 0; i < path->getControlCount(); ++i) {
            const auto* control = path->getControl(i)->as<ControlType>();
            const ompl::base::State* from = path->getState(i);
            if (control->kind == Kind::kRelocate) {
                Draft relocated;
                relocated.pose = drafts.back().pose;
                relocated.fingers = control->fingers;
                relocated.event = PlanEvent::kRelocate;
                drafts.push_back(relocated);
                continue;
            }
            if (control->kind != Kind::kMove) continue;
            const auto steps = static_cast<std::size_t>(path->getControlDuration(i) + 0.5);
            const FingerCoordinates fingers = space.fingers(from);
            const IntegrationResult* known = integrated ? integrated(i) : nullptr;
            IntegrationResult replayed;
            if (known == nullptr) {
                replayed = model.integrator().replay(data, ManipulationStateSpace::pose(from),
                                                     model.fingerContacts(fingers), control->move, steps);
            }
            const IntegrationResult& result = known != nullptr ? *known : replayed;
            for (std::size_t k = 0; k < result.path.size(); ++k) {
                const IntegrationState& state = result.path[k];
                Outgoing outgoing{state.contacts_W, state.mode, state.fingerForces, state.environmentForces};
                if (k == 0) {
                    drafts.back().outgoing = outgoing;  // the edge's first state is the previous step
                    continue;
                }
                Draft moved;
                moved.pose = state.pose;
                moved.fingers = fingers;
                moved.event = PlanEvent::kMove;
                if (k + 1 < result.path.size()) moved.outgoing = outgoing;
                drafts.push_back(moved);
            }
        }
    }

    // Steps followed by a relocation (or by nothing) are at rest, held by the fingers they keep.
    for (std::size_t k = 0; k < drafts.size(); ++k) {
        if (drafts[k].outgoing) continue;
        FingerCoordinates kept = drafts[k].fingers;
        if (k + 1 < drafts.size()) {
            for (std::size_t i = 0; i < kept.size(); ++i) {
                if (drafts[k + 1].fingers[i] != kept[i]) kept[i].reset();
            }
        }
        Outgoing outgoing = staticOutgoing(model, data, drafts[k].pose, kept);
        if (std::any_of(kept.begin(), kept.end(), [](const std::optional<double>& s) { return s.has_value(); })) {
            // Report the forces on the step's own fingers: the ones being moved carry none.
            FingerForces forces(kept.size());
            for (std::size_t i = 0; i < kept.size(); ++i) {
                if (drafts[k].fingers[i]) forces[i] = kept[i] ? *outgoing.fingerForces[i] : Vector2::Zero();
            }
            outgoing.fingerForces = std::move(forces);
        }
        drafts[k].outgoing = outgoing;
    }

    Plan plan;
    plan.problemName = problem.name;
    plan.planner = std::move(info);
    Pose2 output = problem.start;
    for (std::size_t k = 0; k < drafts.size(); ++k) {
        if (k > 0) {
            const Pose2& previous = drafts[k - 1].pose;
            output = Pose2(drafts[k].pose.translation,
                           output.theta + wrapAngle(drafts[k].pose.theta - previous.theta));
        }
        plan.steps.push_back(toPlanStep(model, drafts[k], output));
    }
    plan.solved = problem.goal.contains(plan.steps.back().pose);
    return plan;
}

PlanningTree planningTree(const ompl::base::PlannerData& data) {
    PlanningTree tree;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        tree.nodes.push_back(ManipulationStateSpace::pose(data.getVertex(i).getState()));
    }
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        std::vector<unsigned int> children;
        data.getEdges(i, children);
        for (unsigned int child : children) tree.edges.emplace_back(i, child);
    }
    return tree;
}

PlanPlannerInfo plannerInfo(const ManipulationSetup& setup, const ompl::base::Planner& planner, double timeSeconds) {
    PlanPlannerInfo info;
    info.name = planner.getName();
    info.seed = ompl::RNG::getSeed();
    info.timeSeconds = timeSeconds;
    if (const auto* modePlanner = dynamic_cast<const ContactModeRRT*>(&planner)) {
        info.treeNodes = modePlanner->treeNodes();
    } else {
        ompl::control::PlannerData data(setup.getSpaceInformation());
        planner.getPlannerData(data);
        info.treeNodes = data.numVertices();
    }
    std::map<std::string, std::string> values;
    planner.params().getParams(values);
    const std::vector<std::string>& physics = ManipulationSetup::physicsParameterNames();
    for (const auto& [name, value] : setup.parameterValues()) {
        if (std::find(physics.begin(), physics.end(), name) != physics.end()) values[name] = value;
    }
    info.parameters.assign(values.begin(), values.end());
    return info;
}

Plan buildPlan(const ManipulationSetup& setup) {
    const ompl::base::Planner& planner = *setup.getPlanner();
    return buildPlan(*setup.manipulationSpace(), setup.haveSolutionPath() ? &setup.getSolutionPath() : nullptr,
                     plannerInfo(setup, planner, setup.getLastPlanComputationTime()));
}

}  // namespace cmgp
