// Uses only the installed headers and libraries: builds a C-space and plans
// through it. Exits 0 when the answers are the analytic ones.
#include <cmath>
#include <cstdio>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"

int main() {
  namespace gm = cspace::geometry;
  namespace pl = cspace::planner;
  const gm::PolygonWithHoles wall{{{4, -3}, {5, -3}, {5, 3}, {4, 3}}, {}};
  const gm::PolygonWithHoles robot{{{-0.25, -0.25}, {0.25, -0.25}, {0.25, 0.25}, {-0.25, 0.25}},
                                   {}};
  const auto cspace = gm::BuildCspace2({wall}, robot, {0, 0});
  if (!cspace.ok()) {
    std::fprintf(stderr, "BuildCspace2: %s\n", cspace.error().message.c_str());
    return 1;
  }
  const double area = gm::Area(cspace.value().obstacles);  // 1.5 x 6.5
  const pl::GridFrame frame{{-1, -5}, 0.25, 44, 40};
  const pl::OccupancyGrid grid = pl::RasterizeConservative(cspace.value().obstacles, frame);
  const pl::PathPlan plan = pl::Plan(pl::PolygonGrid2{cspace.value().obstacles, grid, frame},
                                     {{0, 0}, {9, 0}, pl::Search::kAStar});
  std::printf("area %.6f, plan %s, length %.6f\n", area, pl::PlanStatusName(plan.status),
              plan.length);
  const bool ok = area == 9.75 && plan.status == pl::PlanStatus::kFound && plan.length > 9.0;
  return ok ? 0 : 1;
}
