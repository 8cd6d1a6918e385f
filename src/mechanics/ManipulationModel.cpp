#include "cmgp/mechanics/ManipulationModel.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "cmgp/common/Exception.h"
#include "cmgp/common/PlanTolerances.h"

namespace cmgp {

namespace {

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
        const auto arc = outline.arcInterval(segment, kPlanOnOutlineTolerance);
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

// ManipulationModel ids, from 1 (0 marks a thread that has no data yet).
std::atomic<std::uint64_t> nextModelId{1};

// The defaults' shares of eps_pen: the detector and the finger disks tolerate half of it, and a
// back-off onto a new contact ends within a twentieth of it.
constexpr double kPenetrationShare = 0.5;
constexpr double kBackoffShare = 0.05;

}  // namespace

PhysicsParameters PhysicsParameters::forProblem(const Problem& problem) {
    const double penetration = ObjectTolerances::forArea(problem.objectOutline.area()).penetration;
    PhysicsParameters parameters;
    parameters.contacts.maxPenetration = std::min(parameters.contacts.maxPenetration, kPenetrationShare * penetration);
    parameters.integrator.backoffWindow = std::min(parameters.integrator.backoffWindow, kBackoffShare * penetration);
    parameters.integrator.fingerTolerance =
        std::min(parameters.integrator.fingerTolerance, kPenetrationShare * penetration);
    return parameters;
}

ManipulationModel::ManipulationModel(Problem problem) : ManipulationModel(problem, PhysicsParameters::forProblem(problem)) {}

ManipulationModel::ManipulationModel(Problem problem, PhysicsParameters parameters)
    : problem_(std::move(problem)),
      parameters_(parameters),
      mechanics_(MechanicsModel::fromProblem(problem_)),
      id_(nextModelId++) {
    // The planner must see every pair the plan checker pairs, and stay below its penetration limit.
    const double maxPenetration = ObjectTolerances::forArea(problem_.objectOutline.area()).penetration;
    CMGP_THROW_UNLESS(parameters_.contacts.contactBand > 0.0 && parameters_.contacts.contactBand <= kPlanPairingBand,
                      "contact_band: must be in (0, " << kPlanPairingBand << "] m (the plan checker pairs contacts "
                                                      << "within " << kPlanPairingBand << " m)");
    CMGP_THROW_UNLESS(parameters_.contacts.maxPenetration > 0.0 && parameters_.contacts.maxPenetration < maxPenetration,
                      "max_penetration: must be in (0, " << maxPenetration << ") m (the plan checker's eps_pen)");
    parameters_.enumeration.characteristicLength = problem_.characteristicLength();
    detector_ = std::make_unique<ContactDetector>(problem_.objectPieces, obstaclePolygons(problem_),
                                                  parameters_.contacts);
    allowedArcs_ = allowedArcsOf(problem_);
    integrator_ = std::make_unique<const ForwardIntegrator>(problem_, *detector_, parameters_.integrator);
    // A bad mode-QP parameter is reported here, with the others, not by the first createData().
    createData();
}

ManipulationModel::~ManipulationModel() = default;

ManipulationData& ManipulationModel::threadData() const {
    // A data per call instead costs about 1 us of a 2-3 us integration step in allocations (the
    // mode QP's workspace; MechanicsBenchmark step/*), about 15 % of a stock OMPL planner's run.
    thread_local std::uint64_t owner = 0;
    thread_local std::optional<ManipulationData> data;
    if (owner != id_) {
        data.emplace(createData());
        owner = id_;
    }
    return *data;
}

Contact ManipulationModel::fingerContact(double s) const {
    const Outline::Point p = problem_.objectOutline.at(s);
    Contact contact;
    contact.point = p.point;
    contact.normal = p.inwardNormal;
    contact.distance = 0.0;
    return contact;
}

FingerContacts ManipulationModel::fingerContacts(const FingerCoordinates& fingers) const {
    FingerContacts contacts(fingers.size());
    for (std::size_t i = 0; i < fingers.size(); ++i) {
        if (fingers[i]) contacts[i] = fingerContact(*fingers[i]);
    }
    return contacts;
}

FingerCoordinates ManipulationModel::initialFingers() const {
    FingerCoordinates fingers(static_cast<std::size_t>(problem_.fingerCount));
    for (std::size_t i = 0; i < problem_.initialFingers.size(); ++i) {
        fingers[i] = problem_.objectOutline.project(problem_.initialFingers[i]);
    }
    return fingers;
}

std::vector<EnumeratedMode> ManipulationModel::modes(const std::vector<Contact>& contacts_W,
                                                     const Pose2& X_WO) const {
    // A contact that is not touching neither constrains the motion at first order nor carries
    // force: the modes are those of the touching contacts, with every other contact separate (the
    // integrator keeps the motion from closing a gap by more than it is wide).
    const std::vector<Contact> contacts_O = toObjectFrame(contacts_W, X_WO);
    std::vector<Contact> touching;
    std::vector<std::size_t> touchingIndex;
    for (std::size_t i = 0; i < contacts_O.size(); ++i) {
        if (contacts_O[i].distance > mechanics_.forceGap) continue;
        touching.push_back(contacts_O[i]);
        touchingIndex.push_back(i);
    }
    std::vector<EnumeratedMode> modes = enumerateContactModes(touching, parameters_.enumeration);
    for (EnumeratedMode& mode : modes) {
        std::vector<ContactState> states(contacts_O.size(), ContactState::kSeparate);
        for (std::size_t t = 0; t < touchingIndex.size(); ++t) states[touchingIndex[t]] = mode.mode[t];
        mode.mode = ContactMode(std::move(states));
    }
    return modes;
}

bool ManipulationModel::fingerPlacementValid(unsigned int finger, double s, const Pose2& X_WO) const {
    const Vector2 p_W = X_WO.transformPoint(problem_.objectOutline.at(s).point);
    if (!problem_.fingerWorkspaces.empty() && !problem_.fingerWorkspaces[finger].contains(p_W)) return false;
    return detector_->fingerClearance(p_W, problem_.fingerRadius) >= -parameters_.integrator.fingerTolerance;
}

bool ManipulationModel::poseValid(const Pose2& X_WO) const {
    return detector_->penetrationDepth(X_WO) <= parameters_.contacts.maxPenetration;
}

}  // namespace cmgp
