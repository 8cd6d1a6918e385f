#include "cmgp/checker/ProblemValidation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/common/Exception.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/geometry/Polygon.h"

namespace cmgp {

namespace {

// Finger points and forbidden segments must lie this close to the object outline [m].
constexpr double kOnOutlineTolerance = 1e-6;

// A polygon whose |area| is at most this fraction of its squared extent has zero area, and two
// vertices closer than this fraction of the extent coincide.
constexpr double kDegenerateRelative = 1e-12;

// A closed interval a kind of number must lie in (the ranges of ProblemValidation.h), and its name.
struct Interval {
    double lo;
    double hi;
    const char* what;
};

constexpr Interval kCoordinates{-kMaxProblemCoordinate, kMaxProblemCoordinate, "the range of coordinates, m or rad"};
constexpr Interval kGravityComponents{-kMaxProblemScale, kMaxProblemScale, "the range of gravity, m/s^2"};
// The longest side spans the whole range of coordinates.
constexpr Interval kBoxSides{kMinProblemLength, 2.0 * kMaxProblemCoordinate, "the range of box sides, m"};
constexpr Interval kScales{kMinProblemScale, kMaxProblemScale, "the range of physical scales, SI units"};
constexpr Interval kFrictionCoefficients{0.0, kMaxProblemScale, "the range of friction coefficients"};
constexpr Interval kFingerRadii{0.0, kMaxProblemCoordinate, "the range of finger radii, m"};
// The largest radius spans the whole range of coordinates; the smallest keeps (d / r)^2 finite.
constexpr Interval kToleranceRadii{kMinProblemScale, 2.0 * kMaxProblemCoordinate,
                                   "the range of goal tolerances, m or rad"};

const char* const kAxisNames[3] = {"x", "y", "theta"};

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string showPair(double a, double b) { return "[" + showNumber(a) + ", " + showNumber(b) + "]"; }

// A number that is not finite as a problem file spells it: numbers from code are reported in the
// words a file's would be.
std::string spelledNonFinite(double value) {
    if (std::isnan(value)) return ".nan";
    return value > 0.0 ? ".inf" : "-.inf";
}

bool isValidName(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
}

// Checks values of a description; every failure names the source and the field path.
class Rules {
public:
    Rules(std::string source, const std::optional<UnreadableField>& unreadable)
        : source_(std::move(source)), unreadable_(unreadable) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw Exception(source_ + ": " + path + ": " + what);
    }

    // The turn of a top-level field: the error of reading it comes before any of its rules.
    void turn(ProblemField field) const {
        if (unreadable_ && unreadable_->field == field) fail(unreadable_->path, unreadable_->what);
    }

    template <typename T>
    const T& required(const std::optional<T>& value, const std::string& path) const {
        if (!value) fail(path, "missing required field");
        return *value;
    }

    // A required field checked by check(value, path, args...), a member of Rules.
    template <typename T, typename Check, typename... Args>
    auto required(const std::optional<T>& value, const std::string& path, Check check, const Args&... args) const {
        return std::invoke(check, *this, required(value, path), path, args...);
    }

    double finite(double value, const std::string& path) const {
        if (!std::isfinite(value)) fail(path, "expected a finite number, got " + spelledNonFinite(value));
        return value;
    }

    // `value` if it lies in `range`.
    double inRange(double value, const std::string& path, const Interval& range) const {
        finite(value, path);
        if (!(value >= range.lo && value <= range.hi)) {
            fail(path, "out of range: expected a number in [" + showNumber(range.lo) + ", " + showNumber(range.hi) +
                           "] (" + range.what + "), got " + showNumber(value));
        }
        return value;
    }

    double positive(double value, const std::string& path) const {
        if (!(finite(value, path) > 0.0)) fail(path, "must be > 0, got " + showNumber(value));
        return value;
    }

    // A positive physical scale (mass, force, torque) in the range of scales.
    double scale(double value, const std::string& path) const { return inRange(positive(value, path), path, kScales); }

    // A number >= 0 in `range`.
    double nonNegativeIn(double value, const std::string& path, const Interval& range) const {
        if (!(finite(value, path) >= 0.0)) fail(path, "must be >= 0, got " + showNumber(value));
        return inRange(value, path, range);
    }

