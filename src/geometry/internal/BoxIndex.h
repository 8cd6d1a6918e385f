#pragma once

// A broad phase for polygons: their axis-aligned bounding boxes, inflated by a margin, in a
// Boost.Geometry R-tree. Queries return polygon indices in ascending order, so a caller that scans
// the candidates visits them in the same order as a scan over every polygon would.

#include <cstddef>
#include <memory>
#include <vector>

#include "cmgp/geometry/Polygon.h"

namespace cmgp::internal {

class BoxIndex {
public:
    /// Indexes `polygons` (any orientation, at least one vertex each) with boxes grown by `margin` [m].
    BoxIndex(const std::vector<Polygon>& polygons, double margin);
    ~BoxIndex();
    BoxIndex(const BoxIndex&) = delete;
    BoxIndex& operator=(const BoxIndex&) = delete;

    /// The polygons whose inflated box contains `p` (boundary included), ascending.
    std::vector<std::size_t> containing(const Vector2& p) const;

    /// The polygons whose inflated box meets the inflated box of polygon `i` (`i` among them), ascending.
    std::vector<std::size_t> overlapping(std::size_t i) const;

    /// The polygons whose inflated box meets the box [lo, hi] (boundary included), ascending.
    std::vector<std::size_t> meeting(const Vector2& lo, const Vector2& hi) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cmgp::internal
