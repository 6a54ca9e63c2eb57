#pragma once
// The edges of a set of C-obstacles bucketed by the cells of a
// grid, for exact segment checks that look only at the edges near the
// segment (the any-angle planner's line of sight, the exact search's edges).

#include <cstdint>
#include <utility>
#include <vector>

#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::planner {

class EdgeIndex2d {
 public:
  // Which edges a query has already tested, so an edge that spans several
  // of the cells a segment passes is tested once. Scratch of one thread.
  struct Seen {
    std::vector<std::uint32_t> stamp;
    std::uint32_t query = 0;
  };

  EdgeIndex2d() = default;
  // Every ring edge of set, in each cell of grid it may touch (widened by
  // margin, which must cover the rounding of the cells' bounds and of the
  // interpolation at the coordinates' magnitude). O(n + cells touched).
  EdgeIndex2d(const geometry::PolygonSet& set, const geometry::BucketGrid& grid, double margin);

  // Whether the closed segment pq meets no edge (a point when p == q). From
  // a point outside every C-obstacle that means the segment is free: it
  // crosses no boundary, so it stays in p's face. Exact (ClassifySegments,
  // OnSegment); const and thread-safe without seen, in which case an edge
  // in several cells may be tested more than once. O(edges in the cells pq
  // passes).
  bool Clear(const geometry::Point2& p, const geometry::Point2& q, Seen* seen = nullptr) const;

  std::size_t edges() const { return edges_.size(); }

 private:
  geometry::BucketGrid grid_;
  double margin_ = 0.0;
  std::vector<std::pair<geometry::Point2, geometry::Point2>> edges_;
  geometry::CellBuckets buckets_;
};

}  // namespace cspace::planner
