#include "cmgp/planners/PlanObjective.h"

#include <cmath>

#include "cmgp/common/Exception.h"

namespace cmgp {

const std::vector<std::string>& PlanObjective::names() {
    static const std::vector<std::string> names = {"weighted", "length", "relocations", "mode-switches"};
    return names;
}

PlanObjective PlanObjective::named(const std::string& name) {
    if (name == "weighted") return PlanObjective{};
    if (name == "length") return PlanObjective{1.0, 0.0, 0.0};
    if (name == "relocations") return PlanObjective{0.0, 1.0, 0.0};
    if (name == "mode-switches") return PlanObjective{0.0, 0.0, 1.0};
    throw Exception("unknown objective \"" + name +
                    "\" (expected \"weighted\", \"length\", \"relocations\" or \"mode-switches\")");
}

double PlanObjective::cost(const PlanQuality& quality, double characteristicLength) const {
    return lengthWeight * quality.length / characteristicLength +
           relocationWeight * static_cast<double>(quality.relocations) +
           modeSwitchWeight * static_cast<double>(quality.modeSwitches);
}

ContactPlanObjective::ContactPlanObjective(const ompl::base::SpaceInformationPtr& si, PlanObjective objective)
    : ompl::base::OptimizationObjective(si),
      space_(ManipulationStateSpace::of(*si, "ContactPlanObjective")),
      objective_(objective) {
    description_ = "contact plan cost";
}

ompl::base::Cost ContactPlanObjective::stateCost(const ompl::base::State* /*s*/) const { return identityCost(); }

ompl::base::Cost ContactPlanObjective::motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const {
    const Pose2 a = ManipulationStateSpace::pose(s1);
    const Pose2 b = ManipulationStateSpace::pose(s2);
    PlanQuality motion;
    motion.length = std::abs(b.x() - a.x()) + std::abs(b.y() - a.y()) + std::abs(wrapAngle(b.theta - a.theta));
    for (unsigned int i = 0; i < space_->fingerCount(); ++i) {
        if (ManipulationStateSpace::fingerCoordinate(s1, i) != ManipulationStateSpace::fingerCoordinate(s2, i)) {
            motion.relocations = 1;
            break;
        }
    }
    return ompl::base::Cost(objective_.cost(motion, space_->model().mechanics().characteristicLength));
}

}  // namespace cmgp
