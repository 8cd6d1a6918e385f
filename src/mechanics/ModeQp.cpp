#include "cmgp/mechanics/ModeQp.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cmgp/common/Exception.h"
#include "cmgp/modes/ModeEnumeration.h"

namespace cmgp {

namespace {

// A contact state is relabelled from the returned twist with a tolerance relative to the twist
// scale sigma: at most kRelabelTolerance, at most a tenth of the strict velocity margin (so a
// margin row is never mistaken for an equality) and at least kRelabelToleranceFloor (ten times the
// QP solver's feasibility tolerance on unit rows).
constexpr double kRelabelTolerance = 1e-6;
constexpr double kRelabelMarginFraction = 0.1;
constexpr double kRelabelToleranceFloor = 1e-8;
// A desired step (including depth terms) below this times l is no motion at all.
constexpr double kNegligibleStep = 1e-14;
// Depth terms below this fraction of the twist scale leave the zero twist feasible.
constexpr double kNegligibleDepth = 1e-12;
// A planar twist whose limit-surface norm is below this fraction of the twist scale is static.
constexpr double kStaticMotion = 1e-12;
// Rescaling the coupled QP's forces to the exact limit surface multiplies its absolute error (of the
// order of its feasibility tolerance) by 1 / (limit-surface norm of the motion); below this norm
// (a motion this much shorter than the twist scale) the forces are solved for the exact wrench instead.
constexpr double kRescaledMotion = 1e-3;
// Physical normal forces may exceed a finger limit by this relative amount (round-off).
constexpr double kForceLimitSlack = 1e-9;
// A scaled external wrench below this needs no contact force.
constexpr double kNegligibleWrench = 1e-12;

/// (x, y, z / l): a contact row or wrench on scaled twists (v_x, v_y, l omega).
Vector3 scaled(const Vector3& v, double l) { return Vector3(v.x(), v.y(), v.z() / l); }

/// Gives `qp` the shape (n variables, mE equalities, mI inequalities), reallocating only when the
/// shape changes, and zeroes it.
void shapeQp(QpProblem& qp, Eigen::Index n, Eigen::Index mE, Eigen::Index mI) {
    if (qp.H.rows() != n || qp.H.cols() != n) qp.H.resize(n, n);
    if (qp.g.size() != n) qp.g.resize(n);
    if (qp.A_E.rows() != mE || qp.A_E.cols() != n) qp.A_E.resize(mE, n);
    if (qp.b_E.size() != mE) qp.b_E.resize(mE);
    if (qp.A_I.rows() != mI || qp.A_I.cols() != n) qp.A_I.resize(mI, n);
    if (qp.b_I.size() != mI) qp.b_I.resize(mI);
    qp.H.setZero();
    qp.g.setZero();
    qp.A_E.setZero();
    qp.b_E.setZero();
    qp.A_I.setZero();
    qp.b_I.setZero();
}

void validateContacts(const std::vector<Contact>& contacts, const char* what) {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        CMGP_THROW_UNLESS(contacts[i].point.allFinite() && contacts[i].normal.allFinite() &&
                              std::isfinite(contacts[i].distance) && contacts[i].normal.norm() > 0.0,
                          "ModeQp: " << what << " contact " << i << " is not finite or has a zero normal");
    }
}

// The state of a contact moving with normal velocity v_n and slip v_t: separating when v_n > tol,
// else sliding with a slip beyond tol (right along +t), else fixed.
ContactState contactStateOf(double normalVelocity, double slip, double tolerance) {
    if (normalVelocity > tolerance) return ContactState::kSeparate;
    if (slip > tolerance) return ContactState::kRightSlide;
    if (slip < -tolerance) return ContactState::kLeftSlide;
    return ContactState::kFixed;
}

// The checks of a mode QP's inputs; `twist` names V_O in the message.
void validateInputs(const Pose2& X_WO, const std::vector<Contact>& environment_O, const ContactMode& mode,
                    const std::vector<Contact>& fingers_O, const Twist2& V_O, const char* twist) {
    CMGP_THROW_UNLESS(mode.size() == environment_O.size(), "ModeQp: the mode has " << mode.size()
                                                                << " states for " << environment_O.size()
                                                                << " environment contacts");
    CMGP_THROW_UNLESS(V_O.allFinite() && X_WO.translation.allFinite() && std::isfinite(X_WO.theta),
                      "ModeQp: the " << twist << " and the pose must be finite");
    validateContacts(environment_O, "environment");
    validateContacts(fingers_O, "finger");
}

}  // namespace

