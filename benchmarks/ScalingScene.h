#pragma once

// The generated scenes of ScalingBenchmark and ContactScalingBenchmark: a vertical world with a
// floor, a row of nine small boxes inside the reachable region, and, for larger scenes, a grid of
// boxes above it that the object can never reach (beyond the bounds' top plus the object's size).
// The object's neighbourhood is the same in every scene; only the number of obstacles outside it
// changes.

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

namespace cmgp::benchmarks {

constexpr std::uint_fast32_t kSeed = 20210530;
constexpr double kObjectRadius = 0.5;     // circumradius of the object [m]
constexpr double kObstacleSize = 0.1;     // side of a box [m]
constexpr int kNearBoxes = 9;             // boxes within reach, at x = -4, -3, ..., 4 [m]
constexpr double kNearRowHeight = 2.5;    // y of their centres [m], above the object's reach at the start
constexpr double kGridSpacing = 0.5;      // between far boxes [m]
constexpr double kGridBottom = 7.0;       // lowest far row [m]: beyond the bounds' top + object + band
constexpr int kGridColumns = 40;          // far boxes per row
constexpr double kFingerRadius = 0.1;     // fingers.radius [m]
constexpr double kBoundsHalfWidth = 5.0;  // x bounds [-5, 5] [m]
constexpr double kBoundsTop = 5.0;        // y bounds [0, 5] [m]

/// The scene with `obstacles` >= 1 + kNearBoxes convex obstacles (a floor, the near row and
/// obstacles - 1 - kNearBoxes far boxes) and a regular `vertices`-gon with a flat bottom edge resting
/// on the floor, two fingers, as problem YAML.
inline std::string sceneYaml(int obstacles, int vertices) {
    std::ostringstream yaml;
    yaml.precision(17);
    yaml << "format: cmgp-problem/1\nname: scaling_" << obstacles << "_" << vertices << "\n"
         << "world: {type: vertical, gravity: [0.0, -9.81]}\nobject:\n  pieces:\n    - [";
    for (int k = 0; k < vertices; ++k) {
        const double angle = -kPi / 2.0 + kPi / vertices + 2.0 * kPi * k / vertices;
        yaml << (k == 0 ? "" : ", ") << "[" << kObjectRadius * std::cos(angle) << ", "
             << kObjectRadius * std::sin(angle) << "]";
    }
    yaml << "]\n  mass: 1.0\nenvironment:\n"
         << "  - {name: floor, box: {center: [0.0, -0.5], size: [40.0, 1.0], angle: 0.0}}\n";
    const auto box = [&yaml](const std::string& name, double x, double y) {
        yaml << "  - {name: " << name << ", box: {center: [" << x << ", " << y << "], size: [" << kObstacleSize << ", "
             << kObstacleSize << "], angle: 0.0}}\n";
    };
    for (int i = 0; i < kNearBoxes; ++i) box("near" + std::to_string(i), i - kNearBoxes / 2, kNearRowHeight);
    for (int i = 0; i + 1 + kNearBoxes < obstacles; ++i) {
        box("far" + std::to_string(i), (i % kGridColumns - kGridColumns / 2) * kGridSpacing,
            kGridBottom + (i / kGridColumns) * kGridSpacing);
    }
    const double apothem = kObjectRadius * std::cos(kPi / vertices);
    yaml << "friction: {environment: 0.3, manipulator: 0.8}\n"
         << "fingers: {count: 2, radius: " << kFingerRadius << "}\n"
         << "start: [0.0, " << apothem << ", 0.0]\n"
         << "goal: {pose: [0.0, -2.0, 0.0], tolerance: [0.001, 0.001, null]}\n"
         << "bounds: [[" << -kBoundsHalfWidth << ", " << kBoundsHalfWidth << "], [0.0, " << kBoundsTop
         << "], [-3.14159, 3.14159]]\n";
    return yaml.str();
}

}  // namespace cmgp::benchmarks
