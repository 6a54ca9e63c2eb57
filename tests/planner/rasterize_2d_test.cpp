#include "cspace/planner/rasterize_2d.h"

#include <random>

#include <gtest/gtest.h>

#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "cspace/planner/plan.h"
#include "random_polygons.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

// Does the closed square [x0,x1] x [y0,y1] meet the closed polygon? Exact.
bool SquareMeets(double x0, double y0, double x1, double y1, const geometry::PolygonWithHoles& p) {
  const geometry::Ring sq = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (size_t i = 0; i < 4; ++i) {
    if (SegmentHitsPolygons(sq[i], sq[(i + 1) % 4], {p})) return true;
  }
  // The polygon may lie wholly inside the square.
  return geometry::LocatePoint(p.outer[0], sq) != geometry::PointLocation::kOutside;
}

TEST(Rasterize, NeverMissesACellThatMeetsAPolygon) {
  const uint64_t seed = 3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  size_t over = 0, blocked_total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    auto v = geometry::ValidatePolygon(
        trial % 2 ? testing::RandomStar(rng, 5 + trial % 17, 3.0, 0.6, {u(rng), u(rng)})
                  : testing::SquareWithHoles(2, 4.0, 1.0 + 0.5 * u(rng)));
    ASSERT_TRUE(v.ok());
    const GridFrame frame{{-4.0 + 0.1 * u(rng), -4.0 + 0.1 * u(rng)}, 0.13 + 0.05 * u(rng), 70, 70};
    const OccupancyGrid grid = RasterizeConservative({v.value()}, frame);
    for (int j = 0; j < frame.height; ++j) {
      for (int i = 0; i < frame.width; ++i) {
        const double x0 = frame.origin.x + i * frame.resolution,
                     y0 = frame.origin.y + j * frame.resolution;
        const bool meets =
            SquareMeets(x0, y0, x0 + frame.resolution, y0 + frame.resolution, v.value());
        if (meets) {
          ASSERT_TRUE(grid.Blocked(i, j))
              << "seed " << seed << " trial " << trial << " cell " << i << "," << j;
        }
        over += grid.Blocked(i, j) && !meets;
        blocked_total += grid.Blocked(i, j);
      }
    }
  }
  // Over-approximation only by the margin: a handful of cells.
  EXPECT_LT(over, blocked_total / 100 + 1);
}

TEST(PlanOnCspaceGrid, PathAroundABoxIsFreeAndNearShortest) {
  const geometry::PolygonSet c_obstacles = {testing::Rectangle(-1, -1, 1, 1)};
  const GridFrame frame{{-5, -5}, 0.05, 200, 200};
  const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
  const PathPlan plan =
      Plan(PolygonGrid2{c_obstacles, grid, frame}, {{-3, 0}, {3, 0}, Search::kAStar});
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  for (size_t k = 1; k < plan.path.size(); ++k) {
    ASSERT_FALSE(SegmentHitsPolygons(plan.path[k - 1], plan.path[k], c_obstacles));
  }
  // Shortest: over a corner, 2 * (2 + sqrt(5))... via (-1,1) and (1,1): 2*sqrt(5) + 2.
  const double shortest = 2 * std::sqrt(5.0) + 2;
  EXPECT_GE(plan.length, shortest);
  EXPECT_LE(plan.length, shortest * 1.0825 + 2 * std::sqrt(2.0) * frame.resolution);
}

TEST(PlanOnCspaceGrid, StartAndGoalInCollisionAndOutOfBounds) {
  const geometry::PolygonSet c_obstacles = {testing::Rectangle(-1, -1, 1, 1)};
  const GridFrame frame{{-5, -5}, 0.1, 100, 100};
  const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
  EXPECT_EQ(Plan(PolygonGrid2{c_obstacles, grid, frame}, {{0, 0}, {3, 0}, Search::kAStar}).status,
            PlanStatus::kStartInCollision);
  EXPECT_EQ(Plan(PolygonGrid2{c_obstacles, grid, frame}, {{3, 0}, {1, 0}, Search::kAStar}).status,
            PlanStatus::kGoalInCollision);
  EXPECT_EQ(Plan(PolygonGrid2{c_obstacles, grid, frame}, {{3, 0}, {9, 0}, Search::kAStar}).status,
            PlanStatus::kOutOfBounds);
}

