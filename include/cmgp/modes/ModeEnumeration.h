#pragma once

/// \file
/// \brief Enumeration of every kinematically feasible contact mode (paper IV-A, docs/mechanics.md
/// section 4, algorithm ENUM2D): O(n^2) candidates on the planes of the twist arrangement.

#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/modes/ContactMode.h"

namespace cmgp {

/// Tolerances of the enumeration.
struct ModeEnumerationParameters {
    double characteristicLength{1.0};  ///< [m] divides the rows' moment entries (scale-free tolerances)
    double tolerance{1e-9};  ///< sign tolerance on unit-normalised rows (1e-9 exact data; up to 1e-6 noisy)
};

/// A feasible mode with a twist that realises it.
struct EnumeratedMode {
    ContactMode mode;                ///< one state per input contact
    Twist2 witness{Twist2::Zero()};  ///< body twist whose mode (within tolerance) is `mode`
};

/// \brief Every mode in {f, s, r, l}^n realisable by a twist with A xi >= 0, sorted by letters, each
/// with a witness body twist V_O; all-separate only when {A xi > 0} is non-empty, one empty mode for
/// n = 0. Duplicate contacts (same point and normal within 1e-4) get identical letters. Normals n_O
/// point into the object and may have any non-zero length.
/// @throws cmgp::Exception if characteristicLength is not positive and finite, tolerance is negative
/// or not finite, or a contact has a non-finite point or normal or a zero normal
std::vector<EnumeratedMode> enumerateContactModes(const std::vector<Contact>& contacts_O,
                                                  const ModeEnumerationParameters& parameters = {});

/// \brief The mode of twist V_O (any positive multiple) at contacts_O: separate if a.V > tol, else by
/// the sign of b.V, tol relative to the unit rows and |V| (a penetrating direction counts as
/// contacting); duplicates as in enumerateContactModes(), so each witness gets its own mode back.
/// @throws cmgp::Exception on invalid parameters or contacts (as enumerateContactModes()) or a
/// non-finite twist
ContactMode classifyTwist(const std::vector<Contact>& contacts_O, const Twist2& V_O,
                          const ModeEnumerationParameters& parameters = {});

/// The normal contact row a = (n_x, n_y, p x n), v_n = a . V_O, of docs/mechanics.md section 3.
Vector3 normalRow(const Contact& contact_O);
/// The tangential contact row b = (t_x, t_y, p x t), v_t = b . V_O, of docs/mechanics.md section 3.
Vector3 tangentRow(const Contact& contact_O);

}  // namespace cmgp
