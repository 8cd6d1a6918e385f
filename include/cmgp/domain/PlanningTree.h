#pragma once

/// \file
/// \brief The planner's search tree reduced to what a figure needs: object poses and parent links.

#include <cstddef>
#include <utility>
#include <vector>

#include "cmgp/math/Pose2.h"

namespace cmgp {

/// \brief A planning tree as drawn by the renderers (for example converted from OMPL's PlannerData):
/// one object pose per vertex and one (parent, child) index pair per edge.
struct PlanningTree {
    std::vector<Pose2> nodes;                                ///< X_WO of every tree vertex, world frame
    std::vector<std::pair<std::size_t, std::size_t>> edges;  ///< (parent, child) indices into `nodes`
};

}  // namespace cmgp
