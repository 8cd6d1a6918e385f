#include "cmgp/mechanics/MechanicsModel.h"

namespace cmgp {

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
    return model;
}

}  // namespace cmgp
