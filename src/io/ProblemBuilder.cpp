#include "cmgp/io/ProblemBuilder.h"

#include <string>
#include <utility>

#include "cmgp/io/ProblemWriter.h"

namespace cmgp {

namespace {

// The field, given (empty) if it was not.
template <typename T>
T& given(std::optional<T>& field) {
    if (!field) field.emplace();
    return *field;
}

}  // namespace

ProblemBuilder::ProblemBuilder(std::string name) {
    description_.format = kProblemFormat;
    description_.name = std::move(name);
    description_.environment.emplace();
}

ProblemBuilder& ProblemBuilder::description(std::string text) {
    description_.description = std::move(text);
    return *this;
}

ProblemBuilder& ProblemBuilder::verticalWorld(const Vector2& gravity_W) {
    description_.world = WorldDescription{"vertical", gravity_W, std::nullopt};
    return *this;
}

ProblemBuilder& ProblemBuilder::planarWorld(double maxForce, double maxTorque) {
    description_.world =
        WorldDescription{"planar", std::nullopt, SupportDescription{maxForce, maxTorque, std::nullopt}};
    return *this;
}

ProblemBuilder& ProblemBuilder::planarWorldWithFriction(double mu) {
    description_.world = WorldDescription{"planar", std::nullopt, SupportDescription{std::nullopt, std::nullopt, mu}};
    return *this;
}

ProblemBuilder& ProblemBuilder::addObjectPiece(Polygon piece_O) {
    given(given(description_.object).pieces).push_back(std::move(piece_O));
    return *this;
}

ProblemBuilder& ProblemBuilder::mass(double mass) {
    given(description_.object).mass = mass;
    return *this;
}

ProblemBuilder& ProblemBuilder::centerOfMass(const Vector2& p_OCm) {
    given(description_.object).centerOfMass = p_OCm;
    return *this;
}

ProblemBuilder& ProblemBuilder::addObstacle(std::string name, Polygon polygon_W) {
    description_.environment->push_back({std::move(name), std::move(polygon_W), std::nullopt});
    return *this;
}

ProblemBuilder& ProblemBuilder::addBoxObstacle(std::string name, const Vector2& center_W, const Vector2& size,
                                               double angle) {
    description_.environment->push_back({std::move(name), std::nullopt, BoxDescription{center_W, size, angle}});
    return *this;
}

ProblemBuilder& ProblemBuilder::friction(double muEnvironment, double muManipulator) {
    description_.friction = FrictionDescription{muEnvironment, muManipulator};
    return *this;
}

ProblemBuilder& ProblemBuilder::fingers(int count, double radius) {
    FingersDescription& fingers = given(description_.fingers);
    fingers.count = count;
    fingers.radius = radius;
    return *this;
}

ProblemBuilder& ProblemBuilder::maxFingerNormalForce(double force) {
    given(description_.fingers).maxNormalForce = force;
    return *this;
}

ProblemBuilder& ProblemBuilder::addForbiddenSegment(const Segment& segment_O) {
    given(given(description_.fingers).forbiddenSegments).push_back(segment_O);
    return *this;
}

ProblemBuilder& ProblemBuilder::addFingerWorkspace(const Box2& box_W) {
    given(given(description_.fingers).workspaces).push_back(box_W);
    return *this;
}

ProblemBuilder& ProblemBuilder::initialFingers(std::vector<Vector2> p_OF) {
    given(description_.fingers).initial = std::move(p_OF);
    return *this;
}

ProblemBuilder& ProblemBuilder::start(const Pose2& X_WO) {
    description_.start = X_WO;
    return *this;
}

ProblemBuilder& ProblemBuilder::goal(const Pose2& X_WO, const std::array<std::optional<double>, 3>& tolerance) {
    description_.goal = GoalDescription{X_WO, tolerance};
    return *this;
}

ProblemBuilder& ProblemBuilder::bounds(const std::array<Range, 3>& xyTheta) {
    description_.bounds = xyTheta;
    return *this;
}

ProblemBuilder& ProblemBuilder::plannerParameter(std::string key, std::string value) {
    given(description_.planner).emplace_back(std::move(key), std::move(value));
    return *this;
}

std::string ProblemBuilder::toYaml() const { return problemToYaml(description_); }

Problem ProblemBuilder::build(const ProblemLoadOptions& options) const {
    return validateProblem(description_, *description_.name + " (ProblemBuilder)", options);
}

}  // namespace cmgp
