// Any-angle planning on occupancy grids: exact line of sight, lengths.
#include "cspace/planner/grid_theta_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cspace/geometry/predicates_2d.h"
#include "cspace/planner/plan.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

OccupancyGrid FromRows(const std::vector<std::string>& rows) {
  return GridFromRows(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), rows,
                      1 << 20)
      .value();
}

OccupancyGrid RandomGrid(int w, int h, double density, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution blocked(density);
  std::vector<std::string> rows(h, std::string(w, '.'));
  for (auto& row : rows) {
    for (char& c : row) c = blocked(rng) ? '@' : '.';
  }
  return FromRows(rows);
}

// Brute force: the closed segment between the centres meets the closed square
// of cell (i, j), by exact 2D predicates on doubled coordinates.
bool SegmentMeetsCell(Point2 a, Point2 b, int i, int j) {
  const Point2 c[4] = {{2.0 * i, 2.0 * j},
                       {2.0 * i + 2, 2.0 * j},
                       {2.0 * i + 2, 2.0 * j + 2},
                       {2.0 * i, 2.0 * j + 2}};
  for (int k = 0; k < 4 && !(a == b); ++k) {
    if (geometry::ClassifySegments(a, b, c[k], c[(k + 1) % 4]) != geometry::SegmentContact::kNone) {
      return true;
    }
  }
  return a.x >= c[0].x && a.x <= c[2].x && a.y >= c[0].y && a.y <= c[2].y;
}

TEST(GridLineOfSight, EqualsTheBruteForceSupercover) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const OccupancyGrid g = RandomGrid(12, 9, 0.08, trial);
    std::uniform_int_distribution<int> x(0, 11), y(0, 8);
    for (int q = 0; q < 50; ++q) {
      const GridCell a{x(rng), y(rng)}, b{x(rng), y(rng)};
      const Point2 pa{2.0 * a.x + 1, 2.0 * a.y + 1}, pb{2.0 * b.x + 1, 2.0 * b.y + 1};
      bool expected = true;
      for (int j = 0; j < g.height(); ++j) {
        for (int i = 0; i < g.width(); ++i) {
          if (g.Blocked(i, j) && SegmentMeetsCell(pa, pb, i, j)) expected = false;
        }
      }
      ASSERT_EQ(GridLineOfSight(g, a, b), expected)
          << "trial " << trial << " (" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")";
    }
  }
}

TEST(GridLineOfSight, CornersCountAsTouching) {
  const OccupancyGrid g = FromRows({"..", "@."});    // (0,1) blocked
  EXPECT_FALSE(GridLineOfSight(g, {0, 0}, {1, 1}));  // passes the blocked cell's corner
  EXPECT_TRUE(GridLineOfSight(g, {0, 0}, {1, 0}));
}

TEST(GridAnyAngle, StraightInOpenSpaceAndNeverLongerThanAStar) {
  const OccupancyGrid open = RandomGrid(50, 40, 0.0, 1);
  const GridPlan p = Plan(open, {{1, 2}, {45, 31}, Search::kAnyAngle});
  ASSERT_EQ(p.status, PlanStatus::kFound);
  EXPECT_NEAR(p.length, std::hypot(44.0, 29.0), 1e-12);
  EXPECT_EQ(p.path.size(), 2u);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const OccupancyGrid g = RandomGrid(80, 60, 0.2, seed);
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> x(0, 79), y(0, 59);
    GridCell s{x(rng), y(rng)}, t{x(rng), y(rng)};
    while (g.Blocked(s.x, s.y)) s = {x(rng), y(rng)};
    while (g.Blocked(t.x, t.y)) t = {x(rng), y(rng)};
    const GridPlan a = Plan(g, {s, t, Search::kAStar});
    const GridPlan b = Plan(g, {s, t, Search::kAnyAngle});
    ASSERT_EQ(a.status, b.status) << seed;
    if (a.status != PlanStatus::kFound) continue;
    EXPECT_LE(b.length, a.length + 1e-9);
    EXPECT_GE(b.length, std::hypot(double(s.x - t.x), double(s.y - t.y)) - 1e-9);
    for (std::size_t k = 1; k < b.path.size(); ++k) {
      EXPECT_TRUE(GridLineOfSight(g, b.path[k - 1], b.path[k]));
    }
  }
  const OccupancyGrid wall = FromRows({"..@..", "..@..", "..@.."});
  EXPECT_EQ(Plan(wall, {{0, 0}, {4, 0}, Search::kAnyAngle}).status, PlanStatus::kNoPath);
  EXPECT_EQ(Plan(wall, {{2, 0}, {4, 0}, Search::kAnyAngle}).status, PlanStatus::kStartInCollision);
}

}  // namespace
}  // namespace cspace::planner
