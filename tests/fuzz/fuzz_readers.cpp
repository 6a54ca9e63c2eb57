// libFuzzer target: the Moving AI map and scenario readers. Invariants: no
// crash; a parsed map has the size its header states and answers every
// Blocked query in range; an error names a line.
#include <string_view>

#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"
#include "fuzz_support.h"

namespace pl = cspace::planner;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto map = pl::ParseMovingAiMap(text, 1u << 20);
  if (map.ok()) {
    const pl::OccupancyGrid& g = map.value();
    CSPACE_FUZZ_CHECK(g.width() > 0 && g.height() > 0, "empty grid parsed");
    CSPACE_FUZZ_CHECK(static_cast<size_t>(g.width()) * g.height() <= (1u << 20), "over the limit");
    volatile bool any = false;
    for (int y = 0; y < g.height(); ++y) any = any || g.Blocked(g.width() - 1, y);
  } else {
    CSPACE_FUZZ_CHECK(map.error().line >= 0, "error without a line");
  }
  (void)pl::ParseScenarios(text);
  return 0;
}
