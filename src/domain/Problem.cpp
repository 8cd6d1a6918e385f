#include "cmgp/domain/Problem.h"

#include <limits>

namespace cmgp {

double GoalRegion::normalizedDistance(const Pose2& X_WO) const {
    const Vector3 d(X_WO.x() - pose.x(), X_WO.y() - pose.y(), wrapAngle(X_WO.theta - pose.theta));
    double sum = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
        const std::optional<double>& radius = tolerance[static_cast<std::size_t>(axis)];
        if (!radius) continue;
        const double ratio = d[axis] / *radius;
        sum += ratio * ratio;
    }
    return sum;
}

double Problem::weight() const {
    return worldType == WorldType::kVertical ? mass * gravity.norm() : mass * kStandardGravity;
}

double Problem::characteristicLength() const {
    if (objectPieces.empty()) return 0.0;
    Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
    Vector2 hi = -lo;
    for (const Polygon& piece : objectPieces) {
        for (const Vector2& v : piece) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    return 0.5 * (hi - lo).norm();
}

}  // namespace cmgp
