#pragma once

// Spelling numbers, strings, points, poses and polygons as `cmgp-problem/1` YAML (for the problem
// writer).

#include <string>

#include "cmgp/geometry/Polygon.h"
#include "cmgp/math/Pose2.h"

namespace cmgp::internal {

/// The shortest decimal that reads back as exactly `value`; YAML's .nan / .inf / -.inf otherwise.
std::string yamlNumber(double value);
/// A YAML double-quoted scalar, control characters escaped, the text whole.
std::string yamlQuoted(const std::string& text);
/// [x, y]
std::string yamlPoint(const Vector2& p);
/// [x, y, theta]
std::string yamlPose(const Pose2& X);
/// [[x, y], ...]
std::string yamlPolygon(const Polygon& vertices);

}  // namespace cmgp::internal
