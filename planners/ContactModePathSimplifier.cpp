#include "cmgp/planners/ContactModePathSimplifier.h"

#include <cmath>
#include <utility>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/planners/PlanBuilder.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationGoal.h"

namespace cmgp {

namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

// A shortcut toward an intermediate node counts as arriving when it ends within this many object
// lengths l of it (|dp| + l |dtheta|): the rest of the path is integrated again from there, so
// this only spares re-integrations that would start far from where the path went on.
constexpr double kNodeReachTolerance = 0.05;
// Costs and lengths closer than this are equal (a shortcut must lower the cost by more).
constexpr double kCostTolerance = 1e-9;
// Greedy passes over the node pairs at most, per phase: with the step budget (the header's
// kStepBudgetPerPlanStep), the simplifier's work is bounded without a clock, so a simplification
// that no time limit cuts is deterministic.
constexpr int kMaxPasses = 8;

}  // namespace

ContactModePathSimplifier::ContactModePathSimplifier(ompl::control::SpaceInformationPtr si, ompl::base::GoalPtr goal,
                                                     PlanObjective objective)
    : si_(std::move(si)),
      space_(ManipulationStateSpace::of(*si_, "ContactModePathSimplifier")),
      goal_(std::move(goal)),
      objective_(objective),
      extension_(si_.get()),
      data_(space_->model().createData()) {
    scratch_ = si_->allocState();
    source_ = si_->allocState();
    tail_ = si_->allocState();
    grasp_ = si_->allocState();
    extension_.setGoal([this](const Pose2& X_WO) { return inGoal(X_WO); });
}

ContactModePathSimplifier::~ContactModePathSimplifier() {
    si_->freeState(scratch_);
    si_->freeState(source_);
    si_->freeState(tail_);
    si_->freeState(grasp_);
}

bool ContactModePathSimplifier::inGoal(const Pose2& X_WO) const {
    if (const auto* goal = dynamic_cast<const ManipulationGoal*>(goal_.get())) return goal->region().contains(X_WO);
    ManipulationStateSpace::setPose(scratch_, X_WO);
    return goal_->isSatisfied(scratch_);
}

Pose2 ContactModePathSimplifier::goalTarget(const Pose2& from, const Pose2& pathEnd) const {
    const auto* goal = dynamic_cast<const ManipulationGoal*>(goal_.get());
    if (goal == nullptr) return pathEnd;
    const GoalRegion& region = goal->region();
    Pose2 target = region.pose;
    if (!region.tolerance[0]) target.translation.x() = from.x();
    if (!region.tolerance[1]) target.translation.y() = from.y();
    if (!region.tolerance[2]) target.theta = from.theta;
    return target;
}

double ContactModePathSimplifier::costOf(const PlanQuality& quality) const {
    return objective_.cost(quality, space_->model().mechanics().characteristicLength);
}

PlanQuality ContactModePathSimplifier::quality(const ompl::control::PathControl& path) const {
    return planQuality(buildPlan(*space_, &path, {}));
}

PlanQuality ContactModePathSimplifier::qualityOf(const ompl::base::State* start, const std::vector<Hop>& hops) const {
    // Built from the hops' own integrations: no move is integrated a second time to be costed.
    std::vector<const IntegrationResult*> motions;
    const std::unique_ptr<ompl::control::PathControl> path = pathOf(start, hops, &motions);
    return planQuality(buildPlan(*space_, path.get(), {}, [&motions](std::size_t i) { return motions.at(i); }));
}

PlanQuality ContactModePathSimplifier::qualityBound(const ompl::base::State* start, const std::vector<Hop>& hops) const {
    PlanQuality bound;
    Pose2 pose = ManipulationStateSpace::pose(start);
    FingerCoordinates fingers = space_->fingers(start);
    for (const Hop& hop : hops) {
        // A relocation step wherever pathOf() writes one.
        if (hop.fingers != fingers) ++bound.relocations;
        fingers = hop.fingers;
        // The triangle inequality: the steps of a move are at least as long as the move from its
        // start to its end, in each coordinate (theta by its shortest turn).
        bound.length += std::abs(hop.end.x() - pose.x()) + std::abs(hop.end.y() - pose.y()) +
                        std::abs(wrapAngle(hop.end.theta - pose.theta));
        pose = hop.end;
    }
    return bound;
}

