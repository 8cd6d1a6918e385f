#pragma once

/// \file
/// \brief Shortcuts for contact-mode paths (OMPL's PathSimplifier handles geometric paths only), made
/// by the planners' own extension step, so they obey the same physics and validity.

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "cmgp/domain/Plan.h"
#include "cmgp/planners/ModeGuidedExtension.h"
#include "cmgp/planners/PlanObjective.h"

namespace cmgp {

/// \brief Shortens a solution path over a ManipulationSetup's spaces in the cost a robot pays
/// (PlanObjective: length, relocations, mode switches), never making it longer.
///
/// The path is read as hops, each an optional finger relocation at rest and then one move. A greedy
/// pass takes each node i from the start and each later node j from the goal backwards (j = i + 1
/// only to drop a relocation) and tries to reach j from i in one hop, under each contact mode at i:
/// with i's fingers held, then regrasped to a grasp the path uses arriving at or leaving j, then
/// with random relocations (ModeGuidedExtension). A hop ending in the goal or near j is followed by
/// the rest of the path's moves integrated again from its end, each with the grasp the object
/// arrives with if that still makes the move, else with its own fingers after a relocation the kept
/// fingers must hold. The first candidate that reaches the goal, costs less and is not longer
/// replaces the path; one whose cost bound already loses is not finished, and candidates are costed
/// from their hops' own dense paths, never integrated twice.
///
/// Phase 1 relocates only on hops to the goal and never regrasps; phase 2 does both toward every
/// node. The cheap phase first lets a small budget still get the cheap shortcuts
/// (docs/benchmarks/README.md, "Plan quality: the path simplifier"). Each phase repeats passes until
/// one changes nothing, at most eight; all stops at `ptc` or after kStepBudgetPerPlanStep integration
/// steps per plan step, so the work is bounded without a clock and, unless a time limit cuts it,
/// deterministic for a given ompl::RNG seed. A result that fails checkPlan() leaves the path as
/// given. Not thread-safe.
class ContactModePathSimplifier {
public:
    /// \brief What a simplification did.
    struct Report {
        PlanQuality before;           ///< the path given
        PlanQuality after;            ///< the path returned
        std::size_t shortcuts{0};     ///< candidates that replaced the path
        std::size_t attempts{0};      ///< node pairs tried
        bool checked{true};           ///< the result passed the plan rules (false: the path is unchanged)
    };

    /// Integration steps per step of the plan given; a large world's long plan would otherwise take seconds.
    static constexpr std::size_t kStepBudgetPerPlanStep = 1000;

    /// \brief Simplifies paths of `si` (a ManipulationStateSpace and ContactModeControlSpace) that must
    /// still reach `goal`, lowering `objective`.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    ContactModePathSimplifier(ompl::control::SpaceInformationPtr si, ompl::base::GoalPtr goal,
                              PlanObjective objective = {});
    ~ContactModePathSimplifier();
    ContactModePathSimplifier(const ContactModePathSimplifier&) = delete;
    ContactModePathSimplifier& operator=(const ContactModePathSimplifier&) = delete;

    /// \brief The extension step's tunables (relocation attempts, stability filter), for writing.
    ModeGuidedExtension::Settings& extensionSettings() { return extension_.settings(); }

    /// \brief Seeds the relocation draws; by default they come from ompl::RNG's seed sequence.
    void setSeed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }

    /// \brief Simplifies `path`, whose last state satisfies the goal, in place (start kept, goal
    /// reached, never longer, cost not higher); `ptc` is polled between candidates and in integrations.
    Report simplify(ompl::control::PathControl& path, const ompl::base::PlannerTerminationCondition& ptc);

    /// \brief The relocations, mode switches and length of the plan `path` builds.
    PlanQuality quality(const ompl::control::PathControl& path) const;

private:
    /// The fingers held during the move (a relocation where they differ from the previous hop's).
    struct Hop {
        FingerCoordinates fingers;
        MoveCommand command;
        std::size_t steps{0};         ///< 0: a relocation only
        Pose2 end;                    ///< X_WO after the move
        std::shared_ptr<const IntegrationResult> motion;  ///< the move's dense path (null: none)
    };
    struct Candidate;  // a path under evaluation (defined in the .cpp)

    std::vector<Hop> hopsOf(const ompl::control::PathControl& path);
    /// The path of `hops`; `motions`, if given, receives per control its hop's dense path (null for
    /// a relocation).
    std::unique_ptr<ompl::control::PathControl> pathOf(const ompl::base::State* start, const std::vector<Hop>& hops,
                                                      std::vector<const IntegrationResult*>* motions = nullptr) const;
    /// quality() of the path of `hops`, from their own dense paths.
    PlanQuality qualityOf(const ompl::base::State* start, const std::vector<Hop>& hops) const;
    bool connect(const ompl::base::State* start, std::vector<Hop>& hops, std::size_t i, std::size_t j,
                 bool relocateAnywhere, double& cost, PlanQuality& quality,
                 const ompl::base::PlannerTerminationCondition& ptc);
    bool finishFrom(std::vector<Hop>& hops, const std::vector<Hop>& rest, const std::function<bool()>& terminate);
    bool relocationHolds(const Pose2& pose, const FingerCoordinates& from, const FingerCoordinates& to);
    bool inGoal(const Pose2& X_WO) const;
    Pose2 goalTarget(const Pose2& from, const Pose2& pathEnd) const;
    double costOf(const PlanQuality& quality) const;
    /// A lower bound: the hops' relocations, no mode switches, straight moves between the hops' ends.
    PlanQuality qualityBound(const ompl::base::State* start, const std::vector<Hop>& hops) const;
    bool cannotWin(const ompl::base::State* start, const std::vector<Hop>& hops, double cost,
                   const PlanQuality& quality) const;

    ompl::control::SpaceInformationPtr si_;
    const ManipulationStateSpace* space_;
    ompl::base::GoalPtr goal_;
    PlanObjective objective_;
    ModeGuidedExtension extension_;
    ManipulationData data_;  ///< relocationHolds()' QP workspace
    mutable ompl::base::State* scratch_;  ///< a state for goal tests and for building paths
    ompl::base::State* source_;  ///< the node a shortcut starts from
    ompl::base::State* tail_;    ///< the fingers of a move of the rest of the path, integrated again
    ompl::base::State* grasp_;   ///< the node a shortcut starts from, regrasped to a later node's fingers
    ompl::RNG rng_;
};

}  // namespace cmgp
