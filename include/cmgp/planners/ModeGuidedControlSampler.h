#pragma once

/// \file
/// \brief The paper's mode-guided extension packaged as an OMPL DirectedControlSampler, and stock
/// control::RRT using it: isolates the planner loop (OMPL's RRT) from the contact-mode guidance.

#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

#include "cmgp/planners/ModeGuidedExtension.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief Steers toward a target by contact modes: at the source it enumerates every feasible contact
/// mode of the environment contacts, integrates each with the source's fingers held toward the
/// target pose (FORWARD-INTEGRATE, at most the SpaceInformation's maximum control duration in steps)
/// and keeps the move that ends closest to the target under the state-space distance. When no mode
/// moves the object (no fingers yet, or the fingers cannot push it) it relocates a random non-empty
/// subset of fingers to random collision-free points of the allowed outline, but only if the kept
/// fingers and the environment contacts (all sticking) hold the object in static equilibrium
/// (CHANGE-MANIP-CONTACT), trying up to relocationAttempts subsets. The reached state is written to
/// `dest` by re-propagating the chosen control, so it is exactly what OMPL's PathControl::check()
/// and the plan builder replay. One sampler per planner (it owns an RNG); not thread-safe.
class ModeGuidedControlSampler : public ompl::control::DirectedControlSampler {
public:
    /// Finger subsets tried per relocation.
    static constexpr unsigned int kDefaultRelocationAttempts = 8;

    /// \brief `si`, over a ManipulationStateSpace and a ContactModeControlSpace, must outlive the sampler.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit ModeGuidedControlSampler(const ompl::control::SpaceInformation* si,
                                      unsigned int relocationAttempts = kDefaultRelocationAttempts);
    ~ModeGuidedControlSampler() override;
    ModeGuidedControlSampler(const ModeGuidedControlSampler&) = delete;
    ModeGuidedControlSampler& operator=(const ModeGuidedControlSampler&) = delete;

    /// \brief Writes the best control toward the pose of `dest` (the null control when nothing
    /// works) and the state it reaches into `dest` (a copy of `source` when nothing works or the
    /// reached state is invalid).
    /// @return the control's duration in steps (1 for a relocation); 0 when nothing works
    unsigned int sampleTo(ompl::control::Control* control, const ompl::base::State* source,
                          ompl::base::State* dest) override;
    /// sampleTo(control, source, dest): the choice does not depend on the previous control.
    unsigned int sampleTo(ompl::control::Control* control, const ompl::control::Control* previous,
                          const ompl::base::State* source, ompl::base::State* dest) override;

private:
    unsigned int bestMove(ompl::control::Control* control, const ompl::base::State* source,
                          const ompl::base::State* dest);
    bool relocate(ompl::control::Control* control, const ompl::base::State* source);

    const ompl::control::SpaceInformation* siC_;
    const ManipulationStateSpace* space_;
    unsigned int relocationAttempts_;
    std::unique_ptr<ModeGuidedExtension> extension_;  ///< FORWARD-INTEGRATE and CHANGE-MANIP-CONTACT
    ompl::base::State* relocated_;  ///< scratch: the fingers of a relocation under way
    ompl::RNG rng_;
};

/// \brief OMPL's control::RRT with a ModeGuidedControlSampler instead of the SpaceInformation's
/// directed control sampler (random modes); named "ModeGuidedRRT". Everything else, including
/// goal_bias and its other parameters, is stock control::RRT.
class ModeGuidedRRT : public ompl::control::RRT {
public:
    /// `si` over a ManipulationStateSpace and a ContactModeControlSpace.
    explicit ModeGuidedRRT(const ompl::control::SpaceInformationPtr& si);
    using ompl::base::Planner::solve;
    /// Installs a ModeGuidedControlSampler (once), then runs control::RRT::solve().
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
};

}  // namespace cmgp