Wrench2 gravityWrench(const MechanicsModel& model, const Pose2& X_WO) {
    if (model.worldType != WorldType::kVertical) return Wrench2::Zero();
    const Vector2 f_O = X_WO.inverseRotateVector(model.gravityForce_W);
    return Wrench2(f_O.x(), f_O.y(), cross2(model.centerOfMass_O, f_O));
}

Wrench2 supportWrench(const MechanicsModel& model, const Twist2& V_O) {
    if (model.worldType != WorldType::kPlanar || model.supportMaxForce <= 0.0) return Wrench2::Zero();
    const Vector2& r_G = model.centerOfMass_O;
    const Vector2 v_G = V_O.head<2>() + V_O.z() * perpendicular(r_G);
    const double c = model.supportMaxTorque / model.supportMaxForce;
    const double norm = std::sqrt(v_G.squaredNorm() + c * c * V_O.z() * V_O.z());
    if (!(norm > 0.0)) return Wrench2::Zero();
    const Vector2 f = -model.supportMaxForce * v_G / norm;
    const double tau_G = -model.supportMaxForce * c * c * V_O.z() / norm;
    return Wrench2(f.x(), f.y(), tau_G + cross2(r_G, f));
}

Wrench2 contactWrench(const Contact& contact_O, const Vector2& force) {
    const Vector2 f = force.x() * contact_O.normal + force.y() * contactTangent(contact_O.normal);
    return Wrench2(f.x(), f.y(), cross2(contact_O.point, f));
}

ModeQp::ModeQp(MechanicsModel model, ModeQpParameters parameters)
    : model_(std::move(model)), parameters_(parameters) {
    const double l = model_.characteristicLength;
    CMGP_THROW_UNLESS(std::isfinite(l) && l > 0.0, "ModeQp: characteristicLength must be positive (got " << l << ")");
    CMGP_THROW_UNLESS(std::isfinite(model_.forceScale) && model_.forceScale > 0.0,
                      "ModeQp: forceScale must be positive (got " << model_.forceScale << ")");
    CMGP_THROW_UNLESS(std::isfinite(model_.muEnvironment) && model_.muEnvironment >= 0.0 &&
                          std::isfinite(model_.muManipulator) && model_.muManipulator >= 0.0,
                      "ModeQp: friction coefficients must be non-negative");
    CMGP_THROW_UNLESS(!model_.fingerMaxNormalForce || *model_.fingerMaxNormalForce >= 0.0,
                      "ModeQp: the finger force limit must be non-negative");
    CMGP_THROW_UNLESS(model_.gravityForce_W.allFinite() && model_.centerOfMass_O.allFinite(),
                      "ModeQp: gravity and centre of mass must be finite");
    if (model_.worldType == WorldType::kPlanar) {
        CMGP_THROW_UNLESS(model_.supportMaxForce > 0.0 && model_.supportMaxTorque > 0.0 &&
                              std::isfinite(model_.supportMaxForce) && std::isfinite(model_.supportMaxTorque),
                          "ModeQp: a planar world needs a positive support max force and max torque");
    }
    CMGP_THROW_UNLESS(parameters_.forceRegularization > 0.0 && std::isfinite(parameters_.forceRegularization),
                      "ModeQp: forceRegularization must be positive");
    CMGP_THROW_UNLESS(parameters_.velocityMargin >= 0.0 && parameters_.velocityMargin < 1.0,
                      "ModeQp: velocityMargin must be in [0, 1)");
    CMGP_THROW_UNLESS(parameters_.frictionMargin >= 0.0 && parameters_.frictionMargin < 1.0,
                      "ModeQp: frictionMargin must be in [0, 1)");
    CMGP_THROW_UNLESS(parameters_.depthGain >= 0.0 && parameters_.depthGain <= 1.0,
                      "ModeQp: depthGain must be in [0, 1]");

    if (model_.worldType == WorldType::kPlanar) {
        // M = S^-1 T' D T S^-1: the linear support K = k D about the COM (T maps a body twist to
        // the COM twist, T' moves the COM wrench to the origin) on scaled twists S V, S = diag(1, 1, l).
        const Vector2& r = model_.centerOfMass_O;
        Matrix3 T = Matrix3::Identity();
        T(0, 2) = -r.y();
        T(1, 2) = r.x();
        const double c = model_.supportMaxTorque / model_.supportMaxForce;
        const Vector3 D(1.0, 1.0, c * c);
        const Vector3 Sinv(1.0, 1.0, 1.0 / l);
        supportMetric_ = Sinv.asDiagonal() * T.transpose() * D.asDiagonal() * T * Sinv.asDiagonal();
    }
}