bool ContactModePathSimplifier::cannotWin(const ompl::base::State* start, const std::vector<Hop>& hops,
                                          double cost, const PlanQuality& quality) const {
    // The hops' relocations are the plan's, mode switches are at least 0 and the length is at least
    // the bound's (up to rounding of the replayed poses, which the strict comparisons leave room for:
    // a shortcut must win by more than kCostTolerance).
    const PlanQuality bound = qualityBound(start, hops);
    return costOf(bound) >= cost || bound.length > quality.length + 2.0 * kCostTolerance;
}

std::vector<ContactModePathSimplifier::Hop> ContactModePathSimplifier::hopsOf(const ompl::control::PathControl& path) {
    const ManipulationModel& model = space_->model();
    std::vector<Hop> hops;
    FingerCoordinates fingers = space_->fingers(path.getState(0));
    bool relocationPending = false;
    for (std::size_t i = 0; i < path.getControlCount(); ++i) {
        const auto* control = path.getControl(i)->as<ControlType>();
        if (control->kind == Kind::kRelocate) {
            fingers = control->fingers;
            relocationPending = true;
        } else if (control->kind == Kind::kMove) {
            const auto steps = static_cast<std::size_t>(std::llround(path.getControlDuration(i)));
            const ompl::base::State* from = path.getState(i);
            auto motion = std::make_shared<const IntegrationResult>(model.integrator().replay(
                data_, ManipulationStateSpace::pose(from), model.fingerContacts(space_->fingers(from)), control->move,
                steps));
            hops.push_back(Hop{fingers, control->move, steps, ManipulationStateSpace::pose(path.getState(i + 1)),
                               std::move(motion)});
            relocationPending = false;
        }
    }
    if (relocationPending) {
        Hop relocation;
        relocation.fingers = fingers;
        relocation.end = ManipulationStateSpace::pose(path.getState(path.getStateCount() - 1));
        hops.push_back(std::move(relocation));
    }
    return hops;
}

std::unique_ptr<ompl::control::PathControl> ContactModePathSimplifier::pathOf(
    const ompl::base::State* start, const std::vector<Hop>& hops, std::vector<const IntegrationResult*>* motions) const {
    auto path = std::make_unique<ompl::control::PathControl>(si_);
    path->append(start);
    ompl::control::Control* control = si_->allocControl();
    auto* c = control->as<ControlType>();
    si_->copyState(scratch_, start);
    FingerCoordinates fingers = space_->fingers(start);
    for (const Hop& hop : hops) {
        if (hop.fingers != fingers) {
            c->kind = Kind::kRelocate;
            c->move = MoveCommand{};
            c->fingers = hop.fingers;
            ManipulationStateSpace::setFingers(scratch_, hop.fingers);
            path->append(scratch_, control, 1.0);
            if (motions != nullptr) motions->push_back(nullptr);
            fingers = hop.fingers;
        }
        if (hop.steps == 0) continue;
        c->kind = Kind::kMove;
        c->move = hop.command;
        c->fingers.clear();
        ManipulationStateSpace::setPose(scratch_, hop.end);
        path->append(scratch_, control, static_cast<double>(hop.steps));
        if (motions != nullptr) motions->push_back(hop.motion.get());
    }
    si_->freeControl(control);
    return path;
}

bool ContactModePathSimplifier::relocationHolds(const Pose2& pose, const FingerCoordinates& from,
                                                const FingerCoordinates& to) {
    const ManipulationModel& model = space_->model();
    FingerCoordinates kept(to.size());
    for (unsigned int i = 0; i < to.size(); ++i) {
        if (to[i] == from[i]) {
            kept[i] = to[i];
        } else if (to[i] && !model.fingerPlacementValid(i, *to[i], pose)) {
            return false;
        }
    }
    return model.integrator().restState(data_, pose, model.fingerContacts(kept)).has_value();
}

