#pragma once

/**
 * \file
 * \brief The path simplifier for contact-mode paths (OMPL's PathSimplifier serves geometric paths
 * only): shortcuts by the planner's own extension step, with the same physics and validity.
 */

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

/**
 * \brief Shortens a solution path over a ManipulationSetup's spaces in the plan cost a robot pays
 * (PlanObjective: length, relocations, mode switches).
 *
 * The path is read as hops, each an optional finger relocation at rest followed by one move. In
 * greedy passes, for each node i from the start and each later node j from the goal backwards, it
 * tries to reach node j from node i in ONE hop: under every contact mode at node i, first with
 * node i's fingers held, then with relocated fingers (ModeGuidedExtension, the planner's own
 * step). A hop that ends in the goal (j the last node) or near node j is followed by the rest of
 * the path re-integrated from where it ended: each later move's command integrated again, with
 * the fingers the object arrives with when they still make the move, else with its own fingers
 * and a relocation inserted (held only if the kept fingers hold the object). Besides node i's
 * fingers and random relocations, a hop may start by regrasping to the fingers the path uses at
 * node j, so that what follows needs no relocation of its own. The candidate replaces the path when it reaches the goal, costs less and is not
 * longer. This removes detours, relocations that a kept grasp makes unnecessary (j = i + 1) and
 * merges consecutive moves under one mode. It works in two phases, cheap first: relocated
 * fingers only for hops to the goal (the fingers held toward every other node), then relocated
 * fingers toward every node, so that a small budget still gets the cheap shortcuts. In each phase,
 * passes repeat until one changes nothing, the termination condition holds or eight passes are
 * done; and all of it stops once the integrations have taken kStepBudgetPerPlanStep steps per step
 * of the plan given. So the work is bounded without a clock, in proportion to the plan, and a
 * simplification that no time limit cuts is deterministic.
 *
 * Every candidate is built and costed as the plan it would be; the result is checked with the plan
 * rules (checkPlan()), and a result that would fail them is discarded for the path given.
 * Deterministic for a given ompl::RNG seed. Not thread-safe.
 */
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

    /// Integration steps the simplifier may take per step of the plan it is given (a large
    /// world's long plan would otherwise keep it busy for many seconds).
    static constexpr std::size_t kStepBudgetPerPlanStep = 1000;

    /**
     * \brief A simplifier for paths of `si` toward `goal`.
     * @param[in] si control space information over a ManipulationStateSpace and ContactModeControlSpace
     * @param[in] goal the goal the path must still reach
     * @param[in] objective the plan cost to lower
     * @throws cmgp::Exception if the state space is not a ManipulationStateSpace
     */
    ContactModePathSimplifier(ompl::control::SpaceInformationPtr si, ompl::base::GoalPtr goal,
                              PlanObjective objective = {});
    ~ContactModePathSimplifier();
    ContactModePathSimplifier(const ContactModePathSimplifier&) = delete;
    ContactModePathSimplifier& operator=(const ContactModePathSimplifier&) = delete;

    /// \brief The extension step's tunables (relocation attempts, stability filter).
    /// @return the settings, for writing
    ModeGuidedExtension::Settings& extensionSettings() { return extension_.settings(); }

    /// \brief Seeds the simplifier's random numbers (relocation draws); by default they come from
    /// ompl::RNG's seed sequence, like every planner's.
    /// @param[in] seed the seed
    void setSeed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }

    /**
     * \brief Simplifies `path` in place until no shortcut helps or `ptc` holds.
     * @param[in,out] path a solution path whose last state satisfies the goal; replaced by the
     * simplified one (start kept, goal reached, never longer, lower or equal cost)
     * @param[in] ptc termination condition, polled between candidates and inside integrations
     * @return before and after, and what was done
     */
    Report simplify(ompl::control::PathControl& path, const ompl::base::PlannerTerminationCondition& ptc);

    /**
     * \brief The quality of `path` as the plan it builds.
     * @param[in] path a path over the simplifier's spaces
     * @return its relocations, mode switches and length
     */
    PlanQuality quality(const ompl::control::PathControl& path) const;

private:
    /// One hop: the fingers held during the move (a relocation when they differ from the previous
    /// hop's), the move's command and duration, and the pose it ends at.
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
    /// A lower bound of the quality of the plan `hops` build from `start`: its relocations, no mode
    /// switches, and the length of straight moves between the hops' ends.
    PlanQuality qualityBound(const ompl::base::State* start, const std::vector<Hop>& hops) const;
    /// Whether a plan of `hops` is sure to cost at least `cost` or be longer than `quality`.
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