void ModeQp::buildForceBlocks(const std::vector<Contact>& environment_O, const ContactMode* mode,
                              const std::vector<Contact>& fingers_O) {
    const double l = model_.characteristicLength;
    const double shrink = 1.0 - parameters_.frictionMargin;
    blocks_.clear();
    int m = 0;
    for (std::size_t j = 0; j < fingers_O.size(); ++j) {
        ForceBlock block;
        block.first = m;
        block.count = 2;
        block.mu = shrink * model_.muManipulator;
        block.normalLimit = model_.fingerMaxNormalForce.value_or(-1.0);
        blocks_.push_back(block);
        m += 2;
    }
    for (std::size_t i = 0; i < environment_O.size(); ++i) {
        // A contact farther than the force gap is not touching: whatever its mode, no force acts there.
        const bool touching = environment_O[i].distance <= model_.forceGap;
        const ContactState state =
            !touching ? ContactState::kSeparate : mode != nullptr ? (*mode)[i] : ContactState::kFixed;
        ForceBlock block;
        block.first = m;
        switch (state) {
            case ContactState::kFixed:
                block.count = 2;
                block.mu = shrink * model_.muEnvironment;
                break;
            case ContactState::kRightSlide:
            case ContactState::kLeftSlide:
                block.count = 1;
                block.mu = model_.muEnvironment;
                block.slideSign = state == ContactState::kRightSlide ? 1.0 : -1.0;
                break;
            case ContactState::kSeparate:
                block.count = 0;
                break;
        }
        blocks_.push_back(block);
        m += block.count;
    }
    if (generators_.cols() != m) generators_.resize(3, m);
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
        const ForceBlock& block = blocks_[k];
        if (block.count == 0) continue;
        const Contact& contact = k < fingers_O.size() ? fingers_O[k] : environment_O[k - fingers_O.size()];
        const Vector3 a = scaled(normalRow(contact), l);
        const Vector3 b = scaled(tangentRow(contact), l);
        if (block.count == 2) {
            generators_.col(block.first) = a + block.mu * b;
            generators_.col(block.first + 1) = a - block.mu * b;
        } else {
            // Friction opposes the slip: along -t for right-slide, +t for left-slide.
            generators_.col(block.first) = a - block.slideSign * block.mu * b;
        }
    }
}

void ModeQp::buildVelocityRows(const std::vector<Contact>& environment_O, const ContactMode& mode) {
    const double l = model_.characteristicLength;
    rowsE_.clear();
    rhsE_.clear();
    rowsI_.clear();
    rhsI_.clear();
    marginI_.clear();
    unitA_.clear();
    unitB_.clear();
    normalShift_.clear();
    for (std::size_t i = 0; i < environment_O.size(); ++i) {
        const Vector3 aScaled = scaled(normalRow(environment_O[i]), l);
        const Vector3 bScaled = scaled(tangentRow(environment_O[i]), l);
        const Vector3 a = aScaled / aScaled.norm();
        const Vector3 b = bScaled / bScaled.norm();
        // a.V = -beta d per step, on the unit row.
        const double shift = parameters_.depthGain * environment_O[i].distance / aScaled.norm();
        unitA_.push_back(a);
        unitB_.push_back(b);
        normalShift_.push_back(shift);
        const ContactState state = mode[i];
        if (state == ContactState::kSeparate) {
            rowsI_.push_back(a);
            rhsI_.push_back(-shift);
            marginI_.push_back(1);
            continue;
        }
        rowsE_.push_back(a);
        rhsE_.push_back(-shift);
        if (state == ContactState::kFixed) {
            rowsE_.push_back(b);
            rhsE_.push_back(0.0);
        } else {
            rowsI_.push_back(state == ContactState::kRightSlide ? Vector3(b) : Vector3(-b));
            rhsI_.push_back(0.0);
            marginI_.push_back(1);
        }
    }
}

