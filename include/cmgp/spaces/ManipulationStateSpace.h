#pragma once

/**
 * \file
 * \brief The planning state: the object pose in SE(2) and one perimeter coordinate per finger.
 */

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
    /// The compound state with typed accessors.
    class StateType : public ompl::base::CompoundStateSpace::StateType {
    public:
        const ompl::base::SE2StateSpace::StateType* se2() const {
            return as<ompl::base::SE2StateSpace::StateType>(0);
        }
        ompl::base::SE2StateSpace::StateType* se2() { return as<ompl::base::SE2StateSpace::StateType>(0); }
        const PerimeterStateSpace::StateType* fingers() const { return as<PerimeterStateSpace::StateType>(1); }
        PerimeterStateSpace::StateType* fingers() { return as<PerimeterStateSpace::StateType>(1); }
    };

    /**
     * @param[in] model the problem (bounds, fingers, outline, forbidden segments)
     * @param[in] rotationWeight w_r [m/rad] of eq. (8)
     * @param[in] fingerWeight weight of the finger coordinates in the distance
     */
    ManipulationStateSpace(std::shared_ptr<const ManipulationModel> model, double rotationWeight,
                           double fingerWeight);

    const ManipulationModel& model() const { return *model_; }
    const std::shared_ptr<const ManipulationModel>& modelPointer() const { return model_; }
    unsigned int fingerCount() const { return perimeter_->fingerCount(); }
    const PerimeterStateSpace& perimeterSpace() const { return *perimeter_; }

    /// Sets the rotation weight w_r (the SO(2) weight inside SE(2)).
    void setRotationWeight(double rotationWeight);
    double rotationWeight() const { return rotationWeight_; }

    /// The object pose of a state (theta as stored, wrapped).
    static Pose2 pose(const ompl::base::State* state);
    /// Sets the pose (theta wrapped to [-pi, pi), OMPL's SO(2) range).
    static void setPose(ompl::base::State* state, const Pose2& X_WO);
    /// Finger coordinate i (PerimeterStateSpace::kOffObject when off the object).
    static double finger(const ompl::base::State* state, unsigned int i);
    static void setFinger(ompl::base::State* state, unsigned int i, double s);

    /// The on-object fingers of a state as object-frame contacts, in finger order, with their indices.
    std::vector<Contact> fingerContacts(const ompl::base::State* state) const;

    ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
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
    explicit ManipulationStateSampler(const ManipulationStateSpace* space);
    void sampleUniform(ompl::base::State* state) override;
    void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
    void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

private:
    /// Re-draws (or lifts off) the fingers of `state` that are outside their workspace.
    void enforceWorkspaces(ompl::base::State* state);
    const ManipulationStateSpace* manipulationSpace_;
    ompl::base::StateSamplerPtr se2Sampler_;
    PerimeterStateSampler fingerSampler_;
};

}  // namespace cmgp