    Vector2 vector2(const Vector2& v, const std::string& path, const Interval& range) const {
        for (Eigen::Index i = 0; i < 2; ++i) inRange(v[i], indexed(path, static_cast<std::size_t>(i)), range);
        return v;
    }

    // A point [x, y] in the range of coordinates.
    Vector2 point(const Vector2& p, const std::string& path) const { return vector2(p, path, kCoordinates); }

    Pose2 pose(const Pose2& X, const std::string& path) const {
        const Vector3 v = X.vector();
        for (Eigen::Index i = 0; i < 3; ++i) inRange(v[i], indexed(path, static_cast<std::size_t>(i)), kCoordinates);
        return X;
    }

    // A convex counter-clockwise polygon with at least 3 distinct vertices and non-zero area.
    const Polygon& polygon(const Polygon& polygon, const std::string& path) const {
        if (polygon.size() < 3) {
            fail(path, "a polygon needs at least 3 vertices, got " + std::to_string(polygon.size()));
        }
        for (std::size_t i = 0; i < polygon.size(); ++i) point(polygon[i], indexed(path, i));
        checkShape(path, polygon);
        return polygon;
    }

    // A polygon (vertices in the range of coordinates) with distinct vertices, at least
    // kMinProblemLength across, non-zero area, convex and counter-clockwise.
    void checkShape(const std::string& path, const Polygon& polygon) const {
        const std::size_t n = polygon.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vector2& v = polygon[i];
            if (!(std::abs(v.x()) <= kMaxProblemCoordinate && std::abs(v.y()) <= kMaxProblemCoordinate)) {
                fail(path, "vertex " + std::to_string(i) + " = " + showPair(v.x(), v.y()) + " lies outside [-" +
                               showNumber(kMaxProblemCoordinate) + ", " + showNumber(kMaxProblemCoordinate) + "] (" +
                               kCoordinates.what + ")");
            }
        }
        Vector2 lo = polygon.front();
        Vector2 hi = polygon.front();
        for (const Vector2& v : polygon) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        const double extent = (hi - lo).norm();
        if (!(extent >= kMinProblemLength)) {
            fail(path, "the polygon is " + showNumber(extent) + " m across, smaller than " +
                           showNumber(kMinProblemLength) + " m");
        }
        for (std::size_t i = 0; i < n; ++i) {
            if ((polygon[(i + 1) % n] - polygon[i]).norm() <= kDegenerateRelative * extent) {
                fail(path, "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide");
            }
        }
        const double area = signedArea(polygon);
        if (std::abs(area) <= kDegenerateRelative * extent * extent) fail(path, "polygon has zero area");
        if (area < 0.0) fail(path, "polygon is clockwise; list its vertices counter-clockwise");
        if (!isConvexCounterClockwise(polygon)) {
            fail(path, "polygon is not convex; split a non-convex shape into convex pieces");
        }
    }

private:
    std::string source_;
    const std::optional<UnreadableField>& unreadable_;
};

// The four corners of a box {center, size, angle}, counter-clockwise.
Polygon boxPolygon(const Rules& rules, const BoxDescription& box, const std::string& path) {
    const Vector2 center = rules.required(box.center, path + ".center", &Rules::point);
    const std::string sizePath = path + ".size";
    const Vector2& size = rules.required(box.size, sizePath);
    for (Eigen::Index i = 0; i < 2; ++i) rules.finite(size[i], indexed(sizePath, static_cast<std::size_t>(i)));
    if (!(size.x() > 0.0 && size.y() > 0.0)) {
        rules.fail(sizePath, "both sides must be > 0, got " + showPair(size.x(), size.y()));
    }
    rules.vector2(size, sizePath, kBoxSides);
    const double angle = box.angle ? rules.inRange(*box.angle, path + ".angle", kCoordinates) : 0.0;
    const Pose2 X(center, angle);
    const Vector2 half = 0.5 * size;
    const Polygon corners{X.transformPoint(Vector2(-half.x(), -half.y())),
                          X.transformPoint(Vector2(half.x(), -half.y())),
                          X.transformPoint(Vector2(half.x(), half.y())),
                          X.transformPoint(Vector2(-half.x(), half.y()))};
    rules.checkShape(path, corners);
    return corners;
}

