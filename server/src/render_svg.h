#pragma once
// Internal: SVG pictures of 2D scenes.

#include <string>
#include <vector>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::server::internal {

// Obstacles filled grey, C-obstacles (when given: rings of lines and arcs as
// CurvedObstaclesAsBuilt gives them, arcs drawn as SVG arcs) outlined red over
// them, the path (when given) as a blue polyline with start and goal marked.
// y points up (the picture is flipped into SVG's y-down frame). Holes cut
// out by the even-odd rule. Curved obstacles are drawn exactly (rings of
// pieces by lines, arcs and polynomial Bezier segments), as SVG strokes are
// Minkowski sums with a disk: a disk as a circle, a capsule as its segment
// stroked with round caps, a rounded polygon filled and stroked with round
// joins, the stroke twice the radius wide. Footprints (a turning robot placed
// along its path) are drawn the same way in translucent blue, in a group
// with id "footprints".
std::string RenderSvg(const std::vector<geometry::RoundedShape2>& obstacles,
                      const std::vector<geometry::CurvedPolygon2>* c_obstacles,
                      const std::vector<geometry::Point2>& path,
                      const std::vector<geometry::RoundedShape2>& footprints = {});

// Slice k (z layer; 0 in 2D) of a C-space grid: its set cells translucent
// red (group "cspace"), over the obstacle's cells in grey (group
// "obstacle", when given; same frame), in world units with y up, the
// frame outlined. Each row's runs of set cells are one rectangle each.
// Precondition: 0 <= k < nz. O(cells of the slice).
std::string RenderGridSliceSvg(const geometry::BitGrid& cspace, int k,
                               const geometry::BitGrid* obstacle = nullptr);

}  // namespace cspace::server::internal
