// FreeSpace2d against the unindexed exact checks (every polygon, no buckets):
// random points and segments, and the degenerate ones that matter most for
// a validity checker: vertices, points on edges, segments grazing a corner or
// running along an edge, overlapping C-obstacles and holes.
#include <gtest/gtest.h>

#include <random>

#include "cspace/planner/free_space_2d.h"
#include "cspace/planner/rasterize_2d.h"
#include "random_polygons.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

geometry::PolygonSet Scene(std::mt19937_64& rng) {
  geometry::PolygonSet set;
  std::uniform_real_distribution<double> u(0.0, 20.0);
  for (int i = 0; i < 30; ++i) {
    set.push_back(testing::RandomConvexPolygon(rng, 3 + static_cast<int>(rng() % 8),
                                               0.3 + u(rng) / 20, 0.2 + u(rng) / 30,
                                               {u(rng), u(rng)}));
  }
  set.push_back(testing::SquareWithHoles(3, 4.0, 0.5));  // holes, overlapping others
  set.push_back(testing::Rectangle(8, 8, 12, 9));
  return set;
}

TEST(FreeSpace2d, AgreesWithTheUnindexedExactChecks) {
  std::mt19937_64 rng(15);
  for (int scene = 0; scene < 5; ++scene) {
    const geometry::PolygonSet set = Scene(rng);
    const FreeSpace2d free(set);
    std::vector<Point2> probes;
    std::uniform_real_distribution<double> u(-2.0, 22.0);
    for (int i = 0; i < 3000; ++i) probes.push_back({u(rng), u(rng)});
    // Vertices, edge midpoints (on the boundary when exact) and their
    // neighbours one ulp away.
    for (const auto& polygon : set) {
      for (std::size_t k = 0; k < polygon.outer.size(); ++k) {
        const Point2 a = polygon.outer[k], b = polygon.outer[(k + 1) % polygon.outer.size()];
        probes.push_back(a);
        probes.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
        probes.push_back({std::nextafter(a.x, 1e9), a.y});
      }
    }
    std::size_t blocked = 0;
    for (const Point2& p : probes) {
      const bool want = !SegmentHitsPolygons(p, p, set);
      ASSERT_EQ(free.Free(p), want) << p.x << " " << p.y;
      blocked += !want;
    }
    EXPECT_GT(blocked, probes.size() / 20);  // the probes do meet obstacles
    std::size_t hits = 0;
    for (std::size_t i = 0; i + 1 < probes.size(); i += 2) {
      const Point2 a = probes[i], b = probes[(i * 7919 + 1) % probes.size()];
      const bool want = !SegmentHitsPolygons(a, b, set);
      ASSERT_EQ(free.FreeMotion(a, b), want) << a.x << " " << a.y << " -> " << b.x << " " << b.y;
      hits += !want;
    }
    EXPECT_GT(hits, 0u);
  }
}

TEST(FreeSpace2d, ContactIsCollisionAndHolesAreFree) {
  const geometry::PolygonWithHoles ring{{{10, 10}, {16, 10}, {16, 16}, {10, 16}},
                                        {{{12, 12}, {12, 14}, {14, 14}, {14, 12}}}};
  const FreeSpace2d free({testing::Rectangle(0, 0, 1, 1), ring});
  EXPECT_FALSE(free.Free({1, 0.5}));  // on an edge
  EXPECT_FALSE(free.Free({1, 1}));    // a vertex
  EXPECT_TRUE(free.Free({std::nextafter(1.0, 2.0), 0.5}));
  EXPECT_FALSE(free.FreeMotion({2, 0}, {0, 2}));      // through the corner (1, 1)
  EXPECT_FALSE(free.FreeMotion({-1, 1}, {2, 1}));     // along the top edge
  EXPECT_TRUE(free.FreeMotion({-1, 1.5}, {2, 1.5}));  // above it
  EXPECT_TRUE(free.FreeMotion({-2, -2}, {-1, -1}));   // outside every box
  EXPECT_TRUE(free.Free({13, 13}));                   // in the hole
  EXPECT_FALSE(free.Free({12, 13}));                  // on the hole's boundary
  EXPECT_TRUE(free.FreeMotion({12.5, 12.5}, {13.5, 13.5}));
  EXPECT_FALSE(free.FreeMotion({13, 13}, {13, 11}));  // out of the hole, into the ring
  EXPECT_TRUE(FreeSpace2d({}).FreeMotion({0, 0}, {1, 1}));
}

}  // namespace
}  // namespace cspace::planner