// How the planar support was given: explicit limits or a Coulomb coefficient.
struct SupportSpec {
    std::optional<double> friction;
    double maxForce{0.0};
    double maxTorque{0.0};
};

SupportSpec checkWorld(const Rules& rules, const WorldDescription& world, Problem& problem) {
    const std::string& type = rules.required(world.type, "world.type");
    if (type == "vertical") {
        problem.worldType = WorldType::kVertical;
        problem.gravity = rules.required(world.gravity, "world.gravity", &Rules::vector2, kGravityComponents);
        if (world.support) {
            rules.fail("world.support", "only a planar world has a support (a vertical world has gravity)");
        }
        return {};
    }
    if (type != "planar") {
        rules.fail("world.type", "expected \"vertical\" or \"planar\", got \"" + clipForMessage(type) + "\"");
    }
    problem.worldType = WorldType::kPlanar;
    if (world.gravity) rules.fail("world.gravity", "only a vertical world has gravity (a planar world has a support)");
    const SupportDescription& support = rules.required(world.support, "world.support");
    const bool hasLimits = support.maxForce || support.maxTorque;
    SupportSpec spec;
    if (support.friction) {
        if (hasLimits) rules.fail("world.support", "give either friction or max_force and max_torque, not both");
        spec.friction = rules.nonNegativeIn(*support.friction, "world.support.friction", kFrictionCoefficients);
        return spec;
    }
    if (!hasLimits) rules.fail("world.support", "expected {max_force, max_torque} or {friction}");
    spec.maxForce = rules.required(support.maxForce, "world.support.max_force", &Rules::scale);
    spec.maxTorque = rules.required(support.maxTorque, "world.support.max_torque", &Rules::scale);
    return spec;
}

void checkObject(const Rules& rules, const ObjectDescription& object, Problem& problem) {
    const std::vector<Polygon>& pieces = rules.required(object.pieces, "object.pieces");
    if (pieces.empty()) rules.fail("object.pieces", "the object needs at least one piece");
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        problem.objectPieces.push_back(rules.polygon(pieces[i], indexed("object.pieces", i)));
    }

    const std::vector<Polygon> rings = unionRings(problem.objectPieces);
    const auto holes = std::count_if(rings.begin(), rings.end(), [](const Polygon& r) { return signedArea(r) < 0.0; });
    const auto parts = static_cast<std::ptrdiff_t>(rings.size()) - holes;
    if (parts != 1) {
        rules.fail("object.pieces", "the pieces do not form one connected object (their union has " +
                                        std::to_string(parts) + " separate parts)");
    }
    if (holes > 0) {
        rules.fail("object.pieces", "the union of the pieces has " + std::to_string(holes) +
                                        " hole(s); the object outline the fingers move on must be one boundary");
    }
    const auto outer = std::find_if(rings.begin(), rings.end(), [](const Polygon& r) { return signedArea(r) > 0.0; });
    problem.objectOutline = Outline(*outer);

    problem.mass = rules.required(object.mass, "object.mass", &Rules::scale);
    problem.centerOfMass = object.centerOfMass ? rules.point(*object.centerOfMass, "object.center_of_mass")
                                               : problem.objectOutline.centroid();
}

// The planar support's limits: from a friction coefficient under uniform pressure (f_max = mu m g,
// m_max = mu m g c, problem format), or as given.
void deriveSupport(const SupportSpec& support, Problem& problem) {
    if (problem.worldType != WorldType::kPlanar) return;
    if (support.friction) {
        const double frictionForce = *support.friction * problem.mass * kStandardGravity;
        problem.supportMaxForce = frictionForce;
        problem.supportMaxTorque = frictionForce * problem.objectOutline.meanDistanceFrom(problem.centerOfMass);
    } else {
        problem.supportMaxForce = support.maxForce;
        problem.supportMaxTorque = support.maxTorque;
    }
}

