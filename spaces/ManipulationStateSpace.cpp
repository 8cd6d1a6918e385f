#include "cmgp/spaces/ManipulationStateSpace.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include <cmath>
#include <utility>

#include "cmgp/common/Exception.h"
#include "cmgp/common/Types.h"

namespace cmgp {

namespace {


// OMPL's SO(2) range is [-pi, pi) (its satisfiesBounds asserts it), not wrapAngle's (-pi, pi].
double so2Angle(double theta) {
    const double wrapped = wrapAngle(theta);
    return wrapped >= kPi ? wrapped - 2.0 * kPi : wrapped;
}

// Attempts to re-draw a finger that fell outside its workspace before sampling it off the object.
constexpr int kWorkspaceRedraws = 20;
// Projection cells: this many per bounds range in x and y.
constexpr double kCellsPerRange = 20.0;

}  // namespace

const ManipulationStateSpace* ManipulationStateSpace::of(const ompl::base::SpaceInformation& si, const char* user) {
    const auto* space = dynamic_cast<const ManipulationStateSpace*>(si.getStateSpace().get());
    CMGP_THROW_UNLESS(space != nullptr, user << ": the state space must be a ManipulationStateSpace");
    return space;
}

ManipulationStateSpace::ManipulationStateSpace(std::shared_ptr<const ManipulationModel> model, double rotationWeight,
                                               double fingerWeight)
    : model_(std::move(model)), rotationWeight_(rotationWeight) {
    CMGP_THROW_UNLESS(model_ != nullptr, "ManipulationStateSpace: no model");
    CMGP_THROW_UNLESS(rotationWeight > 0.0 && fingerWeight > 0.0,
                      "ManipulationStateSpace: rotation and finger weights must be > 0");
    const Problem& problem = model_->problem();
    se2_ = std::make_shared<ompl::base::SE2StateSpace>();
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0, problem.bounds[0].first);
    bounds.setHigh(0, problem.bounds[0].second);
    bounds.setLow(1, problem.bounds[1].first);
    bounds.setHigh(1, problem.bounds[1].second);
    se2_->setBounds(bounds);
    perimeter_ = std::make_shared<PerimeterStateSpace>(static_cast<unsigned int>(problem.fingerCount),
                                                       problem.objectOutline.perimeter(), model_->allowedArcs());
    setName("Manipulation" + getName());
    addSubspace(se2_, 1.0);
    addSubspace(perimeter_, fingerWeight);
    lock();
    setRotationWeight(rotationWeight);
}

ompl::base::State* ManipulationStateSpace::allocState() const {
    // CompoundStateSpace would allocate a plain CompoundState, and the accessors' downcast to
    // StateType would then be undefined behaviour (UBSan's vptr check reports it); OMPL's own
    // SE2StateSpace allocates its StateType the same way. CompoundStateSpace::freeState deletes it
    // through the virtual destructor of State.
    auto* state = new StateType();
    allocStateComponents(state);
    return state;
}

void ManipulationStateSpace::setRotationWeight(double rotationWeight) {
    CMGP_THROW_UNLESS(rotationWeight > 0.0, "rotation_weight: must be > 0");
    rotationWeight_ = rotationWeight;
    se2_->setSubspaceWeight(1, rotationWeight);
}

Pose2 ManipulationStateSpace::pose(const ompl::base::State* state) {
    const auto* se2 = state->as<StateType>()->se2();
    return Pose2(se2->getX(), se2->getY(), se2->getYaw());
}

void ManipulationStateSpace::setPose(ompl::base::State* state, const Pose2& X_WO) {
    auto* se2 = state->as<StateType>()->se2();
    se2->setXY(X_WO.x(), X_WO.y());
    se2->setYaw(so2Angle(X_WO.theta));
}

std::optional<double> ManipulationStateSpace::fingerCoordinate(const ompl::base::State* state, unsigned int i) {
    return state->as<StateType>()->fingers()->coordinate(i);
}

void ManipulationStateSpace::setFinger(ompl::base::State* state, unsigned int i, std::optional<double> s) {
    state->as<StateType>()->fingers()->setCoordinate(i, s);
}

FingerCoordinates ManipulationStateSpace::fingers(const ompl::base::State* state) const {
    FingerCoordinates coordinates(fingerCount());
    for (unsigned int i = 0; i < fingerCount(); ++i) coordinates[i] = fingerCoordinate(state, i);
    return coordinates;
}

void ManipulationStateSpace::setFingers(ompl::base::State* state, const FingerCoordinates& fingers) {
    for (unsigned int i = 0; i < fingers.size(); ++i) setFinger(state, i, fingers[i]);
}

FingerContacts ManipulationStateSpace::fingerContacts(const ompl::base::State* state) const {
    return model_->fingerContacts(fingers(state));
}

