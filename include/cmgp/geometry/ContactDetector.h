#pragma once

/**
 * \file
 * \brief Object-environment contacts, penetration and finger clearance (docs/contacts.md).
 *
 * FCL does the broadphase (a DynamicAABBTreeCollisionManager over the environment pieces, AABBs
 * inflated by the contact band) and boolean overlap tests; contact sets, depths and distances are
 * exact 2D vertex-edge geometry on the true outlines (unions), so seams between environment
 * pieces never create contacts. FCL's signed distance (EPA) and GST_INDEP are never used. FCL is
 * hidden behind a pimpl: only ContactDetector.cpp includes it.
 */

#include <memory>
#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// Tolerances of contact detection.
struct ContactDetectorParameters {
    /// A signed distance <= this counts as a contact [m] (the plan checker pairs within 1e-2).
    double contactBand{1e-2};
    /// Penetration depths up to this are tolerated and still reported as contacts [m].
    double maxPenetration{1e-3};
};

/**
 * \brief Contact queries of one object against one static environment. Every const method is
 * thread-safe (several planners may share one detector).
 */
class ContactDetector {
public:
    /**
     * @param[in] objectPieces convex CCW pieces, body frame; the object is their union
     * @param[in] environmentPieces convex CCW obstacles, world frame; the environment is their union
     * @throws cmgp::Exception on an empty object or invalid tolerances
     */
    ContactDetector(const std::vector<Polygon>& objectPieces, const std::vector<Polygon>& environmentPieces,
                    ContactDetectorParameters parameters = {});
    ~ContactDetector();
    ContactDetector(ContactDetector&&) noexcept;
    ContactDetector& operator=(ContactDetector&&) noexcept;
    ContactDetector(const ContactDetector&) = delete;
    ContactDetector& operator=(const ContactDetector&) = delete;

    const ContactDetectorParameters& parameters() const;

    /**
     * \brief Every object-environment contact within the band at pose X_WO, world frame, in a
     * deterministic order: environment ring, then object-vertex pairs before environment-vertex
     * pairs, then vertex and edge index. A pair counts when -maxPenetration <= d <= contactBand
     * (docs/contacts.md 3.3): a deeper vertex gives no contact, so callers that must reject
     * penetration use penetrationDepth(). Every contact carries the features that touch.
     */
    std::vector<Contact> contacts(const Pose2& X_WO) const;

    /**
     * \brief The exact signed distance of the object to the environment [m]: minus the largest
     * penetration depth (per convex pair, by SAT) when overlapping, else the separation; capped at
     * `cap` (returned when nothing is closer than cap).
     */
    double signedDistance(const Pose2& X_WO, double cap) const;

    /**
     * \brief True when `a` and `b` are the two descriptions of one corner contact: object vertex i
     * on environment edge j, and environment vertex k on object edge e, with i an end of e and k an
     * end of j (the same ring). A contact sliding past a corner hands over from one to the other.
     */
    bool sameCorner(const ContactFeature& a, const ContactFeature& b) const;

    /// Largest penetration depth of the object into any environment piece [m], 0 when clear.
    double penetrationDepth(const Pose2& X_WO) const;

    /// True when some object piece overlaps some environment piece (FCL boolean collide).
    bool overlaps(const Pose2& X_WO) const;

    /**
     * \brief Clearance of a finger disk centred at p_W: the distance from p_W to the environment
     * minus the radius [m]; negative when the disk penetrates.
     */
    double fingerClearance(const Vector2& p_W, double radius) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cmgp