bool ContactModePathSimplifier::finishFrom(std::vector<Hop>& hops, const std::vector<Hop>& rest,
                                           const std::function<bool()>& terminate) {
    const double l = space_->model().mechanics().characteristicLength;
    Pose2 pose = hops.back().end;
    FingerCoordinates fingers = hops.back().fingers;
    for (const Hop& hop : rest) {
        if (inGoal(pose)) return true;
        if (hop.steps > 0 && hop.fingers != fingers) {
            // Keep the grasp the object arrives with if it still makes this move: one relocation fewer.
            ManipulationStateSpace::setFingers(tail_, fingers);
            auto kept = std::make_shared<const IntegrationResult>(
                extension_.integrate(pose, hop.command, tail_, 0, terminate));
            if (kept->steps() > 0 &&
                weightedDistance(kept->path.back().pose, hop.end, l) <= kNodeReachTolerance * l) {
                pose = kept->path.back().pose;
                hops.push_back(Hop{fingers, hop.command, kept->steps(), pose, std::move(kept)});
                continue;
            }
        }
        if (hop.fingers != fingers && !relocationHolds(pose, fingers, hop.fingers)) return false;
        fingers = hop.fingers;
        if (hop.steps == 0) {
            Hop relocation;
            relocation.fingers = fingers;
            relocation.end = pose;
            hops.push_back(std::move(relocation));
            continue;
        }
        ManipulationStateSpace::setFingers(tail_, fingers);
        auto motion = std::make_shared<const IntegrationResult>(
            extension_.integrate(pose, hop.command, tail_, 0, terminate));
        if (motion->steps() == 0) return false;
        pose = motion->path.back().pose;
        hops.push_back(Hop{fingers, hop.command, motion->steps(), pose, std::move(motion)});
    }
    return inGoal(pose);
}

bool ContactModePathSimplifier::connect(const ompl::base::State* start, std::vector<Hop>& hops, std::size_t i,
                                        std::size_t j, bool relocateAnywhere, double& cost, PlanQuality& quality,
                                        const ompl::base::PlannerTerminationCondition& ptc) {
    const ManipulationModel& model = space_->model();
    const double l = model.mechanics().characteristicLength;
    const Pose2 from = i == 0 ? ManipulationStateSpace::pose(start) : hops[i - 1].end;
    const bool toGoal = j == hops.size();
    const Pose2 target = toGoal ? goalTarget(from, hops.back().end) : hops[j - 1].end;
    const FingerCoordinates arriving = i == 0 ? space_->fingers(start) : hops[i - 1].fingers;
    si_->copyState(source_, start);
    ManipulationStateSpace::setPose(source_, from);
    ManipulationStateSpace::setFingers(source_, arriving);
    const std::vector<Contact> contacts_W = model.contacts(from);
    const ExtensionSource source = extension_.source(source_, contacts_W);
    const std::vector<Hop> rest(hops.begin() + static_cast<std::ptrdiff_t>(j), hops.end());
    const auto terminate = [&ptc] { return ptc.eval(); };

    const auto replaces = [&](const ExtensionEdge& edge) {
        const Pose2 end = edge.motion.path.back().pose;
        if (!toGoal && weightedDistance(end, target, l) > kNodeReachTolerance * l) return false;
        std::vector<Hop> candidate(hops.begin(), hops.begin() + static_cast<std::ptrdiff_t>(i));
        candidate.push_back(Hop{space_->fingers(edge.fingers), edge.motion.command, edge.motion.steps(), end, {}});
        // Most candidates lose on a bound of their cost alone: then the rest of the path is not
        // integrated again (before the rest, the bound of the hops so far) nor costed as a plan,
        // and the motion is not copied.
        if (cannotWin(start, candidate, cost, quality)) return false;
        candidate.back().motion = std::make_shared<const IntegrationResult>(edge.motion);
        if (!finishFrom(candidate, rest, terminate) || cannotWin(start, candidate, cost, quality)) return false;
        const PlanQuality candidateQuality = qualityOf(start, candidate);
        const double candidateCost = costOf(candidateQuality);
        if (candidateCost >= cost - kCostTolerance || candidateQuality.length > quality.length + kCostTolerance) {
            return false;
        }
        hops = std::move(candidate);
        cost = candidateCost;
        quality = candidateQuality;
        return true;
    };

    for (const EnumeratedMode& mode : model.modes(contacts_W, from)) {
        if (ptc) return false;
        const std::vector<Twist2> directions = extension_.progressDirections(source, mode.mode, target);
        if (directions.empty()) continue;
        ExtensionEdge held;
        held.fingers = source_;
        held.motion = extension_.extendHeld(source, mode.mode, target, terminate);
        if (held.motion.steps() > 0 && replaces(held)) return true;
        // Relocate now to a grasp the path uses at node j (arriving or leaving), so that what
        // follows needs no relocation of its own.
        for (std::size_t k = j - 1; relocateAnywhere && k <= j && k < hops.size(); ++k) {
            const FingerCoordinates& grasp = hops[k].fingers;
            if (grasp == arriving || !relocationHolds(from, arriving, grasp)) continue;
            si_->copyState(grasp_, source_);
            ManipulationStateSpace::setFingers(grasp_, grasp);
            ExtensionSource regrasped = source;
            regrasped.state = grasp_;
            ExtensionEdge early;
            early.relocated = true;
            early.fingers = grasp_;
            early.motion = extension_.extendHeld(regrasped, mode.mode, target, terminate);
            if (early.motion.steps() > 0 && replaces(early)) return true;
        }
        if ((toGoal || relocateAnywhere) &&
            extension_.extendRelocated(source, mode.mode, target, directions, false, rng_, replaces, terminate)) {
            return true;
        }
    }
    return false;
}

