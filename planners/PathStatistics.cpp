#include "cmgp/planners/PathStatistics.h"

#include <algorithm>

#include "cmgp/spaces/ContactModeControlSpace.h"

namespace cmgp {

PathStatistics pathStatistics(const ompl::control::PathControl& path) {
    using ControlType = ContactModeControlSpace::ControlType;
    using Kind = ContactModeControlSpace::Kind;
    PathStatistics statistics;
    statistics.nodes = path.getStateCount();
    const ControlType* previousMove = nullptr;
    for (std::size_t i = 0; i < path.getControlCount(); ++i) {
        const auto* control = path.getControl(i)->as<ControlType>();
        if (control->kind == Kind::kHold) continue;
        if (control->kind == Kind::kRelocate) {
            ++statistics.contactModes;
            previousMove = nullptr;
            continue;
        }
        const bool sameMode =
            previousMove != nullptr && previousMove->move.mode.size() == control->move.mode.size() &&
            std::equal(control->move.mode.begin(), control->move.mode.end(), previousMove->move.mode.begin(),
                       [](const FeatureMode& a, const FeatureMode& b) {
                           return a.feature == b.feature && a.state == b.state;
                       });
        if (!sameMode) ++statistics.contactModes;
        previousMove = control;
    }
    return statistics;
}

}  // namespace cmgp
