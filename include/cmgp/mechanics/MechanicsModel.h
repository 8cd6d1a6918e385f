#pragma once

/// \file
/// \brief The physical constants of one problem that the quasi-static mechanics needs.

#include <optional>

#include <limits>

#include "cmgp/common/Types.h"
#include "cmgp/domain/Problem.h"

namespace cmgp {

/// \brief Mass, gravity or support friction, friction coefficients and force limits of a problem.
struct MechanicsModel {
    WorldType worldType{WorldType::kVertical};  ///< gravity in the plane (vertical) or a table (planar)
    Vector2 gravityForce_W{0.0, -9.81};  ///< m * gravity [N], world frame (vertical world; zero when planar)
    Vector2 centerOfMass_O{Vector2::Zero()};  ///< [m], object frame
    double muEnvironment{0.0};  ///< Coulomb friction coefficient object-environment
    double muManipulator{0.0};  ///< Coulomb friction coefficient object-finger
    std::optional<double> fingerMaxNormalForce;  ///< [N]; empty = unlimited
    double supportMaxForce{0.0};   ///< f_max [N] of the ellipsoidal limit surface (planar)
    double supportMaxTorque{0.0};  ///< m_max [N m] about the centre of mass (planar)
    double characteristicLength{1.0};  ///< l [m]: scales moments and rotations
    double forceScale{1.0};  ///< [N]: scales forces; the weight (vertical) or f_max (planar, else m * 9.81)
    /// [m]: an environment contact carries force only while its gap is at most this. Half the plan
    /// rules' eps_gap, so that a plan's contacts stay honest when its numbers are rounded.
    double forceGap{std::numeric_limits<double>::infinity()};

    /// \brief The constants of a validated problem: gravity m g when vertical, zero when planar;
    /// forceScale the weight, or f_max in a planar world with a support limit.
    static MechanicsModel fromProblem(const Problem& problem);
};

}  // namespace cmgp
