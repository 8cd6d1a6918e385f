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

/// \brief A control::SimpleSetup for one manipulation problem.
///
/// Physics parameters (contact_band, max_penetration, step_size, friction_margin, velocity_margin,
/// force_regularization) are fixed when the setup is built, because the planner, the propagator and
/// the plan checker must agree on them; they are also declared (read-only: setParam() returns false
/// with a warning) on the state space's ParamSet, which every SpaceInformation includes before and
/// after its setup(), so that OMPL's Benchmark logs them. Every other setting is a parameter of the
/// planner, by the name it declares to OMPL.
class ManipulationSetup : public ompl::control::SimpleSetup {
public:
    /// The planners `plannerName` accepts, in this order: ContactModeRRT, ContactModeTree, OMPL's
    /// control RRT, KPIECE1, SST, EST and PDST (random contact modes, no mode guidance) and
    /// ModeGuidedRRT (OMPL's control RRT steering by contact modes). The geometric baseline's
    /// planners run on a geometric setup instead (cmgp/planners/GeometricBaseline.h).
    static const std::vector<std::string>& plannerNames();

    /// @throws cmgp::Exception `unknown planner "NAME" (known: ContactModeRRT, ...)`
    static void checkPlannerName(const std::string& name);

    /// \brief Builds the model, the spaces (propagation step size 1, control durations 1 to 20
    /// steps), the propagator, the validity checker, the start (the problem's pose and initial
    /// fingers), the goal and the planner. The problem's own `planner:` block (problemSettings()) is
    /// applied first, then `settings` in order (later ones win).
    /// @throws cmgp::Exception "<origin>: <what>" for an unknown key or a bad value; checkPlannerName()'s
    ///         message for an unknown planner; also if ManipulationModel rejects the problem
    explicit ManipulationSetup(Problem problem, const std::vector<ParameterSetting>& settings = {},
                               const std::string& plannerName = "ContactModeRRT");

    /// The problem prepared for planning, shared by the spaces, propagator and checker.
    const ManipulationModel& model() const { return *model_; }
    /// The model, as shared by the state space.
    const std::shared_ptr<const ManipulationModel>& modelPointer() const { return model_; }
    /// The state space of the SpaceInformation.
    const std::shared_ptr<ManipulationStateSpace>& manipulationSpace() const { return manipulationSpace_; }
    /// The planner built at construction.
    const std::string& plannerName() const { return plannerName_; }

    /// A planner with default parameters on this setup's SpaceInformation (for tools::Benchmark or
    /// tools::ParallelPlan).
    /// @throws cmgp::Exception for a name not in plannerNames()
    ompl::base::PlannerPtr allocatePlanner(const std::string& name) const;

    /// \brief Solves with `threads` independent planners of this setup's kind (ContactModeRRT or
    /// ContactModeTree) on its SpaceInformation, each with its own problem definition (the same start
    /// and goal region) and random numbers, concurrently, and keeps the first solution by `rule`
    /// (PlannerRace::Rule). Planner 0 is the setup's own
    /// planner; planners 1..threads-1 are made after it with its parameter values, in index order, so
    /// their random numbers come from OMPL's seed sequence in a fixed order. Afterwards
    /// getPlanner(), getProblemDefinition(), getSolutionPath() and getPlannerData() describe the
    /// chosen run and getLastPlanComputationTime() is the wall time of the whole race. With one
    /// thread it is solve() with that planner's termination condition. `limits` makes the termination
    /// condition of one planner (time, its nodes and iterations).
    /// @return the chosen planner's status (CRASH when any planner crashed)
    /// @throws cmgp::Exception if threads is 0 or the planner is not a ContactModeRRT (or ContactModeTree)
    ompl::base::PlannerStatus solveInParallel(unsigned int threads, const PlannerRace::TerminationFactory& limits,
                                              PlannerRace::Rule rule);

    /// Every parameter of the current planner and of the physics, sorted by name.
    std::vector<std::pair<std::string, std::string>> parameterValues() const;

    /// The parameters set only at construction, listed in the class comment.
    static const std::vector<std::string>& physicsParameterNames();

    /// The values physicsFrom() accepts (its own table), in physicsParameterNames() order.
    static std::vector<std::pair<std::string, NumericRange>> physicsParameterRanges();

    /// \brief The problem's defaults (PhysicsParameters::forProblem()) overridden, in order, by the
    /// physics parameters among `settings`; other keys are ignored.
    /// @throws cmgp::Exception "<origin>: ..." for a value that is not a finite number or is outside
    ///         its range: contact_band [1e-6, 1e-2] m, max_penetration [1e-7, 1.9e-3] m, step_size
    ///         [1e-3, 1], friction_margin [0, 0.5], velocity_margin [0, 0.1], force_regularization
    ///         [1e-9, 0.1]
    static PhysicsParameters physicsFrom(const Problem& problem, const std::vector<ParameterSetting>& settings);

    /// \brief Applies one setting to a parameter `planner` declares, strictly (for planners allocated
    /// with allocatePlanner() or allocateGeometricPlanner(), which start with default parameters).
    /// @throws cmgp::Exception "<origin>: <planner> has no parameter "KEY"", or "<origin>: <why the
    ///         value is refused>"
    static void applyPlannerSetting(ompl::base::Planner& planner, const ParameterSetting& setting);

    /// A problem file's `planner:` block, in file order, with origin "<file>: planner.<key>".
    static std::vector<ParameterSetting> problemSettings(const Problem& problem);

    /// \brief Simplifies the exact solution path in place with a ContactModePathSimplifier (what
    /// SimpleSetup::simplifySolution() is for geometric paths), with the planner's relocation
    /// attempts and stability filter when it is a ContactModeRRT. Nothing happens without an exact
    /// solution. The simplifier stops after `maxSeconds` [s] or when no shortcut helps.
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
    /// \brief Anytime planning, as OMPL's asymptotically optimal planners improve a solution until the
    /// time is up: solves, simplifies the solution, and solves again from an empty tree with the
    /// planner's next random numbers, keeping the solution of lowest plan cost, until `ptc` holds
    /// (or settings.maxRuns runs). The kept solution is left as the solution path; the planner's
    /// tree is the last run's. `ptc` is also each run's termination condition, so a condition on the
    /// planner's iterations (reset by clear()) limits each run.
    AnytimeResult solveAnytime(const ompl::base::PlannerTerminationCondition& ptc, const AnytimeSettings& settings);

private:
    std::shared_ptr<const ManipulationModel> model_;
    std::shared_ptr<ManipulationStateSpace> manipulationSpace_;
    std::string plannerName_;
};

}  // namespace cmgp
