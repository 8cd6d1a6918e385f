#pragma once

/// \file
/// \brief The geometric stability margin of Hou, Jia & Mason (RSS 2020) of a planar contact mode: how
/// large a force disturbance the contacts can still resist (docs/mechanics.md section 8).

#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/geometry/Contact.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// \brief Support values at or below this [N, scaled units] mean the mode cannot balance (margin 0).
constexpr double kStabilityMarginBalanceTolerance = 1e-5;

/// \brief Input of geometricStabilityMargin(); everything in the object frame O, SI units.
struct StabilityMarginInput {
    std::vector<Contact> environment_O;  ///< point p_OC [m], unit normal n_O into the object
    ContactMode environmentMode;  ///< one state per environment contact
    std::vector<Contact> fingers_O;  ///< point p_OC [m], unit normal into the object; always fixed
    double muEnvironment{0.0};  ///< Coulomb friction coefficient of the environment contacts
    double muManipulator{0.0};  ///< Coulomb friction coefficient of the finger contacts
    double maxForce{1.0};       ///< F_max [N]: magnitude of every generator (scaled wrench norm)
    Wrench2 externalWrench_O{Wrench2::Zero()};  ///< (f_x [N], f_y [N], tau [N m]) about O's origin, e.g. gravity
    double characteristicLength{1.0};  ///< L [m]: torques are divided by it
};

/// \brief The mode's force generators (f_x, f_y, tau / L) [N], each of norm F_max, environment contacts
/// first: fixed n + mu t then n - mu t, right-slide n - mu t, left-slide n + mu t, separate none.
/// @throws cmgp::Exception on invalid input (see geometricStabilityMargin())
std::vector<Wrench2> stabilityMarginGenerators(const StabilityMarginInput& input);

/// \brief The margin [N, scaled wrench units] >= 0: min over generator pairs and signs of the support
/// value h(+-u_jk); 0 when one is <= kStabilityMarginBalanceTolerance or the generators span fewer
/// than 3 dimensions. Cost O(k^3) for k generators.
/// @throws cmgp::Exception if the mode size differs from the number of environment contacts, a
/// friction coefficient is negative, F_max or L is not positive, or any value is not finite
double geometricStabilityMargin(const StabilityMarginInput& input);

}  // namespace cmgp
