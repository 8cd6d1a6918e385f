#pragma once

/// \file
/// \brief Fingers with identity: one entry per finger, in problem order, empty while the finger is
/// off the object, so finger i (and workspace i) is the same finger in state, controls and plan.

#include <optional>
#include <vector>

#include "cmgp/geometry/Contact.h"

namespace cmgp {

/// Per finger: its arc coordinate s [m] on the object outline (counter-clockwise from vertex 0).
using FingerCoordinates = std::vector<std::optional<double>>;

/// Per finger: its contact, point p_OC on the outline [m] and inward normal n_O, object frame.
using FingerContacts = std::vector<std::optional<Contact>>;

/// The contacts of the fingers on the object, in finger order (the order of the mode QP's finger
/// forces).
inline std::vector<Contact> placedContacts(const FingerContacts& fingers) {
    std::vector<Contact> placed;
    placed.reserve(fingers.size());
    for (const std::optional<Contact>& finger : fingers) {
        if (finger) placed.push_back(*finger);
    }
    return placed;
}

}  // namespace cmgp
