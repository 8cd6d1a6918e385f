#pragma once

/// \file
/// \brief From a problem to a configured ompl::control::SimpleSetup: state and control spaces,
/// propagator, validity checker, start, goal region and planner.

#include <ompl/base/Planner.h>
#include <ompl/control/SimpleSetup.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/NumericRange.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/mechanics/ManipulationModel.h"
#include "cmgp/planners/PlanObjective.h"
#include "cmgp/planners/PlannerRace.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// One "key = value" parameter setting and where it came from (for error messages).
struct ParameterSetting {
    std::string key;     ///< a physics parameter or a parameter the planner declares, e.g. "goal_bias"
    std::string value;   ///< its value as text, e.g. "0.25"
    std::string origin;  ///< e.g. "p.yaml: planner.goal_bias" or "--set goal_bias"
};

/// \brief A control::SimpleSetup for one manipulation problem. The physics parameters are fixed when it
/// is built, since the planner, the propagator and the plan checker must agree on them, and declared
/// read-only so that OMPL's Benchmark logs them (docs/ompl.md 1.1); every other setting is the
/// planner's own parameter.
class ManipulationSetup : public ompl::control::SimpleSetup {
public:
    /// The planners `plannerName` accepts, in order: ContactModeRRT, ContactModeTree, OMPL's control
    /// RRT, KPIECE1, SST, EST and PDST (random modes) and ModeGuidedRRT (docs/ompl.md section 3).
    static const std::vector<std::string>& plannerNames();

    /// @throws cmgp::Exception `unknown planner "NAME" (known: ContactModeRRT, ...)`
    static void checkPlannerName(const std::string& name);

    /// \brief Builds everything, with control durations of 1 to 20 steps; problemSettings() are applied
    /// first, then `settings` (later ones win).
    /// @throws cmgp::Exception "<origin>: <what>" for an unknown key or a bad value; checkPlannerName()'s
    ///         message for an unknown planner; also if ManipulationModel rejects the problem
    explicit ManipulationSetup(Problem problem, const std::vector<ParameterSetting>& settings = {},
                               const std::string& plannerName = "ContactModeRRT");

    const ManipulationModel& model() const { return *model_; }  ///< shared by spaces, propagator, checker
    const std::shared_ptr<const ManipulationModel>& modelPointer() const { return model_; }  ///< the model, shared
    /// The state space of the SpaceInformation.
    const std::shared_ptr<ManipulationStateSpace>& manipulationSpace() const { return manipulationSpace_; }
    const std::string& plannerName() const { return plannerName_; }  ///< the planner built at construction

    /// A planner with default parameters on this setup's SpaceInformation (for tools::Benchmark).
    /// @throws cmgp::Exception for a name not in plannerNames()
    ompl::base::PlannerPtr allocatePlanner(const std::string& name) const;

    /// \brief Races `threads` planners of this setup's kind (PlannerRace, by `rule`): planner 0 is its
    /// own, the others copies of its parameters made in index order, so their seeds come from OMPL's
    /// seed sequence in a fixed order. Afterwards the setup's getters describe the chosen run and
    /// getLastPlanComputationTime() the whole race. `limits` makes each planner's termination condition.
    /// @return the chosen planner's status (CRASH when any planner crashed)
    /// @throws cmgp::Exception if threads is 0 or the planner is not a ContactModeRRT (or ContactModeTree)
    ompl::base::PlannerStatus solveInParallel(unsigned int threads, const PlannerRace::TerminationFactory& limits,
                                              PlannerRace::Rule rule);

    /// Every parameter of the current planner and of the physics, sorted by name.
    std::vector<std::pair<std::string, std::string>> parameterValues() const;

    /// The parameters set only at construction: contact_band, max_penetration, step_size,
    /// friction_margin, velocity_margin and force_regularization.
    static const std::vector<std::string>& physicsParameterNames();

    /// The values physicsFrom() accepts (its own table), in physicsParameterNames() order.
    static std::vector<std::pair<std::string, NumericRange>> physicsParameterRanges();

    /// \brief The problem's defaults (PhysicsParameters::forProblem()) overridden, in order, by the
    /// physics parameters among `settings`; other keys are ignored.
    /// @throws cmgp::Exception "<origin>: ..." for a value that is not a finite number or is outside
    ///         its range (physicsParameterRanges())
    static PhysicsParameters physicsFrom(const Problem& problem, const std::vector<ParameterSetting>& settings);

    /// \brief Applies one setting strictly to a planner from allocatePlanner() or allocateGeometricPlanner().
    /// @throws cmgp::Exception "<origin>: <planner> has no parameter "KEY"", or "<origin>: <why the
    ///         value is refused>"
    static void applyPlannerSetting(ompl::base::Planner& planner, const ParameterSetting& setting);

    /// A problem file's `planner:` block, in file order, with origin "<file>: planner.<key>".
    static std::vector<ParameterSetting> problemSettings(const Problem& problem);

    /// \brief Simplifies the exact solution path in place (ContactModePathSimplifier) until `maxSeconds`
    /// [s] or no shortcut helps, with a ContactModeRRT's relocation attempts and stability filter.
    /// @return before and after with the time taken, or nothing without an exact solution
    std::optional<PlanSimplification> simplifySolution(double maxSeconds, const PlanObjective& objective = {});

    /// How solveAnytime() spends its time.
    struct AnytimeSettings {
        double simplifyTime{1.0};  ///< [s] the simplifier's budget after each solution; 0: none
        PlanObjective objective;   ///< the plan cost to lower
        std::size_t maxRuns{0};    ///< planner runs at most; 0: until the termination condition
    };
    /// What solveAnytime() found.
    struct AnytimeResult {
        ompl::base::PlannerStatus status;  ///< the best run's status (the last run's if none solved)
        std::size_t runs{0};               ///< planner runs started
        std::size_t solutions{0};          ///< runs that found an exact solution
        double bestCost{0.0};              ///< the plan cost of the kept solution
        std::optional<PlanSimplification> simplification;  ///< the kept solution's simplification
    };
    /// \brief Solves, simplifies and solves again from an empty tree with the next random numbers until
    /// `ptc` holds (or maxRuns), keeping the solution of lowest plan cost. `ptc` is also each run's
    /// condition, so a limit on the planner's iterations (reset by clear()) is per run.
    AnytimeResult solveAnytime(const ompl::base::PlannerTerminationCondition& ptc, const AnytimeSettings& settings);

private:
    std::shared_ptr<const ManipulationModel> model_;
    std::shared_ptr<ManipulationStateSpace> manipulationSpace_;
    std::string plannerName_;
};

}  // namespace cmgp
