#include "cmgp/mechanics/MechanicsModel.h"

#include "cmgp/common/PlanTolerances.h"

namespace cmgp {

namespace {

// The share of eps_gap within which the planner lets a contact carry force: the rest is the margin
// that keeps a force-carrying contact within eps_gap when a plan is rounded (plan rule 7).
constexpr double kForceGapShare = 0.5;

}  // namespace

MechanicsModel MechanicsModel::fromProblem(const Problem& problem) {
    MechanicsModel model;
    model.worldType = problem.worldType;
    // There is no gravity in the plane of a table top.
    model.gravityForce_W = problem.worldType == WorldType::kVertical ? Vector2(problem.mass * problem.gravity)
                                                                      : Vector2(Vector2::Zero());
    model.centerOfMass_O = problem.centerOfMass;
    model.muEnvironment = problem.muEnvironment;
    model.muManipulator = problem.muManipulator;
    model.fingerMaxNormalForce = problem.fingerMaxNormalForce;
    model.supportMaxForce = problem.supportMaxForce;
    model.supportMaxTorque = problem.supportMaxTorque;
    model.characteristicLength = problem.characteristicLength();
    // Vertical: the weight. Planar: the support's f_max, the size of the forces that move the object
    // (the weight m * 9.81 only when no support limit is given).
    model.forceScale = problem.worldType == WorldType::kPlanar && problem.supportMaxForce > 0.0
                           ? problem.supportMaxForce
                           : problem.weight();
    model.forceGap = kForceGapShare * ObjectTolerances::forArea(problem.objectOutline.area()).gap;
    return model;
}

}  // namespace cmgp
