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

/// \brief Every mode in {f, s, r, l}^n realisable by a twist with A xi >= 0, one witness each,
/// sorted by letters. All-separate only when {A xi > 0} is non-empty; n = 0 gives one empty mode.
/// Duplicate contacts (same point and normal within 1e-4) get identical letters. `contacts_O` are
/// in the object frame: points p_OC [m], normals n_O into the object (any non-zero length); each
/// mode has their order, its witness is a body twist V_O (v_x [m/s], v_y [m/s], omega [rad/s]).
/// @throws cmgp::Exception if characteristicLength is not positive and finite, tolerance is negative
/// or not finite, or a contact has a non-finite point or normal or a zero normal
std::vector<EnumeratedMode> enumerateContactModes(const std::vector<Contact>& contacts_O,
                                                  const ModeEnumerationParameters& parameters = {});

/// \brief The mode of twist V_O (any positive multiple gives the same) at contacts_O: separate if
/// a.V > tol, else fixed / right / left by the sign of b.V, tol relative to the unit rows and |V|
/// (so a penetrating direction is classified like a contacting one). Duplicate contacts are
/// classified as one, as in enumerateContactModes(), so every enumerated witness gets its mode.
/// @throws cmgp::Exception on invalid parameters or contacts (as enumerateContactModes()) or a
/// non-finite twist
ContactMode classifyTwist(const std::vector<Contact>& contacts_O, const Twist2& V_O,
                          const ModeEnumerationParameters& parameters = {});

/// The normal contact row of docs/mechanics.md section 3, v_n = a . V_O, of an object-frame contact
/// (p_OC [m], unit n_O): a = (n_x, n_y, p x n) (p x n in m).
Vector3 normalRow(const Contact& contact_O);
/// The tangential contact row of docs/mechanics.md section 3, v_t = b . V_O: b = (t_x, t_y, p x t)
/// with t = (n_y, -n_x) (p x t in m).
Vector3 tangentRow(const Contact& contact_O);

}  // namespace cmgp