bool ModeQp::solveForces(const Wrench2& externalWrench_O, bool withLimits) {
    const double F = model_.forceScale;
    const Vector3 external = scaled(externalWrench_O, model_.characteristicLength) / F;
    const Eigen::Index m = generators_.cols();
    if (alpha_.size() != m) alpha_.resize(m);
    if (m == 0) return external.lpNorm<Eigen::Infinity>() <= kNegligibleWrench;

    Eigen::Index limitRows = 0;
    if (withLimits) {
        for (const ForceBlock& block : blocks_) limitRows += block.count > 0 && block.normalLimit >= 0.0 ? 1 : 0;
    }
    shapeQp(forceQp_, m, 3, m + limitRows);
    forceQp_.H.diagonal().setOnes();
    forceQp_.A_E = generators_;
    forceQp_.b_E = -external;
    forceQp_.A_I.topRows(m).diagonal().setOnes();
    Eigen::Index row = m;
    if (withLimits) {
        for (const ForceBlock& block : blocks_) {
            if (block.count == 0 || block.normalLimit < 0.0) continue;
            forceQp_.A_I.row(row).segment(block.first, block.count).setConstant(-1.0);
            forceQp_.b_I(row) = -block.normalLimit / F;
            ++row;
        }
    }
    const QpResult& solution = solver_.solve(forceQp_);
    if (!solution.optimal()) return false;
    alpha_ = F * solution.x;
    return true;
}

bool ModeQp::solveVelocity(const Vector3& u_desired, double margin, double scale, Vector3& u) {
    const auto mE = static_cast<Eigen::Index>(rowsE_.size());
    const auto mI = static_cast<Eigen::Index>(rowsI_.size());
    if (mE + mI == 0) {
        u = u_desired;
        return true;
    }
    shapeQp(velocityQp_, 3, mE, mI);
    velocityQp_.H.diagonal().setOnes();
    velocityQp_.g = -u_desired;
    for (Eigen::Index k = 0; k < mE; ++k) {
        velocityQp_.A_E.row(k) = rowsE_[k].transpose();
        velocityQp_.b_E(k) = rhsE_[k] / scale;
    }
    for (Eigen::Index k = 0; k < mI; ++k) {
        velocityQp_.A_I.row(k) = rowsI_[k].transpose();
        velocityQp_.b_I(k) = rhsI_[k] / scale + (marginI_[k] ? margin : 0.0);
    }
    const QpResult& solution = solver_.solve(velocityQp_);
    if (!solution.optimal()) return false;
    u = solution.x;
    return true;
}

bool ModeQp::solveCoupled(const Vector3& u_desired, double margin, double scale, Vector3& u, VectorX& forces) {
    const Eigen::Index m = generators_.cols();
    const Eigen::Index n = 3 + m;
    const auto mV = static_cast<Eigen::Index>(rowsE_.size());
    const auto mI = static_cast<Eigen::Index>(rowsI_.size());
    shapeQp(coupledQp_, n, mV + 3, mI + m);
    coupledQp_.H.diagonal().head<3>().setOnes();
    coupledQp_.H.diagonal().tail(m).setConstant(parameters_.forceRegularization);
    coupledQp_.g.head<3>() = -u_desired;
    for (Eigen::Index k = 0; k < mV; ++k) {
        coupledQp_.A_E.row(k).head<3>() = rowsE_[k].transpose();
        coupledQp_.b_E(k) = rhsE_[k] / scale;
    }
    // Equilibrium with the linear support, forces in units of k sigma: G a = M u.
    coupledQp_.A_E.block(mV, 0, 3, 3) = -supportMetric_;
    coupledQp_.A_E.block(mV, 3, 3, m) = generators_;
    for (Eigen::Index k = 0; k < mI; ++k) {
        coupledQp_.A_I.row(k).head<3>() = rowsI_[k].transpose();
        coupledQp_.b_I(k) = rhsI_[k] / scale + (marginI_[k] ? margin : 0.0);
    }
    coupledQp_.A_I.block(mI, 3, m, m).diagonal().setOnes();
    const QpResult& solution = solver_.solve(coupledQp_);
    if (!solution.optimal()) return false;
    u = solution.x.head<3>();
    forces = solution.x.tail(m);
    return true;
}

