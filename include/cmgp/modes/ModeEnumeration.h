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

/// \brief Tolerances of the enumeration.
struct ModeEnumerationParameters {
    /// Moment entries of the contact rows are divided by this [m] (scale-free tolerances).
    double characteristicLength{1.0};
    /// Sign tolerance on unit-normalised rows (1e-9 exact data; up to 1e-6 for noisy normals).
    double tolerance{1e-9};
};

/// \brief A feasible mode with a twist that realises it.
struct EnumeratedMode {
    ContactMode mode;                ///< one state per input contact
    Twist2 witness{Twist2::Zero()};  ///< body twist whose mode (within tolerance) is `mode`
};

/**
 * \brief Every mode in {f, s, r, l}^n realisable by a twist with A xi >= 0, one witness each,
 * sorted by letters. All-separate only when {A xi > 0} is non-empty; n = 0 gives one empty mode.
 * Duplicate contacts (same point and normal within 1e-4) get identical letters.
 * @param[in] contacts_O n contacts in the object frame: points p_OC [m], normals n_O into the object
 * (any non-zero length)
 * @param[in] parameters characteristic length [m] and sign tolerance
 * @return the feasible modes, each of n letters in the order of contacts_O, with a witness body
 * twist V_O (v_x [m/s], v_y [m/s], omega [rad/s]), sorted by letters
 * @throws cmgp::Exception if characteristicLength is not positive and finite, tolerance is negative
 * or not finite, or a contact has a non-finite point or normal or a zero normal
 */
std::vector<EnumeratedMode> enumerateContactModes(const std::vector<Contact>& contacts_O,
                                                  const ModeEnumerationParameters& parameters = {});

/**
 * \brief The mode of twist V_O at the contacts (separate if a.V > tol, else fixed / right / left by
 * the sign of b.V), with the tolerance relative to the unit-normalised rows and |V|. Duplicate
 * contacts (same point and normal within 1e-4, as in enumerateContactModes()) are classified as
 * one and get its letter, so classifyTwist(witness) is the mode of every enumerated witness.
 * @param[in] contacts_O n contacts in the object frame: points p_OC [m], normals n_O into the object
 * @param[in] V_O body twist (v_x [m/s], v_y [m/s], omega [rad/s]); any positive multiple gives the
 * same mode
 * @param[in] parameters characteristic length [m] and sign tolerance
 * @return n states, in the order of contacts_O; a penetrating direction (a.V < -tol) is classified
 * by its tangential sign like a contacting one
 * @throws cmgp::Exception on invalid parameters or contacts (as enumerateContactModes()) or a
 * non-finite twist
 */
ContactMode classifyTwist(const std::vector<Contact>& contacts_O, const Twist2& V_O,
                          const ModeEnumerationParameters& parameters = {});

/**
 * \brief The normal contact row of docs/mechanics.md section 3: v_n = a . V_O.
 * @param[in] contact_O contact with point p_OC [m] and unit normal n_O, object frame
 * @return a = (n_x, n_y, p x n) (p x n in m)
 */
Vector3 normalRow(const Contact& contact_O);
/**
 * \brief The tangential contact row of docs/mechanics.md section 3: v_t = b . V_O.
 * @param[in] contact_O contact with point p_OC [m] and unit normal n_O, object frame
 * @return b = (t_x, t_y, p x t) with t = (n_y, -n_x) (p x t in m)
 */
Vector3 tangentRow(const Contact& contact_O);

}  // namespace cmgp
