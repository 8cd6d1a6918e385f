#pragma once

/// \file
/// \brief The mode-guided extension as an OMPL DirectedControlSampler, and stock control::RRT using it
/// (which isolates the planner loop from the contact-mode guidance).

#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

#include "cmgp/planners/ModeGuidedExtension.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief Steers by contact modes: every feasible mode at the source is integrated toward the target
/// with the fingers held and the move ending closest is kept; when none moves the object, up to
/// relocationAttempts random finger subsets are tried (CHANGE-MANIP-CONTACT). `dest` is written by
/// re-propagating the chosen control, so PathControl::check() replays it exactly. One per planner
/// (it owns an RNG); not thread-safe.
class ModeGuidedControlSampler : public ompl::control::DirectedControlSampler {
public:
    static constexpr unsigned int kDefaultRelocationAttempts = 8;  ///< finger subsets tried per relocation

    /// \brief `si`, over a ManipulationStateSpace and a ContactModeControlSpace, must outlive the sampler.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace
    explicit ModeGuidedControlSampler(const ompl::control::SpaceInformation* si,
                                      unsigned int relocationAttempts = kDefaultRelocationAttempts);
    ~ModeGuidedControlSampler() override;
    ModeGuidedControlSampler(const ModeGuidedControlSampler&) = delete;
    ModeGuidedControlSampler& operator=(const ModeGuidedControlSampler&) = delete;

    /// \brief Writes the best control toward `dest`'s pose and the state it reaches into `dest` (the null
    /// control and a copy of `source` when nothing works or the reached state is invalid).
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

/// \brief "ModeGuidedRRT": stock control::RRT, parameters included, with a ModeGuidedControlSampler
/// instead of the directed control sampler of random modes.
class ModeGuidedRRT : public ompl::control::RRT {
public:
    /// `si` over a ManipulationStateSpace and a ContactModeControlSpace.
    explicit ModeGuidedRRT(const ompl::control::SpaceInformationPtr& si);
    using ompl::base::Planner::solve;
    /// Installs a ModeGuidedControlSampler (once), then runs control::RRT::solve().
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
};

}  // namespace cmgp