void ModeQp::writeForces(const VectorX& alpha, std::size_t fingerCount, ModeQpResult& result) const {
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
        const ForceBlock& block = blocks_[k];
        Vector2 force = Vector2::Zero();
        if (block.count == 2) {
            const double plus = alpha(block.first);
            const double minus = alpha(block.first + 1);
            force = Vector2(plus + minus, block.mu * (plus - minus));
        } else if (block.count == 1) {
            const double normal = alpha(block.first);
            force = Vector2(normal, -block.slideSign * block.mu * normal);
        }
        if (k < fingerCount) {
            result.fingerForces[k] = force;
        } else {
            result.environmentForces[k - fingerCount] = force;
        }
    }
}

ContactMode ModeQp::relabel(const Vector3& V_scaled, double tolerance) const {
    std::vector<ContactState> states;
    states.reserve(unitA_.size());
    for (std::size_t i = 0; i < unitA_.size(); ++i) {
        // The normal velocity relative to closing the gap: zero for a maintained contact.
        states.push_back(contactStateOf(unitA_[i].dot(V_scaled) + normalShift_[i], unitB_[i].dot(V_scaled), tolerance));
    }
    return ContactMode(std::move(states));
}

ModeQpResult ModeQp::closestFeasibleVelocity(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                             const ContactMode& mode, const std::vector<Contact>& fingers_O,
                                             const Twist2& V_desired) {
    validateInputs(X_WO, environment_O, mode, fingers_O, V_desired, "desired twist");

    const double l = model_.characteristicLength;
    ModeQpResult result;
    result.fingerForces.assign(fingers_O.size(), Vector2::Zero());
    result.environmentForces.assign(environment_O.size(), Vector2::Zero());
    result.achievedMode = mode;

    buildForceBlocks(environment_O, &mode, fingers_O);
    buildVelocityRows(environment_O, mode);

    // Scale sigma: the desired step or the depth terms, whichever is larger; the QPs work on
    // u = S V / sigma, which keeps every variable O(1) (all constraints are homogeneous in sigma).
    const Vector3 V_scaled(V_desired.x(), V_desired.y(), l * V_desired.z());
    double depthScale = 0.0;
    double zeroBlocked = 0.0;  // how far the zero twist is from satisfying the depth terms
    for (std::size_t i = 0; i < environment_O.size(); ++i) {
        depthScale = std::max(depthScale, std::abs(normalShift_[i]));
        const double blocked = mode[i] == ContactState::kSeparate ? std::max(0.0, -normalShift_[i])
                                                                  : std::abs(normalShift_[i]);
        zeroBlocked = std::max(zeroBlocked, blocked);
    }
    const double sigma = std::max(V_scaled.norm(), depthScale);
    const bool moving = sigma > kNegligibleStep * l;
    const Vector3 u_desired = moving ? Vector3(V_scaled / sigma) : Vector3(Vector3::Zero());
    const double margin = moving ? parameters_.velocityMargin * V_scaled.norm() / sigma : 0.0;
    const bool zeroFeasible = zeroBlocked <= kNegligibleDepth * sigma;

    Vector3 u = Vector3::Zero();
    if (model_.worldType == WorldType::kVertical) {
        // Decoupled (docs/mechanics.md 5.3 d): forces balance gravity whatever the twist.
        if (!solveForces(gravityWrench(model_, X_WO), true)) return result;
        if (moving) {
            if (!solveVelocity(u_desired, margin, sigma, u)) return result;
            // The strict margins keep u off the zero twist even when the mode admits no progress:
            // fall back to the margin-free motion toward nothing (the depth terms alone).
            Vector3 u_rest = Vector3::Zero();
            if ((zeroFeasible || solveVelocity(Vector3::Zero(), 0.0, sigma, u_rest)) &&
                objective(u_rest, u_desired) <= objective(u, u_desired)) {
                u = u_rest;
            }
        }
        writeForces(alpha_, fingers_O.size(), result);
    } else {
        VectorX* forces = &coupledForces_;
        if (moving) {
            if (!solveCoupled(u_desired, margin, sigma, u, coupledForces_)) return result;
            Vector3 u_rest = Vector3::Zero();
            bool restFeasible = zeroFeasible;
            if (!zeroFeasible) restFeasible = solveCoupled(Vector3::Zero(), 0.0, sigma, u_rest, shiftForces_);
            if (restFeasible && objective(u_rest, u_desired) <= objective(u, u_desired)) {
                u = u_rest;
                forces = zeroFeasible ? nullptr : &shiftForces_;
            }
        } else {
            forces = nullptr;
        }
        const double supportNorm = std::sqrt(std::max(0.0, u.dot(supportMetric_ * u)));
        if (forces == nullptr || !(supportNorm > kStaticMotion)) {
            // A zero twist is static: no support friction, no contact forces.
            u.setZero();
        } else {
            // Rescale from the linear support to the exact limit-surface wrench (its magnitude is
            // f_max whatever the speed): alpha = f_max a / sqrt(u' M u).
            alpha_ = (model_.supportMaxForce / supportNorm) * *forces;
            bool withinLimits = true;
            for (std::size_t k = 0; k < fingers_O.size() && withinLimits; ++k) {
                const ForceBlock& block = blocks_[k];
                const double normal = alpha_.segment(block.first, block.count).sum();
                withinLimits = block.normalLimit < 0.0 || normal <= block.normalLimit * (1.0 + kForceLimitSlack);
            }
            if (!withinLimits || supportNorm < kRescaledMotion) {
                const Vector3 xi = sigma * u;
                const Twist2 V(xi.x(), xi.y(), xi.z() / l);
                if (!solveForces(supportWrench(model_, V), true)) return result;
            }
            writeForces(alpha_, fingers_O.size(), result);
        }
    }

    const Vector3 xi = sigma * u;
    result.V_O = Twist2(xi.x(), xi.y(), xi.z() / l);
    const double tolerance =
        std::max(kRelabelToleranceFloor, std::min(kRelabelTolerance, kRelabelMarginFraction * margin)) * sigma;
    result.achievedMode = relabel(xi, tolerance);
    result.status = QpStatus::kOptimal;
    return result;
}

