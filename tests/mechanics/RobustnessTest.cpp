// Numerical robustness properties over thousands of random inputs near contact, on every reference
// problem and on random contact sets:
// - enumeration never returns an infeasible mode: each witness twist realises its mode (A xi >= 0,
//   classifyTwist(witness) == mode), modes are distinct and the all-fixed mode is always there;
// - the mode QP never returns a wrong "optimal": the velocity rows of the requested mode hold for
//   the returned twist, the forces lie in their cones and balance gravity (or the limit-surface
//   support) within a small residual, every number is finite, and infeasible answers carry V = 0;
// - forward integration never returns a penetrating state (the integrator's back-off window,
//   1e-4 m, far inside the plan's 2e-3 m), a finger disk penetrating beyond its tolerance, or a step
//   longer than the plan's 0.25 in |dx| + |dy| + |dtheta|.
// Poses near contact come from bisection on the exact signed distance along random directions
// (translations and rotations) from clear poses, with gaps from exactly touching to 5e-3 m.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/mechanics/ManipulationModel.h"
#include "cmgp/mechanics/ModeQp.h"
#include "cmgp/common/PlanTolerances.h"
#include "cmgp/modes/ModeEnumeration.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr unsigned kSeed = 20210530;
constexpr double kMaxGap = 5e-3;              // largest gap of a generated near-contact pose [m]
constexpr int kPosesPerProblem = 400;         // near-contact poses per reference problem
constexpr int kModesPerPose = 4;              // mode QPs per pose (random modes of its contacts)
constexpr int kIntegrationEvery = 4;          // one forward integration every this many poses
constexpr std::size_t kIntegrationSteps = 40; // step budget of those integrations
constexpr double kSignTolerance = 1e-6;       // on unit-normalised rows and twists
constexpr double kDuplicateTolerance = 1e-4;  // enumeration's duplicate-contact tolerance
constexpr double kResidualTolerance = 1e-6;   // equilibrium residual, times W (and W l)

double l1Step(const Pose2& a, const Pose2& b) {
    return std::abs(b.x() - a.x()) + std::abs(b.y() - a.y()) + std::abs(wrapAngle(b.theta - a.theta));
}

// (v_x, v_y, l omega) / |.|, or zero.
Vector3 unitScaled(const Vector3& row, double l) {
    const Vector3 scaled(row.x(), row.y(), row.z() / l);
    return scaled.norm() > 0.0 ? Vector3(scaled / scaled.norm()) : Vector3::Zero();
}
double weightedNorm(const Twist2& V, double l) { return Vector3(V.x(), V.y(), l * V.z()).norm(); }
Vector3 unitTwist(const Twist2& V, double l) {
    const Vector3 scaled(V.x(), V.y(), l * V.z());
    return scaled.norm() > 0.0 ? Vector3(scaled / scaled.norm()) : Vector3::Zero();
}