// Issue 17: an endpoint outside every C-obstacle by less than a cell has its
// cell blocked by the conservative raster; it must still be judged free and
// joined to the grid, never answered start/goal_in_collision.
TEST(PlanOnCspaceGrid, ExactlyFreeEndpointsInBlockedCellsAreJoined) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int joined = 0, found = 0;
  for (int scene = 0; scene < 40; ++scene) {
    geometry::PolygonSet c_obstacles;
    for (int i = 0; i < 12; ++i) {
      c_obstacles.push_back(testing::RandomConvexPolygon(rng, 3 + static_cast<int>(rng() % 5),
                                                         0.3 + u(rng), 0.2 + u(rng),
                                                         {1 + 18 * u(rng), 1 + 18 * u(rng)}));
    }
    const GridFrame frame{{0, 0}, 0.25, 80, 80};
    const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
    // Just outside a vertex of an obstacle, along the ray from its centroid.
    const geometry::Ring& ring = c_obstacles[rng() % c_obstacles.size()].outer;
    Point2 centre{0, 0};
    for (const Point2& v : ring)
      centre = {centre.x + v.x / ring.size(), centre.y + v.y / ring.size()};
    const Point2 v = ring[rng() % ring.size()];
    const double len = std::hypot(v.x - centre.x, v.y - centre.y), d = 1e-6 + 0.2 * u(rng);
    const Point2 near{v.x + (v.x - centre.x) / len * d, v.y + (v.y - centre.y) / len * d};
    Point2 far{0.1, 0.1};
    if (SegmentHitsPolygons(near, near, c_obstacles) || SegmentHitsPolygons(far, far, c_obstacles))
      continue;
    const GridCell cell{static_cast<int>(near.x / 0.25), static_cast<int>(near.y / 0.25)};
    joined += grid.Blocked(cell.x, cell.y);
    for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
      for (const auto& [start, goal] : {std::pair{near, far}, std::pair{far, near}}) {
        const PathPlan plan = Plan(PolygonGrid2{c_obstacles, grid, frame}, {start, goal, search});
        ASSERT_NE(plan.status, PlanStatus::kStartInCollision) << scene;
        ASSERT_NE(plan.status, PlanStatus::kGoalInCollision) << scene;
        if (plan.status != PlanStatus::kFound) continue;
        ++found;
        ASSERT_EQ(plan.path.front(), start);
        ASSERT_EQ(plan.path.back(), goal);
        for (std::size_t k = 1; k < plan.path.size(); ++k) {
          ASSERT_FALSE(SegmentHitsPolygons(plan.path[k - 1], plan.path[k], c_obstacles)) << scene;
        }
      }
    }
  }
  EXPECT_GT(joined, 10) << "too few endpoints had their cell blocked to test the joining";
  EXPECT_GT(found, 4 * joined / 2);
}

TEST(PlanOnCspaceGrid, EndpointsThatSeeEachOtherInBlockedCellsGetTheSegment) {
  const geometry::PolygonSet c_obstacles = {testing::Rectangle(0, 0, 1, 1)};
  const GridFrame frame{{-2, -2}, 1.0, 5, 5};
  const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
  const PathPlan plan =
      Plan(PolygonGrid2{c_obstacles, grid, frame}, {{1.1, 0.2}, {1.1, 0.8}, Search::kAStar});
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  EXPECT_EQ(plan.path, (std::vector<Point2>{{1.1, 0.2}, {1.1, 0.8}}));
  EXPECT_NEAR(plan.length, 0.6, 1e-12);
}

}  // namespace
}  // namespace cspace::planner