// The force scale the planner divides every force by (the weight, or the planar support's f_max)
// lies in the range of scales; the field named is the one that sets it.
void checkForceScale(const Rules& rules, const SupportSpec& support, const Problem& problem) {
    const bool planar = problem.worldType == WorldType::kPlanar;
    const double scale = planar ? problem.supportMaxForce : problem.weight();
    if (scale >= kMinProblemScale && scale <= kMaxProblemScale) return;
    const std::string quantity = !planar          ? "the weight m |g| = "
                                 : support.friction ? "the support's f_max = mu m g = "
                                                    : "the support's f_max = ";
    rules.fail(!planar            ? "world.gravity"
               : support.friction ? "world.support.friction"
                                  : "world.support.max_force",
               quantity + showNumber(scale) + " N is outside [" + showNumber(kMinProblemScale) + ", " +
                   showNumber(kMaxProblemScale) + "] (the force scale of the planner)");
}

void checkEnvironment(const Rules& rules, const std::vector<ObstacleDescription>& environment, Problem& problem) {
    problem.environment.reserve(environment.size());
    for (std::size_t i = 0; i < environment.size(); ++i) {
        const ObstacleDescription& entry = environment[i];
        const std::string path = indexed("environment", i);
        if (entry.polygon.has_value() == entry.box.has_value()) rules.fail(path, "give exactly one of polygon or box");
        problem.environment.push_back(
            {entry.name, entry.polygon ? rules.polygon(*entry.polygon, path + ".polygon")
                                       : boxPolygon(rules, *entry.box, path + ".box")});
    }
}

void checkFriction(const Rules& rules, const FrictionDescription& friction, Problem& problem) {
    problem.muEnvironment =
        rules.required(friction.environment, "friction.environment", &Rules::nonNegativeIn, kFrictionCoefficients);
    problem.muManipulator =
        rules.required(friction.manipulator, "friction.manipulator", &Rules::nonNegativeIn, kFrictionCoefficients);
}

// A list that must hold exactly one entry per finger.
template <typename T>
const std::vector<T>& perFinger(const Rules& rules, const std::vector<T>& items, int count, const std::string& path,
                                const std::string& what) {
    if (items.size() != static_cast<std::size_t>(count)) {
        rules.fail(path, "expected " + std::to_string(count) + " " + what + " (one per finger), got " +
                             std::to_string(items.size()));
    }
    return items;
}

void checkFingers(const Rules& rules, const FingersDescription& fingers, Problem& problem) {
    problem.fingerCount = rules.required(fingers.count, "fingers.count");
    if (problem.fingerCount < 1) {
        rules.fail("fingers.count", "must be >= 1, got " + std::to_string(problem.fingerCount));
    }
    if (problem.fingerCount > kMaxFingerCount) {
        rules.fail("fingers.count", "at most " + std::to_string(kMaxFingerCount) + " fingers, got " +
                                        std::to_string(problem.fingerCount));
    }
    problem.fingerRadius = rules.required(fingers.radius, "fingers.radius", &Rules::nonNegativeIn, kFingerRadii);
    if (fingers.maxNormalForce) {
        problem.fingerMaxNormalForce = rules.scale(*fingers.maxNormalForce, "fingers.max_normal_force");
    }

    if (fingers.forbiddenSegments) {
        for (std::size_t i = 0; i < fingers.forbiddenSegments->size(); ++i) {
            const Segment& segment = (*fingers.forbiddenSegments)[i];
            const std::string path = indexed("fingers.forbidden_segments", i);
            rules.point(segment.first, indexed(path, 0));
            rules.point(segment.second, indexed(path, 1));
            if (!problem.objectOutline.arcInterval(segment, kOnOutlineTolerance)) {
                rules.fail(path, "the segment does not lie on the object outline (within " +
                                     showNumber(kOnOutlineTolerance) + " m)");
            }
            problem.forbiddenSegments.push_back(segment);
        }
    }
    if (fingers.workspaces) {
        const std::vector<Box2>& boxes =
            perFinger(rules, *fingers.workspaces, problem.fingerCount, "fingers.workspaces", "boxes");
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const Box2& box = boxes[i];
            const std::string path = indexed("fingers.workspaces", i);
            rules.point(box.min, indexed(path, 0));
            rules.point(box.max, indexed(path, 1));
            if (!(box.min.x() < box.max.x() && box.min.y() < box.max.y())) {
                rules.fail(path, "expected min < max in x and y, got [" + showPair(box.min.x(), box.min.y()) + ", " +
                                     showPair(box.max.x(), box.max.y()) + "]");
            }
            problem.fingerWorkspaces.push_back(box);
        }
    }
    if (fingers.initial) {
        const std::vector<Vector2>& points =
            perFinger(rules, *fingers.initial, problem.fingerCount, "fingers.initial", "points");
        for (std::size_t i = 0; i < points.size(); ++i) {
            const std::string path = indexed("fingers.initial", i);
            const Vector2 p_O = rules.point(points[i], path);
            const double distance = problem.objectOutline.distance(p_O);
            if (distance > kOnOutlineTolerance) {
                rules.fail(path, "the point is " + showNumber(distance) +
                                     " m from the object outline (it must lie on it, within " +
                                     showNumber(kOnOutlineTolerance) + " m)");
            }
            problem.initialFingers.push_back(p_O);
        }
    }
}

