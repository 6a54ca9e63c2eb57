#include "cspace/planner/edge_index_2d.h"

#include "cspace/geometry/predicates_2d.h"

namespace cspace::planner {

EdgeIndex2d::EdgeIndex2d(const geometry::PolygonSet& set, const geometry::BucketGrid& grid,
                         double margin)
    : grid_(grid), margin_(margin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;  // (cell, edge)
  auto add_ring = [&](const geometry::Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const auto e = static_cast<std::uint32_t>(edges_.size());
      edges_.push_back({ring[k], ring[(k + 1) % ring.size()]});
      grid_.ForCellsNear(edges_.back().first, edges_.back().second, margin_, margin_,
                         [&](int c, int r) {
                           entries.push_back({static_cast<std::uint32_t>(grid_.Cell(c, r)), e});
                           return true;
                         });
    }
  };
  for (const auto& polygon : set) {
    add_ring(polygon.outer);
    for (const auto& hole : polygon.holes) add_ring(hole);
  }
  buckets_ = geometry::CellBuckets(grid_.Cells(), entries);
}

bool EdgeIndex2d::Clear(const geometry::Point2& p, const geometry::Point2& q, Seen* seen) const {
  if (edges_.empty()) return true;
  if (seen != nullptr) {
    seen->stamp.resize(edges_.size(), 0);
    ++seen->query;
  }
  return grid_.ForCellsNear(p, q, margin_, margin_, [&](int c, int r) {
    for (const std::uint32_t e : buckets_.Items(grid_.Cell(c, r))) {
      if (seen != nullptr) {
        if (seen->stamp[e] == seen->query) continue;
        seen->stamp[e] = seen->query;
      }
      const auto& [a, b] = edges_[e];
      const bool meets =
          p == q ? geometry::OnSegment(p, a, b)
                 : geometry::ClassifySegments(p, q, a, b) != geometry::SegmentContact::kNone;
      if (meets) return false;
    }
    return true;
  });
}

}  // namespace cspace::planner
