#pragma once

/// \file
/// \brief A `cmgp-problem/1` problem as its file gives it, field by field, before any rule of the
/// format is checked: what the YAML parser produces and ProblemBuilder fills, and what
/// validateProblem() turns into a Problem. Fields the file leaves out are empty.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"

namespace cmgp {

/// The `format` of every problem file.
inline constexpr const char* kProblemFormat = "cmgp-problem/1";

/// The top-level fields, in the order validateProblem() checks them.
enum class ProblemField {
    kFormat,       ///< `format`
    kName,         ///< `name`
    kDescription,  ///< `description`
    kWorld,        ///< `world`
    kObject,       ///< `object`
    kEnvironment,  ///< `environment`
    kFriction,     ///< `friction`
    kFingers,      ///< `fingers`
    kStart,        ///< `start`
    kGoal,         ///< `goal`
    kBounds,       ///< `bounds`
    kPlanner       ///< `planner`
};

/// `world.support`: either both limits or a friction coefficient.
struct SupportDescription {
    std::optional<double> maxForce;   ///< `max_force` f_max [N]
    std::optional<double> maxTorque;  ///< `max_torque` m_max [N m]
    std::optional<double> friction;   ///< `friction` mu
};

/// `world`.
struct WorldDescription {
    std::optional<std::string> type;            ///< `type`, "vertical" or "planar"
    std::optional<Vector2> gravity;             ///< `gravity`, world frame [m/s^2]
    std::optional<SupportDescription> support;  ///< `support`
};

/// `object`.
struct ObjectDescription {
    std::optional<std::vector<Polygon>> pieces;  ///< `pieces`, body frame [m]
    std::optional<double> mass;                  ///< `mass` [kg]
    std::optional<Vector2> centerOfMass;         ///< `center_of_mass`, body frame [m]
};

/// An obstacle's `box`.
struct BoxDescription {
    std::optional<Vector2> center;  ///< `center`, world frame [m]
    std::optional<Vector2> size;    ///< `size`: full width and height [m]
    std::optional<double> angle;    ///< `angle` about the centre [rad]
};

/// One entry of `environment`: a polygon or a box.
struct ObstacleDescription {
    std::string name;                   ///< `name`; empty when the entry has none
    std::optional<Polygon> polygon;     ///< `polygon`, world frame [m]
    std::optional<BoxDescription> box;  ///< `box`
};

/// `friction`.
struct FrictionDescription {
    std::optional<double> environment;  ///< `environment`
    std::optional<double> manipulator;  ///< `manipulator`
};

/// `fingers`.
struct FingersDescription {
    std::optional<int> count;                              ///< `count`
    std::optional<double> radius;                          ///< `radius` [m]
    std::optional<double> maxNormalForce;                  ///< `max_normal_force` [N]; null is empty
    std::optional<std::vector<Segment>> forbiddenSegments; ///< `forbidden_segments`, body frame [m]
    std::optional<std::vector<Box2>> workspaces;           ///< `workspaces`, world frame [m]
    std::optional<std::vector<Vector2>> initial;           ///< `initial`, body frame [m]
};

/// `goal`.
struct GoalDescription {
    std::optional<Pose2> pose;                                     ///< `pose`
    std::optional<std::array<std::optional<double>, 3>> tolerance; ///< `tolerance`; null radii are empty
};

/// The YAML-type error of a field the parser could not read, e.g. a list where a number belongs.
struct UnreadableField {
    ProblemField field;  ///< the top-level field it is in
    std::string path;    ///< its field path, e.g. "object.pieces[0][1]"
    std::string what;    ///< e.g. "expected a number, got heavy"
};

/// A problem as given, each top-level field under its key's name.
struct ProblemDescription {
    std::optional<std::string> format;                          ///< `format`
    std::optional<std::string> name;                            ///< `name`
    std::optional<std::string> description;                     ///< `description`
    std::optional<WorldDescription> world;                      ///< `world`
    std::optional<ObjectDescription> object;                    ///< `object`
    std::optional<std::vector<ObstacleDescription>> environment; ///< `environment`
    std::optional<FrictionDescription> friction;                ///< `friction`
    std::optional<FingersDescription> fingers;                  ///< `fingers`
    std::optional<Pose2> start;                                 ///< `start`
    std::optional<GoalDescription> goal;                        ///< `goal`
    std::optional<std::array<std::pair<double, double>, 3>> bounds;  ///< `bounds`: x, y, theta
    std::optional<std::vector<std::pair<std::string, std::string>>> planner;  ///< `planner`, in file order

    /// The first field the parser could not read; the fields after it are not read. It is reported
    /// in that field's turn, so that a rule an earlier field breaks is reported first, as if the
    /// file were read and checked field by field.
    std::optional<UnreadableField> unreadable;
};

}  // namespace cmgp