ContactModePathSimplifier::Report ContactModePathSimplifier::simplify(
    ompl::control::PathControl& path, const ompl::base::PlannerTerminationCondition& given) {
    Report report;
    const Plan original = buildPlan(*space_, &path, {});
    report.before = planQuality(original);
    report.after = report.before;
    // The work budget: integration steps in proportion to the plan, counted, not timed.
    const std::size_t stepsAtStart = extension_.statistics().integrationSteps.load();
    const std::size_t stepBudget = kStepBudgetPerPlanStep * original.steps.size();
    const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerOrTerminationCondition(
        given, ompl::base::PlannerTerminationCondition([this, stepsAtStart, stepBudget] {
            return extension_.statistics().integrationSteps.load() - stepsAtStart >= stepBudget;
        }));
    std::vector<Hop> hops = hopsOf(path);
    if (hops.empty() || !inGoal(hops.back().end)) return report;
    ompl::base::State* start = si_->cloneState(path.getState(0));
    const FingerCoordinates startFingers = space_->fingers(start);
    PlanQuality current = report.before;
    double cost = costOf(current);
    // Two phases: first the cheap shortcuts (relocations only toward the goal, the fingers held
    // toward every other node), then, once those change nothing, relocations toward every node.
    for (const bool relocateAnywhere : {false, true}) {
        bool changed = true;
        for (int pass = 0; pass < kMaxPasses && changed && !ptc; ++pass) {
            changed = false;
            for (std::size_t i = 0; i < hops.size() && !ptc; ++i) {
                const FingerCoordinates& arriving = i == 0 ? startFingers : hops[i - 1].fingers;
                for (std::size_t j = hops.size(); j > i && !ptc; --j) {
                    // A single hop without a relocation is already the shortest way to its end.
                    if (j == i + 1 && hops[i].fingers == arriving) continue;
                    ++report.attempts;
                    if (connect(start, hops, i, j, relocateAnywhere, cost, current, ptc)) {
                        ++report.shortcuts;
                        changed = true;
                        break;
                    }
                }
            }
        }
    }
    if (report.shortcuts > 0) {
        const std::unique_ptr<ompl::control::PathControl> simplified = pathOf(start, hops);
        const Plan plan = buildPlan(*space_, simplified.get(), {});
        report.checked = plan.solved && checkPlan(space_->model().problem(), plan).valid();
        if (report.checked) {
            path = *simplified;
            report.after = current;
        }
    }
    si_->freeState(start);
    return report;
}

}  // namespace cmgp
