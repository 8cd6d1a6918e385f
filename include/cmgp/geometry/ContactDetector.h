#pragma once

/// \file
/// \brief Object-environment contacts, penetration and finger clearance (docs/contacts.md).
///
/// FCL does the broadphase (a DynamicAABBTreeCollisionManager over the environment pieces, AABBs
/// inflated by the contact band) and boolean overlap tests; contact sets, depths and distances are
/// exact 2D vertex-edge geometry on the true outlines (unions), so seams between environment
/// pieces never create contacts. FCL's signed distance (EPA) and GST_INDEP are never used. FCL is
/// hidden behind a pimpl: only ContactDetector.cpp includes it.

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

/// \brief Contact queries of one object against one static environment. Every const method is
/// thread-safe (several planners may share one detector).
class ContactDetector {
public:
    /// \brief Builds the outlines and the FCL broadphase once. The object is the union of
    /// `objectPieces` (convex CCW, object frame O [m]), the environment the union of
    /// `environmentPieces` (convex CCW, world frame W [m]; may be empty).
    /// @throws cmgp::Exception if contactBand is not positive and finite, maxPenetration is negative
    /// or not finite, the object has no pieces, a piece is not convex counter-clockwise, or the
    /// object pieces do not form one connected region without holes
    ContactDetector(const std::vector<Polygon>& objectPieces, const std::vector<Polygon>& environmentPieces,
                    ContactDetectorParameters parameters = {});
    ~ContactDetector();
    /// A moved-from detector must not be queried.
    ContactDetector(ContactDetector&& other) noexcept;
    /// A moved-from detector must not be queried.
    ContactDetector& operator=(ContactDetector&& other) noexcept;
    ContactDetector(const ContactDetector&) = delete;
    ContactDetector& operator=(const ContactDetector&) = delete;

    /// As given at construction.
    const ContactDetectorParameters& parameters() const;

    /// \brief Every object-environment contact within the band at pose X_WO, world frame, in a
    /// deterministic order: environment ring, then object-vertex pairs before environment-vertex
    /// pairs, then vertex and edge index. A pair counts when -maxPenetration <= d <= contactBand
    /// (docs/contacts.md 3.3): a deeper vertex gives no contact, so callers that must reject
    /// penetration use penetrationDepth(). Every contact carries the features that touch.
    /// @return contacts with points p_WC [m], unit normals n_W into the object and signed distances [m]
    std::vector<Contact> contacts(const Pose2& X_WO) const;

    /// \brief The pair `feature` (from contacts()) evaluated at pose X_WO whatever its distance, so a
    /// contact can be followed through a motion (plan-format.md rule 3). For an object vertex against
    /// an environment edge: the signed distance of the vertex to the edge *segment* (positive outside
    /// the environment), the closest point on the segment (world), the edge's normal into the object;
    /// for an environment vertex against an object edge, the same with the roles swapped (normal =
    /// the object edge's inward normal, world frame). A vertex whose projection falls past an end of
    /// the segment has left that edge: its distance is the (positive) distance to that end.
    /// `feature` must come from contacts() of this detector.
    /// @return point p_W [m] on the edge segment, unit normal n_W into the object, signed distance [m],
    /// `feature` copied through
    /// @throws cmgp::Exception if an index of `feature` is out of range
    Contact followPair(const ContactFeature& feature, const Pose2& X_WO) const;

    /// \brief Exact slip of the pair from X1 to X2 [m]: how far the object's material contact point
    /// moves relative to the environment along t = (n_y, -n_x) of the pair's normal at X1 (positive =
    /// right-slide, docs/contacts.md). Object vertex on an environment edge: (p_W(X2) - p_W(X1)) . t_W
    /// of the vertex. Environment vertex v on an object edge: -(X2^-1 v - X1^-1 v) . t_O (t_O in the
    /// object frame). `feature` must come from contacts() of this detector.
    /// @throws cmgp::Exception if an index of `feature` is out of range
    double pairSlip(const ContactFeature& feature, const Pose2& X1, const Pose2& X2) const;

    /// \brief The exact signed distance of the object to the environment [m]: minus the largest
    /// penetration depth (per convex pair, by SAT) when overlapping, else the separation; capped at
    /// `cap` [m] (returned when nothing is closer; pieces farther than max(cap, 0) are not measured).
    double signedDistance(const Pose2& X_WO, double cap) const;

    /// \brief True when `a` and `b` are the two descriptions of one corner contact: object vertex i
    /// on environment edge j, and environment vertex k on object edge e, with i an end of e and k an
    /// end of j (the same ring). A contact sliding past a corner hands over from one to the other.
    /// False for a ring index out of range.
    bool sameCorner(const ContactFeature& a, const ContactFeature& b) const;

    /// Largest penetration depth [m] into any environment piece (exact SAT):
    /// max(0, -signedDistance(X_WO, 0)), 0 when clear or touching.
    double penetrationDepth(const Pose2& X_WO) const;

    /// Whether some object piece overlaps or touches some environment piece (FCL collide with
    /// libccd; the exact 2D test if FCL throws).
    bool overlaps(const Pose2& X_WO) const;

    /// Clearance [m] of a finger disk of `radius` [m] centred at p_W: the signed distance of p_W to
    /// the nearest environment piece minus the radius, negative when the disk penetrates, +infinity
    /// when the environment is empty.
    double fingerClearance(const Vector2& p_W, double radius) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cmgp