void checkGoal(const Rules& rules, const GoalDescription& goal, Problem& problem) {
    problem.goal.pose = rules.required(goal.pose, "goal.pose", &Rules::pose);
    const std::array<std::optional<double>, 3>& radii = rules.required(goal.tolerance, "goal.tolerance");
    for (std::size_t axis = 0; axis < radii.size(); ++axis) {
        if (!radii[axis]) continue;
        const std::string path = indexed("goal.tolerance", axis);
        const double radius = rules.finite(*radii[axis], path);
        if (!(radius > 0.0)) {
            rules.fail(path, "a radius must be > 0 (or null to ignore the axis), got " + showNumber(radius));
        }
        problem.goal.tolerance[axis] = rules.inRange(radius, path, kToleranceRadii);
    }
}

void checkBounds(const Rules& rules, const std::array<std::pair<double, double>, 3>& bounds, Problem& problem) {
    for (std::size_t axis = 0; axis < bounds.size(); ++axis) {
        const std::string path = indexed("bounds", axis);
        const auto& [lo, hi] = bounds[axis];
        rules.inRange(lo, indexed(path, 0), kCoordinates);
        rules.inRange(hi, indexed(path, 1), kCoordinates);
        if (!(lo < hi)) rules.fail(path, "expected min < max, got " + showPair(lo, hi));
        problem.bounds[axis] = bounds[axis];
    }
}

void checkPlanner(const Rules& rules, const std::vector<std::pair<std::string, std::string>>& planner,
                  Problem& problem) {
    std::set<std::string> seen;
    for (const auto& [key, value] : planner) {
        if (!seen.insert(key).second) rules.fail("planner." + clipForMessage(key), "duplicate key");
    }
    problem.plannerParameters = planner;
}

