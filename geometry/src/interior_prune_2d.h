#pragma once
// Internal: drops convolution segments certified to lie in the interior of
// the Minkowski sum, before the arrangement is built.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "convolution_2d.h"
#include "cspace/geometry/deadline.h"

namespace cspace::geometry::internal {

// Lee, Kim & Elber §6 trim the convolution with a simpler inner Minkowski
// sum; here the inner set is the union of the translates a + q (q a vertex of
// b) and p + b (p a vertex of a), all subsets of a (+) b. They are
// rasterized on a grid over the segments' bounding box: a cell counts as
// inside when no edge of some translate comes within a margin of it (far
// above the rounding of the translated coordinates) and its centre lies
// inside that translate, so the whole closed cell is inside the sum. A
// segment every cell of which is inside lies in the sum's interior and cannot
// carry its boundary; it is removed. Rings have their polygon's interior on
// the left. At most `budget` cell visits are spent on translates; past the
// deadline (checked before each translate) nothing is removed. The grid's
// rows are split into `bands` bands certified on as many threads; a band
// skips the translates that cannot help it, so the segments removed may
// depend on the count, never the sum. The segments' order is kept.
// Returns the number of segments removed.
std::size_t PruneInteriorSegments(const std::vector<const Ring*>& rings_a,
                                  const std::vector<const Ring*>& rings_b, std::size_t budget,
                                  const Deadline& deadline, std::vector<OrientedSegment>& segments,
                                  int bands = 1);

// The bands for `threads` threads: one per 1 024 segments, at most `threads`
// (two bands hand one to a waiting helper thread, RunPair: 2.30 -> 2.00 ms
// for the 2 840 segments of star 200 + star 50).
inline int PruneBands(std::size_t segments, int threads) {
  return static_cast<int>(std::clamp<std::size_t>(segments / 1024, 1, std::max(1, threads)));
}

}  // namespace cspace::geometry::internal
