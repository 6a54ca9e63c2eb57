#include "cspace/planner/free_space_2d.h"

#include <algorithm>
#include <cmath>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/planner/rasterize_2d.h"

namespace cspace::planner {
namespace {

bool Overlap(const geometry::Box2& a, const geometry::Box2& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

}  // namespace

FreeSpace2d::FreeSpace2d(geometry::PolygonSet c_obstacles) : set_(std::move(c_obstacles)) {
  boxes_.reserve(set_.size());
  for (const auto& polygon : set_) boxes_.push_back(geometry::BoundingBox(polygon.outer));
  if (!boxes_.empty()) extent_ = boxes_[0];
  for (const geometry::Box2& b : boxes_) extent_ = geometry::Union(extent_, b);
  const int side = std::clamp(static_cast<int>(std::ceil(std::sqrt(4.0 * set_.size()))), 1, 512);
  grid_ = geometry::BucketGrid::Over(extent_, side, side);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;
  for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
    grid_.ForCellsOfBox(boxes_[i], [&](int c, int r) {
      entries.push_back({static_cast<std::uint32_t>(grid_.Cell(c, r)), i});
    });
  }
  buckets_ = geometry::CellBuckets(grid_.Cells(), entries);
}

bool FreeSpace2d::Free(const geometry::Point2& p) const {
  if (set_.empty() || !geometry::Contains(extent_, p)) return true;
  for (const std::uint32_t i : buckets_.Items(grid_.Cell(grid_.ColIn(p.x), grid_.RowIn(p.y)))) {
    if (!geometry::Contains(boxes_[i], p)) continue;
    const geometry::PolygonWithHoles& polygon = set_[i];
    const geometry::PointLocation outer = geometry::LocatePoint(p, polygon.outer);
    if (outer == geometry::PointLocation::kOutside) continue;
    if (outer == geometry::PointLocation::kBoundary) return false;
    bool in_hole = false;
    for (const geometry::Ring& hole : polygon.holes) {
      const geometry::PointLocation h = geometry::LocatePoint(p, hole);
      if (h == geometry::PointLocation::kBoundary) return false;
      if (h == geometry::PointLocation::kInside) in_hole = true;
    }
    if (!in_hole) return false;
  }
  return true;
}

bool FreeSpace2d::FreeMotion(const geometry::Point2& a, const geometry::Point2& b) const {
  if (a == b) return Free(a);
  const geometry::Box2 box{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x),
                           std::max(a.y, b.y)};
  if (set_.empty() || !Overlap(extent_, box)) return true;
  // The cells the segment may meet, widened far beyond the rounding of the
  // interpolation; every decision on their polygons is exact.
  std::vector<std::uint32_t> candidates;
  grid_.ForCellsNear(a, b, 1e-6 * grid_.cw, 1e-6 * grid_.ch, [&](int c, int r) {
    for (const std::uint32_t i : buckets_.Items(grid_.Cell(c, r))) candidates.push_back(i);
    return true;
  });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (const std::uint32_t i : candidates) {
    if (Overlap(boxes_[i], box) && SegmentHitsPolygon(a, b, set_[i])) return false;
  }
  return true;
}

}  // namespace cspace::planner
