#include "cmgp/modes/ModeEnumeration.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "cmgp/common/Exception.h"
#include "cmgp/common/Types.h"

namespace cmgp {
namespace {

/// Contacts closer than this in point [m] and in normal are one contact (docs/mechanics.md 4.5).
constexpr double kDuplicatePointTolerance = 1e-4;
constexpr double kDuplicateNormalTolerance = 1e-4;
/// A normal shorter than this cannot define a contact.
constexpr double kMinimumNormalNorm = 1e-12;

/// Unit-normalised contact rows in scaled twist coordinates (v_x, v_y, l * omega), l the
/// characteristic length: a_s . V_s = (a . V) / |a_s|, so signs are those of the unscaled rows.
struct ScaledRows {
    std::vector<Vector3> a;
    std::vector<Vector3> b;
};

void validateParameters(const ModeEnumerationParameters& parameters) {
    CMGP_THROW_UNLESS(std::isfinite(parameters.characteristicLength) && parameters.characteristicLength > 0.0,
                      "mode enumeration: characteristicLength must be positive and finite (got "
                          << parameters.characteristicLength << ")");
    CMGP_THROW_UNLESS(std::isfinite(parameters.tolerance) && parameters.tolerance >= 0.0,
                      "mode enumeration: tolerance must be non-negative and finite (got " << parameters.tolerance
                                                                                           << ")");
}

void validateContact(const Contact& contact, std::size_t index) {
    CMGP_THROW_UNLESS(contact.point.allFinite() && contact.normal.allFinite(),
                      "mode enumeration: contact " << index << " has a non-finite point or normal");
    CMGP_THROW_UNLESS(contact.normal.norm() > kMinimumNormalNorm,
                      "mode enumeration: contact " << index << " has a zero normal");
}

Vector3 scaledUnitRow(const Vector3& row, double characteristicLength) {
    const Vector3 scaled(row.x(), row.y(), row.z() / characteristicLength);
    return scaled / scaled.norm();
}

ScaledRows buildScaledRows(const std::vector<Contact>& contacts_O, double characteristicLength) {
    ScaledRows rows;
    rows.a.reserve(contacts_O.size());
    rows.b.reserve(contacts_O.size());
    for (const Contact& contact : contacts_O) {
        rows.a.push_back(scaledUnitRow(normalRow(contact), characteristicLength));
        rows.b.push_back(scaledUnitRow(tangentRow(contact), characteristicLength));
    }
    return rows;
}

int signWithTolerance(double value, double tolerance) {
    if (value > tolerance) return 1;
    if (value < -tolerance) return -1;
    return 0;
}

/// Writes the mode of a scaled twist into `states` and returns its robustness (the smallest |value|
/// among the rows that must be strictly non-zero; +infinity when none must be), or nothing when the
/// twist penetrates a contact.
std::optional<double> classifyScaled(const ScaledRows& rows, const Vector3& V_s, double tolerance,
                                     std::vector<ContactState>& states) {
    double strictMargin = std::numeric_limits<double>::infinity();
    states.resize(rows.a.size());
    for (std::size_t i = 0; i < rows.a.size(); ++i) {
        const double normalValue = rows.a[i].dot(V_s);
        const int normalSign = signWithTolerance(normalValue, tolerance);
        if (normalSign < 0) return std::nullopt;
        if (normalSign > 0) {
            states[i] = ContactState::kSeparate;
            strictMargin = std::min(strictMargin, normalValue);
            continue;
        }
        const double tangentValue = rows.b[i].dot(V_s);
        const int tangentSign = signWithTolerance(tangentValue, tolerance);
        if (tangentSign == 0) {
            states[i] = ContactState::kFixed;
        } else {
            states[i] = tangentSign > 0 ? ContactState::kRightSlide : ContactState::kLeftSlide;
            strictMargin = std::min(strictMargin, std::abs(tangentValue));
        }
    }
    return strictMargin;
}

/// Indices into the de-duplicated contacts, one per input contact, and the unique contacts.
struct Deduplication {
    std::vector<Contact> unique;
    std::vector<std::size_t> uniqueIndexOf;

