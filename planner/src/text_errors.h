#pragma once
// Internal: the errors of the planner's text and image readers
// (occupancy_grid.cpp, ros_map.cpp).

#include <cstddef>
#include <string>

#include "cspace/geometry/result.h"

namespace cspace::planner::detail {

// kMalformedText naming `line` (as each reader documents it).
inline geometry::Error MalformedText(int line, std::string message) {
  return {geometry::Status::kMalformedText, std::move(message), {}, geometry::Limit::kNone, line};
}

// kLimitExceeded (Limit::kGridCells): `what` ("the grid has N cells") over
// max_cells.
inline geometry::Error TooManyCells(int line, const std::string& what, std::size_t max_cells) {
  return {geometry::Status::kLimitExceeded,
          what + "; the limit is " + std::to_string(max_cells),
          {},
          geometry::Limit::kGridCells,
          line};
}

}  // namespace cspace::planner::detail
