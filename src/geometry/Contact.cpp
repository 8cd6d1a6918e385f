#include "cmgp/geometry/Contact.h"

namespace cmgp {

Contact toObjectFrame(const Contact& contact_W, const Pose2& X_WO) {
    return Contact{X_WO.inverseTransformPoint(contact_W.point), X_WO.inverseRotateVector(contact_W.normal),
                   contact_W.distance, contact_W.feature};
}

std::vector<Contact> toObjectFrame(const std::vector<Contact>& contacts_W, const Pose2& X_WO) {
    // One rotation for all contacts (cos and sin per contact showed in the integrator's profile).
    const Matrix2 R_OW = X_WO.rotation().transpose();
    std::vector<Contact> contacts_O;
    contacts_O.reserve(contacts_W.size());
    for (const Contact& c : contacts_W) {
        contacts_O.push_back(Contact{R_OW * (c.point - X_WO.translation), R_OW * c.normal, c.distance, c.feature});
    }
    return contacts_O;
}

Contact toWorldFrame(const Contact& contact_O, const Pose2& X_WO) {
    return Contact{X_WO.transformPoint(contact_O.point), X_WO.rotateVector(contact_O.normal), contact_O.distance,
                   contact_O.feature};
}

}  // namespace cmgp