    /// The mode of the input contacts from one state per unique contact: duplicates share a letter.
    ContactMode expand(const std::vector<ContactState>& uniqueStates) const {
        std::vector<ContactState> states(uniqueIndexOf.size());
        for (std::size_t i = 0; i < states.size(); ++i) states[i] = uniqueStates[uniqueIndexOf[i]];
        return ContactMode(std::move(states));
    }
};

Deduplication deduplicate(const std::vector<Contact>& contacts_O) {
    Deduplication result;
    result.uniqueIndexOf.reserve(contacts_O.size());
    for (const Contact& contact : contacts_O) {
        std::size_t match = result.unique.size();
        for (std::size_t k = 0; k < result.unique.size(); ++k) {
            if ((contact.point - result.unique[k].point).norm() < kDuplicatePointTolerance &&
                (contact.normal - result.unique[k].normal).norm() < kDuplicateNormalTolerance) {
                match = k;
                break;
            }
        }
        if (match == result.unique.size()) result.unique.push_back(contact);
        result.uniqueIndexOf.push_back(match);
    }
    return result;
}

/// A line through the origin of the plane a_i^perp: its angle phi in [0, pi) from e1 and its unit
/// direction (cos phi, sin phi) in the (e1, e2) coordinates.
struct PlaneLine {
    double angle{0.0};
    Vector2 direction{Vector2::UnitX()};
};

/// Reusable buffers of the per-contact line computation.
struct LineWorkspace {
    std::vector<PlaneLine> lines;
    std::vector<Vector2> merged;  ///< unit directions of the merged lines, by increasing angle
    std::vector<ContactState> states;
};

/// The lines cut in the plane a_i^perp by the other rows, sorted by angle and merged within the
/// tolerance, including the wrap-around pair near 0 and pi (ENUM2D steps 3.2-3.3). Each merged
/// line is the normalised sum of its members' directions; after a wrap-around merge the first one
/// may lie just below angle 0.
void mergedLines(const ScaledRows& rows, std::size_t i, const Vector3& e1, const Vector3& e2, double tolerance,
                 LineWorkspace& workspace) {
    std::vector<PlaneLine>& lines = workspace.lines;
    lines.clear();
    auto addLine = [&](const Vector3& h) {
        const Vector3 d = rows.a[i].cross(h);
        if (d.norm() <= tolerance) return;
        Vector2 direction(d.dot(e1), d.dot(e2));
        direction.normalize();
        if (direction.y() < 0.0 || (direction.y() == 0.0 && direction.x() < 0.0)) direction = -direction;
        lines.push_back(PlaneLine{std::atan2(direction.y(), direction.x()), direction});
    };
    for (std::size_t j = 0; j < rows.a.size(); ++j) {
        if (j != i) addLine(rows.a[j]);
        addLine(rows.b[j]);
    }
    std::sort(lines.begin(), lines.end(), [](const PlaneLine& p, const PlaneLine& q) { return p.angle < q.angle; });

    // Chain-merge lines whose angles differ by at most the tolerance.
    std::vector<Vector2>& merged = workspace.merged;
    merged.clear();
    double previousAngle = 0.0;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        if (k > 0 && lines[k].angle - previousAngle <= tolerance) {
            merged.back() += lines[k].direction;
        } else {
            merged.push_back(lines[k].direction);
        }
        previousAngle = lines[k].angle;
    }
    // Wrap-around: a cluster ending near pi is the same line as the one starting near 0.
    if (merged.size() >= 2 && lines.front().angle + kPi - lines.back().angle <= tolerance) {
        merged.front() -= merged.back();
        merged.pop_back();
    }
    for (Vector2& direction : merged) direction.normalize();
    // b_i always cuts a_i^perp (t is orthogonal to n); only an extreme lever arm against the
    // characteristic length hides that line below the tolerance. Keep the plane's candidates then.
    if (merged.empty()) merged.push_back(Vector2::UnitX());
}

/// Orthonormal basis (e1, e2) of the plane orthogonal to the unit vector a (ENUM2D step 3.1).
void planeBasis(const Vector3& a, Vector3& e1, Vector3& e2) {
    Eigen::Index leastAligned = 0;
    a.cwiseAbs().minCoeff(&leastAligned);
    e1 = a.cross(Vector3::Unit(leastAligned)).normalized();
    e2 = a.cross(e1);
}

/// Unit bisector of the sector swept counter-clockwise from unit x to unit y (angle in (0, pi]):
/// (x + y) + R(-90 deg)(y - x) = 2 (cos + sin)(half angle) * bisector, well conditioned up to pi.
Vector2 sectorBisector(const Vector2& x, const Vector2& y) {
    const Vector2 difference = y - x;
    return (x + y + Vector2(difference.y(), -difference.x())).normalized();
}

/// Converts a scaled twist (v_x, v_y, l * omega) back to a body twist (v_x, v_y, omega).
Twist2 unscaleTwist(const Vector3& V_s, double characteristicLength) {
    return Twist2(V_s.x(), V_s.y(), V_s.z() / characteristicLength);
}

/// The modes of the unique contacts found so far, each with its most robust witness. Few modes
/// arise (tens), so a linear search beats hashing and allocates only for new modes.
class ModeCollector {
public:
    struct Entry {
        std::vector<ContactState> states;
        Vector3 witness_s{Vector3::Zero()};
        double strictMargin{0.0};
    };

