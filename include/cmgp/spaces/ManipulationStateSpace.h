#pragma once

/**
 * \file
 * \brief The planning state: the object pose in SE(2) and one perimeter coordinate per finger.
 */

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <memory>
#include <optional>
#include <vector>

#include "cmgp/math/Pose2.h"
#include "cmgp/mechanics/ManipulationModel.h"
#include "cmgp/spaces/PerimeterStateSpace.h"

namespace cmgp {

/**
 * \brief SE(2) x PerimeterStateSpace(n fingers). Value order: x, y, theta, s_0, ..., s_{n-1}.
 *
 * The SE(2) distance is the paper's eq. (8) metric |dp| + w_r |dtheta| (the SO(2) subspace weight
 * is the rotation weight); the finger part is weighted by `fingerWeight`. Environment contacts,
 * modes and forces are functions of the pose (or of the edge) and are never part of the state.
 * The x, y bounds are the problem's sampling bounds; theta is stored in OMPL's SO(2) range [-pi, pi).
 */
class ManipulationStateSpace : public ompl::base::CompoundStateSpace {
public:
    /// \brief The compound state with typed accessors.
    class StateType : public ompl::base::CompoundStateSpace::StateType {
    public:
        /// \brief The object pose part.
        /// @return the SE(2) substate: x [m], y [m], yaw [rad] in [-pi, pi)
        const ompl::base::SE2StateSpace::StateType* se2() const {
            return as<ompl::base::SE2StateSpace::StateType>(0);
        }
        /// \brief The object pose part, for writing.
        /// @return the SE(2) substate
        ompl::base::SE2StateSpace::StateType* se2() { return as<ompl::base::SE2StateSpace::StateType>(0); }
        /// \brief The finger part.
        /// @return the perimeter substate: one arc coordinate [m] per finger (or none)
        const PerimeterStateSpace::StateType* fingers() const { return as<PerimeterStateSpace::StateType>(1); }
        /// \brief The finger part, for writing.
        /// @return the perimeter substate
        PerimeterStateSpace::StateType* fingers() { return as<PerimeterStateSpace::StateType>(1); }
    };

    /**
     * \brief The space of a problem: SE(2) bounded by the problem's x-y sampling bounds, and one
     * perimeter coordinate per finger over the model's allowed arcs.
     * @param[in] model the problem (bounds, fingers, outline, forbidden segments)
     * @param[in] rotationWeight w_r [m/rad] of eq. (8), > 0
     * @param[in] fingerWeight weight of the finger coordinates in the distance, > 0
     * @throws cmgp::Exception if model is null or a weight is not positive (and as
     *         PerimeterStateSpace)
     */
    ManipulationStateSpace(std::shared_ptr<const ManipulationModel> model, double rotationWeight,
                           double fingerWeight);

    /**
     * The manipulation space of a SpaceInformation, for the OMPL components that need its model.
     * @param[in] si a space information
     * @param[in] user the component, for the error message
     * @return its state space, never null
     * @throws cmgp::Exception "<user>: the state space must be a ManipulationStateSpace"
     */
    static const ManipulationStateSpace* of(const ompl::base::SpaceInformation& si, const char* user);

    /// \brief The problem.
    /// @return the model given at construction
    const ManipulationModel& model() const { return *model_; }
    /// \brief The problem, shared.
    /// @return the shared pointer given at construction
    const std::shared_ptr<const ManipulationModel>& modelPointer() const { return model_; }
    /// \brief The number of fingers.
    /// @return n, the problem's finger count
    unsigned int fingerCount() const { return perimeter_->fingerCount(); }
    /// \brief The finger subspace.
    /// @return subspace 1
    const PerimeterStateSpace& perimeterSpace() const { return *perimeter_; }

    /// \brief A new state of this space, allocated as StateType (so its typed accessors are valid).
    /// @return the state; release it with freeState()
    ompl::base::State* allocState() const override;

