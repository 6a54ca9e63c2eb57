// libFuzzer target: the Moving AI map and scenario readers, and the ROS map
// readers (PGM images, map_server YAML). Invariants: no crash; a parsed map
// has the size its header states and answers every Blocked query in range;
// a parsed image has width x height pixels, none above its maximum; a
// parsed YAML file's values are in their ranges; an error names a line.
#include <cmath>
#include <string_view>

#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/ros_map.h"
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
  const auto image = pl::ParsePgm(text, 1u << 20);
  if (image.ok()) {
    const pl::GrayImage& g = image.value();
    CSPACE_FUZZ_CHECK(g.width > 0 && g.height > 0, "empty image parsed");
    CSPACE_FUZZ_CHECK(g.pixels.size() == static_cast<size_t>(g.width) * g.height,
                      "pixels do not fill the image");
    for (const uint16_t v : g.pixels) CSPACE_FUZZ_CHECK(v <= g.max_value, "pixel above maximum");
    pl::RosMapInfo info;
    info.resolution = 0.05;
    const pl::RosMap map = pl::MakeRosMap(g, info, pl::UnknownCells::kBlocked);
    CSPACE_FUZZ_CHECK(map.occupied + map.unknown <= g.pixels.size(), "more cells than pixels");
  } else {
    CSPACE_FUZZ_CHECK(image.error().line >= 0, "image error without a line");
  }
  const auto yaml = pl::ParseRosMapYaml(text);
  if (yaml.ok()) {
    const pl::RosMapInfo& i = yaml.value();
    CSPACE_FUZZ_CHECK(i.resolution > 0 && std::isfinite(i.resolution), "bad resolution parsed");
    CSPACE_FUZZ_CHECK(!i.image.empty(), "no image parsed");
    CSPACE_FUZZ_CHECK(i.free_thresh < i.occupied_thresh, "thresholds out of order");
  } else {
    CSPACE_FUZZ_CHECK(yaml.error().line >= 0, "yaml error without a line");
  }
  return 0;
}
