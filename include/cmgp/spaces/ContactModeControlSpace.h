#pragma once

/// \file
/// \brief Controls are contact modes: an edge moves the object under a mode, or relocates fingers.

#include <ompl/control/ControlSampler.h>
#include <ompl/control/ControlSpace.h>

#include <memory>
#include <vector>

#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// \brief The control space of the manipulation problem; a control is constant along its edge. Its
/// nominal dimension 3 + n (target pose and finger coordinates) is only for OMPL's bookkeeping.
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
        MoveCommand move;             ///< kMove: each propagation step is one FORWARD-INTEGRATE step
        FingerCoordinates fingers;    ///< kRelocate: one coordinate per finger (none lifts it off)
    };

    /// \brief Contact modes with more contacts than this cannot be serialized.
    static constexpr unsigned int kMaxSerializedContacts = 64;

    /// \brief The control space of a manipulation state space (shared).
    explicit ContactModeControlSpace(const std::shared_ptr<ManipulationStateSpace>& stateSpace);

    /// \brief The ManipulationStateSpace given at construction.
    const ManipulationStateSpace& manipulationSpace() const { return *manipulationSpace_; }

    unsigned int getDimension() const override;  ///< 3 + n (target pose and n finger coordinates)
    /// \brief A kHold control with every finger off the object; release it with freeControl().
    ompl::control::Control* allocControl() const override;
    void freeControl(ompl::control::Control* control) const override;  ///< releases a control from allocControl()
    /// \brief Copies kind, move command and finger coordinates.
    void copyControl(ompl::control::Control* destination, const ompl::control::Control* source) const override;
    /// \brief Exact equality of the fields the kind uses: none for kHold, the finger coordinates for
    /// kRelocate, the target and the per-feature mode for kMove.
    bool equalControls(const ompl::control::Control* control1, const ompl::control::Control* control2) const override;
    /// \brief Sets kHold, an empty move command, every finger off the object.
    void nullControl(ompl::control::Control* control) const override;
    /// \brief A RandomModeControlSampler with the default relocation probability.
    ompl::control::ControlSamplerPtr allocDefaultControlSampler() const override;
    /// \brief Prints "ContactModeControl [hold]", "[relocate s_0 ...]" or "[move <letters> -> (x, y, theta)]".
    void printControl(const ompl::control::Control* control, std::ostream& out) const override;
    /// \brief Prints the name of the space and its three kinds of control.
    void printSettings(std::ostream& out) const override;
    /// \brief (5 + n + 1 + 5 kMaxSerializedContacts) * sizeof(double) bytes.
    unsigned int getSerializationLength() const override;
    /// \brief Writes doubles: kind, target (x, y, theta), theta centre, n finger coordinates, the
    /// contact count, then per contact its feature (kind, object index, ring, environment index), state.
    /// @throws cmgp::Exception if the move command has more than kMaxSerializedContacts contacts
    void serialize(void* serialization, const ompl::control::Control* control) const override;
    /// \brief Reads a control written by serialize().
    void deserialize(ompl::control::Control* control, const void* serialization) const override;

private:
    std::shared_ptr<ManipulationStateSpace> manipulationSpace_;
};

/// \brief Random controls without mode guidance, for OMPL's stock control planners.
class RandomModeControlSampler : public ompl::control::ControlSampler {
public:
    /// \brief The relocation probability of allocDefaultControlSampler()'s sampler.
    static constexpr double kDefaultRelocationProbability = 0.2;

    /// \brief `space` must outlive the sampler; relocationProbability is in [0, 1].
    explicit RandomModeControlSampler(const ContactModeControlSpace* space,
                                      double relocationProbability = kDefaultRelocationProbability);
    /// \brief A random relocation: without a state there are no contacts to choose a mode for.
    void sample(ompl::control::Control* control) override;
    /// \brief A random relocation with probability relocationProbability, else a move under a mode
    /// drawn uniformly from those enumerated at the state's pose toward a target drawn uniformly in
    /// the problem's bounds (x, y, theta).
    /// @throws cmgp::Exception as ForwardIntegrator::moveCommand()
    void sample(ompl::control::Control* control, const ompl::base::State* state) override;
    /// \brief sample(control); `previous` is not used.
    void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous) override;
    /// \brief sample(control, state); `previous` is not used.
    void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous,
                    const ompl::base::State* state) override;

private:
    void sampleRelocation(ompl::control::Control* control);
    const ContactModeControlSpace* modeSpace_;
    double relocationProbability_;
};

}  // namespace cmgp
