#pragma once

/**
 * \file
 * \brief From a problem to a configured ompl::control::SimpleSetup: state and control spaces,
 * propagator, validity checker, start, goal region and planner.
 */

#include <ompl/base/Planner.h>
#include <ompl/control/SimpleSetup.h>

#include <memory>
#include <string>
#include <vector>

#include "cmgp/io/Problem.h"
#include "cmgp/mechanics/ManipulationModel.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// One "key = value" parameter setting and where it came from (for error messages).
struct ParameterSetting {
    std::string key;
    std::string value;
    std::string origin;  ///< e.g. "p.yaml: planner.goal_bias" or "--set goal_bias"
};

/**
 * \brief A control::SimpleSetup for one manipulation problem.
 *
 * Physics parameters (contact_band, max_penetration, step_size, friction_margin, velocity_margin,
 * force_regularization) are fixed when the setup is built, because the planner, the propagator and
 * the plan checker must agree on them; they are also declared (read-only) on the
 * SpaceInformation's ParamSet so that OMPL's Benchmark logs them. Every other setting is a
 * parameter of the planner, by the name it declares to OMPL.
 */
class ManipulationSetup : public ompl::control::SimpleSetup {
public:
    /// The planners `plannerName` accepts: ContactModeRRT, ContactModeTree and OMPL's control RRT,
    /// KPIECE1, SST and PDST (random contact modes, no mode guidance).
    static const std::vector<std::string>& plannerNames();

    /**
     * @param[in] problem a loaded problem
     * @param[in] settings parameter overrides, applied in order (later ones win)
     * @param[in] plannerName one of plannerNames()
     * @throws cmgp::Exception "<origin>: <what>" for an unknown key or a bad value, or an unknown planner
     */
    explicit ManipulationSetup(Problem problem, const std::vector<ParameterSetting>& settings = {},
                               const std::string& plannerName = "ContactModeRRT");

    const ManipulationModel& model() const { return *model_; }
    const std::shared_ptr<const ManipulationModel>& modelPointer() const { return model_; }
    const std::shared_ptr<ManipulationStateSpace>& manipulationSpace() const { return manipulationSpace_; }
    const std::string& plannerName() const { return plannerName_; }

    /// Allocates a planner of the given name on this setup's SpaceInformation.
    ompl::base::PlannerPtr allocatePlanner(const std::string& name) const;

    /// Every parameter of the planner and of the physics with its value, sorted by name.
    std::vector<std::pair<std::string, std::string>> parameterValues() const;

    /// Physics parameter names (set only at construction).
    static const std::vector<std::string>& physicsParameterNames();

    /// The physics parameters among `settings` (other keys are ignored). @throws cmgp::Exception on bad values
    static PhysicsParameters physicsFrom(const std::vector<ParameterSetting>& settings);

    /// The settings of a problem file's `planner:` block, with origins "<file>: planner.<key>".
    static std::vector<ParameterSetting> problemSettings(const Problem& problem);

private:
    void declarePhysicsParameters();

    std::shared_ptr<const ManipulationModel> model_;
    std::shared_ptr<ManipulationStateSpace> manipulationSpace_;
    std::string plannerName_;
};

}  // namespace cmgp
