#pragma once
// Conservative rasterization of 2D C-obstacles (planned on by plan.h).

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "cspace/geometry/types_2d.h"
#include "cspace/planner/edge_index_2d.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

// Cell (i, j) of the grid is the closed square [x0 + i r, x0 + (i+1) r] x
// [y0 + j r, y0 + (j+1) r]; row j of the OccupancyGrid is y index j.
struct GridFrame {
  geometry::Point2 origin;  // (x0, y0)
  double resolution = 1.0;
  int width = 0;
  int height = 0;
  geometry::Point2 Center(int i, int j) const {
    return {origin.x + (i + 0.5) * resolution, origin.y + (j + 0.5) * resolution};
  }
};

// Blocks every cell whose closed square meets a polygon (closed, holes
// excluded): the cells an edge comes near (within a margin of 1e-7 cells,
// far above the rounding of the cell bounds) and the cells whose centre is
// inside. Never misses a cell that meets a polygon; may block a few that only
// come within the margin. O(cells + sum of edge lengths in cells).
OccupancyGrid RasterizeConservative(const geometry::PolygonSet& polygons, const GridFrame& frame);

// The edges of the set bucketed by the frame's cells, with the margin
// RasterizeConservative uses (it covers the rounding of the cell bounds at
// the coordinates' magnitude): line of sight for the planners. O(n + cells
// the edges touch).
EdgeIndex2d FrameEdgeIndex(const geometry::PolygonSet& set, const GridFrame& frame);

// The cells of a footprint on an occupancy grid, as offsets (dx, dy) from the
// robot's cell (footprint coordinates in cells, the reference at that cell's
// centre): the cells whose closed square meets the footprint
// (RasterizeConservative). An offset of `width` columns or `height` rows
// already leaves a width x height map from every cell, so the footprint is
// rasterized in a window of at most (2 width + 1) x (2 height + 1) cells
// whatever its size; nullopt when that window has more than max_cells cells.
std::optional<std::vector<std::pair<int, int>>> FootprintOffsets(
    const geometry::PolygonWithHoles& footprint, int width, int height, std::size_t max_cells);

// Whether the closed segment pq meets the closed polygon (its holes' insides
// excluded). Exact; O(its vertices).
bool SegmentHitsPolygon(const geometry::Point2& p, const geometry::Point2& q,
                        const geometry::PolygonWithHoles& polygon);

// Whether the closed segment pq meets any polygon of the set (closed). Exact.
bool SegmentHitsPolygons(const geometry::Point2& p, const geometry::Point2& q,
                         const geometry::PolygonSet& set);

}  // namespace cspace::planner
