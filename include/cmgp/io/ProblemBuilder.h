#pragma once

/// \file
/// \brief Building a `cmgp-problem/1` problem in code, field by field as in a problem file.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/checker/ProblemValidation.h"
#include "cmgp/common/Types.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/domain/ProblemDescription.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// \brief Builds a Problem in code: each setter fills the field of a ProblemDescription its comment
/// names, and build() passes it to validateProblem(), the checks and derivations a problem file
/// gets, with no YAML in between. A field never set is absent (optional fields take the format's
/// default, a missing required one is reported by build()), except `environment`, empty until an
/// obstacle is added. Setters of single fields overwrite; `add...` setters append.
///
/// @code
/// const cmgp::Problem problem = cmgp::ProblemBuilder("push_block")
///     .verticalWorld({0.0, -9.81})
///     .addObjectPiece({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
///     .mass(1.0)
///     .addBoxObstacle("floor", {0.0, -0.5}, {10.0, 1.0})
///     .friction(0.3, 0.8)
///     .fingers(1, 0.1)
///     .start({-2.0, 0.5, 0.0})
///     .goal({2.0, 0.5, 0.0}, {0.1, 0.1, std::nullopt})
///     .bounds({{{-4.0, 4.0}, {0.0, 3.0}, {-3.2, 3.2}}})
///     .build();
/// @endcode
class ProblemBuilder {
public:
    /// [min, max] of one pose axis: [m] for x and y, [rad] for theta.
    using Range = std::pair<double, double>;

    /// `name`, checked by build().
    explicit ProblemBuilder(std::string name);

    /// `description`.
    ProblemBuilder& description(std::string text);
    /// `world: {type: vertical, gravity}` [m/s^2].
    ProblemBuilder& verticalWorld(const Vector2& gravity_W);
    /// `world: {type: planar, support: {max_force, max_torque}}` [N], [N m].
    ProblemBuilder& planarWorld(double maxForce, double maxTorque);
    /// `world: {type: planar, support: {friction}}`.
    ProblemBuilder& planarWorldWithFriction(double mu);
    /// `object.pieces`: a convex counter-clockwise piece, body frame [m].
    ProblemBuilder& addObjectPiece(Polygon piece_O);
    /// `object.mass` [kg].
    ProblemBuilder& mass(double mass);
    /// `object.center_of_mass`, body frame [m].
    ProblemBuilder& centerOfMass(const Vector2& p_OCm);
    /// `environment: {name, polygon}`, world frame [m]; an empty name is none.
    ProblemBuilder& addObstacle(std::string name, Polygon polygon_W);
    /// `environment: {name, box: {center, size, angle}}`: world frame [m], full sides [m], [rad].
    ProblemBuilder& addBoxObstacle(std::string name, const Vector2& center_W, const Vector2& size,
                                   double angle = 0.0);
    /// `friction: {environment, manipulator}`.
    ProblemBuilder& friction(double muEnvironment, double muManipulator);
    /// `fingers: {count, radius}` [m].
    ProblemBuilder& fingers(int count, double radius);
    /// `fingers.max_normal_force` [N].
    ProblemBuilder& maxFingerNormalForce(double force);
    /// `fingers.forbidden_segments`, body frame [m].
    ProblemBuilder& addForbiddenSegment(const Segment& segment_O);
    /// `fingers.workspaces`, world frame [m].
    ProblemBuilder& addFingerWorkspace(const Box2& box_W);
    /// `fingers.initial`, body frame [m].
    ProblemBuilder& initialFingers(std::vector<Vector2> p_OF);
    /// `start`.
    ProblemBuilder& start(const Pose2& X_WO);
    /// `goal: {pose, tolerance}`: radii [m, m, rad]; an empty one ignores its axis.
    ProblemBuilder& goal(const Pose2& X_WO, const std::array<std::optional<double>, 3>& tolerance);
    /// `bounds` of x, y, theta.
    ProblemBuilder& bounds(const std::array<Range, 3>& xyTheta);
    /// `planner: {key: value}`, e.g. ("goal_bias", "0.25").
    ProblemBuilder& plannerParameter(std::string key, std::string value);

    /// problemToYaml() of the fields, to save them as a problem file.
    std::string toYaml() const;

    /// \brief validateProblem() of the fields, with "<name> (ProblemBuilder)" as the source.
    /// @throws cmgp::Exception "<name> (ProblemBuilder): <field path>: <what is wrong>"
    Problem build(const ProblemLoadOptions& options = {}) const;

private:
    ProblemDescription description_;
};

}  // namespace cmgp
