#pragma once

/// \file
/// \brief The planning state: the object pose in SE(2) and one perimeter coordinate per finger.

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

/// \brief SE(2) x PerimeterStateSpace(n fingers), values x, y, theta in [-pi, pi), s_0, ..., s_{n-1},
/// with the paper's eq. (8) pose metric (docs/ompl.md section 4.1). Contacts, modes and forces are
/// functions of the pose (or the edge), never part of the state.
class ManipulationStateSpace : public ompl::base::CompoundStateSpace {
public:
    /// \brief The compound state with typed accessors.
    class StateType : public ompl::base::CompoundStateSpace::StateType {
    public:
        /// \brief The object pose: x [m], y [m], yaw [rad] in [-pi, pi).
        const ompl::base::SE2StateSpace::StateType* se2() const {
            return as<ompl::base::SE2StateSpace::StateType>(0);
        }
        /// \brief The object pose, for writing.
        ompl::base::SE2StateSpace::StateType* se2() { return as<ompl::base::SE2StateSpace::StateType>(0); }
        /// \brief The fingers: one arc coordinate [m] per finger (or none).
        const PerimeterStateSpace::StateType* fingers() const { return as<PerimeterStateSpace::StateType>(1); }
        /// \brief The fingers, for writing.
        PerimeterStateSpace::StateType* fingers() { return as<PerimeterStateSpace::StateType>(1); }
    };

    /// \brief SE(2) in the problem's x-y sampling bounds, a perimeter coordinate per finger over the
    /// allowed arcs; rotationWeight is w_r [m/rad] of eq. (8), fingerWeight the perimeter part's.
    /// @throws cmgp::Exception if model is null or a weight is not positive (and as
    ///         PerimeterStateSpace)
    ManipulationStateSpace(std::shared_ptr<const ManipulationModel> model, double rotationWeight,
                           double fingerWeight);

    /// \brief The manipulation space of `si`, never null, for the OMPL components that need its model.
    /// @throws cmgp::Exception "<user>: the state space must be a ManipulationStateSpace"
    static const ManipulationStateSpace* of(const ompl::base::SpaceInformation& si, const char* user);

    const ManipulationModel& model() const { return *model_; }  ///< the model given at construction
    const std::shared_ptr<const ManipulationModel>& modelPointer() const { return model_; }  ///< the model, shared
    unsigned int fingerCount() const { return perimeter_->fingerCount(); }  ///< the problem's finger count n
    const PerimeterStateSpace& perimeterSpace() const { return *perimeter_; }  ///< the finger subspace (subspace 1)

    /// \brief A new state allocated as StateType, so its typed accessors are valid.
    ompl::base::State* allocState() const override;

    /// \brief Sets w_r [m/rad], the SO(2) weight inside SE(2).
    /// @throws cmgp::Exception "rotation_weight: must be > 0"
    void setRotationWeight(double rotationWeight);
    double rotationWeight() const { return rotationWeight_; }  ///< w_r [m/rad]

    static Pose2 pose(const ompl::base::State* state);  ///< X_WO of a state, theta as stored, in [-pi, pi)
    /// \brief Sets X_WO, theta wrapped to [-pi, pi) (OMPL's SO(2) range); x and y are not clamped.
    static void setPose(ompl::base::State* state, const Pose2& X_WO);
    /// \brief s_i [m] on the outline, or empty when finger i is off the object; i is not checked.
    static std::optional<double> fingerCoordinate(const ompl::base::State* state, unsigned int i);
    /// \brief Sets s_i in [0, L) [m], or lifts finger i off the object; i is not checked.
    static void setFinger(ompl::base::State* state, unsigned int i, std::optional<double> s);
    /// \brief fingerCoordinate() of every finger, in finger order.
    FingerCoordinates fingers(const ompl::base::State* state) const;
    /// \brief Sets every finger; `fingers` has fingerCount() entries (not checked).
    static void setFingers(ompl::base::State* state, const FingerCoordinates& fingers);

    /// \brief ManipulationModel::fingerContacts() of the state's fingers.
    FingerContacts fingerContacts(const ompl::base::State* state) const;

    /// \brief A ManipulationStateSampler of this space.
    ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
    /// \brief The default projection: the object position (x, y), cells of 1/20 of the bounds.
    void registerProjections() override;

private:
    std::shared_ptr<const ManipulationModel> model_;
    std::shared_ptr<ompl::base::SE2StateSpace> se2_;
    std::shared_ptr<PerimeterStateSpace> perimeter_;
    double rotationWeight_;
};

/// \brief Uniform sampling of poses in the bounds and fingers on the allowed arcs; a finger outside its
/// workspace is re-drawn a bounded number of times, then lifted off, so no sample violates one.
class ManipulationStateSampler : public ompl::base::StateSampler {
public:
    explicit ManipulationStateSampler(const ManipulationStateSpace* space);  ///< `space` must outlive the sampler
    /// \brief x, y uniform in the bounds, theta uniform in the problem's theta bounds (then wrapped),
    /// fingers by PerimeterStateSampler::sampleUniform(), then the workspace rule.
    void sampleUniform(ompl::base::State* state) override;
    /// \brief Both subspace samplers' sampleUniformNear() (SE(2) centre clamped into the bounds), then
    /// the workspace rule.
    void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
    /// \brief Both subspace samplers' sampleGaussian(), then the workspace rule.
    void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

private:
    /// Re-draws (or lifts off) the fingers of `state` that are outside their workspace.
    void enforceWorkspaces(ompl::base::State* state);
    const ManipulationStateSpace* manipulationSpace_;
    ompl::base::StateSamplerPtr se2Sampler_;
    PerimeterStateSampler fingerSampler_;
};

}  // namespace cmgp
