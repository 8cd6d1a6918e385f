#pragma once

/// \file
/// \brief A point contact between the object and the environment (or a finger).

#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// \brief Which vertex touches which edge: stable while the same features stay in contact, so contacts
/// (and a mode) can be tracked across poses independently of their order.
struct ContactFeature {
    /// Which body contributes the vertex.
    enum class Kind {
        kObjectVertex,      ///< an object outline vertex on an environment edge
        kEnvironmentVertex  ///< an environment vertex on an object outline edge
    };
    Kind kind{Kind::kObjectVertex};  ///< which body contributes the vertex
    int objectIndex{-1};       ///< object outline vertex (kObjectVertex) or edge (kEnvironmentVertex)
    int environmentRing{-1};   ///< environment outline ring
    int environmentIndex{-1};  ///< ring edge (kObjectVertex) or vertex (kEnvironmentVertex)

    /// Same kind and same indices.
    friend bool operator==(const ContactFeature& a, const ContactFeature& b) {
        return a.kind == b.kind && a.objectIndex == b.objectIndex && a.environmentRing == b.environmentRing &&
               a.environmentIndex == b.environmentIndex;
    }
    friend bool operator!=(const ContactFeature& a, const ContactFeature& b) { return !(a == b); }  ///< !(a == b)
};

/// \brief A contact: point, unit normal pointing *into the object*, signed distance, in the caller's
/// frame: ContactDetector returns world-frame contacts (p_WC, n_W), the mechanics take object-frame
/// ones (p_OC, n_O) from toObjectFrame().
struct Contact {
    Vector2 point{Vector2::Zero()};   ///< contact point [m]
    Vector2 normal{Vector2::UnitY()}; ///< unit normal from the environment into the object
    double distance{0.0};             ///< signed gap [m]; negative when penetrating
    ContactFeature feature;           ///< the touching features (set by ContactDetector)
};

/// (p_WC, n_W) -> (p_OC, n_O); distance and feature unchanged.
Contact toObjectFrame(const Contact& contact_W, const Pose2& X_WO);

/// toObjectFrame() of each contact, in order.
std::vector<Contact> toObjectFrame(const std::vector<Contact>& contacts_W, const Pose2& X_WO);

/// (p_OC, n_O) -> (p_WC, n_W); distance and feature unchanged.
Contact toWorldFrame(const Contact& contact_O, const Pose2& X_WO);

}  // namespace cmgp
