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

/// \brief Counts the nodes and the contact modes of a path over a ContactModeControlSpace, by the
/// rule ContactModeRRT applies to its own solutions: every relocation counts (it changes the finger
/// contacts), a move counts when its environment mode (per contact feature) differs from the
/// previous move's or follows a relocation, and hold controls count nothing. Works for any planner's
/// path on a ManipulationSetup whose controls are ContactModeControlSpace::ControlType, so stock
/// OMPL planners get the same columns.
PathStatistics pathStatistics(const ompl::control::PathControl& path);

}  // namespace cmgp
