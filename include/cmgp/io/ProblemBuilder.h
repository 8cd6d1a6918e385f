#pragma once

/**
 * \file
 * \brief Building a `cmgp-problem/1` problem in code, field by field as in a problem file.
 */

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

/**
 * \brief Builds a Problem in code. Every setter mirrors one field of the problem format (its name
 * is given in each comment); build() writes the problem file these fields describe and reads it
 * with parseProblem(), so the problem is checked against every rule of the format and its derived
 * fields (object outline, default centre of mass, planar support limits from a friction
 * coefficient, box corners) are computed exactly as loadProblem() computes them.
 *
 * A field that is never set is left out of the file: optional fields then take the format's
 * default (the centre of mass is the area centroid, fingers have no force limit, no forbidden
 * segments, workspaces or initial fingers), and a missing required field is reported by build().
 * The one exception is `environment`: with no obstacle added it is written as an empty list.
 * Setters of single fields overwrite; `add...` setters append in call order.
 *
 * @code
 * const cmgp::Problem problem = cmgp::ProblemBuilder("push_block")
 *     .verticalWorld({0.0, -9.81})
 *     .addObjectPiece({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
 *     .mass(1.0)
 *     .addBoxObstacle("floor", {0.0, -0.5}, {10.0, 1.0})
 *     .friction(0.3, 0.8)
 *     .fingers(1, 0.1)
 *     .start({-2.0, 0.5, 0.0})
 *     .goal({2.0, 0.5, 0.0}, {0.1, 0.1, std::nullopt})
 *     .bounds({{{-4.0, 4.0}, {0.0, 3.0}, {-3.2, 3.2}}})
 *     .build();
 * @endcode
 */
class ProblemBuilder {
public:
    /** \brief A closed interval [min, max] of one pose axis: [m] for x and y, [rad] for theta. */
    using Range = std::pair<double, double>;

    /**
     * \brief An empty problem named `name`; every other field is unset.
     * @param[in] name the problem's `name` ([a-z0-9_]+, checked by build())
     */
    explicit ProblemBuilder(std::string name);

    /**
     * \brief `description`.
     * @param[in] text one line of text
     * @return *this, for chaining
     */
    ProblemBuilder& description(std::string text);

    /**
     * \brief `world: {type: vertical, gravity}`.
     * @param[in] gravity_W gravity in the world frame [m/s^2]
     * @return *this, for chaining
     */
    ProblemBuilder& verticalWorld(const Vector2& gravity_W);

    /**
     * \brief `world: {type: planar, support: {max_force, max_torque}}`: a table top seen from
     * above whose support is the ellipsoidal limit surface with these limits.
     * @param[in] maxForce f_max [N], > 0
     * @param[in] maxTorque m_max [N m] about the centre of mass, > 0
     * @return *this, for chaining
     */
    ProblemBuilder& planarWorld(double maxForce, double maxTorque);

    /**
     * \brief `world: {type: planar, support: {friction}}`: Coulomb support friction with uniform
     * pressure; the loader derives f_max = mu m g and m_max = mu m g c (see the problem format).
     * @param[in] mu support friction coefficient (dimensionless), >= 0
     * @return *this, for chaining
     */
    ProblemBuilder& planarWorldWithFriction(double mu);

    /**
     * \brief Appends to `object.pieces`.
     * @param[in] piece_O a convex counter-clockwise polygon, body frame [m]
     * @return *this, for chaining
     */
    ProblemBuilder& addObjectPiece(Polygon piece_O);

    /**
     * \brief `object.mass`.
     * @param[in] mass the object's mass [kg], > 0
     * @return *this, for chaining
     */
    ProblemBuilder& mass(double mass);

    /**
     * \brief `object.center_of_mass` (default: the area centroid).
     * @param[in] p_OCm body frame [m]
     * @return *this, for chaining
     */
    ProblemBuilder& centerOfMass(const Vector2& p_OCm);

    /**
     * \brief Appends `{name, polygon}` to `environment`.
     * @param[in] name the obstacle's name (may be empty: no name)
     * @param[in] polygon_W a convex counter-clockwise polygon, world frame [m]
     * @return *this, for chaining
     */
    ProblemBuilder& addObstacle(std::string name, Polygon polygon_W);

