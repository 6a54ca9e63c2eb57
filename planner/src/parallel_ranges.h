#pragma once
// Internal: the planner's name for geometry's ParallelRanges.

#include "cspace/geometry/parallel_ranges.h"

namespace cspace::planner::detail {
using geometry::ParallelRanges;
}  // namespace cspace::planner::detail