// A witness realises its mode: no contact penetrates, separating contacts open, the others keep
// contact and slide (or stick) as their letter says (within 1e-6 on unit rows), and classifyTwist
// gives the mode back. With `nearDuplicates` the check is the one the enumeration promises for
// contacts within 1e-4 of each other (point and normal): they get the letters of the first of them
// and its witness, so the others realise the mode only within that tolerance (a copy tilted by 1e-8
// may stay touching where the first opens by 1e-8), and classifyTwist (tolerance 1e-9) may label
// them differently.
::testing::AssertionResult witnessRealisesMode(const std::vector<Contact>& contacts_O, const EnumeratedMode& m,
                                               const ModeEnumerationParameters& parameters, bool nearDuplicates) {
    const double l = parameters.characteristicLength;
    const Vector3 w = unitTwist(m.witness, l);
    const double slack = nearDuplicates ? kDuplicateTolerance : kSignTolerance;
    const double open = nearDuplicates ? -slack : 0.0;  // what a separating contact must exceed
    if (!m.witness.allFinite()) return ::testing::AssertionFailure() << "non-finite witness";
    for (std::size_t i = 0; i < contacts_O.size(); ++i) {
        const double vn = unitScaled(normalRow(contacts_O[i]), l).dot(w);
        const double vt = unitScaled(tangentRow(contacts_O[i]), l).dot(w);
        const ContactState s = m.mode[i];
        bool ok = vn >= -slack;
        if (s == ContactState::kSeparate) ok = ok && vn > open;
        if (s != ContactState::kSeparate) ok = ok && std::abs(vn) <= slack;
        if (s == ContactState::kFixed) ok = ok && std::abs(vt) <= slack;
        if (s == ContactState::kRightSlide) ok = ok && vt > open;
        if (s == ContactState::kLeftSlide) ok = ok && vt < -open;
        if (!ok) {
            return ::testing::AssertionFailure() << "mode " << m.mode.toString() << " contact " << i << ": v_n " << vn
                                                 << ", v_t " << vt << ", witness " << m.witness.transpose();
        }
    }
    if (!nearDuplicates && classifyTwist(contacts_O, m.witness, parameters) != m.mode) {
        return ::testing::AssertionFailure() << "mode " << m.mode.toString() << ": the witness classifies as "
                                             << classifyTwist(contacts_O, m.witness, parameters).toString();
    }
    return ::testing::AssertionSuccess();
}

// Every enumerated mode is realised by its witness; modes are distinct; all-fixed is present.
::testing::AssertionResult enumerationIsSound(const std::vector<Contact>& contacts_O,
                                              const ModeEnumerationParameters& parameters, std::size_t* modeCount,
                                              bool nearDuplicates = false) {
    const std::vector<EnumeratedMode> modes = enumerateContactModes(contacts_O, parameters);
    *modeCount += modes.size();
    std::set<std::string> seen;
    bool allFixed = false;
    for (const EnumeratedMode& m : modes) {
        if (m.mode.size() != contacts_O.size()) return ::testing::AssertionFailure() << "mode of the wrong size";
        if (!seen.insert(m.mode.toString()).second) {
            return ::testing::AssertionFailure() << "duplicate mode " << m.mode.toString();
        }
        allFixed = allFixed || std::all_of(m.mode.states().begin(), m.mode.states().end(),
                                           [](ContactState s) { return s == ContactState::kFixed; });
        const ::testing::AssertionResult realised = witnessRealisesMode(contacts_O, m, parameters, nearDuplicates);
        if (!realised) return realised;
    }
    if (!allFixed) return ::testing::AssertionFailure() << "the all-fixed mode (zero twist) is missing";
    return ::testing::AssertionSuccess();
}

