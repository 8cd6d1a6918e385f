#pragma once

/**
 * \file
 * \brief Enumeration of every kinematically feasible contact mode (paper IV-A, docs/mechanics.md
 * section 4, algorithm ENUM2D): O(n^2) candidates on the planes of the twist arrangement.
 */

#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// Tolerances of the enumeration.
struct ModeEnumerationParameters {
    /// Moment entries of the contact rows are divided by this [m] (scale-free tolerances).
    double characteristicLength{1.0};
    /// Sign tolerance on unit-normalised rows (1e-9 exact data; up to 1e-6 for noisy normals).
    double tolerance{1e-9};
};

/// A feasible mode with a twist that realises it.
struct EnumeratedMode {
    ContactMode mode;
    Twist2 witness{Twist2::Zero()};  ///< body twist whose mode (within tolerance) is `mode`
};

/**
 * \brief Every mode in {f, s, r, l}^n realisable by a twist with A xi >= 0, one witness each,
 * sorted by letters. All-separate only when {A xi > 0} is non-empty; n = 0 gives one empty mode.
 * Duplicate contacts (same point and normal within 1e-4) get identical letters.
 * @param[in] contacts_O contacts in the object frame (point, unit normal into the object)
 */
std::vector<EnumeratedMode> enumerateContactModes(const std::vector<Contact>& contacts_O,
                                                  const ModeEnumerationParameters& parameters = {});

/**
 * \brief The mode of twist V_O at the contacts (separate if a.V > tol, else fixed / right / left by
 * the sign of b.V), with the tolerance relative to the unit-normalised rows and |V|.
 */
ContactMode classifyTwist(const std::vector<Contact>& contacts_O, const Twist2& V_O,
                          const ModeEnumerationParameters& parameters = {});

/// Contact rows a = (n; p x n), b = (t; p x t) of docs/mechanics.md section 3: v_n = a.V, v_t = b.V.
Vector3 normalRow(const Contact& contact_O);
Vector3 tangentRow(const Contact& contact_O);

}  // namespace cmgp