namespace cspace::planner {
namespace {

struct Box {
  double x0, y0, x1, y1;
};

// Whether segment ab meets the open box (Liang-Barsky clipping with strict
// bounds; the test's obstacles are axis-aligned boxes).
bool CrossesInterior(const Point2& a, const Point2& b, const Box& box) {
  double t0 = 0, t1 = 1;
  const double d[2] = {b.x - a.x, b.y - a.y}, p[2] = {a.x, a.y};
  const double lo[2] = {box.x0, box.y0}, hi[2] = {box.x1, box.y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (!(lo[k] < p[k] && p[k] < hi[k])) return false;
      continue;
    }
    double ta = (lo[k] - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// Shortest path among boxes that may touch their boundary: Dijkstra over the
// visibility graph of start, goal and box corners.
double VisibilityGraphShortest(const std::vector<Box>& boxes, Point2 s, Point2 t) {
  std::vector<Point2> nodes = {s, t};
  for (const Box& b : boxes) {
    nodes.insert(nodes.end(), {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}});
  }
  auto visible = [&](const Point2& a, const Point2& b) {
    for (const Box& box : boxes) {
      if (CrossesInterior(a, b, box)) return false;
    }
    return true;
  };
  std::vector<double> d(nodes.size(), 1e300);
  std::vector<char> done(nodes.size(), 0);
  d[0] = 0;
  for (size_t it = 0; it < nodes.size(); ++it) {
    size_t u = nodes.size();
    for (size_t v = 0; v < nodes.size(); ++v) {
      if (!done[v] && (u == nodes.size() || d[v] < d[u])) u = v;
    }
    done[u] = 1;
    for (size_t v = 0; v < nodes.size(); ++v) {
      if (!done[v] && visible(nodes[u], nodes[v])) {
        d[v] = std::min(d[v], d[u] + std::hypot(nodes[u].x - nodes[v].x, nodes[u].y - nodes[v].y));
      }
    }
  }
  return d[1];
}

TEST(PlanAnyAngle, WithinOnePercentOfTheVisibilityGraphAndFree) {
  const std::vector<Box> boxes = {
      {-1.25, -1.25, 1.25, 1.25}, {2.0, -3.0, 3.0, 0.5}, {-3.5, 0.5, -2.5, 4.0}};
  geometry::PolygonSet c_obstacles;
  for (const Box& b : boxes) c_obstacles.push_back(testing::Rectangle(b.x0, b.y0, b.x1, b.y1));
  const GridFrame frame{{-6, -6}, 0.05, 240, 240};
  const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
  struct Query {
    Point2 s, t;
  };
  for (const Query& q : {Query{{-4.5, 0}, {4.5, 0}}, Query{{-4, -4}, {4, 4}},
                         Query{{0, -4}, {-4, 4.5}}, Query{{5, -5}, {-5, 5}}}) {
    const PathPlan any =
        Plan(PolygonGrid2{c_obstacles, grid, frame}, {q.s, q.t, Search::kAnyAngle});
    ASSERT_EQ(any.status, PlanStatus::kFound);
    for (size_t k = 1; k < any.path.size(); ++k) {
      ASSERT_FALSE(SegmentHitsPolygons(any.path[k - 1], any.path[k], c_obstacles));
    }
    const double shortest = VisibilityGraphShortest(boxes, q.s, q.t);
    EXPECT_GE(any.length, shortest - 1e-9);
    EXPECT_LE(any.length, 1.01 * shortest) << q.s.x << "," << q.s.y;
    const PathPlan grid_path =
        Plan(PolygonGrid2{c_obstacles, grid, frame}, {q.s, q.t, Search::kAStar});
    ASSERT_EQ(grid_path.status, PlanStatus::kFound);
    EXPECT_LE(grid_path.length, shortest * 1.0825 + 2 * std::sqrt(2.0) * frame.resolution);
    EXPECT_LE(any.length, grid_path.length + 1e-9);
  }
}

}  // namespace
}  // namespace cspace::planner