// The returned twist satisfies the requested mode's velocity rows with the depth terms (contacting:
// a.V = -beta d, separating: a.V >= -beta d; fixed: b.V = 0; sliding: b.V of the right sign), unless
// `checkVelocity` is false (static equilibrium: V = 0 whatever the gaps); the forces lie in their
// cones and balance the object, and everything is finite.
::testing::AssertionResult qpResultIsPhysical(const MechanicsModel& model, const ModeQpParameters& qpParameters,
                                              const Pose2& X_WO, const std::vector<Contact>& env_O,
                                              const ContactMode& mode, const std::vector<Contact>& fingers_O,
                                              const Twist2& V_d, const ModeQpResult& r, bool checkVelocity = true) {
    const double l = model.characteristicLength;
    const double W = model.forceScale;
    if (!r.V_O.allFinite()) return ::testing::AssertionFailure() << "non-finite twist";
    if (!r.feasible()) {
        if (!r.V_O.isZero()) return ::testing::AssertionFailure() << "an infeasible answer moves";
        return ::testing::AssertionSuccess();
    }
    if (r.environmentForces.size() != env_O.size() || r.fingerForces.size() != fingers_O.size()) {
        return ::testing::AssertionFailure() << "force lists of the wrong size";
    }
    const double scale = std::max(Vector3(r.V_O.x(), r.V_O.y(), l * r.V_O.z()).norm(),
                                  Vector3(V_d.x(), V_d.y(), l * V_d.z()).norm());
    const double velocityTolerance = kSignTolerance * scale + 1e-9 * l;
    const double beta = qpParameters.depthGain;
    const double forceTolerance = 1e-8 * W;
    Wrench2 total = model.worldType == WorldType::kVertical ? gravityWrench(model, X_WO) : supportWrench(model, r.V_O);
    for (std::size_t i = 0; i < env_O.size(); ++i) {
        const double vn = normalRow(env_O[i]).dot(r.V_O) + beta * env_O[i].distance;
        const double vt = tangentRow(env_O[i]).dot(r.V_O);
        const ContactState s = mode[i];
        const Vector2 f = r.environmentForces[i];
        const double mu = model.muEnvironment;
        bool velocityOk = !checkVelocity || vn >= -velocityTolerance;
        if (checkVelocity) {
            if (isContacting(s)) velocityOk = velocityOk && std::abs(vn) <= velocityTolerance;
            if (s == ContactState::kFixed) velocityOk = velocityOk && std::abs(vt) <= velocityTolerance;
            if (s == ContactState::kRightSlide) velocityOk = velocityOk && vt >= -velocityTolerance;
            if (s == ContactState::kLeftSlide) velocityOk = velocityOk && vt <= velocityTolerance;
        }
        bool forceOk = f.allFinite() && f.x() >= -forceTolerance;
        if (s == ContactState::kSeparate) forceOk = forceOk && f.norm() <= forceTolerance;
        if (s == ContactState::kFixed) forceOk = forceOk && std::abs(f.y()) <= mu * f.x() + forceTolerance;
        // Sliding: friction on the cone edge, opposing the slip along +t (right) or -t (left).
        if (s == ContactState::kRightSlide) forceOk = forceOk && std::abs(f.y() + mu * f.x()) <= forceTolerance;
        if (s == ContactState::kLeftSlide) forceOk = forceOk && std::abs(f.y() - mu * f.x()) <= forceTolerance;
        if (!velocityOk || !forceOk) {
            return ::testing::AssertionFailure() << "mode " << mode.toString() << " contact " << i << ": v_n + beta d "
                                                 << vn << ", v_t " << vt << ", force " << f.transpose() << ", V "
                                                 << r.V_O.transpose();
        }
        total += contactWrench(env_O[i], f);
    }
    for (std::size_t j = 0; j < fingers_O.size(); ++j) {
        const Vector2 f = r.fingerForces[j];
        const bool ok = f.allFinite() && f.x() >= -forceTolerance &&
                        std::abs(f.y()) <= model.muManipulator * f.x() + forceTolerance &&
                        (!model.fingerMaxNormalForce || f.x() <= *model.fingerMaxNormalForce + forceTolerance);
        if (!ok) return ::testing::AssertionFailure() << "finger " << j << " force " << f.transpose();
        total += contactWrench(fingers_O[j], f);
    }
    const Vector3 residual(total.x() / W, total.y() / W, total.z() / (W * l));
    if (!(residual.norm() <= kResidualTolerance)) {
        return ::testing::AssertionFailure() << "mode " << mode.toString() << ": net wrench / W "
                                             << residual.transpose() << " (V " << r.V_O.transpose() << ")";
    }
    return ::testing::AssertionSuccess();
}

/// Random poses at a small gap from the environment, for one problem.
class NearContactSampler {
public:
    NearContactSampler(const Problem& problem, const ContactDetector& detector, std::mt19937& rng)
        : problem_(problem), detector_(detector), rng_(rng), l_(problem.characteristicLength()) {}