ompl::base::StateSamplerPtr ManipulationStateSpace::allocDefaultStateSampler() const {
    return std::make_shared<ManipulationStateSampler>(this);
}

void ManipulationStateSpace::registerProjections() {
    // The (x, y) position of the object, cells of 1/20 of the bounds.
    class PositionProjection : public ompl::base::ProjectionEvaluator {
    public:
        explicit PositionProjection(const ManipulationStateSpace* space)
            : ompl::base::ProjectionEvaluator(space), bounds_(space->model().problem().bounds) {}
        unsigned int getDimension() const override { return 2; }
        void defaultCellSizes() override {
            cellSizes_ = {(bounds_[0].second - bounds_[0].first) / kCellsPerRange,
                          (bounds_[1].second - bounds_[1].first) / kCellsPerRange};
        }
        void project(const ompl::base::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
            const Pose2 X = ManipulationStateSpace::pose(state);
            projection(0) = X.x();
            projection(1) = X.y();
        }

    private:
        std::array<std::pair<double, double>, 3> bounds_;
    };
    registerDefaultProjection(std::make_shared<PositionProjection>(this));
}

ManipulationStateSampler::ManipulationStateSampler(const ManipulationStateSpace* space)
    : ompl::base::StateSampler(space),
      manipulationSpace_(space),
      se2Sampler_(space->getSubspace(0)->allocDefaultStateSampler()),
      fingerSampler_(&space->perimeterSpace()) {}

void ManipulationStateSampler::enforceWorkspaces(ompl::base::State* state) {
    const ManipulationModel& model = manipulationSpace_->model();
    if (model.problem().fingerWorkspaces.empty()) return;
    const Pose2 X_WO = ManipulationStateSpace::pose(state);
    const PerimeterStateSpace& perimeter = manipulationSpace_->perimeterSpace();
    for (unsigned int i = 0; i < manipulationSpace_->fingerCount(); ++i) {
        std::optional<double> s = ManipulationStateSpace::fingerCoordinate(state, i);
        const Box2& workspace = model.problem().fingerWorkspaces[i];
        auto inside = [&](double coordinate) {
            return workspace.contains(X_WO.transformPoint(model.problem().objectOutline.at(coordinate).point));
        };
        if (!s || inside(*s)) continue;
        s.reset();
        for (int attempt = 0; attempt < kWorkspaceRedraws; ++attempt) {
            const double candidate = perimeter.allowedArcCoordinate(rng_.uniformReal(0.0, perimeter.allowedLength()));
            if (inside(candidate)) {
                s = candidate;
                break;
            }
        }
        ManipulationStateSpace::setFinger(state, i, s);
    }
}

void ManipulationStateSampler::sampleUniform(ompl::base::State* state) {
    auto* compound = state->as<ManipulationStateSpace::StateType>();
    se2Sampler_->sampleUniform(compound->se2());
    const auto& thetaBounds = manipulationSpace_->model().problem().bounds[2];
    compound->se2()->setYaw(so2Angle(rng_.uniformReal(thetaBounds.first, thetaBounds.second)));
    fingerSampler_.sampleUniform(compound->fingers());
    enforceWorkspaces(state);
}

void ManipulationStateSampler::sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                                                 double distance) {
    auto* compound = state->as<ManipulationStateSpace::StateType>();
    const auto* center = near->as<ManipulationStateSpace::StateType>();
    // OMPL's RealVectorStateSampler::sampleUniformNear draws each coordinate from
    // [max(low, c - d), min(high, c + d)]: an empty interval, and an assertion in RNG::uniformReal,
    // when the centre lies farther than d outside the bounds, as tree states may (an object pushed
    // beyond the sampling box; control EST samples near them). Sample around the centre clamped
    // into the bounds instead.
    const ompl::base::StateSpace& se2Space = *manipulationSpace_->getSubspace(0);
    ompl::base::State* clamped = se2Space.cloneState(center->se2());
    se2Space.enforceBounds(clamped);
    se2Sampler_->sampleUniformNear(compound->se2(), clamped, distance);
    se2Space.freeState(clamped);
    fingerSampler_.sampleUniformNear(compound->fingers(), center->fingers(), distance);
    enforceWorkspaces(state);
}

void ManipulationStateSampler::sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                                              double stdDev) {
    auto* compound = state->as<ManipulationStateSpace::StateType>();
    const auto* center = mean->as<ManipulationStateSpace::StateType>();
    se2Sampler_->sampleGaussian(compound->se2(), center->se2(), stdDev);
    fingerSampler_.sampleGaussian(compound->fingers(), center->fingers(), stdDev);
    enforceWorkspaces(state);
}

}  // namespace cmgp
