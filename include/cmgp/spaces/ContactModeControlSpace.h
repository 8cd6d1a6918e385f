#pragma once

/**
 * \file
 * \brief Controls are contact modes: an edge either moves the object under a mode toward a target
 * with the fingers held, or relocates fingers with the object at rest.
 */

#include <ompl/control/ControlSampler.h>
#include <ompl/control/ControlSpace.h>

#include <memory>
#include <vector>

#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/**
 * \brief The control space of the manipulation problem. A control is constant along its edge:
 * - kMove: a MoveCommand (the environment contact mode, per contact feature, and the target pose);
 *   each propagation step is one FORWARD-INTEGRATE step with the fingers held;
 * - kRelocate: the new coordinate of every finger (PerimeterStateSpace::kOffObject lifts one off);
 *   the pose does not change;
 * - kHold: the null control; nothing changes.
 * Its nominal dimension is 3 + n (target pose and finger coordinates), for OMPL's bookkeeping.
 */
class ContactModeControlSpace : public ompl::control::ControlSpace {
public:
    /// What an edge does.
    enum class Kind { kHold, kMove, kRelocate };

    /// The control type.
    class ControlType : public ompl::control::Control {
    public:
        Kind kind{Kind::kHold};
        MoveCommand move;             ///< kMove
        std::vector<double> fingers;  ///< kRelocate: one coordinate per finger
    };

    /// Contact modes with more contacts than this cannot be serialized.
    static constexpr unsigned int kMaxSerializedContacts = 64;

    explicit ContactModeControlSpace(const std::shared_ptr<ManipulationStateSpace>& stateSpace);

    const ManipulationStateSpace& manipulationSpace() const { return *manipulationSpace_; }

    unsigned int getDimension() const override;
    ompl::control::Control* allocControl() const override;
    void freeControl(ompl::control::Control* control) const override;
    void copyControl(ompl::control::Control* destination, const ompl::control::Control* source) const override;
    bool equalControls(const ompl::control::Control* control1, const ompl::control::Control* control2) const override;
    void nullControl(ompl::control::Control* control) const override;
    ompl::control::ControlSamplerPtr allocDefaultControlSampler() const override;
    void printControl(const ompl::control::Control* control, std::ostream& out) const override;
    void printSettings(std::ostream& out) const override;
    unsigned int getSerializationLength() const override;
    void serialize(void* serialization, const ompl::control::Control* control) const override;
    void deserialize(ompl::control::Control* control, const void* serialization) const override;

private:
    std::shared_ptr<ManipulationStateSpace> manipulationSpace_;
};

/**
 * \brief Random controls without mode guidance, for OMPL's stock control planners: at a state, a
 * relocation of random fingers with probability relocationProbability, else a move under a mode
 * drawn uniformly from the modes enumerated at that state toward a uniformly random target in the
 * bounds.
 */
class RandomModeControlSampler : public ompl::control::ControlSampler {
public:
    static constexpr double kDefaultRelocationProbability = 0.2;

    explicit RandomModeControlSampler(const ContactModeControlSpace* space,
                                      double relocationProbability = kDefaultRelocationProbability);
    /// Without a state there are no contacts to choose a mode for: a random relocation.
    void sample(ompl::control::Control* control) override;
    void sample(ompl::control::Control* control, const ompl::base::State* state) override;
    void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous) override;
    void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous,
                    const ompl::base::State* state) override;

private:
    void sampleRelocation(ompl::control::Control* control);
    const ContactModeControlSpace* modeSpace_;
    double relocationProbability_;
};

}  // namespace cmgp