// The corners (lower, upper) of the axis-aligned box around `points`.
std::pair<Vector2, Vector2> boundingBox(const std::vector<Vector2>& points) {
    Vector2 lo = points.front();
    Vector2 hi = lo;
    for (const Vector2& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return {lo, hi};
}

// The obstacles whose bounding box comes within `margin` of the object's at pose X_WO: the only
// ones the object can touch or penetrate there, so a contact detector over them answers every
// query at that pose within `margin` as one over the whole environment would, without building
// the whole environment's union and index (a third of the load time of 10^5 boxes).
std::vector<Polygon> obstaclesNear(const Problem& problem, const Pose2& X_WO, double margin) {
    std::vector<Vector2> objectPoints;
    for (const Polygon& piece : problem.objectPieces) {
        for (const Vector2& v : piece) objectPoints.push_back(X_WO.transformPoint(v));
    }
    const auto [lo, hi] = boundingBox(objectPoints);
    const Vector2 grownLo = lo - Vector2::Constant(margin);
    const Vector2 grownHi = hi + Vector2::Constant(margin);
    std::vector<Polygon> nearby;
    for (const Obstacle& obstacle : problem.environment) {
        const auto [obstacleLo, obstacleHi] = boundingBox(obstacle.polygon);
        if ((obstacleLo.array() <= grownHi.array()).all() && (obstacleHi.array() >= grownLo.array()).all()) {
            nearby.push_back(obstacle.polygon);
        }
    }
    return nearby;
}

// The rules that involve several fields: the start lies inside the bounds, clear of the environment,
// and at rest with the initial fingers (none: the environment alone; plan-format.md rule 5), so
// that no plan starts with an object that is already falling or sliding.
void checkStart(const Rules& rules, const Problem& problem, const ProblemLoadOptions& options) {
    const Vector3 start = problem.start.vector();
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const auto& [lo, hi] = problem.bounds[axis];
        const double value = start[static_cast<Eigen::Index>(axis)];
        if (value < lo || value > hi) {
            rules.fail("start", std::string(kAxisNames[axis]) + " = " + showNumber(value) + " lies outside bounds[" +
                                    std::to_string(axis) + "] = " + showPair(lo, hi));
        }
    }
    const ContactDetectorParameters parameters;
    const std::vector<Polygon> obstacles = obstaclesNear(problem, problem.start, parameters.contactBand);
    if (!obstacles.empty()) {
        const ContactDetector detector(problem.objectPieces, obstacles, parameters);
        const double depth = detector.penetrationDepth(problem.start);
        if (depth > options.maxPenetration) {
            rules.fail("start", "the object penetrates the environment by " + showNumber(depth) +
                                    " m at the start pose (at most " + showNumber(options.maxPenetration) +
                                    " m is allowed)");
        }
    }
    const std::vector<std::optional<Vector2>> initialFingers(problem.initialFingers.begin(),
                                                             problem.initialFingers.end());
    if (const std::optional<std::string> reason = restViolation(problem, problem.start, initialFingers)) {
        rules.fail("start", "the object is not at rest at the start pose: " + *reason);
    }
}

}  // namespace

Problem validateProblem(ProblemDescription description, const std::string& source, const ProblemLoadOptions& options) {
    CMGP_THROW_UNLESS(std::isfinite(options.maxPenetration) && options.maxPenetration >= 0.0,
                      "ProblemLoadOptions: maxPenetration must be finite and >= 0, got " << options.maxPenetration);
    const Rules rules(source, description.unreadable);
    Problem problem;
    problem.sourcePath = source;

    rules.turn(ProblemField::kFormat);
    const std::string& format = rules.required(description.format, "format");
    if (format != kProblemFormat) {
        rules.fail("format",
                   std::string("expected \"") + kProblemFormat + "\", got \"" + clipForMessage(format) + "\"");
    }
    rules.turn(ProblemField::kName);
    problem.name = rules.required(description.name, "name");
    if (!isValidName(problem.name)) {
        rules.fail("name", "\"" + clipForMessage(problem.name) + "\" is not a valid name (use only a-z, 0-9 and _)");
    }
    rules.turn(ProblemField::kDescription);
    problem.description = description.description.value_or("");

    rules.turn(ProblemField::kWorld);
    const SupportSpec support = checkWorld(rules, rules.required(description.world, "world"), problem);
    rules.turn(ProblemField::kObject);
    checkObject(rules, rules.required(description.object, "object"), problem);
    deriveSupport(support, problem);
    checkForceScale(rules, support, problem);
    rules.turn(ProblemField::kEnvironment);
    checkEnvironment(rules, rules.required(description.environment, "environment"), problem);
    // The obstacles are most of a large problem; the start's checks build a contact detector over them.
    description.environment.reset();
    rules.turn(ProblemField::kFriction);
    checkFriction(rules, rules.required(description.friction, "friction"), problem);
    rules.turn(ProblemField::kFingers);
    checkFingers(rules, rules.required(description.fingers, "fingers"), problem);
    rules.turn(ProblemField::kStart);
    problem.start = rules.required(description.start, "start", &Rules::pose);
    rules.turn(ProblemField::kGoal);
    checkGoal(rules, rules.required(description.goal, "goal"), problem);
    rules.turn(ProblemField::kBounds);
    checkBounds(rules, rules.required(description.bounds, "bounds"), problem);
    rules.turn(ProblemField::kPlanner);
    if (description.planner) checkPlanner(rules, *description.planner, problem);

    checkStart(rules, problem, options);
    return problem;
}

}  // namespace cmgp
