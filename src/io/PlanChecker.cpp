#include "cmgp/io/PlanChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
constexpr const char* kRuleForces = "forces";

/// Regularisation of the least-residual QP that only sizes the unbalanced wrench for messages
/// (generator magnitudes scaled by the force scale).
constexpr double kResidualRegularization = 1e-8;
/// Used as the force scale when the problem has neither weight nor support force [N].
constexpr double kFallbackForceScale = 1.0;

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", value);
    return buffer;
}

std::string precise(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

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

class Checker {
public:
    Checker(const Problem& problem, const PlanCheckerTolerances& tolerances)
        : problem_(problem),
          tolerances_(tolerances),
          detector_(problem.objectPieces, environmentPolygons(problem),
                    ContactDetectorParameters{tolerances.pairingBand, tolerances.maxPenetration}),
          length_(problem.characteristicLength()),
          forceScale_(forceScale(problem)) {}

    PlanCheckReport run(const Plan& plan) {
        PlanCheckReport report;
        report.steps = plan.steps.size();
        if (plan.steps.empty()) {
            log_.add(0, kRuleStart, "the plan has no steps; it must begin at the start pose");
            report.violations = log_.release();
            return report;
        }
        const std::size_t n = plan.steps.size();
        finite_.assign(n, false);
        contacts_W_.assign(n, {});
        contacts_O_.assign(n, {});
        for (std::size_t k = 0; k < n; ++k) checkStep(k, plan.steps[k]);
        checkStart(plan.steps.front());
        for (std::size_t k = 1; k < n; ++k) checkTransition(k, plan.steps[k - 1], plan.steps[k]);
        for (std::size_t k = 0; k < n; ++k) {
            checkWrittenForces(k, plan.steps[k], k + 1 < n ? &plan.steps[k + 1] : nullptr);
        }
        if (plan.solved && finite_.back() && !problem_.goal.contains(plan.steps.back().pose)) {
            log_.add(n - 1, kRuleGoal,
                     "the plan is marked solved but its last pose " + poseText(plan.steps.back().pose) +
                         " is outside the goal region (normalized distance " +
                         number(problem_.goal.normalizedDistance(plan.steps.back().pose)) + " > 1)");
        }
        report.violations = log_.release();
        return report;
    }

private:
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

    // ---- rule 2 and rule 5 (finite) ----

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
        const double depth = detector_.penetrationDepth(X_WO);
        if (depth > tolerances_.maxPenetration) {
            log_.add(k, kRulePenetration,
                     "the object penetrates the environment by " + number(depth) + " m (limit " +
                         number(tolerances_.maxPenetration) + " m)");
        }
        for (std::size_t j = 0; j < step.fingers.size(); ++j) {
            if (step.fingers[j]) checkFinger(k, j, *step.fingers[j], X_WO);
        }
        contacts_W_[k] = detector_.contacts(X_WO);
        contacts_O_[k] = toObjectFrame(contacts_W_[k], X_WO);
    }

    void checkFinger(std::size_t k, std::size_t j, const Vector2& p_O, const Pose2& X_WO) {
        const std::string name = "finger " + std::to_string(j);
        const Vector2 p_W = X_WO.transformPoint(p_O);
        const double clearance = detector_.fingerClearance(p_W, problem_.fingerRadius);
        if (clearance < -tolerances_.maxPenetration) {
            log_.add(k, kRuleFingerPenetration,
                     name + " (disk of radius " + number(problem_.fingerRadius) + " m at " + point(p_W) +
                         ") penetrates the environment by " + number(-clearance) + " m (limit " +
                         number(tolerances_.maxPenetration) + " m)");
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

    // ---- rules 3, 4 and 5 (dense) ----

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
            checkMove(k, previous, step);
        }
    }

    void checkMove(std::size_t k, const PlanStep& previous, const PlanStep& step) {
        const std::size_t common = std::min(previous.fingers.size(), step.fingers.size());
        if (previous.fingers.size() != step.fingers.size()) {
            log_.add(k, kRuleFingersChanged, "the number of fingers changed during a move");
        }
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

        const Pose2& X_k = previous.pose;
        const Twist2 xi = logarithm(X_k, step.pose);
        const std::vector<Contact>& environment_O = contacts_O_[k - 1];
        Generators generators;
        std::string modes;
        for (const Contact& contact : environment_O) {
            const ContactState state = classify(contact, xi);
            modes += contactStateLetter(state);
            addEnvironmentGenerators(generators, contact, state, xi);
        }
        const std::vector<FingerContact> fingers = fingerContacts(previous.fingers);
        addFingerGenerators(generators, fingers);

        const std::optional<Wrench2> external = externalWrench(X_k, xi);
        if (!external) return;  // planar world at rest: the support holds the object
        const Balance balance = balanceWrench(generators, *external);
        if (!balance.balanced) {
            log_.add(k, kRuleQuasistatic,
                     "no contact forces make the move from step " + std::to_string(k - 1) +
                         " quasi-static (body twist " + twistText(xi) + ", environment contacts \"" + modes + "\", " +
                         std::to_string(fingers.size()) + " finger(s)): " + unbalancedText(balance));
        }
    }

    void checkRelocation(std::size_t k, const PlanStep& previous, const PlanStep& step, const Vector3& d) {
        if (d.cwiseAbs().maxCoeff() > tolerances_.holdTolerance) {
            log_.add(k, kRuleRelocatePose,
                     "the object moved by (" + number(d.x()) + ", " + number(d.y()) + ", " + number(d.z()) +
                         ") during a finger relocation (limit " + number(tolerances_.holdTolerance) + ")");
        }
        // Planar world: at rest the support supplies any wrench inside its limit surface, zero
        // included, so the object is in equilibrium with all contact forces zero.
        if (problem_.worldType == WorldType::kPlanar) return;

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
        Generators generators;
        for (const Contact& contact : contacts_O_[k]) {
            addEnvironmentGenerators(generators, contact, ContactState::kFixed, Twist2::Zero());
        }
        addFingerGenerators(generators, fingerContacts(kept));
        const Balance balance = balanceWrench(generators, gravityWrench(step.pose));
        if (!balance.balanced) {
            log_.add(
                k, kRuleRelocateEquilibrium,
                "the kept fingers [" + keptNames + "] and the " + std::to_string(contacts_O_[k].size()) +
                    " environment contact(s) cannot hold the object in static equilibrium: " + unbalancedText(balance));
        }
    }

    // ---- forces written in the plan ----

    void checkWrittenForces(std::size_t k, const PlanStep& step, const PlanStep* next) {
        bool present = !step.fingerForces.empty();
        for (const PlanContact& contact : step.envContacts) present = present || contact.force.has_value();
        if (!present || !finite_[k]) return;

        const Pose2& X_WO = step.pose;
        const bool moving = next != nullptr && finite_[k + 1] && next->event != PlanEvent::kRelocate;
        const Twist2 xi = moving ? logarithm(X_WO, next->pose) : Twist2::Zero();
        const double tolerance = tolerances_.forceTolerance * forceScale_;
        Wrench2 total = Wrench2::Zero();

        if (!step.fingerForces.empty() && step.fingerForces.size() != step.fingers.size()) {
            log_.add(k, kRuleForces,
                     std::to_string(step.fingerForces.size()) + " finger forces for " +
                         std::to_string(step.fingers.size()) + " fingers");
        }
        const std::size_t fingerEntries = std::min(step.fingerForces.size(), step.fingers.size());
        for (std::size_t j = 0; j < fingerEntries; ++j) {
            const std::string name = "finger " + std::to_string(j);
            const Vector2 force = step.fingerForces[j].value_or(Vector2::Zero());
            if (!step.fingers[j]) {
                if (force.cwiseAbs().maxCoeff() > tolerance) {
                    log_.add(k, kRuleForces,
                             name + " does not touch the object but carries force " + point(force) + " N");
                }
                continue;
            }
            const Vector2& p_O = *step.fingers[j];
            checkCone(k, name, force, problem_.muManipulator, tolerance);
            if (problem_.fingerMaxNormalForce && force.x() > *problem_.fingerMaxNormalForce + tolerance) {
                log_.add(k, kRuleForces,
                         name + " normal force " + number(force.x()) + " N exceeds max_normal_force " +
                             number(*problem_.fingerMaxNormalForce) + " N");
            }
            const ContactRows rows = contactRows(p_O, fingerNormal(p_O));
            total += force.x() * rows.a + force.y() * rows.b;
        }

        for (std::size_t i = 0; i < step.envContacts.size(); ++i) {
            const PlanContact& written = step.envContacts[i];
            if (!written.force) continue;
            const Vector2& force = *written.force;
            const std::string name = "env_contacts[" + std::to_string(i) + "]";
            const std::optional<std::size_t> match = matchContact(k, written);
            if (!match) {
                if (force.cwiseAbs().maxCoeff() > tolerance) {
                    log_.add(k, kRuleForces,
                             name + " at " + point(written.point) + " carries force " + point(force) +
                                 " N but the object does not touch the environment there");
                }
                continue;
            }
            const Contact& contact = contacts_O_[k][*match];
            const ContactState state = moving ? classify(contact, xi) : ContactState::kFixed;
            checkCone(k, name, force, problem_.muEnvironment, tolerance);
            const double mu = problem_.muEnvironment;
            if (state == ContactState::kSeparate && force.cwiseAbs().maxCoeff() > tolerance) {
                log_.add(k, kRuleForces,
                         name + " separates in the motion to the next step but carries force " + point(force) + " N");
            } else if (state == ContactState::kRightSlide && std::abs(force.y() + mu * force.x()) > tolerance) {
                log_.add(k, kRuleForces,
                         name + " slides along +t: its tangential force must be -mu * normal = " +
                             number(-mu * force.x()) + " N, not " + number(force.y()) + " N");
            } else if (state == ContactState::kLeftSlide && std::abs(force.y() - mu * force.x()) > tolerance) {
                log_.add(k, kRuleForces,
                         name + " slides along -t: its tangential force must be mu * normal = " +
                             number(mu * force.x()) + " N, not " + number(force.y()) + " N");
            }
            const ContactRows rows = contactRows(contact.point, contact.normal);
            total += force.x() * rows.a + force.y() * rows.b;
        }

        if (const std::optional<Wrench2> external = externalWrench(X_WO, xi)) {
            const Wrench2 residual = total + *external;
            if (residual.head<2>().norm() > tolerance || std::abs(residual.z()) > tolerance * length_) {
                log_.add(k, kRuleForces,
                         "the written forces leave a net force of " + number(residual.head<2>().norm()) +
                             " N and a net torque of " + number(residual.z()) + " N m on the object (limit " +
                             number(tolerance) + " N, " + number(tolerance * length_) + " N m)");
            }
        } else {
            // Planar world at rest: the support must be able to supply -total.
            const double excess = limitSurfaceValue(-total);
            if (excess > 1.0 + tolerances_.forceTolerance) {
                log_.add(k, kRuleForces,
                         "the written forces push the resting object with a wrench outside the support's limit "
                         "surface (value " +
                             number(excess) + " > 1)");
            }
        }
    }

    void checkCone(std::size_t k, const std::string& name, const Vector2& force, double mu, double tolerance) {
        if (force.x() < -tolerance) {
            log_.add(k, kRuleForces, name + " pulls: normal force " + number(force.x()) + " N < 0");
        } else if (std::abs(force.y()) > mu * force.x() + tolerance) {
            log_.add(k, kRuleForces,
                     name + " force " + point(force) +
                         " N is outside its friction cone (|tangential| <= " + number(mu) + " * normal)");
        }
    }

    /// The detected contact (index into contacts at step k) that a written contact stands for.
    std::optional<std::size_t> matchContact(std::size_t k, const PlanContact& written) const {
        // Several contacts can share a point (a corner on a corner) with nearly parallel normals:
        // take the closest point, and among points equally close the best-aligned normal.
        std::optional<std::size_t> best;
        double bestDistance = tolerances_.pairingBand;
        double bestCosine = tolerances_.normalMatchCosine;
        const double normalNorm = written.normal.norm();
        if (normalNorm == 0.0) return best;
        for (std::size_t i = 0; i < contacts_W_[k].size(); ++i) {
            const Contact& detected = contacts_W_[k][i];
            const double distance = (detected.point - written.point).norm();
            const double cosine = detected.normal.dot(written.normal) / normalNorm;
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

    // ---- mechanics ----

    /// The state of a contact under body displacement xi (see PlanCheckerTolerances::velocityTolerance).
    ContactState classify(const Contact& contact_O, const Twist2& xi) const {
        const ContactRows rows = contactRows(contact_O.point, contact_O.normal);
        const double scale = std::sqrt(xi.head<2>().squaredNorm() + length_ * length_ * xi.z() * xi.z());
        const double tolerance = tolerances_.velocityTolerance * scale + std::max(0.0, -contact_O.distance) +
                                 tolerances_.absoluteVelocityTolerance * length_;
        const double normalVelocity = rows.a.dot(xi);
        const double slip = rows.b.dot(xi);
        if (normalVelocity > tolerance) return ContactState::kSeparate;
        if (std::abs(slip) <= tolerance) return ContactState::kFixed;
        return slip > 0.0 ? ContactState::kRightSlide : ContactState::kLeftSlide;
    }

    void addEnvironmentGenerators(Generators& generators, const Contact& contact_O, ContactState state,
                                  const Twist2& xi) const {
        const ContactRows rows = contactRows(contact_O.point, contact_O.normal);
        const double mu = problem_.muEnvironment;
        switch (state) {
            case ContactState::kSeparate:
                return;
            case ContactState::kFixed:
                generators.addSticking(rows, mu, -1);
                return;
            case ContactState::kRightSlide:
            case ContactState::kLeftSlide:
                generators.addSliding(rows, mu, rows.b.dot(xi) > 0.0 ? 1.0 : -1.0);
                return;
        }
    }

    void addFingerGenerators(Generators& generators, const std::vector<FingerContact>& fingers) const {
        for (const FingerContact& finger : fingers) {
            generators.addSticking(contactRows(finger.point, finger.normal), problem_.muManipulator, finger.index);
        }
    }

    Vector2 fingerNormal(const Vector2& p_O) const {
        return problem_.objectOutline.at(problem_.objectOutline.project(p_O)).inwardNormal;
    }

    std::vector<FingerContact> fingerContacts(const std::vector<std::optional<Vector2>>& fingers) const {
        std::vector<FingerContact> contacts;
        for (std::size_t j = 0; j < fingers.size(); ++j) {
            if (fingers[j])
                contacts.push_back(FingerContact{static_cast<int>(j), *fingers[j], fingerNormal(*fingers[j])});
        }
        return contacts;
    }

    /// Gravity m g at the centre of mass, object frame of pose X_WO, about the object origin.
    Wrench2 gravityWrench(const Pose2& X_WO) const {
        const Vector2 f_O = X_WO.inverseRotateVector(problem_.mass * problem_.gravity);
        Wrench2 wrench;
        wrench << f_O, cross2(problem_.centerOfMass, f_O);
        return wrench;
    }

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
        const double scale = std::sqrt(xi.head<2>().squaredNorm() + length_ * length_ * xi.z() * xi.z());
        if (scale <= tolerances_.absoluteVelocityTolerance * length_ || norm == 0.0) return std::nullopt;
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

    /**
     * Whether generator magnitudes alpha >= 0 (finger sums within max_normal_force) exist with
     * |sum alpha_j w_j + external| within the equilibrium tolerance. Decided by
     * min 1/2 |alpha|^2 over that polytope (magnitudes in units of the force scale W, torques in W l);
     * when infeasible, a second QP finds the least-squares residual for the message.
     */
    Balance balanceWrench(const Generators& generators, const Wrench2& external) {
        const Eigen::DiagonalMatrix<double, 3> toScaled(1.0, 1.0, 1.0 / length_);
        const int n = static_cast<int>(generators.wrenches.size());
        MatrixX G(3, n);
        for (int j = 0; j < n; ++j) G.col(j) = toScaled * generators.wrenches[static_cast<std::size_t>(j)];
        const Vector3 F = toScaled * external / forceScale_;
        const double tau = tolerances_.equilibriumTolerance;

        Balance balance;
        if (n == 0) {
            balance.balanced = F.cwiseAbs().maxCoeff() <= tau;
            balance.residual = external;
            return balance;
        }

        // Finger force limits: sum of a finger's generator magnitudes <= max_normal_force / W.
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
        VectorX boundValues = VectorX::Zero(n + limits);
        bounds.topRows(n).setIdentity();
        for (int l = 0; l < limits; ++l) {
            for (int j = 0; j < n; ++j) {
                if (generators.finger[static_cast<std::size_t>(j)] == limitedFingers[static_cast<std::size_t>(l)]) {
                    bounds(n + l, j) = -1.0;
                }
            }
            boundValues(n + l) = -*problem_.fingerMaxNormalForce / forceScale_;
        }

        QpProblem feasibility;
        feasibility.H = MatrixX::Identity(n, n);
        feasibility.g = VectorX::Zero(n);
        feasibility.A_E = MatrixX::Zero(0, n);
        feasibility.b_E = VectorX::Zero(0);
        feasibility.A_I.resize(n + limits + 6, n);
        feasibility.A_I << bounds, G, -G;
        feasibility.b_I.resize(n + limits + 6);
        feasibility.b_I << boundValues, -F - Vector3::Constant(tau), F - Vector3::Constant(tau);
        const QpResult& result = solver_.solve(feasibility);
        balance.status = result.status;
        if (result.optimal()) {
            balance.balanced = true;
            balance.residual = forceScale_ * (toScaled.inverse() * (G * result.x + F));
            return balance;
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
        balance.residual = forceScale_ * (toScaled.inverse() * residual);
        return balance;
    }

    std::string unbalancedText(const Balance& balance) const {
        std::string text = "the smallest net wrench the contacts leave is " +
                           number(balance.residual.head<2>().norm()) + " N, " + number(balance.residual.z()) +
                           " N m (limit " + number(tolerances_.equilibriumTolerance * forceScale_) + " N, " +
                           number(tolerances_.equilibriumTolerance * forceScale_ * length_) + " N m)";
        if (balance.status != QpStatus::kInfeasible && balance.status != QpStatus::kOptimal) {
            text += std::string(" [force QP: ") + qpStatusName(balance.status) + "]";
        }
        return text;
    }

    const Problem& problem_;
    PlanCheckerTolerances tolerances_;
    ContactDetector detector_;
    double length_{1.0};
    double forceScale_{1.0};
    ActiveSetQpSolver solver_;
    ViolationLog log_;
    std::vector<bool> finite_;
    std::vector<std::vector<Contact>> contacts_W_;
    std::vector<std::vector<Contact>> contacts_O_;
};

}  // namespace

std::size_t PlanCheckReport::count(const std::string& rule) const {
    return static_cast<std::size_t>(
        std::count_if(violations.begin(), violations.end(), [&](const PlanViolation& v) { return v.rule == rule; }));
}

PlanCheckReport checkPlan(const Problem& problem, const Plan& plan, const PlanCheckerTolerances& tolerances) {
    return Checker(problem, tolerances).run(plan);
}

std::string formatViolation(const PlanViolation& violation) {
    return "step " + std::to_string(violation.step) + ": " + violation.rule + ": " + violation.message;
}

std::string formatSummary(const PlanCheckReport& report) {
    if (report.valid()) return "valid: " + std::to_string(report.steps) + " steps, 0 violations";
    const std::size_t count = report.violations.size();
    return "invalid: " + std::to_string(count) + (count == 1 ? " violation" : " violations") + " in " +
           std::to_string(report.steps) + " steps";
}

}  // namespace cmgp
