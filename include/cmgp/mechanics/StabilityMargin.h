#pragma once

/**
 * \file
 * \brief The geometric stability margin of Hou, Jia & Mason (RSS 2020) for a planar contact mode
 * (docs/mechanics.md section 8): how large a force disturbance the contacts can still resist.
 *
 * Problem solved: with every contact force generator g_i (a wrench the contact can apply to the
 * object, of magnitude F_max) and the external wrench F_G, the reachable net wrenches form the
 * zonotope P = F_G + sum_i [0, g_i]; the margin is the distance from the origin (balance) to the
 * boundary of P, in the scaled wrench space (f_x, f_y, tau / L) [N], or 0 when the origin is not
 * inside P by more than kStabilityMarginBalanceTolerance.
 *
 * Departures from the reference implementation (yifan-hou/prehensile_manipulation):
 * - Finger normals point into the object like environment normals (cmgp's convention), so finger
 *   generators are scaled by +F_max; the reference's -F_max compensates its normals pointing into
 *   the hand. Either way every generator is a wrench the contact can apply to the object.
 * - Each generator is unit-normalised after the torque scaling 1/L (the reference normalises
 *   before), so the margin is invariant when the geometry, L and the torques are scaled together.
 * - The external wrench is scaled like the generators (the reference leaves it unscaled, which is
 *   the same for its zero-torque gravity).
 * - No hull code: the facet normals of a 3-D zonotope are the unit cross products of pairs of
 *   non-parallel generators, and the margin is the smallest support value over them.
 */

#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/geometry/Contact.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// \brief Support values at or below this [N, scaled units] mean the mode cannot balance (margin 0).
constexpr double kStabilityMarginBalanceTolerance = 1e-5;

/// \brief Input of geometricStabilityMargin(); everything in the object frame O, SI units.
struct StabilityMarginInput {
    /// Environment contacts (point p_OC [m], unit normal n_O into the object).
    std::vector<Contact> environment_O;
    /// One state per environment contact: fixed gives both friction-cone edges, right/left slide the
    /// single edge opposing the slip, separate nothing.
    ContactMode environmentMode;
    /// Finger contacts (point [m], unit normal into the object); always fixed.
    std::vector<Contact> fingers_O;
    double muEnvironment{0.0};  ///< Coulomb friction coefficient of the environment contacts
    double muManipulator{0.0};  ///< Coulomb friction coefficient of the finger contacts
    double maxForce{1.0};       ///< F_max [N]: magnitude of every generator (scaled wrench norm)
    /// External wrench F_O (f_x [N], f_y [N], tau [N m]) about the object origin, e.g. gravity.
    Wrench2 externalWrench_O{Wrench2::Zero()};
    double characteristicLength{1.0};  ///< L [m]: torques are divided by it
};

/**
 * \brief The force generators of the mode in the scaled wrench space (f_x, f_y, tau / L) [N]:
 * environment contacts first (in order, per their state), then fingers; a fixed contact gives
 * n + mu t then n - mu t, a right-slide contact n - mu t, a left-slide one n + mu t (t = (n_y, -n_x)),
 * each as the wrench (f; p x f / L) normalised to length F_max.
 * @param[in] input contacts, mode, friction, F_max and L in the object frame
 * @return the generators (f_x [N], f_y [N], tau / L [N]), each of norm F_max
 * @throws cmgp::Exception on invalid input (see geometricStabilityMargin())
 */
std::vector<Wrench2> stabilityMarginGenerators(const StabilityMarginInput& input);

/**
 * \brief Geometric stability margin [N, scaled wrench units] of docs/mechanics.md section 8: the
 * minimum over pairs j < k of generators and both signs of h(+-u_jk) = +-u_jk . F_G +
 * sum_i max(0, +-u_jk . g_i), u_jk = unit(g_j x g_k); 0 if any value is <= 1e-5 or the generators
 * span fewer than 3 dimensions (the mode cannot balance). Cost O(k^3) for k generators.
 * @param[in] input contacts, mode, friction, F_max, external wrench and L in the object frame
 * @return the margin, >= 0
 * @throws cmgp::Exception if the mode size differs from the number of environment contacts, a
 *         friction coefficient is negative, F_max or L is not positive, or any value is not finite
 */
double geometricStabilityMargin(const StabilityMarginInput& input);

}  // namespace cmgp
