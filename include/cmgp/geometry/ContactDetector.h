#pragma once

/// \file
/// \brief Object-environment contacts, penetration and finger clearance by exact 2D geometry on the
/// unioned outlines, FCL only for the broadphase, behind a pimpl (docs/contacts.md section 3).

#include <memory>
#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// Tolerances of contact detection.
struct ContactDetectorParameters {
    double contactBand{1e-2};  ///< [m] a signed distance <= this is a contact (the plan checker pairs within 1e-2)
    double maxPenetration{1e-3};  ///< [m] penetrations up to this are tolerated and still reported as contacts
};

/// \brief Contact queries of one object against one static environment. Every const method is
/// thread-safe (several planners may share one detector).
class ContactDetector {
public:
    /// \brief From convex CCW pieces [m], the object's in O, the environment's (maybe none) in W.
    /// @throws cmgp::Exception if contactBand is not positive and finite, maxPenetration is negative
    /// or not finite, the object has no pieces, a piece is not convex counter-clockwise, or the
    /// object pieces do not form one connected region without holes
    ContactDetector(const std::vector<Polygon>& objectPieces, const std::vector<Polygon>& environmentPieces,
                    ContactDetectorParameters parameters = {});
    ~ContactDetector();
    ContactDetector(ContactDetector&& other) noexcept;  ///< a moved-from detector must not be queried
    ContactDetector& operator=(ContactDetector&& other) noexcept;  ///< a moved-from detector must not be queried
    ContactDetector(const ContactDetector&) = delete;
    ContactDetector& operator=(const ContactDetector&) = delete;

    const ContactDetectorParameters& parameters() const;  ///< as given at construction

    /// \brief Every pair at X_WO with -maxPenetration <= d <= contactBand (docs/contacts.md 3.3), in the
    /// order given there, world frame (p_WC [m], n_W into the object), with its features. A deeper
    /// vertex gives no contact: callers that must reject penetration use penetrationDepth().
    std::vector<Contact> contacts(const Pose2& X_WO) const;

    /// \brief The pair `feature` (from contacts() of this detector) at X_WO whatever its distance, so a
    /// contact can be followed through a motion (plan-format.md rule 3); the distance is to the edge
    /// *segment*, so a vertex past an end of its edge measures to that end.
    /// @throws cmgp::Exception if an index of `feature` is out of range
    Contact followPair(const ContactFeature& feature, const Pose2& X_WO) const;

    /// \brief The exact slip [m] from X1 to X2 of the object's material contact point along t = (n_y, -n_x)
    /// of the pair's normal at X1 (positive = right-slide); `feature` from contacts() of this detector.
    /// @throws cmgp::Exception if an index of `feature` is out of range
    double pairSlip(const ContactFeature& feature, const Pose2& X1, const Pose2& X2) const;

    /// \brief The exact signed distance [m] of the object to the environment (minus the SAT penetration
    /// depth when overlapping), at most `cap` [m]: pieces farther than max(cap, 0) are not measured.
    double signedDistance(const Pose2& X_WO, double cap) const;

    /// \brief Whether `a` and `b` are the two descriptions of one corner contact, which a contact sliding
    /// past the corner hands over between (docs/contacts.md 3.3); false for a ring out of range.
    bool sameCorner(const ContactFeature& a, const ContactFeature& b) const;

    /// Largest penetration depth [m] into any environment piece: max(0, -signedDistance(X_WO, 0)).
    double penetrationDepth(const Pose2& X_WO) const;

    /// Whether some object piece overlaps or touches some environment piece (FCL, or exact 2D if it throws).
    bool overlaps(const Pose2& X_WO) const;

    /// Signed distance [m] of p_W to the nearest environment piece minus `radius` [m]: negative when
    /// the finger disk penetrates, +infinity when the environment is empty.
    double fingerClearance(const Vector2& p_W, double radius) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cmgp
