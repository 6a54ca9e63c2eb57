#pragma once
// Occupancy grids: the Moving AI benchmark format and robot footprints.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cspace/geometry/result.h"

namespace cspace::planner {

// A width x height grid of cells, row-major from the top row (y = 0), as in
// the Moving AI format. A cell is blocked or free.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height)
      : width_(width), height_(height), blocked_(size_t(width) * height, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  bool Inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool Blocked(int x, int y) const { return blocked_[Index(x, y)] != 0; }
  void SetBlocked(int x, int y, bool b) { blocked_[Index(x, y)] = b ? 1 : 0; }
  size_t Index(int x, int y) const { return size_t(y) * width_ + x; }
  friend bool operator==(const OccupancyGrid&, const OccupancyGrid&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> blocked_;
};

// Parses a Moving AI map ("type octile", "height H", "width W", "map", then H
// rows of W characters). Passable: . G S; blocked: @ O T W. Any other
// character, a short or long row or a missing header line is kMalformedText
// naming the 1-based line (Error::line); a grid over max_cells cells is
// kLimitExceeded (Limit::kGridCells, line 2). O(W * H).
geometry::Result<OccupancyGrid> ParseMovingAiMap(std::string_view text, size_t max_cells);

// The same grid from rows of characters (as in {"rows": ["..@", ...]}).
// Errors as ParseMovingAiMap's, naming the 0-based row in Error::line.
geometry::Result<OccupancyGrid> GridFromRows(int width, int height,
                                             const std::vector<std::string>& rows,
                                             size_t max_cells);

// The configuration-space grid of a disk robot of `radius` cells: a cell is
// blocked when some blocked cell's centre lies within radius of its centre
// (the grid form of Wang, "Computing Minkowski Sum of Periodic Surface
// Models", §5, Fig. 7: the obstacle cells dilated by the reflected footprint).
// Cells outside the grid count as blocked (the robot stays on the map).
// Exact squared Euclidean distance transform (Felzenszwalb & Huttenlocher),
// two separable passes in integers: O(W * H), independent of the radius.
OccupancyGrid DilateByDisk(const OccupancyGrid& grid, double radius);

// Dilation by an arbitrary footprint given as cell offsets (dx, dy) relative
// to the robot's cell: cell c is blocked when c + o is blocked for some
// offset o, or c + o is off the grid. Word-parallel: each offset ORs one
// shifted bit row per row,
// O(W * H * |offsets| / 64).
OccupancyGrid DilateByOffsets(const OccupancyGrid& grid,
                              const std::vector<std::pair<int, int>>& offsets);

}  // namespace cspace::planner