    /**
     * \brief Appends `{name, box: {center, size, angle}}` to `environment`.
     * @param[in] name the obstacle's name (may be empty: no name)
     * @param[in] center_W the box centre, world frame [m]
     * @param[in] size full width and height [m], both > 0
     * @param[in] angle rotation of the box about its centre [rad]
     * @return *this, for chaining
     */
    ProblemBuilder& addBoxObstacle(std::string name, const Vector2& center_W, const Vector2& size,
                                   double angle = 0.0);

    /**
     * \brief `friction: {environment, manipulator}`.
     * @param[in] muEnvironment Coulomb coefficient object-environment (dimensionless), >= 0
     * @param[in] muManipulator Coulomb coefficient object-finger (dimensionless), >= 0
     * @return *this, for chaining
     */
    ProblemBuilder& friction(double muEnvironment, double muManipulator);

    /**
     * \brief `fingers: {count, radius}`.
     * @param[in] count number of point fingers, >= 1
     * @param[in] radius radius [m] of the disk around each contact point that must clear the environment, >= 0
     * @return *this, for chaining
     */
    ProblemBuilder& fingers(int count, double radius);

    /**
     * \brief `fingers.max_normal_force` (default: unlimited).
     * @param[in] force limit per finger [N], > 0
     * @return *this, for chaining
     */
    ProblemBuilder& maxFingerNormalForce(double force);

    /**
     * \brief Appends to `fingers.forbidden_segments`.
     * @param[in] segment_O a part of the outline, body frame [m]
     * @return *this, for chaining
     */
    ProblemBuilder& addForbiddenSegment(const Segment& segment_O);

    /**
     * \brief Appends to `fingers.workspaces` (give one per finger).
     * @param[in] box_W world-frame box [m]
     * @return *this, for chaining
     */
    ProblemBuilder& addFingerWorkspace(const Box2& box_W);

    /**
     * \brief `fingers.initial`.
     * @param[in] p_OF one contact point per finger on the outline, body frame [m]
     * @return *this, for chaining
     */
    ProblemBuilder& initialFingers(std::vector<Vector2> p_OF);

    /**
     * \brief `start`.
     * @param[in] X_WO the object's start pose: x [m], y [m], theta [rad]
     * @return *this, for chaining
     */
    ProblemBuilder& start(const Pose2& X_WO);

    /**
     * \brief `goal: {pose, tolerance}`.
     * @param[in] X_WO the goal pose: x [m], y [m], theta [rad]
     * @param[in] tolerance radii r_x [m], r_y [m], r_theta [rad] of the goal ellipsoid, each > 0;
     *            an empty radius ignores that axis
     * @return *this, for chaining
     */
    ProblemBuilder& goal(const Pose2& X_WO, const std::array<std::optional<double>, 3>& tolerance);

    /**
     * \brief `bounds`.
     * @param[in] xyTheta sampling ranges of x [m], y [m] and theta [rad], each min < max
     * @return *this, for chaining
     */
    ProblemBuilder& bounds(const std::array<Range, 3>& xyTheta);

    /**
     * \brief Appends `key: value` to the `planner:` block: a planner parameter override.
     * @param[in] key a parameter name the planner declares to OMPL, e.g. "goal_bias"
     * @param[in] value its value as a string, e.g. "0.25" (its unit is the parameter's)
     * @return *this, for chaining
     */
    ProblemBuilder& plannerParameter(std::string key, std::string value);

    /**
     * \brief The `cmgp-problem/1` YAML file the fields describe (fields never set are absent).
     * Numbers are written in their shortest exact form, so they read back bit for bit; a
     * non-finite number is written as YAML's .inf or .nan, which build() rejects.
     * @return the YAML text
     */
    std::string toYaml() const;

    /**
     * \brief parseProblem(toYaml(), "<name> (ProblemBuilder)", options): the validated problem
     * with every derived field filled as loadProblem() fills it.
     * @param[in] options the tolerated start penetration [m]
     * @return the validated problem; sourcePath is "<name> (ProblemBuilder)"
     * @throws cmgp::Exception "<name> (ProblemBuilder): <field path>: <what is wrong>" for a field
     *         that breaks a rule of the format or a required field never set
     */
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