    void add(const std::vector<ContactState>& states, double strictMargin, const Vector3& V_s) {
        for (Entry& entry : entries_) {
            if (entry.states != states) continue;
            if (strictMargin > entry.strictMargin) {
                entry.witness_s = V_s;
                entry.strictMargin = strictMargin;
            }
            return;
        }
        entries_.push_back(Entry{states, V_s, strictMargin});
    }

    const std::vector<Entry>& entries() const { return entries_; }

private:
    std::vector<Entry> entries_;
};

/// ENUM2D on de-duplicated contacts, returning modes of those contacts with scaled witnesses.
ModeCollector enumerateUnique(const ScaledRows& rows, double tolerance) {
    ModeCollector collector;
    LineWorkspace workspace;
    const std::size_t n = rows.a.size();
    const Vector3 zero = Vector3::Zero();
    collector.add(std::vector<ContactState>(n, ContactState::kFixed), std::numeric_limits<double>::infinity(), zero);

    // Sum of the feasible candidates, for the all-separate test (ENUM2D step 5(b)).
    Vector3 sigma = Vector3::Zero();
    auto tryCandidate = [&](const Vector3& u) {
        const std::optional<double> strictMargin = classifyScaled(rows, u, tolerance, workspace.states);
        if (!strictMargin) return;
        collector.add(workspace.states, *strictMargin, u);
        sigma += u;
    };
    for (std::size_t i = 0; i < n; ++i) {
        Vector3 e1, e2;
        planeBasis(rows.a[i], e1, e2);
        mergedLines(rows, i, e1, e2, tolerance, workspace);
        const std::vector<Vector2>& lines = workspace.merged;
        for (std::size_t k = 0; k < lines.size(); ++k) {
            // The sector from line k to the next one (the last sector ends at line 0 turned by pi).
            const Vector2& ray = lines[k];
            const Vector2 next = (k + 1 < lines.size()) ? lines[k + 1] : Vector2(-lines.front());
            const Vector2 middle = sectorBisector(ray, next);
            const Vector3 rayDirection = ray.x() * e1 + ray.y() * e2;
            const Vector3 middleDirection = middle.x() * e1 + middle.y() * e2;
            tryCandidate(rayDirection);
            tryCandidate(-rayDirection);
            tryCandidate(middleDirection);
            tryCandidate(-middleDirection);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        bool feasible = true;
        for (std::size_t j = 0; j < n && feasible; ++j) feasible = rows.a[j].dot(rows.a[i]) >= -tolerance;
        if (feasible) sigma += rows.a[i];
    }
    const double sigmaNorm = sigma.norm();
    if (n > 0 && sigmaNorm > 0.0) {
        bool strictlyInside = true;
        for (std::size_t j = 0; j < n && strictlyInside; ++j) {
            strictlyInside = rows.a[j].dot(sigma) > tolerance * sigmaNorm;
        }
        if (strictlyInside) {
            const Vector3 witness_s = sigma / sigmaNorm;
            double strictMargin = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < n; ++j) strictMargin = std::min(strictMargin, rows.a[j].dot(witness_s));
            collector.add(std::vector<ContactState>(n, ContactState::kSeparate), strictMargin, witness_s);
        }
    }
    return collector;
}

}  // namespace