    /// A pose whose signed distance to the environment is in [0, kMaxGap] (a quarter exactly
    /// touching, within 1e-12 m), reached from a clear pose by translating or rotating.
    std::optional<Pose2> sample() {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const auto& b = problem_.bounds;
        for (int attempt = 0; attempt < kAttempts; ++attempt) {
            const Pose2 clear(b[0].first + unit(rng_) * (b[0].second - b[0].first),
                              b[1].first + unit(rng_) * (b[1].second - b[1].first),
                              b[2].first + unit(rng_) * (b[2].second - b[2].first));
            if (detector_.signedDistance(clear, kMaxGap) < kMaxGap) continue;
            // Direction of approach: a translation (unit xy) or a rotation about the origin.
            const bool rotate = unit(rng_) < kRotationShare;
            const double angle = 2.0 * kPi * unit(rng_);
            const Vector3 direction = rotate ? Vector3(0.0, 0.0, unit(rng_) < 0.5 ? 1.0 / l_ : -1.0 / l_)
                                             : Vector3(std::cos(angle), std::sin(angle), 0.0);
            const auto along = [&](double t) {
                return Pose2(clear.x() + t * direction.x(), clear.y() + t * direction.y(),
                             clear.theta + t * direction.z());
            };
            // March until the object penetrates, then bisect onto the requested gap.
            double lo = 0.0, hi = -1.0;
            for (double t = kMarch * l_; t <= kMaxTravel * l_; t += kMarch * l_) {
                if (detector_.signedDistance(along(t), kMaxGap) < 0.0) {
                    hi = t;
                    break;
                }
                lo = t;
            }
            if (hi < 0.0) continue;
            const double gap = unit(rng_) < kTouchingShare ? 0.0 : kMaxGap * unit(rng_);
            for (int it = 0; it < kBisections; ++it) {
                const double mid = 0.5 * (lo + hi);
                (detector_.signedDistance(along(mid), kMaxGap) >= gap ? lo : hi) = mid;
            }
            const Pose2 touching = along(lo);
            return unit(rng_) < kPivotShare ? pivotOntoSecondContact(touching, unit(rng_) < 0.5 ? 1.0 : -1.0) : touching;
        }
        return std::nullopt;
    }

private:
    /// Rotates `X` about its first contact point (direction `sign`, else the other) until a second
    /// contact touches: corner-and-face and two-corner configurations. `X` when neither works.
    Pose2 pivotOntoSecondContact(const Pose2& X, double sign) const {
        const std::vector<Contact> contacts = detector_.contacts(X);
        if (contacts.empty()) return X;
        const Vector2 p = contacts.front().point;
        for (const double direction : {sign, -sign}) {
            const auto pivoted = [&](double angle) {
                const double c = std::cos(direction * angle), s = std::sin(direction * angle);
                const Vector2 r = X.translation - p;
                return Pose2(p + Vector2(c * r.x() - s * r.y(), s * r.x() + c * r.y()), X.theta + direction * angle);
            };
            if (detector_.signedDistance(pivoted(kPivotProbe), kMaxGap) < -kPivotProbe * l_) continue;
            double lo = 0.0, hi = -1.0;
            for (double angle = kPivotStep; angle <= kMaxPivot; angle += kPivotStep) {
                if (detector_.penetrationDepth(pivoted(angle)) > kPivotDepth) {
                    hi = angle;
                    break;
                }
                lo = angle;
            }
            if (hi < 0.0) continue;
            for (int it = 0; it < kBisections; ++it) {
                const double mid = 0.5 * (lo + hi);
                (detector_.penetrationDepth(pivoted(mid)) > kPivotDepth ? hi : lo) = mid;
            }
            return pivoted(lo);
        }
        return X;
    }

