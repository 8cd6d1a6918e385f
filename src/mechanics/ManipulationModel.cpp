#include "cmgp/mechanics/ManipulationModel.h"

#include <algorithm>
#include <cmath>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

// The plan checker pairs contacts within this distance [m] (spec/plan-format.md rule 3), so the
// planner must not consider contacts farther away than this.
constexpr double kCheckerPairingBand = 1e-2;
// ... and it rejects penetrations beyond this [m] (rule 2); the planner must stay below it.
constexpr double kCheckerPenetration = 2e-3;
// A forbidden segment must lie on the outline within this distance [m] (as the loader checks).
constexpr double kOnOutlineTolerance = 1e-6;

std::vector<Polygon> obstaclePolygons(const Problem& problem) {
    std::vector<Polygon> polygons;
    polygons.reserve(problem.environment.size());
    for (const Obstacle& obstacle : problem.environment) polygons.push_back(obstacle.polygon);
    return polygons;
}

// [0, L] minus the arcs of the forbidden segments.
std::vector<std::pair<double, double>> allowedArcsOf(const Problem& problem) {
    const Outline& outline = problem.objectOutline;
    const double L = outline.perimeter();
    std::vector<std::pair<double, double>> forbidden;
    for (const Segment& segment : problem.forbiddenSegments) {
        const auto arc = outline.arcInterval(segment, kOnOutlineTolerance);
        CMGP_THROW_UNLESS(arc.has_value(), problem.sourcePath << ": fingers.forbidden_segments: a segment is not on "
                                                                  "the object outline");
        if (arc->second > L) {
            forbidden.emplace_back(arc->first, L);
            forbidden.emplace_back(0.0, arc->second - L);
        } else {
            forbidden.push_back(*arc);
        }
    }
    std::sort(forbidden.begin(), forbidden.end());
    std::vector<std::pair<double, double>> allowed;
    double cursor = 0.0;
    for (const auto& [s0, s1] : forbidden) {
        if (s0 > cursor) allowed.emplace_back(cursor, s0);
        cursor = std::max(cursor, s1);
    }
    if (cursor < L) allowed.emplace_back(cursor, L);
    CMGP_THROW_UNLESS(!allowed.empty(), problem.sourcePath << ": fingers.forbidden_segments: they cover the whole "
                                                               "outline; no finger can touch the object");
    return allowed;
}

}  // namespace

ManipulationModel::ManipulationModel(Problem problem, PhysicsParameters parameters)
    : problem_(std::move(problem)), parameters_(parameters), mechanics_(MechanicsModel::fromProblem(problem_)) {
    CMGP_THROW_UNLESS(parameters_.contacts.contactBand > 0.0 && parameters_.contacts.contactBand <= kCheckerPairingBand,
                      "contact_band: must be in (0, " << kCheckerPairingBand << "] m (the plan checker pairs contacts "
                                                      << "within " << kCheckerPairingBand << " m)");
    CMGP_THROW_UNLESS(parameters_.contacts.maxPenetration > 0.0 &&
                          parameters_.contacts.maxPenetration < kCheckerPenetration,
                      "max_penetration: must be in (0, " << kCheckerPenetration << ") m");
    parameters_.enumeration.characteristicLength = problem_.characteristicLength();
    detector_ = std::make_unique<ContactDetector>(problem_.objectPieces, obstaclePolygons(problem_),
                                                  parameters_.contacts);
    allowedArcs_ = allowedArcsOf(problem_);
}

ManipulationModel::~ManipulationModel() = default;

Contact ManipulationModel::fingerContact(double s) const {
    const Outline::Point p = problem_.objectOutline.at(s);
    Contact contact;
    contact.point = p.point;
    contact.normal = p.inwardNormal;
    contact.distance = 0.0;
    return contact;
}

std::vector<EnumeratedMode> ManipulationModel::modes(const std::vector<Contact>& contacts_W,
                                                     const Pose2& X_WO) const {
    return enumerateContactModes(toObjectFrame(contacts_W, X_WO), parameters_.enumeration);
}

bool ManipulationModel::fingerPlacementValid(unsigned int finger, double s, const Pose2& X_WO) const {
    const Vector2 p_W = X_WO.transformPoint(problem_.objectOutline.at(s).point);
    if (!problem_.fingerWorkspaces.empty() && !problem_.fingerWorkspaces[finger].contains(p_W)) return false;
    return detector_->fingerClearance(p_W, problem_.fingerRadius) >= -parameters_.integrator.fingerTolerance;
}

bool ManipulationModel::poseValid(const Pose2& X_WO) const {
    return detector_->penetrationDepth(X_WO) <= parameters_.contacts.maxPenetration;
}

ManipulationModel::IntegratorLease::IntegratorLease(const ManipulationModel& model,
                                                    std::unique_ptr<ForwardIntegrator> integrator)
    : model_(&model), integrator_(std::move(integrator)) {}

ManipulationModel::IntegratorLease::~IntegratorLease() {
    if (!integrator_) return;
    std::lock_guard<std::mutex> lock(model_->poolMutex_);
    model_->pool_.push_back(std::move(integrator_));
}

ManipulationModel::IntegratorLease ManipulationModel::leaseIntegrator() const {
    {
        std::lock_guard<std::mutex> lock(poolMutex_);
        if (!pool_.empty()) {
            std::unique_ptr<ForwardIntegrator> integrator = std::move(pool_.back());
            pool_.pop_back();
            return IntegratorLease(*this, std::move(integrator));
        }
    }
    return IntegratorLease(*this, std::make_unique<ForwardIntegrator>(problem_, *detector_, parameters_.integrator,
                                                                     parameters_.modeQp));
}

}  // namespace cmgp
