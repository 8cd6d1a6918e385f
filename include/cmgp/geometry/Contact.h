#pragma once

/**
 * \file
 * \brief A point contact between the object and the environment (or a finger).
 */

#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/**
 * \brief Which pair of features touches: an object vertex on an environment edge, or an environment
 * vertex on an object edge. Stable while the same features stay in contact, so contacts can be
 * tracked across poses (and a contact mode carried along a motion) independently of their order.
 */
struct ContactFeature {
    /// \brief Which body contributes the vertex.
    enum class Kind {
        kObjectVertex,      ///< an object outline vertex on an environment edge
        kEnvironmentVertex  ///< an environment vertex on an object outline edge
    };
    Kind kind{Kind::kObjectVertex};  ///< which body contributes the vertex
    int objectIndex{-1};       ///< object outline vertex (kObjectVertex) or edge (kEnvironmentVertex)
    int environmentRing{-1};   ///< environment outline ring
    int environmentIndex{-1};  ///< ring edge (kObjectVertex) or vertex (kEnvironmentVertex)

    /// \brief Feature equality: same kind and same indices.
    /// @param[in] a first feature
    /// @param[in] b second feature
    /// @return true when every field of a equals that of b
    friend bool operator==(const ContactFeature& a, const ContactFeature& b) {
        return a.kind == b.kind && a.objectIndex == b.objectIndex && a.environmentRing == b.environmentRing &&
               a.environmentIndex == b.environmentIndex;
    }
    /// \brief Feature inequality.
    /// @param[in] a first feature
    /// @param[in] b second feature
    /// @return !(a == b)
    friend bool operator!=(const ContactFeature& a, const ContactFeature& b) { return !(a == b); }
};

/**
 * \brief A contact: point, unit normal pointing *into the object*, signed distance.
 *
 * The frame is the caller's: ContactDetector returns world-frame contacts (p_WC, n_W); the mechanics
 * take object-frame contacts (p_OC, n_O), obtained with toObjectFrame().
 */
struct Contact {
    Vector2 point{Vector2::Zero()};   ///< contact point [m]
    Vector2 normal{Vector2::UnitY()}; ///< unit normal from the environment into the object
    double distance{0.0};             ///< signed gap [m]; negative when penetrating
    ContactFeature feature;           ///< the touching features (set by ContactDetector)
};

/**
 * \brief Expresses a world-frame contact in the object frame.
 * @param[in] contact_W contact with point p_WC [m] and normal n_W
 * @param[in] X_WO object pose in the world
 * @return the contact with point p_OC [m] and normal n_O; distance and feature unchanged
 */
Contact toObjectFrame(const Contact& contact_W, const Pose2& X_WO);

/**
 * \brief Expresses world-frame contacts in the object frame, element by element.
 * @param[in] contacts_W contacts with points p_WC [m] and normals n_W
 * @param[in] X_WO object pose in the world
 * @return the same contacts, in the same order, with points p_OC [m] and normals n_O
 */
std::vector<Contact> toObjectFrame(const std::vector<Contact>& contacts_W, const Pose2& X_WO);

/**
 * \brief Expresses an object-frame contact in the world frame.
 * @param[in] contact_O contact with point p_OC [m] and normal n_O
 * @param[in] X_WO object pose in the world
 * @return the contact with point p_WC [m] and normal n_W; distance and feature unchanged
 */
Contact toWorldFrame(const Contact& contact_O, const Pose2& X_WO);

}  // namespace cmgp