    static constexpr int kAttempts = 50;
    static constexpr int kBisections = 60;
    static constexpr double kRotationShare = 0.3;
    static constexpr double kTouchingShare = 0.25;
    static constexpr double kMarch = 0.05;     // march step, times l
    static constexpr double kMaxTravel = 6.0;  // march range, times l
    static constexpr double kPivotShare = 0.5;   // poses pivoted onto a second contact
    static constexpr double kPivotProbe = 1e-3;  // [rad]: a first small rotation must not dig in
    static constexpr double kPivotStep = 0.02;   // [rad]
    static constexpr double kMaxPivot = 1.6;     // [rad]
    static constexpr double kPivotDepth = 5e-5;  // [m]: penetration that marks the second contact

    const Problem& problem_;
    const ContactDetector& detector_;
    std::mt19937& rng_;
    double l_;
};

// Random fingers clear of the environment at X, each within its workspace: fingers 0 to k - 1 on
// the object for a random k, the others off.
FingerContacts randomFingers(const ManipulationModel& model, const Pose2& X, std::mt19937& rng) {
    FingerContacts fingers(static_cast<std::size_t>(model.problem().fingerCount));
    const auto& arcs = model.allowedArcs();
    std::uniform_int_distribution<std::size_t> pickArc(0, arcs.size() - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> count(0, model.problem().fingerCount);
    const int wanted = count(rng);
    for (int finger = 0; finger < wanted; ++finger) {
        for (int attempt = 0; attempt < 20; ++attempt) {
            const auto& arc = arcs[pickArc(rng)];
            const double s = arc.first + unit(rng) * (arc.second - arc.first);
            if (model.fingerPlacementValid(static_cast<unsigned>(finger), s, X)) {
                fingers[static_cast<std::size_t>(finger)] = model.fingerContact(s);
                break;
            }
        }
        if (!fingers[static_cast<std::size_t>(finger)]) break;
    }
    return fingers;
}

struct Tally {
    std::size_t poses{0}, contacts{0}, modes{0}, qpSolves{0}, qpFeasible{0}, integrations{0}, steps{0};
    double maxPenetration{0.0}, maxFingerPenetration{0.0}, maxStep{0.0};
};

class ReferenceProblemRobustness : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceProblemRobustness, EnumerationQpAndIntegrationKeepTheirInvariants) {
    const ManipulationModel model(loadProblem(test::problemPath(GetParam())));
    const Problem& problem = model.problem();
    const ContactDetector& detector = model.detector();
    const ModeEnumerationParameters& enumeration = model.parameters().enumeration;
    ModeQp qp(model.mechanics(), model.parameters().modeQp);
    const ForwardIntegrator& integrator = model.integrator();
    ManipulationData data = model.createData();
    const double l = problem.characteristicLength();
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    NearContactSampler sampler(problem, detector, rng);
    Tally tally;

