// The scene C-space cache: entries hold the domain objects, their query
// structures are built once on first use (also under concurrent first use),
// and the byte budget evicts the least recently used entries.
#include "cspace/server/cspace_cache.h"

#include <gtest/gtest.h>

#include <thread>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/planner/point_query_2d.h"

namespace cspace::server {
namespace {

geometry::PolygonWithHoles Box(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

std::shared_ptr<const CachedCspace> Entry(double x) {
  return std::make_shared<CachedCspace>(
      geometry::BuildCspace2({Box(x, 0, x + 1, 1)}, Box(-0.5, -0.5, 0.5, 0.5), {0, 0}).value());
}

TEST(CspaceCache, ClearanceIndexIsBuiltOnceOnFirstUse) {
  const auto entry = Entry(0);
  const planner::ClearanceIndex2d* seen[2] = {nullptr, nullptr};
  std::thread a([&] { seen[0] = &entry->Clearance2(); });
  std::thread b([&] { seen[1] = &entry->Clearance2(); });
  a.join();
  b.join();
  EXPECT_EQ(seen[0], seen[1]);
  std::vector<char> inside;
  std::vector<double> distance;
  const std::vector<geometry::Point2> points = {{0.5, 0.5}, {5, 0.5}};
  entry->Clearance2().Query(points, inside, distance, 1);
  EXPECT_TRUE(inside[0]);
  EXPECT_FALSE(inside[1]);
  EXPECT_DOUBLE_EQ(distance[1], 5 - 1.5);
}

TEST(CspaceCache, BudgetEvictsTheLeastRecentlyUsed) {
  const auto first = Entry(0);
  // Room for three: an entry counts its value and its key (5 bytes) twice.
  CspaceCache cache(3 * (first->bytes() + 2 * 5));
  cache.Put("s\n1\na", first);
  cache.Put("s\n1\nb", Entry(10));
  cache.Put("s\n1\nc", Entry(20));
  ASSERT_NE(cache.Get("s\n1\na"), nullptr);  // a is now the most recent
  cache.Put("s\n1\nd", Entry(30));           // evicts b
  EXPECT_EQ(cache.Get("s\n1\nb"), nullptr);
  EXPECT_NE(cache.Get("s\n1\na"), nullptr);
  EXPECT_EQ(cache.Stats().evictions, 1u);
  cache.EraseScene("s");
  EXPECT_EQ(cache.Stats().entries, 0u);
  EXPECT_EQ(cache.Stats().bytes, 0u);
}

}  // namespace
}  // namespace cspace::server
