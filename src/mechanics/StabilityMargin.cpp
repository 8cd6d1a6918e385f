#include "cmgp/mechanics/StabilityMargin.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cmgp/common/Exception.h"

namespace cmgp {
namespace {

/// A normal shorter than this cannot define a contact.
constexpr double kMinimumNormalNorm = 1e-12;
/// Generators whose cross product is below this fraction of |g_j| |g_k| are parallel (no facet).
constexpr double kParallelTolerance = 1e-9;
/// The generators span fewer than 3 dimensions when sigma_3 <= this * sigma_1.
constexpr double kRankTolerance = 1e-9;
constexpr std::size_t kWrenchDimension = 3;

void validateContacts(const std::vector<Contact>& contacts, const char* what) {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        CMGP_THROW_UNLESS(contacts[i].point.allFinite() && contacts[i].normal.allFinite(),
                          "stability margin: " << what << " contact " << i << " has a non-finite point or normal");
        CMGP_THROW_UNLESS(contacts[i].normal.norm() > kMinimumNormalNorm,
                          "stability margin: " << what << " contact " << i << " has a zero normal");
    }
}

void validate(const StabilityMarginInput& input) {
    CMGP_THROW_UNLESS(input.environmentMode.size() == input.environment_O.size(),
                      "stability margin: the environment mode has " << input.environmentMode.size()
                                                                    << " states for " << input.environment_O.size()
                                                                    << " environment contacts");
    CMGP_THROW_UNLESS(std::isfinite(input.muEnvironment) && input.muEnvironment >= 0.0,
                      "stability margin: muEnvironment must be non-negative (got " << input.muEnvironment << ")");
    CMGP_THROW_UNLESS(std::isfinite(input.muManipulator) && input.muManipulator >= 0.0,
                      "stability margin: muManipulator must be non-negative (got " << input.muManipulator << ")");
    CMGP_THROW_UNLESS(std::isfinite(input.maxForce) && input.maxForce > 0.0,
                      "stability margin: maxForce must be positive (got " << input.maxForce << ")");
    CMGP_THROW_UNLESS(std::isfinite(input.characteristicLength) && input.characteristicLength > 0.0,
                      "stability margin: characteristicLength must be positive (got " << input.characteristicLength
                                                                                       << ")");
    CMGP_THROW_UNLESS(input.externalWrench_O.allFinite(), "stability margin: the external wrench is not finite");
    validateContacts(input.environment_O, "environment");
    validateContacts(input.fingers_O, "finger");
}

/// Scaled wrench (f, p x f / L) of force direction f at p, normalised to length F_max.
Wrench2 generator(const Contact& contact, const Vector2& forceDirection, double characteristicLength,
                  double maxForce) {
    const Wrench2 scaled(forceDirection.x(), forceDirection.y(),
                         cross2(contact.point, forceDirection) / characteristicLength);
    return maxForce * scaled / scaled.norm();
}

/// Appends the cone edges n + mu t and n - mu t (fixed contact).
void addFixedGenerators(const Contact& contact, double mu, const StabilityMarginInput& input,
                        std::vector<Wrench2>& generators) {
    const Vector2 n = contact.normal.normalized();
    const Vector2 t = contactTangent(n);
    generators.push_back(generator(contact, n + mu * t, input.characteristicLength, input.maxForce));
    generators.push_back(generator(contact, n - mu * t, input.characteristicLength, input.maxForce));
}

/// Support value of P = F_G + sum [0, g_i] in direction u.
double supportValue(const Vector3& u, const Wrench2& F_G, const std::vector<Wrench2>& generators) {
    double value = u.dot(F_G);
    for (const Wrench2& g : generators) value += std::max(0.0, u.dot(g));
    return value;
}

bool spansThreeDimensions(const std::vector<Wrench2>& generators) {
    if (generators.size() < kWrenchDimension) return false;
    Eigen::Matrix<double, 3, Eigen::Dynamic> G(3, static_cast<Eigen::Index>(generators.size()));
    for (std::size_t i = 0; i < generators.size(); ++i) G.col(static_cast<Eigen::Index>(i)) = generators[i];
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, Eigen::Dynamic>> svd(G);
    const Vector3 sigma = svd.singularValues();
    return sigma(2) > kRankTolerance * sigma(0);
}

}  // namespace

std::vector<Wrench2> stabilityMarginGenerators(const StabilityMarginInput& input) {
    validate(input);
    std::vector<Wrench2> generators;
    generators.reserve(2 * (input.environment_O.size() + input.fingers_O.size()));
    for (std::size_t i = 0; i < input.environment_O.size(); ++i) {
        const Contact& contact = input.environment_O[i];
        const Vector2 n = contact.normal.normalized();
        const Vector2 t = contactTangent(n);
        switch (input.environmentMode[i]) {
            case ContactState::kFixed:
                addFixedGenerators(contact, input.muEnvironment, input, generators);
                break;
            case ContactState::kRightSlide:
                // The material point slides along +t, so friction acts along -t.
                generators.push_back(
                    generator(contact, n - input.muEnvironment * t, input.characteristicLength, input.maxForce));
                break;
            case ContactState::kLeftSlide:
                generators.push_back(
                    generator(contact, n + input.muEnvironment * t, input.characteristicLength, input.maxForce));
                break;
            case ContactState::kSeparate:
                break;
        }
    }
    for (const Contact& finger : input.fingers_O) addFixedGenerators(finger, input.muManipulator, input, generators);
    return generators;
}

double geometricStabilityMargin(const StabilityMarginInput& input) {
    const std::vector<Wrench2> generators = stabilityMarginGenerators(input);
    if (!spansThreeDimensions(generators)) return 0.0;

    const Wrench2 F_G(input.externalWrench_O.x(), input.externalWrench_O.y(),
                      input.externalWrench_O.z() / input.characteristicLength);
    double margin = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < generators.size(); ++j) {
        for (std::size_t k = j + 1; k < generators.size(); ++k) {
            const Vector3 normal = generators[j].cross(generators[k]);
            const double normalNorm = normal.norm();
            if (normalNorm <= kParallelTolerance * generators[j].norm() * generators[k].norm()) continue;
            const Vector3 u = normal / normalNorm;
            for (const Vector3& direction : {u, Vector3(-u)}) {
                const double value = supportValue(direction, F_G, generators);
                if (value <= kStabilityMarginBalanceTolerance) return 0.0;
                margin = std::min(margin, value);
            }
        }
    }
    return margin;
}

}  // namespace cmgp
