#pragma once

/// \file
/// \brief Building a `cmgp-problem/1` problem in code, field by field as in a problem file.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// \brief Builds a Problem in code. Every setter mirrors one field of the problem format (its name
/// is given in each comment); build() writes the problem file these fields describe and reads it
/// with parseProblem(), so the problem is checked against every rule of the format and its derived
/// fields (object outline, default centre of mass, planar support limits from a friction
/// coefficient, box corners) are computed exactly as loadProblem() computes them.
///
/// A field that is never set is left out of the file: optional fields then take the format's
/// default (the centre of mass is the area centroid, fingers have no force limit, no forbidden
/// segments, workspaces or initial fingers), and a missing required field is reported by build().
/// The one exception is `environment`: with no obstacle added it is written as an empty list.
/// Setters of single fields overwrite; `add...` setters append in call order.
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
    /// A closed interval [min, max] of one pose axis: [m] for x and y, [rad] for theta.
    using Range = std::pair<double, double>;

    /// An empty problem; `name` ([a-z0-9_]+) is checked by build().
    explicit ProblemBuilder(std::string name);

    // Each setter names its field of the problem format; all return *this.

    /// `description`: one line of text.
    ProblemBuilder& description(std::string text);

    /// `world: {type: vertical, gravity}`, gravity_W [m/s^2].
    ProblemBuilder& verticalWorld(const Vector2& gravity_W);

    /// `world: {type: planar, support: {max_force, max_torque}}`: a table top seen from above whose
    /// support is the ellipsoidal limit surface with f_max [N] > 0 and m_max [N m] > 0 about the
    /// centre of mass.
    ProblemBuilder& planarWorld(double maxForce, double maxTorque);

    /// `world: {type: planar, support: {friction}}`: Coulomb support friction `mu` >= 0 with
    /// uniform pressure; the loader derives f_max = mu m g and m_max = mu m g c (see the problem format).
    ProblemBuilder& planarWorldWithFriction(double mu);

    /// Appends to `object.pieces` a convex counter-clockwise polygon, body frame [m].
    ProblemBuilder& addObjectPiece(Polygon piece_O);

    /// `object.mass` [kg], > 0.
    ProblemBuilder& mass(double mass);

    /// `object.center_of_mass`, body frame [m] (default: the area centroid).
    ProblemBuilder& centerOfMass(const Vector2& p_OCm);

    /// Appends `{name, polygon}` to `environment`: a convex counter-clockwise polygon, world frame
    /// [m]; an empty name means no name.
    ProblemBuilder& addObstacle(std::string name, Polygon polygon_W);

    /// Appends `{name, box: {center, size, angle}}` to `environment`: centre in the world frame [m],
    /// full width and height [m] (both > 0), rotation about the centre [rad].
    ProblemBuilder& addBoxObstacle(std::string name, const Vector2& center_W, const Vector2& size,
                                   double angle = 0.0);

    /// `friction: {environment, manipulator}`: Coulomb coefficients object-environment and
    /// object-finger, each >= 0.
    ProblemBuilder& friction(double muEnvironment, double muManipulator);

    /// `fingers: {count, radius}`: count >= 1 point fingers; `radius` [m] >= 0 is the disk around
    /// each contact point that must clear the environment.
    ProblemBuilder& fingers(int count, double radius);

    /// `fingers.max_normal_force` [N] per finger, > 0 (default: unlimited).
    ProblemBuilder& maxFingerNormalForce(double force);

    /// Appends to `fingers.forbidden_segments` a part of the outline, body frame [m].
    ProblemBuilder& addForbiddenSegment(const Segment& segment_O);

    /// Appends to `fingers.workspaces` a world-frame box [m] (give one per finger).
    ProblemBuilder& addFingerWorkspace(const Box2& box_W);

    /// `fingers.initial`: one contact point per finger on the outline, body frame [m].
    ProblemBuilder& initialFingers(std::vector<Vector2> p_OF);

    /// `start`: x [m], y [m], theta [rad].
    ProblemBuilder& start(const Pose2& X_WO);

    /// `goal: {pose, tolerance}`: radii r_x [m], r_y [m], r_theta [rad] of the goal ellipsoid, each
    /// > 0; an empty radius ignores that axis.
    ProblemBuilder& goal(const Pose2& X_WO, const std::array<std::optional<double>, 3>& tolerance);

    /// `bounds`: sampling ranges of x [m], y [m] and theta [rad], each min < max.
    ProblemBuilder& bounds(const std::array<Range, 3>& xyTheta);

    /// Appends `key: value` to the `planner:` block, e.g. ("goal_bias", "0.25"): a parameter the
    /// planner declares to OMPL, in that parameter's unit.
    ProblemBuilder& plannerParameter(std::string key, std::string value);

    /// The `cmgp-problem/1` YAML the fields describe (fields never set are absent). Numbers are
    /// written in their shortest exact form, so they read back bit for bit; a non-finite number is
    /// written as YAML's .inf or .nan, which build() rejects.
    std::string toYaml() const;

    /// \brief parseProblem(toYaml(), "<name> (ProblemBuilder)", options): the validated problem with
    /// every derived field filled as loadProblem() fills it; sourcePath is "<name> (ProblemBuilder)".
    /// @throws cmgp::Exception "<name> (ProblemBuilder): <field path>: <what is wrong>" for a field
    ///         that breaks a rule of the format or a required field never set
    Problem build(const ProblemLoadOptions& options = {}) const;

private:
    struct ObstacleEntry {
        std::string name;
        std::string shape;  // the YAML of `polygon: ...` or `box: {...}`
    };

    std::string name_;
    std::optional<std::string> description_;
    std::optional<std::string> world_;  // the YAML map of `world:`
    std::vector<Polygon> pieces_;
    std::optional<double> mass_;
    std::optional<Vector2> centerOfMass_;
    std::vector<ObstacleEntry> environment_;
    std::optional<std::pair<double, double>> friction_;
    std::optional<std::pair<int, double>> fingers_;
    std::optional<double> maxFingerNormalForce_;
    std::vector<Segment> forbiddenSegments_;
    std::vector<Box2> fingerWorkspaces_;
    std::optional<std::vector<Vector2>> initialFingers_;
    std::optional<Pose2> start_;
    std::optional<std::pair<Pose2, std::array<std::optional<double>, 3>>> goal_;
    std::optional<std::array<Range, 3>> bounds_;
    std::vector<std::pair<std::string, std::string>> plannerParameters_;
};

}  // namespace cmgp