    for (int trial = 0; trial < kPosesPerProblem; ++trial) {
        const std::optional<Pose2> sampled = sampler.sample();
        if (!sampled) continue;
        const Pose2 X = *sampled;
        ++tally.poses;
        const std::vector<Contact> contacts_W = detector.contacts(X);
        const std::vector<Contact> contacts_O = toObjectFrame(contacts_W, X);
        tally.contacts += contacts_O.size();
        ASSERT_TRUE(enumerationIsSound(contacts_O, enumeration, &tally.modes)) << "pose " << X.vector().transpose();
        const std::vector<EnumeratedMode> modes = enumerateContactModes(contacts_O, enumeration);
        const FingerContacts placement = randomFingers(model, X, rng);
        const std::vector<Contact> fingers = placedContacts(placement);

        std::uniform_int_distribution<std::size_t> pickMode(0, modes.size() - 1);
        for (int k = 0; k < kModesPerPose; ++k) {
            const EnumeratedMode& m = modes[pickMode(rng)];
            Twist2 V_d = 0.1 * Twist2(l * unit(rng), l * unit(rng), unit(rng));
            // The first draw heads along the mode's witness (a motion the mode admits).
            if (k == 0 && !m.witness.isZero()) V_d = 0.1 * l * m.witness / weightedNorm(m.witness, l);
            const ModeQpResult r = qp.closestFeasibleVelocity(X, contacts_O, m.mode, fingers, V_d);
            ++tally.qpSolves;
            tally.qpFeasible += r.feasible() ? 1 : 0;
            ASSERT_TRUE(qpResultIsPhysical(model.mechanics(), qp.parameters(), X, contacts_O, m.mode, fingers, V_d, r))
                << "pose " << X.vector().transpose() << ", " << fingers.size() << " fingers";
        }
        const ModeQpResult rest = qp.staticEquilibrium(X, contacts_O, fingers);
        const ContactMode allFixed(std::vector<ContactState>(contacts_O.size(), ContactState::kFixed));
        ASSERT_TRUE(qpResultIsPhysical(model.mechanics(), qp.parameters(), X, contacts_O, allFixed, fingers,
                                       Twist2::Zero(), rest, false));

        if (trial % kIntegrationEvery != 0) continue;
        const EnumeratedMode& m = modes[pickMode(rng)];
        const Pose2 target(X.x() + l * unit(rng), X.y() + l * unit(rng), X.theta + unit(rng));
        const IntegrationResult result = integrator.integrate(data, X, m.mode, placement, target, kIntegrationSteps);
        ++tally.integrations;
        tally.steps += result.steps();
        ASSERT_FALSE(result.path.empty());
        for (std::size_t s = 0; s < result.path.size(); ++s) {
            const Pose2& pose = result.path[s].pose;
            ASSERT_TRUE(pose.vector().allFinite());
            const double depth = detector.penetrationDepth(pose);
            tally.maxPenetration = std::max(tally.maxPenetration, depth);
            EXPECT_LE(depth, ObjectTolerances::forArea(problem.objectOutline.area()).penetration) << "state " << s << " from " << X.vector().transpose();
            for (const Contact& finger : fingers) {
                const double clearance = detector.fingerClearance(pose.transformPoint(finger.point), problem.fingerRadius);
                tally.maxFingerPenetration = std::max(tally.maxFingerPenetration, -clearance);
            }
            if (s > 0) tally.maxStep = std::max(tally.maxStep, l1Step(result.path[s - 1].pose, pose));
        }
    }
    // The integrator's own bounds: back-off window 1e-4 m, finger tolerance 1e-3 m, steps of 0.2.
    const ForwardIntegratorParameters& p = integrator.parameters();
    EXPECT_LE(tally.maxPenetration, p.backoffWindow + 1e-9);
    EXPECT_LE(tally.maxFingerPenetration, p.fingerTolerance + 1e-9);
    EXPECT_LE(tally.maxStep, std::min(p.maxStepL1, kPlanMaxStepLength) + 1e-9);
    // Enough of everything was exercised for the properties to mean something.
    EXPECT_GT(tally.poses, static_cast<std::size_t>(kPosesPerProblem / 2));
    EXPECT_GT(tally.contacts, tally.poses / 2);
    EXPECT_GT(tally.qpFeasible, 0u);
    EXPECT_GT(tally.steps, 0u);
    RecordProperty("poses", static_cast<int>(tally.poses));
    RecordProperty("qp_solves", static_cast<int>(tally.qpSolves));
    RecordProperty("integration_steps", static_cast<int>(tally.steps));
    std::cout << GetParam() << ": " << tally.poses << " poses, " << tally.contacts << " contacts, " << tally.modes
              << " modes, " << tally.qpSolves << " QPs (" << tally.qpFeasible << " feasible), " << tally.integrations
              << " integrations, " << tally.steps << " steps; max penetration " << tally.maxPenetration
              << " m, max finger penetration " << tally.maxFingerPenetration << " m, max step " << tally.maxStep
              << "\n";
}