Vector3 normalRow(const Contact& contact_O) {
    return Vector3(contact_O.normal.x(), contact_O.normal.y(), cross2(contact_O.point, contact_O.normal));
}

Vector3 tangentRow(const Contact& contact_O) {
    const Vector2 t = contactTangent(contact_O.normal);
    return Vector3(t.x(), t.y(), cross2(contact_O.point, t));
}

std::vector<EnumeratedMode> enumerateContactModes(const std::vector<Contact>& contacts_O,
                                                  const ModeEnumerationParameters& parameters) {
    validateParameters(parameters);
    for (std::size_t i = 0; i < contacts_O.size(); ++i) validateContact(contacts_O[i], i);

    const Deduplication dedup = deduplicate(contacts_O);
    const ScaledRows rows = buildScaledRows(dedup.unique, parameters.characteristicLength);
    const ModeCollector collector = enumerateUnique(rows, parameters.tolerance);

    // Map the unique contacts' letters back to the input contacts, then sort by letters.
    std::vector<EnumeratedMode> result;
    result.reserve(collector.entries().size());
    for (const ModeCollector::Entry& entry : collector.entries()) {
        result.push_back(
            EnumeratedMode{dedup.expand(entry.states), unscaleTwist(entry.witness_s, parameters.characteristicLength)});
    }
    std::sort(result.begin(), result.end(),
              [](const EnumeratedMode& p, const EnumeratedMode& q) { return p.mode < q.mode; });
    return result;
}

ContactMode classifyTwist(const std::vector<Contact>& contacts_O, const Twist2& V_O,
                          const ModeEnumerationParameters& parameters) {
    validateParameters(parameters);
    for (std::size_t i = 0; i < contacts_O.size(); ++i) validateContact(contacts_O[i], i);
    CMGP_THROW_UNLESS(V_O.allFinite(), "classifyTwist: the twist is not finite");

    // The contacts enumerateContactModes() identifies are classified as one, so the mode is always
    // one of its modes (a near-duplicate 1e-5 m from its twin would otherwise separate by a sliver
    // of the twist while its twin sticks: a mode the enumeration never lists).
    const Deduplication dedup = deduplicate(contacts_O);
    const ScaledRows rows = buildScaledRows(dedup.unique, parameters.characteristicLength);
    const Vector3 V_s(V_O.x(), V_O.y(), V_O.z() * parameters.characteristicLength);
    const double tolerance = parameters.tolerance * V_s.norm();
    std::vector<ContactState> states;
    states.reserve(dedup.unique.size());
    for (std::size_t i = 0; i < dedup.unique.size(); ++i) {
        if (signWithTolerance(rows.a[i].dot(V_s), tolerance) > 0) {
            states.push_back(ContactState::kSeparate);
            continue;
        }
        const int tangentSign = signWithTolerance(rows.b[i].dot(V_s), tolerance);
        if (tangentSign == 0) {
            states.push_back(ContactState::kFixed);
        } else {
            states.push_back(tangentSign > 0 ? ContactState::kRightSlide : ContactState::kLeftSlide);
        }
    }
    return dedup.expand(states);
}

}  // namespace cmgp
