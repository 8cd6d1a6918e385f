#include "cmgp/checker/PlanChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "cmgp/geometry/Contact.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"
#include "cmgp/modes/ContactMode.h"
#include "cmgp/qp/ActiveSetQpSolver.h"

namespace cmgp {

namespace {

// Written and detected contact points closer than this [m] are the same point.
constexpr double kSamePointDistance = 1e-9;

constexpr const char* kRuleStart = "start";
constexpr const char* kRuleEvent = "event";
constexpr const char* kRuleGoal = "goal";
constexpr const char* kRuleFinite = "finite";
constexpr const char* kRulePenetration = "penetration";
constexpr const char* kRuleFingerCount = "finger-count";
constexpr const char* kRuleFingerPenetration = "finger-penetration";
constexpr const char* kRuleFingerOffOutline = "finger-off-outline";
constexpr const char* kRuleFingerForbidden = "finger-forbidden";
constexpr const char* kRuleFingerWorkspace = "finger-workspace";
constexpr const char* kRuleFingersChanged = "fingers-changed";
constexpr const char* kRuleQuasistatic = "quasistatic";
constexpr const char* kRuleRelocatePose = "relocate-pose";
constexpr const char* kRuleRelocateEquilibrium = "relocate-equilibrium";
constexpr const char* kRuleDense = "dense";
constexpr const char* kRuleRest = "rest";
constexpr const char* kRuleLabels = "labels";
constexpr const char* kRuleForces = "forces";

/// Regularisation of the least-residual QP that only sizes the unbalanced wrench for messages
/// (generator magnitudes scaled by the force scale).
constexpr double kResidualRegularization = 1e-8;
constexpr double kMillimetresPerMetre = 1e3;
/// Used as the force scale when the problem has neither weight nor support force [N].
constexpr double kFallbackForceScale = 1.0;

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", value + 0.0);  // + 0.0: -0 prints as 0
    return buffer;
}

std::string precise(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

/// A length given in metres, written in millimetres: "4.85 mm".
std::string millimetres(double metres) { return number(metres * kMillimetresPerMetre) + " mm"; }

std::string point(const Vector2& p) { return "(" + number(p.x()) + ", " + number(p.y()) + ")"; }

std::string poseText(const Pose2& X) {
    return "(" + precise(X.x()) + ", " + precise(X.y()) + ", " + precise(X.theta) + ")";
}

std::string twistText(const Twist2& xi) {
    return "(" + number(xi.x()) + ", " + number(xi.y()) + ", " + number(xi.z()) + ")";
}

/// (dx, dy, wrap(dtheta)) from X1 to X2, world frame.
Vector3 poseDifference(const Pose2& X1, const Pose2& X2) {
    return Vector3(X2.x() - X1.x(), X2.y() - X1.y(), wrapAngle(X2.theta - X1.theta));
}

bool finite(const Vector2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// The first field of the step holding a number that is not finite, e.g. "fingers[1]"; empty when
/// every number is finite.
std::optional<std::string> nonFiniteField(const PlanStep& step) {
    if (!std::isfinite(step.pose.x()) || !std::isfinite(step.pose.y()) || !std::isfinite(step.pose.theta)) {
        return std::string("pose");
    }
    for (std::size_t j = 0; j < step.fingers.size(); ++j) {
        if (step.fingers[j] && !finite(*step.fingers[j])) return "fingers[" + std::to_string(j) + "]";
    }
    for (std::size_t j = 0; j < step.fingerForces.size(); ++j) {
        if (step.fingerForces[j] && !finite(*step.fingerForces[j])) return "finger_forces[" + std::to_string(j) + "]";
    }
    for (std::size_t i = 0; i < step.envContacts.size(); ++i) {
        const PlanContact& contact = step.envContacts[i];
        if (!finite(contact.point) || !finite(contact.normal) || (contact.force && !finite(*contact.force))) {
            return "env_contacts[" + std::to_string(i) + "]";
        }
    }
    return std::nullopt;
}

/// Collects violations, merging a second message for the same (step, rule) into the first.
class ViolationLog {
public:
    void add(std::size_t step, const char* rule, const std::string& message) {
        const auto key = std::make_pair(step, std::string(rule));
        const auto it = index_.find(key);
        if (it != index_.end()) {
            violations_[it->second].message += "; " + message;
            return;
        }
        index_.emplace(key, violations_.size());
        violations_.push_back(PlanViolation{step, rule, message});
    }

    std::vector<PlanViolation> release() {
        std::stable_sort(violations_.begin(), violations_.end(),
                         [](const PlanViolation& a, const PlanViolation& b) { return a.step < b.step; });
        index_.clear();
        return std::move(violations_);
    }

private:
    std::vector<PlanViolation> violations_;
    std::map<std::pair<std::size_t, std::string>, std::size_t> index_;
};

/// The two rows of a contact (docs/mechanics.md 3): v_n = a.xi, v_t = b.xi; a force
/// [normal, tangential] produces the wrench normal a + tangential b.
struct ContactRows {
    Wrench2 a{Wrench2::Zero()};
    Wrench2 b{Wrench2::Zero()};
};

ContactRows contactRows(const Vector2& p_O, const Vector2& n_O) {
    const Vector2 t_O = contactTangent(n_O);
    ContactRows rows;
    rows.a << n_O, cross2(p_O, n_O);
    rows.b << t_O, cross2(p_O, t_O);
    return rows;
}

/// Cone-generator wrenches of the contact forces, with the finger each belongs to (-1: environment).
struct Generators {
    std::vector<Wrench2> wrenches;
    std::vector<int> finger;

    void add(const Wrench2& wrench, int fingerIndex) {
        wrenches.push_back(wrench);
        finger.push_back(fingerIndex);
    }
    /// Both cone edges n +- mu t: any force in the cone.
    void addSticking(const ContactRows& rows, double mu, int fingerIndex) {
        add(rows.a + mu * rows.b, fingerIndex);
        add(rows.a - mu * rows.b, fingerIndex);
    }
    /// The cone edge opposing a slip of sign `slip` (+1: the contact point moves along +t).
    void addSliding(const ContactRows& rows, double mu, double slip) { add(rows.a - slip * mu * rows.b, -1); }
};

/// Outcome of a balance test.
struct Balance {
    bool balanced{false};
    QpStatus status{QpStatus::kOptimal};
    Wrench2 residual{Wrench2::Zero()};  ///< smallest net wrench found [N, N, N m]
};

/// A finger, with its inward normal taken from the outline (object frame).
struct FingerContact {
    int index{0};
    Vector2 point{Vector2::Zero()};
    Vector2 normal{Vector2::UnitX()};
};

/// A candidate pair of rule 3 followed through the motion X1 -> X2 (X2 = X1 at rest).
struct FollowedPair {
    Contact contact_O;       ///< at X1, object frame: the vertex, the pair's normal into the object
    double firstGap{0.0};    ///< signed distance to the edge segment at X1 [m]
    double secondGap{0.0};   ///< the same at X2 [m]
    double slip{0.0};        ///< ContactDetector::pairSlip from X1 to X2 [m], + = right-slide

    /// The larger of the two gaps [m]: the pair may carry force only if it is <= eps_gap.
    double gap() const { return std::max(firstGap, secondGap); }
};

/// The problem's scales, its pairs and the balance tests: what rules 3, 4, 5 and 7 share, and all
/// that restViolation() needs.
class Mechanics {
public:
    Mechanics(const Problem& problem, const PlanCheckerTolerances& tolerances)
        : problem_(problem),
          tolerances_(tolerances),
          // Pairs deeper than eps_pen are still listed (rule 2 reports the penetration).
          detector_(problem.objectPieces, environmentPolygons(problem),
                    ContactDetectorParameters{tolerances.pairingBand, tolerances.pairingBand}),
          object_(ObjectTolerances::forArea(problem.objectOutline.area())),
          length_(std::sqrt(problem.objectOutline.area())),
          forceScale_(forceScale(problem)),
          balanceFraction_(problem.worldType == WorldType::kPlanar ? tolerances.planarBalance
                                                                   : tolerances.verticalBalance) {}

    const ContactDetector& detector() const { return detector_; }
    const ObjectTolerances& object() const { return object_; }
    /// L = sqrt(object area) [m]: torque limits are force limits times this.
    double length() const { return length_; }
    /// The weight (vertical) or the support's max_force (planar) [N].
    double forceScale() const { return forceScale_; }
    /// Rules 3-5 and 7: the largest net force forces may leave [N] (times L: net torque [N m]).
    double balanceTolerance() const { return balanceFraction_ * forceScale_; }
    /// Rule 7: the slack of cone, edge and zero-force conditions [N].
    double declaredForceTolerance() const { return tolerances_.declaredForceTolerance * forceScale_; }

    /// The candidates among `candidates_W` (contacts at X1) within the pairing band of their edge
    /// segment at X1, followed to X2.
    std::vector<FollowedPair> follow(const std::vector<Contact>& candidates_W, const Pose2& X1, const Pose2& X2) const {
        std::vector<FollowedPair> pairs;
        for (const Contact& candidate : candidates_W) {
            if (const std::optional<FollowedPair> pair = followOne(candidate, X1, X2)) pairs.push_back(*pair);
        }
        return pairs;
    }

    /// One candidate followed from X1 to X2; nothing when it lies beyond the pairing band at X1.
    std::optional<FollowedPair> followOne(const Contact& candidate_W, const Pose2& X1, const Pose2& X2) const {
        FollowedPair pair;
        pair.firstGap = detector_.followPair(candidate_W.feature, X1).distance;
        if (pair.firstGap > tolerances_.pairingBand) return std::nullopt;
        pair.secondGap = detector_.followPair(candidate_W.feature, X2).distance;
        pair.slip = detector_.pairSlip(candidate_W.feature, X1, X2);
        pair.contact_O = toObjectFrame(candidate_W, X1);
        return pair;
    }

    bool carriesForce(const FollowedPair& pair) const { return pair.gap() <= object_.gap; }
    /// +1 / -1 when the pair slides along +t / -t (|slip| > eps_slip), 0 when it sticks.
    int slipSign(const FollowedPair& pair) const {
        if (std::abs(pair.slip) <= object_.slip) return 0;
        return pair.slip > 0.0 ? 1 : -1;
    }

    /// The generators of a pair: none across a gap, the cone edge opposing a slip, else the cone.
    void addPair(Generators& generators, const FollowedPair& pair) const {
        if (!carriesForce(pair)) return;
        const ContactRows rows = contactRows(pair.contact_O.point, pair.contact_O.normal);
        const int sign = slipSign(pair);
        if (sign == 0) {
            generators.addSticking(rows, problem_.muEnvironment, -1);
        } else {
            generators.addSliding(rows, problem_.muEnvironment, sign);
        }
    }

    void addFingers(Generators& generators, const std::vector<FingerContact>& fingers) const {
        for (const FingerContact& finger : fingers) {
            generators.addSticking(contactRows(finger.point, finger.normal), problem_.muManipulator, finger.index);
        }
    }

    Vector2 fingerNormal(const Vector2& p_O) const {
        return problem_.objectOutline.at(problem_.objectOutline.project(p_O)).inwardNormal;
    }

    std::vector<FingerContact> fingerContacts(const std::vector<std::optional<Vector2>>& fingers_O) const {
        std::vector<FingerContact> contacts;
        for (std::size_t j = 0; j < fingers_O.size(); ++j) {
            if (fingers_O[j]) {
                contacts.push_back(FingerContact{static_cast<int>(j), *fingers_O[j], fingerNormal(*fingers_O[j])});
            }
        }
        return contacts;
    }

    /// Whether a body displacement is no motion at all (every component within holdTolerance).
    bool atRest(const Twist2& xi) const { return xi.cwiseAbs().maxCoeff() <= tolerances_.holdTolerance; }

    /**
     * The wrench the contact forces must balance during body displacement xi from X_WO: gravity
     * (vertical), or the exact limit-surface support wrench (planar, mechanics.md 5.4); empty in the
     * planar world at rest, where the support supplies whatever is needed inside its limit surface.
     */
    std::optional<Wrench2> externalWrench(const Pose2& X_WO, const Twist2& xi) const {
        if (problem_.worldType == WorldType::kVertical) return gravityWrench(X_WO);
        const double fMax = problem_.supportMaxForce;
        const double c = fMax > 0.0 ? problem_.supportMaxTorque / fMax : 0.0;
        const Vector2& r_G = problem_.centerOfMass;
        const Vector2 v_G = xi.head<2>() + xi.z() * perpendicular(r_G);
        const double norm = std::sqrt(v_G.squaredNorm() + c * c * xi.z() * xi.z());
        if (atRest(xi) || norm == 0.0) return std::nullopt;
        const Vector2 f = -fMax * v_G / norm;
        const double tau_G = -fMax * c * c * xi.z() / norm;
        Wrench2 wrench;
        wrench << f, tau_G + cross2(r_G, f);
        return wrench;
    }

    /// w' A w for a support wrench about the object origin (1 on the limit surface).
    double limitSurfaceValue(const Wrench2& w_O) const {
        const Vector2 f = w_O.head<2>();
        const double tau_G = w_O.z() - cross2(problem_.centerOfMass, f);
        const double forceRatio = problem_.supportMaxForce > 0.0 ? f.norm() / problem_.supportMaxForce : 0.0;
        const double torqueRatio = problem_.supportMaxTorque > 0.0 ? tau_G / problem_.supportMaxTorque : 0.0;
        return std::sqrt(forceRatio * forceRatio + torqueRatio * torqueRatio);
    }

    /// Whether a net wrench is within the balance tolerance: |force| and |torque| / L.
    bool withinBalance(const Wrench2& residual) const {
        const double limit = balanceTolerance();
        return residual.head<2>().norm() <= limit && std::abs(residual.z()) <= limit * length_;
    }

    /**
     * Whether generator magnitudes alpha >= 0 (finger sums within max_normal_force) exist whose net
     * wrench with `external` is within the balance tolerance. Decided by min 1/2 |alpha|^2 over that
     * polytope (magnitudes in units of the force scale W, torques in W L; the disk of net forces is
     * replaced by its inscribed octagon, so an accepted balance is within the limit); when
     * infeasible, a second QP finds the least-squares residual for the message.
     */
    Balance balance(const Generators& generators, const Wrench2& external) {
        const Eigen::DiagonalMatrix<double, 3> toScaled(1.0, 1.0, 1.0 / length_);
        const int n = static_cast<int>(generators.wrenches.size());
        MatrixX G(3, n);
        for (int j = 0; j < n; ++j) G.col(j) = toScaled * generators.wrenches[static_cast<std::size_t>(j)];
        const Vector3 F = toScaled * external / forceScale_;

        Balance result;
        if (n == 0) {
            result.residual = external;
            result.balanced = withinBalance(external);
            return result;
        }
        const auto [bounds, boundValues] = fingerLimits(generators);

        // Octagon rows: |d_i . r_f| <= fraction cos(pi / 8) for d_i at multiples of pi / 4.
        MatrixX D(kOctagonDirections, 3);
        for (int i = 0; i < kOctagonDirections; ++i) {
            const double angle = kPi * i / kOctagonDirections;
            D.row(i) << std::cos(angle), std::sin(angle), 0.0;
        }
        const VectorX forceSlack = VectorX::Constant(kOctagonDirections, balanceFraction_ * std::cos(kPi / 8.0));
        const Vector3 torqueRow(0.0, 0.0, 1.0);
        const int rows = static_cast<int>(bounds.rows()) + 2 * kOctagonDirections + 2;
        QpProblem feasibility;
        feasibility.H = MatrixX::Identity(n, n);
        feasibility.g = VectorX::Zero(n);
        feasibility.A_E = MatrixX::Zero(0, n);
        feasibility.b_E = VectorX::Zero(0);
        feasibility.A_I.resize(rows, n);
        feasibility.A_I << bounds, D * G, -D * G, torqueRow.transpose() * G, -torqueRow.transpose() * G;
        feasibility.b_I.resize(rows);
        feasibility.b_I << boundValues, -D * F - forceSlack, D * F - forceSlack, -F.z() - balanceFraction_,
            F.z() - balanceFraction_;
        const QpResult& solved = solver_.solve(feasibility);
        result.status = solved.status;
        if (solved.optimal()) {
            result.balanced = true;
            result.residual = forceScale_ * (toScaled.inverse() * (G * solved.x + F));
            return result;
        }

        QpProblem leastResidual;
        leastResidual.H = G.transpose() * G + kResidualRegularization * MatrixX::Identity(n, n);
        leastResidual.g = G.transpose() * F;
        leastResidual.A_E = MatrixX::Zero(0, n);
        leastResidual.b_E = VectorX::Zero(0);
        leastResidual.A_I = bounds;
        leastResidual.b_I = boundValues;
        const QpResult& best = solver_.solve(leastResidual);
        const Vector3 residual = best.x.size() == n ? Vector3(G * best.x + F) : F;
        result.residual = forceScale_ * (toScaled.inverse() * residual);
        return result;
    }

    /// "10 N and 0 N m unbalanced (limit 0.05 N, 0.1 N m)", with the QP status if it failed.
    std::string unbalancedText(const Balance& balance) const {
        std::string text = number(balance.residual.head<2>().norm()) + " N and " +
                           number(balance.residual.z()) + " N m unbalanced (limit " + number(balanceTolerance()) +
                           " N, " + number(balanceTolerance() * length_) + " N m)";
        if (balance.status != QpStatus::kInfeasible && balance.status != QpStatus::kOptimal) {
            text += std::string(" [force QP: ") + qpStatusName(balance.status) + "]";
        }
        return text;
    }

    /// Rules 4 and 5: static equilibrium at X_WO with `fingers` and the pairs of `candidates_W`
    /// within eps_gap, all sticking; empty when it holds (always in the planar world).
    std::optional<std::string> staticViolation(const Pose2& X_WO, const std::vector<Contact>& candidates_W,
                                               const std::vector<FingerContact>& fingers) {
        if (problem_.worldType == WorldType::kPlanar) return std::nullopt;
        Generators generators;
        std::size_t touching = 0;
        for (const FollowedPair& pair : follow(candidates_W, X_WO, X_WO)) {
            touching += carriesForce(pair) ? 1 : 0;
            addPair(generators, pair);
        }
        addFingers(generators, fingers);
        const Balance result = balance(generators, gravityWrench(X_WO));
        if (result.balanced) return std::nullopt;
        return std::to_string(fingers.size()) + " finger(s) and " + std::to_string(touching) +
               " environment pair(s) within the gap limit of " + millimetres(object_.gap) + " leave " +
               unbalancedText(result);
    }

    /// The environment contacts at X_WO: every pair within the pairing band (world frame).
    std::vector<Contact> candidates(const Pose2& X_WO) const { return detector_.contacts(X_WO); }

private:
    static constexpr int kOctagonDirections = 4;
    static constexpr double kPi = 3.14159265358979323846;

    static std::vector<Polygon> environmentPolygons(const Problem& problem) {
        std::vector<Polygon> polygons;
        polygons.reserve(problem.environment.size());
        for (const Obstacle& obstacle : problem.environment) polygons.push_back(obstacle.polygon);
        return polygons;
    }

    static double forceScale(const Problem& problem) {
        const double scale = problem.worldType == WorldType::kPlanar && problem.supportMaxForce > 0.0
                                 ? problem.supportMaxForce
                                 : problem.weight();
        return scale > 0.0 ? scale : kFallbackForceScale;
    }

    /// Gravity m g at the centre of mass, object frame of pose X_WO, about the object origin.
    Wrench2 gravityWrench(const Pose2& X_WO) const {
        const Vector2 f_O = X_WO.inverseRotateVector(problem_.mass * problem_.gravity);
        Wrench2 wrench;
        wrench << f_O, cross2(problem_.centerOfMass, f_O);
        return wrench;
    }

    /// alpha >= 0 and, per finger, the sum of its generator magnitudes <= max_normal_force / W.
    std::pair<MatrixX, VectorX> fingerLimits(const Generators& generators) const {
        const int n = static_cast<int>(generators.wrenches.size());
        std::vector<int> limitedFingers;
        if (problem_.fingerMaxNormalForce) {
            for (int finger : generators.finger) {
                if (finger >= 0 &&
                    std::find(limitedFingers.begin(), limitedFingers.end(), finger) == limitedFingers.end()) {
                    limitedFingers.push_back(finger);
                }
            }
        }
        const int limits = static_cast<int>(limitedFingers.size());
        MatrixX bounds = MatrixX::Zero(n + limits, n);
        VectorX values = VectorX::Zero(n + limits);
        bounds.topRows(n).setIdentity();
        for (int l = 0; l < limits; ++l) {
            for (int j = 0; j < n; ++j) {
                if (generators.finger[static_cast<std::size_t>(j)] == limitedFingers[static_cast<std::size_t>(l)]) {
                    bounds(n + l, j) = -1.0;
                }
            }
            values(n + l) = -*problem_.fingerMaxNormalForce / forceScale_;
        }
        return {bounds, values};
    }

    const Problem& problem_;
    PlanCheckerTolerances tolerances_;
    ContactDetector detector_;
    ObjectTolerances object_;
    double length_{1.0};
    double forceScale_{1.0};
    double balanceFraction_{kPlanVerticalBalance};
    ActiveSetQpSolver solver_;
};

/// How the pairs of a move may carry force, for messages.
class PairCensus {
public:
    void add(const FollowedPair& pair, const Mechanics& mechanics) {
        if (!mechanics.carriesForce(pair)) {
            ++apart_;
            nearestApart_ = std::min(nearestApart_, pair.gap());
        } else if (mechanics.slipSign(pair) == 0) {
            ++sticking_;
        } else {
            ++sliding_;
        }
    }

    /// "pairs: 1 sticking, 0 sliding, 2 apart (gap >= 3 mm, limit 1 mm)".
    std::string text(const Mechanics& mechanics) const {
        std::string text = "pairs: " + std::to_string(sticking_) + " sticking, " + std::to_string(sliding_) +
                           " sliding, " + std::to_string(apart_) + " apart";
        if (apart_ > 0) {
            text += " (gap >= " + millimetres(nearestApart_) + ", limit " + millimetres(mechanics.object().gap) + ")";
        }
        return text;
    }

private:
    std::size_t sticking_{0};
    std::size_t sliding_{0};
    std::size_t apart_{0};
    double nearestApart_{std::numeric_limits<double>::infinity()};
};

class Checker {
public:
    Checker(const Problem& problem, const PlanCheckerTolerances& tolerances)
        : problem_(problem), tolerances_(tolerances), mechanics_(problem, tolerances) {}

    PlanCheckReport run(const Plan& plan) {
        PlanCheckReport report;
        report.steps = plan.steps.size();
        report.gapLimit = mechanics_.object().gap;
        if (plan.steps.empty()) {
            log_.add(0, kRuleStart, "the plan has no steps; it must begin at the start pose");
            report.violations = log_.release();
            return report;
        }
        const std::size_t n = plan.steps.size();
        finite_.assign(n, false);
        candidates_W_.assign(n, {});
        for (std::size_t k = 0; k < n; ++k) checkStep(k, plan.steps[k]);
        checkStart(plan.steps.front());
        for (std::size_t k = 1; k < n; ++k) checkTransition(k, plan.steps[k - 1], plan.steps[k]);
        checkRest(plan);
        for (std::size_t k = 0; k < n; ++k) {
            const PlanStep* next = k + 1 < n ? &plan.steps[k + 1] : nullptr;
            checkLabels(k, plan.steps[k], next);
            checkDeclaredForces(k, plan.steps[k], next);
        }
        if (plan.solved && finite_.back() && !problem_.goal.contains(plan.steps.back().pose)) {
            log_.add(n - 1, kRuleGoal,
                     "the plan is marked solved but its last pose " + poseText(plan.steps.back().pose) +
                         " is outside the goal region (normalized distance " +
                         number(problem_.goal.normalizedDistance(plan.steps.back().pose)) + " > 1)");
        }
        report.violations = log_.release();
        report.largestLoadedGap = largestLoadedGap_;
        return report;
    }

private:
    // ---- rule 1 ----

    void checkStart(const PlanStep& first) {
        if (first.event != PlanEvent::kStart) {
            log_.add(
                0, kRuleEvent,
                std::string("the first step has event \"") + planEventName(first.event) + "\", expected \"start\"");
        }
        if (!finite_[0]) return;
        const Vector3 d = poseDifference(problem_.start, first.pose);
        if (d.cwiseAbs().maxCoeff() > tolerances_.startTolerance) {
            log_.add(0, kRuleStart,
                     "the first pose " + poseText(first.pose) + " is not the start pose " + poseText(problem_.start) +
                         ": it differs by (" + number(d.x()) + ", " + number(d.y()) + ", " + number(d.z()) +
                         ") (limit " + number(tolerances_.startTolerance) + " per component)");
        }
    }

    // ---- rule 2 and rule 6 (finite) ----

    void checkStep(std::size_t k, const PlanStep& step) {
        if (k > 0 && step.event == PlanEvent::kStart) {
            log_.add(k, kRuleEvent, "only the first step may have event \"start\"");
        }
        if (step.fingers.size() != static_cast<std::size_t>(problem_.fingerCount)) {
            log_.add(k, kRuleFingerCount,
                     "the step lists " + std::to_string(step.fingers.size()) + " fingers, the problem has " +
                         std::to_string(problem_.fingerCount));
        }
        if (const std::optional<std::string> field = nonFiniteField(step)) {
            log_.add(k, kRuleFinite, *field + " holds a number that is not finite");
            return;
        }
        finite_[k] = true;
        const Pose2& X_WO = step.pose;
        const double maxPenetration = mechanics_.object().penetration;
        const double depth = mechanics_.detector().penetrationDepth(X_WO);
        if (depth > maxPenetration) {
            log_.add(k, kRulePenetration,
                     "the object penetrates the environment by " + millimetres(depth) + " (limit " +
                         millimetres(maxPenetration) + ")");
        }
        for (std::size_t j = 0; j < step.fingers.size(); ++j) {
            if (step.fingers[j]) checkFinger(k, j, *step.fingers[j], X_WO);
        }
        candidates_W_[k] = mechanics_.candidates(X_WO);
    }

    void checkFinger(std::size_t k, std::size_t j, const Vector2& p_O, const Pose2& X_WO) {
        const std::string name = "finger " + std::to_string(j);
        const Vector2 p_W = X_WO.transformPoint(p_O);
        const double maxPenetration = mechanics_.object().penetration;
        const double clearance = mechanics_.detector().fingerClearance(p_W, problem_.fingerRadius);
        if (clearance < -maxPenetration) {
            log_.add(k, kRuleFingerPenetration,
                     name + " (disk of radius " + number(problem_.fingerRadius) + " m at " + point(p_W) +
                         ") penetrates the environment by " + millimetres(-clearance) + " (limit " +
                         millimetres(maxPenetration) + ")");
        }
        const double offOutline = problem_.objectOutline.distance(p_O);
        if (offOutline > tolerances_.onOutlineTolerance) {
            log_.add(k, kRuleFingerOffOutline,
                     name + " at " + point(p_O) + " (object frame) is " + number(offOutline) +
                         " m from the object outline (limit " + number(tolerances_.onOutlineTolerance) + " m)");
        }
        const double slack = tolerances_.onOutlineTolerance;
        for (std::size_t s = 0; s < problem_.forbiddenSegments.size(); ++s) {
            const Segment& segment = problem_.forbiddenSegments[s];
            // On the segment and more than the slack away from both of its ends.
            if (distanceToSegment(p_O, segment.first, segment.second) <= slack &&
                (p_O - segment.first).norm() > slack && (p_O - segment.second).norm() > slack) {
                log_.add(k, kRuleFingerForbidden,
                         name + " at " + point(p_O) + " (object frame) is on forbidden segment " + std::to_string(s) +
                             " " + point(segment.first) + "-" + point(segment.second));
            }
        }
        if (j < problem_.fingerWorkspaces.size()) {
            const Box2& box = problem_.fingerWorkspaces[j];
            if (!box.contains(p_W, tolerances_.onOutlineTolerance)) {
                log_.add(k, kRuleFingerWorkspace,
                         name + " at " + point(p_W) + " (world frame) is outside its workspace [" + point(box.min) +
                             ", " + point(box.max) + "]");
            }
        }
    }

    // ---- rules 3, 4 and 6 (dense) ----

    void checkTransition(std::size_t k, const PlanStep& previous, const PlanStep& step) {
        if (!finite_[k - 1] || !finite_[k]) return;
        const Vector3 d = poseDifference(previous.pose, step.pose);
        const double stepLength = d.cwiseAbs().sum();
        if (stepLength > tolerances_.maxStepLength + tolerances_.stepLengthSlack) {
            log_.add(k, kRuleDense,
                     "the pose moves by |dx| + |dy| + |dtheta| = " + number(stepLength) + " from step " +
                         std::to_string(k - 1) + " (limit " + number(tolerances_.maxStepLength) + ")");
        }
        if (step.event == PlanEvent::kRelocate) {
            checkRelocation(k, previous, step, d);
        } else {
            checkHeldFingers(k, previous, step);
            checkMove(k, previous, step);
        }
    }

    void checkHeldFingers(std::size_t k, const PlanStep& previous, const PlanStep& step) {
        if (previous.fingers.size() != step.fingers.size()) {
            log_.add(k, kRuleFingersChanged, "the number of fingers changed during a move");
        }
        const std::size_t common = std::min(previous.fingers.size(), step.fingers.size());
        for (std::size_t j = 0; j < common; ++j) {
            const auto& before = previous.fingers[j];
            const auto& after = step.fingers[j];
            if (before.has_value() != after.has_value()) {
                log_.add(k, kRuleFingersChanged,
                         "finger " + std::to_string(j) + (before ? " left" : " touched") + " the object during a move");
            } else if (before && (*after - *before).norm() > tolerances_.holdTolerance) {
                log_.add(k, kRuleFingersChanged,
                         "finger " + std::to_string(j) + " moved from " + point(*before) + " to " + point(*after) +
                             " (object frame) by " + number((*after - *before).norm()) + " m during a move (limit " +
                             number(tolerances_.holdTolerance) + " m)");
            }
        }
    }

    /// Rule 3 for the move from step k - 1 (pose X1, its fingers held) to step k (pose X2).
    void checkMove(std::size_t k, const PlanStep& previous, const PlanStep& step) {
        const Pose2& X1 = previous.pose;
        const Pose2& X2 = step.pose;
        const Twist2 xi = logarithm(X1, X2);
        const std::optional<Wrench2> external = mechanics_.externalWrench(X1, xi);
        if (!external) return;  // planar world at rest: the support holds the object

        Generators generators;
        PairCensus census;
        for (const FollowedPair& pair : mechanics_.follow(candidates_W_[k - 1], X1, X2)) {
            census.add(pair, mechanics_);
            mechanics_.addPair(generators, pair);
        }
        const std::vector<FingerContact> fingers = mechanics_.fingerContacts(previous.fingers);
        mechanics_.addFingers(generators, fingers);
        const Balance balance = mechanics_.balance(generators, *external);
        if (!balance.balanced) {
            log_.add(k, kRuleQuasistatic,
                     "no contact forces make the move from step " + std::to_string(k - 1) +
                         " quasi-static (body twist " + twistText(xi) + "; " + census.text(mechanics_) + "; " +
                         std::to_string(fingers.size()) +
                         " finger(s)): the best forces leave " + mechanics_.unbalancedText(balance));
        }
    }

    void checkRelocation(std::size_t k, const PlanStep& previous, const PlanStep& step, const Vector3& d) {
        if (d.cwiseAbs().maxCoeff() > tolerances_.holdTolerance) {
            log_.add(k, kRuleRelocatePose,
                     "the object moved by (" + number(d.x()) + ", " + number(d.y()) + ", " + number(d.z()) +
                         ") during a finger relocation (limit " + number(tolerances_.holdTolerance) + ")");
        }
        std::vector<std::optional<Vector2>> kept(std::min(previous.fingers.size(), step.fingers.size()));
        std::string keptNames;
        for (std::size_t j = 0; j < kept.size(); ++j) {
            const auto& before = previous.fingers[j];
            const auto& after = step.fingers[j];
            if (before && after && (*after - *before).norm() <= tolerances_.holdTolerance) {
                kept[j] = before;
                keptNames += (keptNames.empty() ? "" : ", ") + std::to_string(j);
            }
        }
        const std::optional<std::string> reason =
            mechanics_.staticViolation(step.pose, candidates_W_[k], mechanics_.fingerContacts(kept));
        if (reason) {
            log_.add(k, kRuleRelocateEquilibrium,
                     "the kept fingers [" + keptNames + "] and the environment cannot hold the object: " + *reason);
        }
    }

    // ---- rule 5 ----

    void checkRest(const Plan& plan) {
        const std::size_t last = plan.steps.size() - 1;
        if (finite_[0]) {
            std::vector<std::optional<Vector2>> initial(problem_.initialFingers.begin(), problem_.initialFingers.end());
            const std::optional<std::string> reason = mechanics_.staticViolation(
                plan.steps[0].pose, candidates_W_[0], mechanics_.fingerContacts(initial));
            if (reason) {
                log_.add(0, kRuleRest,
                         "the object is not at rest at the start with the problem's initial fingers: " + *reason);
            }
        }
        if (finite_[last]) {
            const std::optional<std::string> reason = mechanics_.staticViolation(
                plan.steps[last].pose, candidates_W_[last], mechanics_.fingerContacts(plan.steps[last].fingers));
            if (reason) log_.add(last, kRuleRest, "the object is not at rest at the last step: " + *reason);
        }
    }

    // ---- rule 7: what the plan declares ----

    /// The motion a step's labels and forces belong to: to the next step when it is a move, else
    /// none (the step before a relocation and the last step are at rest).
    const PlanStep* motionTarget(std::size_t k, const PlanStep* next) const {
        if (next == nullptr || !finite_[k + 1] || next->event == PlanEvent::kRelocate) return nullptr;
        return next;
    }

    /// The pair a declared contact of step k stands for, followed through the step's motion.
    std::optional<FollowedPair> declaredPair(std::size_t k, const PlanStep& step, const PlanStep* target,
                                             const PlanContact& declared) const {
        const std::optional<std::size_t> match = matchContact(k, declared);
        if (!match) return std::nullopt;
        const Pose2& X2 = target != nullptr ? target->pose : step.pose;
        return mechanics_.followOne(candidates_W_[k][*match], step.pose, X2);
    }

    void checkLabels(std::size_t k, const PlanStep& step, const PlanStep* next) {
        if (!finite_[k]) return;
        const PlanStep* target = motionTarget(k, next);
        const double limit = mechanics_.object().slip;
        for (std::size_t i = 0; i < step.envContacts.size(); ++i) {
            const PlanContact& declared = step.envContacts[i];
            if (declared.mode == ContactState::kSeparate) continue;
            const std::optional<FollowedPair> pair = declaredPair(k, step, target, declared);
            if (!pair) continue;
            const bool fixedSlips = declared.mode == ContactState::kFixed && std::abs(pair->slip) > limit;
            const bool rightGoesLeft = declared.mode == ContactState::kRightSlide && pair->slip < -limit;
            const bool leftGoesRight = declared.mode == ContactState::kLeftSlide && pair->slip > limit;
            if (!fixedSlips && !rightGoesLeft && !leftGoesRight) continue;
            log_.add(k, kRuleLabels,
                     "env_contacts[" + std::to_string(i) + "] is declared " + contactStateName(declared.mode) +
                         " but slips " + millimetres(std::abs(pair->slip)) +
                         (pair->slip > 0.0 ? " along +t" : " along -t") + " to the next step (limit " +
                         millimetres(limit) + (fixedSlips ? ")" : " the other way)"));
        }
    }

    void checkDeclaredForces(std::size_t k, const PlanStep& step, const PlanStep* next) {
        bool present = !step.fingerForces.empty();
        for (const PlanContact& contact : step.envContacts) present = present || contact.force.has_value();
        if (!present || !finite_[k]) return;

        const PlanStep* target = motionTarget(k, next);
        const Twist2 xi = target != nullptr ? logarithm(step.pose, target->pose) : Twist2::Zero();
        const Wrench2 total = declaredFingerWrench(k, step) + declaredEnvironmentWrench(k, step, target);
        checkDeclaredBalance(k, step.pose, xi, total);
    }

    /// Checks the declared finger forces of step k; their net wrench (object frame, about the origin).
    Wrench2 declaredFingerWrench(std::size_t k, const PlanStep& step) {
        const double tolerance = mechanics_.declaredForceTolerance();
        if (!step.fingerForces.empty() && step.fingerForces.size() != step.fingers.size()) {
            log_.add(k, kRuleForces,
                     std::to_string(step.fingerForces.size()) + " finger forces for " +
                         std::to_string(step.fingers.size()) + " fingers");
        }
        Wrench2 total = Wrench2::Zero();
        const std::size_t entries = std::min(step.fingerForces.size(), step.fingers.size());
        for (std::size_t j = 0; j < entries; ++j) {
            const std::string name = "finger " + std::to_string(j);
            const Vector2 force = step.fingerForces[j].value_or(Vector2::Zero());
            if (!step.fingers[j]) {
                if (force.norm() > tolerance) {
                    log_.add(k, kRuleForces,
                             name + " does not touch the object but carries " + number(force.norm()) + " N");
                }
                continue;
            }
            const Vector2& p_O = *step.fingers[j];
            checkCone(k, name, force, problem_.muManipulator);
            if (problem_.fingerMaxNormalForce && force.x() > *problem_.fingerMaxNormalForce + tolerance) {
                log_.add(k, kRuleForces,
                         name + " normal force " + number(force.x()) + " N exceeds max_normal_force " +
                             number(*problem_.fingerMaxNormalForce) + " N");
            }
            const ContactRows rows = contactRows(p_O, mechanics_.fingerNormal(p_O));
            total += force.x() * rows.a + force.y() * rows.b;
        }
        return total;
    }

    /// Checks the declared environment forces of step k against the pairs they stand for, followed
    /// through the motion to `target` (none: at rest); their net wrench on the object.
    Wrench2 declaredEnvironmentWrench(std::size_t k, const PlanStep& step, const PlanStep* target) {
        const double tolerance = mechanics_.declaredForceTolerance();
        const double mu = problem_.muEnvironment;
        Wrench2 total = Wrench2::Zero();
        for (std::size_t i = 0; i < step.envContacts.size(); ++i) {
            const PlanContact& declared = step.envContacts[i];
            if (!declared.force) continue;
            const Vector2& force = *declared.force;
            const bool loaded = force.norm() > tolerance;
            const std::string name = "env_contacts[" + std::to_string(i) + "]";
            const std::optional<FollowedPair> pair = declaredPair(k, step, target, declared);
            if (!pair) {
                if (loaded) {
                    log_.add(k, kRuleForces,
                             name + " at " + point(declared.point) + " carries " + number(force.norm()) +
                                 " N but no object-environment pair within " + millimetres(tolerances_.pairingBand) +
                                 " has that point and normal " + point(declared.normal));
                }
                continue;
            }
            checkCone(k, name, force, mu);
            if (loaded) largestLoadedGap_ = std::max(largestLoadedGap_.value_or(0.0), pair->gap());
            const int sign = slidingSign(declared.mode, *pair, target != nullptr);
            if (declared.mode == ContactState::kSeparate && loaded) {
                log_.add(k, kRuleForces, name + " is declared separate but carries " + number(force.norm()) + " N");
            } else if (!mechanics_.carriesForce(*pair) && loaded) {
                log_.add(k, kRuleForces,
                         name + " carries " + number(force.norm()) + " N across a gap of " +
                             millimetres(pair->gap()) + " (limit " + millimetres(mechanics_.object().gap) + ")");
            } else if (sign != 0 && std::abs(force.y() + sign * mu * force.x()) > tolerance) {
                log_.add(k, kRuleForces,
                         name + " slides along " + (sign > 0 ? "+t" : "-t") + " (declared " +
                             contactStateName(declared.mode) + ", slip " + millimetres(pair->slip) +
                             "): its tangential force must be " + number(-sign * mu * force.x()) + " N, not " +
                             number(force.y()) + " N");
            }
            const ContactRows rows = contactRows(pair->contact_O.point, pair->contact_O.normal);
            total += force.x() * rows.a + force.y() * rows.b;
        }
        return total;
    }

    /// The direction a declared force must oppose (+1: sliding along +t, 0: anywhere in the cone): the
    /// slip of the motion when it exceeds eps_slip, else the declared slide of a moving step (a
    /// controller commanding a slide pushes on the cone edge).
    int slidingSign(ContactState declared, const FollowedPair& pair, bool moving) const {
        const int actual = mechanics_.slipSign(pair);
        if (actual != 0 || !moving) return actual;
        if (declared == ContactState::kRightSlide) return 1;
        if (declared == ContactState::kLeftSlide) return -1;
        return 0;
    }

    void checkDeclaredBalance(std::size_t k, const Pose2& X_WO, const Twist2& xi, const Wrench2& total) {
        if (const std::optional<Wrench2> external = mechanics_.externalWrench(X_WO, xi)) {
            const Wrench2 residual = total + *external;
            if (!mechanics_.withinBalance(residual)) {
                const double limit = mechanics_.balanceTolerance();
                log_.add(k, kRuleForces,
                         "the declared forces leave " + number(residual.head<2>().norm()) + " N and " +
                             number(residual.z()) + " N m unbalanced (limit " + number(limit) + " N, " +
                             number(limit * mechanics_.length()) + " N m)");
            }
            return;
        }
        // Planar world at rest: the support must be able to supply -total.
        const double value = mechanics_.limitSurfaceValue(-total);
        if (value > 1.0 + tolerances_.planarBalance) {
            log_.add(k, kRuleForces,
                     "the declared forces push the resting object with a wrench outside the support's limit "
                     "surface (value " +
                         number(value) + ", limit " + number(1.0 + tolerances_.planarBalance) + ")");
        }
    }

    void checkCone(std::size_t k, const std::string& name, const Vector2& force, double mu) {
        const double tolerance = mechanics_.declaredForceTolerance();
        if (force.x() < -tolerance) {
            log_.add(k, kRuleForces, name + " pulls: normal force " + number(force.x()) + " N < 0");
        } else if (std::abs(force.y()) > mu * force.x() + tolerance) {
            log_.add(k, kRuleForces,
                     name + " force " + point(force) + " N is outside its friction cone (|tangential| <= " +
                         number(mu) + " * normal)");
        }
    }

    /// The candidate (index into candidates_W_[k]) that a declared contact stands for.
    std::optional<std::size_t> matchContact(std::size_t k, const PlanContact& declared) const {
        // Several pairs can share a point (a corner on a corner) with nearly parallel normals:
        // take the closest point, and among points equally close the best-aligned normal.
        std::optional<std::size_t> best;
        double bestDistance = tolerances_.pairingBand;
        double bestCosine = tolerances_.normalMatchCosine;
        const double normalNorm = declared.normal.norm();
        if (normalNorm == 0.0) return best;
        for (std::size_t i = 0; i < candidates_W_[k].size(); ++i) {
            const Contact& candidate = candidates_W_[k][i];
            const double distance = (candidate.point - declared.point).norm();
            const double cosine = candidate.normal.dot(declared.normal) / normalNorm;
            if (distance > tolerances_.pairingBand || cosine < tolerances_.normalMatchCosine) continue;
            const bool closer = distance < bestDistance - kSamePointDistance;
            const bool asClose = std::abs(distance - bestDistance) <= kSamePointDistance;
            if (best && !closer && !(asClose && cosine > bestCosine)) continue;
            best = i;
            bestDistance = distance;
            bestCosine = cosine;
        }
        return best;
    }

    const Problem& problem_;
    PlanCheckerTolerances tolerances_;
    Mechanics mechanics_;
    ViolationLog log_;
    std::optional<double> largestLoadedGap_;  ///< see PlanCheckReport::largestLoadedGap
    std::vector<bool> finite_;
    std::vector<std::vector<Contact>> candidates_W_;  ///< per step: every pair within the pairing band
};
}  // namespace

std::size_t PlanCheckReport::count(const std::string& rule) const {
    return static_cast<std::size_t>(
        std::count_if(violations.begin(), violations.end(), [&](const PlanViolation& v) { return v.rule == rule; }));
}

PlanCheckReport checkPlan(const Problem& problem, const Plan& plan, const PlanCheckerTolerances& tolerances) {
    return Checker(problem, tolerances).run(plan);
}

std::optional<std::string> restViolation(const Problem& problem, const Pose2& X_WO,
                                         const std::vector<std::optional<Vector2>>& fingers_O) {
    Mechanics mechanics(problem, PlanCheckerTolerances{});
    return mechanics.staticViolation(X_WO, mechanics.candidates(X_WO), mechanics.fingerContacts(fingers_O));
}

std::string formatViolation(const PlanViolation& violation) {
    return "step " + std::to_string(violation.step) + ": " + violation.rule + ": " + violation.message;
}

std::string formatSummary(const PlanCheckReport& report) {
    const std::string gap = report.largestLoadedGap ? "; largest gap under force " +
                                                          millimetres(*report.largestLoadedGap) + " (limit " +
                                                          millimetres(report.gapLimit) + ")"
                                                    : "";
    if (report.valid()) return "valid: " + std::to_string(report.steps) + " steps, 0 violations" + gap;
    const std::size_t count = report.violations.size();
    return "invalid: " + std::to_string(count) + (count == 1 ? " violation" : " violations") + " in " +
           std::to_string(report.steps) + " steps" + gap;
}

}  // namespace cmgp
