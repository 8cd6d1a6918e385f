#pragma once

/// \file
/// \brief The per-path counts of the paper's Table I for any planner's solution path: nodes and
/// contact modes in the path.

#include <ompl/control/PathControl.h>

#include <cstddef>

namespace cmgp {

/// Table I's path columns of one solution path.
struct PathStatistics {
    std::size_t nodes{0};         ///< states of the path, the start included
    std::size_t contactModes{0};  ///< distinct contact states along the path (see pathStatistics())
};

/// \brief The counts of any planner's path, as ContactModeRRT counts its own: every relocation counts
/// as a mode, a move when its per-feature mode differs from the previous move's or follows a
/// relocation, a hold not at all.
PathStatistics pathStatistics(const ompl::control::PathControl& path);

}  // namespace cmgp
