#pragma once

/// \file
/// \brief Fingers with identity: one entry per finger, in problem order, empty while the finger is
/// off the object, so finger i (and workspace i) is the same finger in state, controls and plan.

#include <cstddef>
#include <optional>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/geometry/Contact.h"

namespace cmgp {

/// Per finger: its arc coordinate s [m] on the object outline (counter-clockwise from vertex 0).
using FingerCoordinates = std::vector<std::optional<double>>;

/// Per finger: its contact, point p_OC on the outline [m] and inward normal n_O, object frame.
using FingerContacts = std::vector<std::optional<Contact>>;

/// Per finger: its contact force [normal, tangential] [N], empty while the finger is off the object.
using FingerForces = std::vector<std::optional<Vector2>>;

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

/// The forces of placedContacts(fingers), in that order, given back to their fingers.
inline FingerForces perFinger(const FingerContacts& fingers, const std::vector<Vector2>& placedForces) {
    FingerForces forces(fingers.size());
    std::size_t placed = 0;
    for (std::size_t i = 0; i < fingers.size(); ++i) {
        if (fingers[i]) forces[i] = placedForces.at(placed++);
    }
    return forces;
}

}  // namespace cmgp
