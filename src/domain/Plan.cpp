#include "cmgp/domain/Plan.h"

#include <cmath>

namespace cmgp {

const char* planEventName(PlanEvent event) {
    switch (event) {
        case PlanEvent::kStart:
            return "start";
        case PlanEvent::kMove:
            return "move";
        case PlanEvent::kRelocate:
            return "relocate";
    }
    return "?";
}

namespace {

// The labels of the contacts that are not separating, in contact order.
std::vector<ContactState> touchingModes(const PlanStep& step) {
    std::vector<ContactState> modes;
    for (const PlanContact& contact : step.envContacts) {
        if (contact.mode != ContactState::kSeparate) modes.push_back(contact.mode);
    }
    return modes;
}

}  // namespace

PlanQuality planQuality(const Plan& plan) {
    PlanQuality quality;
    for (std::size_t k = 1; k < plan.steps.size(); ++k) {
        const PlanStep& previous = plan.steps[k - 1];
        const PlanStep& step = plan.steps[k];
        quality.length += std::abs(step.pose.x() - previous.pose.x()) + std::abs(step.pose.y() - previous.pose.y()) +
                          std::abs(step.pose.theta - previous.pose.theta);
        if (step.event == PlanEvent::kRelocate) ++quality.relocations;
        if (step.event == PlanEvent::kMove && previous.event == PlanEvent::kMove &&
            touchingModes(step) != touchingModes(previous)) {
            ++quality.modeSwitches;
        }
    }
    return quality;
}

}  // namespace cmgp
