#pragma once
// Internal: SVG pictures of 2D scenes.

#include <string>
#include <vector>

#include "cspace/geometry/types_2d.h"

namespace cspace::server::internal {

// Obstacles filled grey, C-obstacles (when given) outlined red over them, the
// path (when given) as a blue polyline with start and goal marked. y points
// up (the picture is flipped into SVG's y-down frame). Holes cut out by the
// even-odd rule.
std::string RenderSvg(const std::vector<geometry::PolygonWithHoles>& obstacles,
                      const geometry::PolygonSet* c_obstacles,
                      const std::vector<geometry::Point2>& path);

}  // namespace cspace::server::internal
