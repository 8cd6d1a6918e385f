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
 * - kRelocate: the new coordinate of every finger (none lifts it off the object);
 *   the pose does not change;
 * - kHold: the null control; nothing changes.
 * Its nominal dimension is 3 + n (target pose and finger coordinates), for OMPL's bookkeeping.
 */
class ContactModeControlSpace : public ompl::control::ControlSpace {
public:
    /// \brief What an edge does.
    enum class Kind {
        kHold,     ///< nothing changes
        kMove,     ///< the object moves under a contact mode with the fingers held
        kRelocate  ///< the fingers change with the object at rest
    };

    /// \brief The control type.
    class ControlType : public ompl::control::Control {
    public:
        Kind kind{Kind::kHold};       ///< what the edge does; selects the field that is read
        MoveCommand move;             ///< kMove
        FingerCoordinates fingers;    ///< kRelocate: one coordinate per finger
    };

    /// \brief Contact modes with more contacts than this cannot be serialized.
    static constexpr unsigned int kMaxSerializedContacts = 64;

    /// \brief The control space of a manipulation state space.
    /// @param[in] stateSpace the state space (shared)
    explicit ContactModeControlSpace(const std::shared_ptr<ManipulationStateSpace>& stateSpace);

    /// \brief The state space.
    /// @return the ManipulationStateSpace given at construction
    const ManipulationStateSpace& manipulationSpace() const { return *manipulationSpace_; }

    /// \brief The nominal dimension.
    /// @return 3 + n (target pose and n finger coordinates)
    unsigned int getDimension() const override;
    /// \brief Allocates a kHold control with every finger off the object.
    /// @return a new control; release it with freeControl()
    ompl::control::Control* allocControl() const override;
    /// \brief Releases a control from allocControl().
    /// @param[in] control the control
    void freeControl(ompl::control::Control* control) const override;
    /// \brief Copies kind, move command and finger coordinates.
    /// @param[out] destination a control of this space
    /// @param[in] source a control of this space
    void copyControl(ompl::control::Control* destination, const ompl::control::Control* source) const override;
    /**
     * \brief Equality of the fields the kind uses: none for kHold, the finger coordinates for
     * kRelocate, the target and the per-feature mode for kMove (compared exactly).
     * @param[in] control1 a control of this space
     * @param[in] control2 a control of this space
     * @return true when equal
     */
    bool equalControls(const ompl::control::Control* control1, const ompl::control::Control* control2) const override;
    /// \brief Sets the null control: kHold, an empty move command, every finger off the object.
    /// @param[out] control a control of this space
    void nullControl(ompl::control::Control* control) const override;
    /// \brief The default sampler.
    /// @return a RandomModeControlSampler with the default relocation probability
    ompl::control::ControlSamplerPtr allocDefaultControlSampler() const override;
    /// \brief Prints "ContactModeControl [hold]", "[relocate s_0 ...]" or "[move <letters> -> (x, y, theta)]".
    /// @param[in] control a control of this space
    /// @param[in,out] out the stream
    void printControl(const ompl::control::Control* control, std::ostream& out) const override;
    /// \brief Prints the name of the space and its three kinds of control.
    /// @param[in,out] out the stream
    void printSettings(std::ostream& out) const override;
    /// \brief The size of a serialised control (room for kMaxSerializedContacts contacts).
    /// @return (5 + n + 1 + 5 kMaxSerializedContacts) * sizeof(double) bytes
    unsigned int getSerializationLength() const override;
    /**
     * \brief Writes the control as doubles: kind, target (x, y, theta), theta centre, n finger
     * coordinates, the contact count, then per contact its feature (kind, object index, ring,
     * environment index) and state.
     * @param[out] serialization getSerializationLength() bytes
     * @param[in] control a control of this space
     * @throws cmgp::Exception if the move command has more than kMaxSerializedContacts contacts
     */
    void serialize(void* serialization, const ompl::control::Control* control) const override;
    /// \brief Reads a control written by serialize().
    /// @param[out] control a control of this space
    /// @param[in] serialization getSerializationLength() bytes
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
    /// \brief The relocation probability of allocDefaultControlSampler()'s sampler.
    static constexpr double kDefaultRelocationProbability = 0.2;

    /// \brief A sampler of `space`.
    /// @param[in] space the control space; must outlive the sampler
    /// @param[in] relocationProbability probability in [0, 1] that sample(control, state) relocates
    explicit RandomModeControlSampler(const ContactModeControlSpace* space,
                                      double relocationProbability = kDefaultRelocationProbability);
    /// \brief Without a state there are no contacts to choose a mode for: a random relocation, every
    /// finger drawn uniformly on the allowed arcs.
    /// @param[out] control a control of the space
    void sample(ompl::control::Control* control) override;
    /**
     * \brief A random relocation with probability relocationProbability, else a move under a mode
     * drawn uniformly from those enumerated at the state's pose toward a target drawn uniformly in
     * the problem's bounds (x, y, theta).
     * @param[out] control a control of the space
     * @param[in] state the state the control is applied at
     * @throws cmgp::Exception as ForwardIntegrator::moveCommand()
     */
    void sample(ompl::control::Control* control, const ompl::base::State* state) override;
    /// \brief sample(control): the previous control is not used.
    /// @param[out] control a control of the space
    /// @param[in] previous ignored
    void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous) override;
    /// \brief sample(control, state): the previous control is not used.
    /// @param[out] control a control of the space
    /// @param[in] previous ignored
    /// @param[in] state the state the control is applied at
    void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous,
                    const ompl::base::State* state) override;

private:
    void sampleRelocation(ompl::control::Control* control);
    const ContactModeControlSpace* modeSpace_;
    double relocationProbability_;
};

}  // namespace cmgp