    /// \brief Sets the rotation weight w_r (the SO(2) weight inside SE(2)).
    /// @param[in] rotationWeight w_r [m/rad], > 0
    /// @throws cmgp::Exception "rotation_weight: must be > 0"
    void setRotationWeight(double rotationWeight);
    /// \brief The rotation weight.
    /// @return w_r [m/rad]
    double rotationWeight() const { return rotationWeight_; }

    /// \brief The object pose of a state.
    /// @param[in] state a state of this space
    /// @return X_WO, theta as stored, in [-pi, pi)
    static Pose2 pose(const ompl::base::State* state);
    /// \brief Sets the object pose of a state (theta wrapped to [-pi, pi), OMPL's SO(2) range).
    /// @param[in,out] state a state of this space
    /// @param[in] X_WO object pose in the world; x and y are not clamped to the bounds
    static void setPose(ompl::base::State* state, const Pose2& X_WO);
    /// @param[in] state a state of this space
    /// @param[in] i finger index, < fingerCount() (not checked)
    /// @return s_i [m] on the outline, or empty when finger i is off the object
    static std::optional<double> fingerCoordinate(const ompl::base::State* state, unsigned int i);
    /// @param[in,out] state a state of this space
    /// @param[in] i finger index, < fingerCount() (not checked)
    /// @param[in] s arc coordinate in [0, L) [m], or empty to lift finger i off the object
    static void setFinger(ompl::base::State* state, unsigned int i, std::optional<double> s);
    /// @param[in] state a state of this space
    /// @return fingerCoordinate() of every finger, in finger order
    FingerCoordinates fingers(const ompl::base::State* state) const;
    /// @param[in,out] state a state of this space
    /// @param[in] fingers one entry per finger (fingerCount() of them; not checked)
    static void setFingers(ompl::base::State* state, const FingerCoordinates& fingers);

    /// @param[in] state a state of this space
    /// @return ManipulationModel::fingerContacts() of the state's fingers: one entry per finger
    FingerContacts fingerContacts(const ompl::base::State* state) const;

    /// \brief The default sampler.
    /// @return a ManipulationStateSampler of this space
    ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
    /// \brief Registers the default projection: the object position (x, y), cells of 1/20 of the
    /// bounds.
    void registerProjections() override;

private:
    std::shared_ptr<const ManipulationModel> model_;
    std::shared_ptr<ompl::base::SE2StateSpace> se2_;
    std::shared_ptr<PerimeterStateSpace> perimeter_;
    double rotationWeight_;
};

/**
 * \brief Uniform sampling of poses in the problem's bounds and of fingers over the allowed outline
 * arcs; a finger whose sampled contact point falls outside its workspace is re-drawn (a bounded
 * number of times) and otherwise sampled off the object, so no sample violates a workspace.
 */
class ManipulationStateSampler : public ompl::base::StateSampler {
public:
    /// \brief A sampler of `space`.
    /// @param[in] space the space; must outlive the sampler
    explicit ManipulationStateSampler(const ManipulationStateSpace* space);
    /// \brief x, y uniform in the bounds, theta uniform in the problem's theta bounds (then wrapped),
    /// fingers by PerimeterStateSampler::sampleUniform(), then the workspace rule.
    /// @param[out] state a state of the space
    void sampleUniform(ompl::base::State* state) override;
    /**
     * \brief SE(2) and fingers by their samplers' sampleUniformNear(), then the workspace rule. The
     * SE(2) centre is first clamped into the bounds (a centre outside them is allowed).
     * @param[out] state a state of the space
     * @param[in] near the centre state
     * @param[in] distance the neighbourhood size handed to both subspace samplers
     */
    void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
    /**
     * \brief SE(2) and fingers by their samplers' sampleGaussian(), then the workspace rule.
     * @param[out] state a state of the space
     * @param[in] mean the mean state
     * @param[in] stdDev the standard deviation handed to both subspace samplers
     */
    void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

private:
    /// Re-draws (or lifts off) the fingers of `state` that are outside their workspace.
    void enforceWorkspaces(ompl::base::State* state);
    const ManipulationStateSpace* manipulationSpace_;
    ompl::base::StateSamplerPtr se2Sampler_;
    PerimeterStateSampler fingerSampler_;
};

}  // namespace cmgp