INSTANTIATE_TEST_SUITE_P(ReferenceProblems, ReferenceProblemRobustness,
                         ::testing::Values("01_move_and_pivot_block", "02_pick_up_blade", "03_unpacking",
                                           "04_block_up_cliff", "05_obstacle_course", "06_inhand_t_shape",
                                           "07_narrow_passage_pushing"));

// A random contact on the boundary of the box [-h, h]^2: a point on a random edge, normal into the
// box, sometimes a corner (two normals at one point).
Contact randomBoxContact(std::mt19937& rng, const Vector2& half) {
    std::uniform_int_distribution<int> side(0, 3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> share(0.0, 1.0);
    const double u = share(rng) < 0.2 ? (share(rng) < 0.5 ? -1.0 : 1.0) : unit(rng);  // corners
    Contact c;
    switch (side(rng)) {
        case 0:
            c.point = Vector2(half.x() * u, -half.y());
            c.normal = Vector2(0.0, 1.0);
            break;
        case 1:
            c.point = Vector2(half.x(), half.y() * u);
            c.normal = Vector2(-1.0, 0.0);
            break;
        case 2:
            c.point = Vector2(half.x() * u, half.y());
            c.normal = Vector2(0.0, -1.0);
            break;
        default:
            c.point = Vector2(-half.x(), half.y() * u);
            c.normal = Vector2(1.0, 0.0);
            break;
    }
    return c;
}

// Random contact sets of 1 to 6 contacts, including hard cases: exact duplicates, near-duplicates
// (1e-9 apart), normals tilted by tiny angles, and general random points and unit normals.
TEST(EnumerationRobustness, RandomContactSetsGiveRealisableModesOnly) {
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> share(0.0, 1.0);
    std::uniform_int_distribution<int> size(1, 6);
    constexpr int kSets = 5000;
    std::size_t modeCount = 0;
    for (int trial = 0; trial < kSets; ++trial) {
        const Vector2 half(0.2 + share(rng), 0.2 + share(rng));
        std::vector<Contact> contacts;
        const int n = size(rng);
        bool nearDuplicates = false;  // inexact copies (moved by 1e-9 or tilted by 1e-7)
        for (int i = 0; i < n; ++i) {
            const double kind = share(rng);
            if (kind < 0.15 && !contacts.empty()) {
                contacts.push_back(contacts[static_cast<std::size_t>(share(rng) * contacts.size()) % contacts.size()]);
                if (share(rng) < 0.5) {
                    contacts.back().point += Vector2(1e-9 * unit(rng), 1e-9 * unit(rng));
                    nearDuplicates = true;
                }
            } else if (kind < 0.3) {
                Contact c;
                c.point = Vector2(half.x() * unit(rng), half.y() * unit(rng));
                const double angle = 3.14159265358979323846 * unit(rng);
                c.normal = Vector2(std::cos(angle), std::sin(angle));
                contacts.push_back(c);
            } else {
                Contact c = randomBoxContact(rng, half);
                if (share(rng) < 0.3) {
                    const double tilt = 1e-7 * unit(rng);
                    c.normal = Vector2(std::cos(tilt) * c.normal.x() - std::sin(tilt) * c.normal.y(),
                                       std::sin(tilt) * c.normal.x() + std::cos(tilt) * c.normal.y());
                    nearDuplicates = true;
                }
                contacts.push_back(c);
            }
        }
        ModeEnumerationParameters parameters;
        parameters.characteristicLength = half.norm();
        const ::testing::AssertionResult sound = enumerationIsSound(contacts, parameters, &modeCount, nearDuplicates);
        if (!sound) {
            std::ostringstream set;
            set.precision(17);
            for (const Contact& c : contacts) set << "\n  p " << c.point.transpose() << "  n " << c.normal.transpose();
            FAIL() << sound.message() << "\nset " << trial << ", l = " << half.norm() << ":" << set.str();
        }
    }
    EXPECT_GT(modeCount, static_cast<std::size_t>(kSets));
}

}  // namespace
}  // namespace cmgp