ModeQpResult ModeQp::staticEquilibrium(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                       const std::vector<Contact>& fingers_O) {
    // At rest on a table the support wrench is zero: zero forces are an equilibrium. Touching
    // contacts stick; the others are apart.
    std::vector<ContactState> states;
    states.reserve(environment_O.size());
    for (const Contact& contact : environment_O) {
        states.push_back(contact.distance <= model_.forceGap ? ContactState::kFixed : ContactState::kSeparate);
    }
    return balancingForces(X_WO, environment_O, ContactMode(std::move(states)), fingers_O, Twist2::Zero());
}

ModeQpResult ModeQp::balancingForces(const Pose2& X_WO, const std::vector<Contact>& environment_O,
                                     const ContactMode& mode, const std::vector<Contact>& fingers_O,
                                     const Twist2& V_O) {
    validateInputs(X_WO, environment_O, mode, fingers_O, V_O, "motion");
    ModeQpResult result;
    result.V_O = V_O;
    result.fingerForces.assign(fingers_O.size(), Vector2::Zero());
    result.environmentForces.assign(environment_O.size(), Vector2::Zero());
    result.achievedMode = mode;
    const Wrench2 external =
        model_.worldType == WorldType::kVertical ? gravityWrench(model_, X_WO) : supportWrench(model_, V_O);
    buildForceBlocks(environment_O, &mode, fingers_O);
    if (!solveForces(external, true)) return result;
    writeForces(alpha_, fingers_O.size(), result);
    result.status = QpStatus::kOptimal;
    return result;
}

}  // namespace cmgp
