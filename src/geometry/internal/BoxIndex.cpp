#include "BoxIndex.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <utility>

// Boost 1.74's Boost.Geometry includes a header it deprecated itself (see Polygon.cpp).
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry/algorithms/covered_by.hpp>
#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace cmgp::internal {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using BoostPoint = bg::model::d2::point_xy<double>;
using BoostBox = bg::model::box<BoostPoint>;
using Entry = std::pair<BoostBox, std::size_t>;

// Entries per R*-tree node (the value Boost.Geometry's documentation uses).
constexpr std::size_t kNodeCapacity = 16;

BoostBox inflatedBox(const Polygon& polygon, double margin) {
    Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
    Vector2 hi = -lo;
    for (const Vector2& v : polygon) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return BoostBox(BoostPoint(lo.x() - margin, lo.y() - margin), BoostPoint(hi.x() + margin, hi.y() + margin));
}

template <typename Predicate>
std::vector<std::size_t> sortedIndices(const bgi::rtree<Entry, bgi::rstar<kNodeCapacity>>& tree,
                                       const Predicate& predicate) {
    std::vector<Entry> hits;
    tree.query(predicate, std::back_inserter(hits));
    std::vector<std::size_t> indices;
    indices.reserve(hits.size());
    for (const Entry& hit : hits) indices.push_back(hit.second);
    std::sort(indices.begin(), indices.end());
    return indices;
}

}  // namespace

struct BoxIndex::Impl {
    std::vector<BoostBox> boxes;
    bgi::rtree<Entry, bgi::rstar<kNodeCapacity>> tree;
};

BoxIndex::BoxIndex(const std::vector<Polygon>& polygons, double margin) : impl_(std::make_unique<Impl>()) {
    std::vector<Entry> entries;
    entries.reserve(polygons.size());
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        impl_->boxes.push_back(inflatedBox(polygons[i], margin));
        entries.emplace_back(impl_->boxes.back(), i);
    }
    // Bulk loading (packing) builds a balanced tree in O(n log n).
    impl_->tree = bgi::rtree<Entry, bgi::rstar<kNodeCapacity>>(entries.begin(), entries.end());
}

BoxIndex::~BoxIndex() = default;

std::vector<std::size_t> BoxIndex::containing(const Vector2& p) const {
    return sortedIndices(impl_->tree, bgi::covers(BoostPoint(p.x(), p.y())));
}

std::vector<std::size_t> BoxIndex::overlapping(std::size_t i) const {
    return sortedIndices(impl_->tree, bgi::intersects(impl_->boxes[i]));
}

std::vector<std::size_t> BoxIndex::meeting(const Vector2& lo, const Vector2& hi) const {
    return sortedIndices(impl_->tree, bgi::intersects(BoostBox(BoostPoint(lo.x(), lo.y()), BoostPoint(hi.x(), hi.y()))));
}

}  // namespace cmgp::internal
