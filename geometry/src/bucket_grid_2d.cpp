#include "cspace/geometry/bucket_grid_2d.h"

#include <cmath>

namespace cspace::geometry {

BucketGrid BucketGrid::Over(const Box2& box, int nx, int ny) {
  BucketGrid g{box.x0, box.y0, (box.x1 - box.x0) / nx, (box.y1 - box.y0) / ny, nx, ny};
  if (!(g.cw > 0) || !std::isfinite(g.cw)) {
    g.cw = 1;
    g.nx = 1;
  }
  if (!(g.ch > 0) || !std::isfinite(g.ch)) {
    g.ch = 1;
    g.ny = 1;
  }
  return g;
}

CellBuckets::CellBuckets(std::size_t cells,
                         const std::vector<std::pair<std::uint32_t, std::uint32_t>>& entries)
    : first_(cells + 1, 0), ids_(entries.size()) {
  for (const auto& [cell, item] : entries) ++first_[cell + 1];
  for (std::size_t c = 0; c < cells; ++c) first_[c + 1] += first_[c];
  std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
  for (const auto& [cell, item] : entries) ids_[fill[cell]++] = item;
}

}  // namespace cspace::geometry
