// Occupancy grids through the polygons of their blocked cells: the polygons
// against the cells they stand for, no_path against the grid's own
// connectivity, and the exact shortest path against an independent
// visibility graph written here (every convex lattice corner moved eta off
// its cell diagonally, every pair joined when the closed segment meets no
// closed blocked square nor leaves the map's open box, tested square by
// square with exact orientations; Dijkstra over all pairs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/planner/free_space_2d.h"
#include "cspace/planner/grid_polygons.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/shortest_path_2d.h"

namespace cspace::planner {
namespace {

using geometry::Orientation;
using geometry::Point2;

// A seeded grid: random cells at `density`, and a few walls with one-cell
// doors, so that narrow passages, pinches and enclosed regions all occur.
OccupancyGrid RandomGrid(std::mt19937& rng, double density) {
  std::uniform_int_distribution<int> side(6, 24);
  OccupancyGrid grid(side(rng), side(rng));
  std::bernoulli_distribution blocked(density);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) grid.SetBlocked(x, y, blocked(rng));
  }
  std::uniform_int_distribution<int> coin(0, 1);
  for (int w = 0; w < 2; ++w) {
    if (coin(rng) != 0) {
      const int x = std::uniform_int_distribution<int>(0, grid.width() - 1)(rng);
      const int door = std::uniform_int_distribution<int>(0, grid.height() - 1)(rng);
      for (int y = 0; y < grid.height(); ++y) grid.SetBlocked(x, y, y != door);
    } else {
      const int y = std::uniform_int_distribution<int>(0, grid.height() - 1)(rng);
      const int door = std::uniform_int_distribution<int>(0, grid.width() - 1)(rng);
      for (int x = 0; x < grid.width(); ++x) grid.SetBlocked(x, y, x != door);
    }
  }
  return grid;
}

bool BlockedOrOff(const OccupancyGrid& grid, int x, int y) {
  return !grid.Inside(x, y) || grid.Blocked(x, y);
}

// Whether the closed segment ab meets the closed square [x, x+1] x [y, y+1]:
// their boxes overlap and the square's corners are not all strictly on one
// side of the line ab.
bool MeetsSquare(const Point2& a, const Point2& b, int x, int y) {
  if (std::max(a.x, b.x) < x || std::min(a.x, b.x) > x + 1 || std::max(a.y, b.y) < y ||
      std::min(a.y, b.y) > y + 1) {
    return false;
  }
  if (a == b) return true;
  const Point2 corners[4] = {{double(x), double(y)},
                             {double(x + 1), double(y)},
                             {double(x + 1), double(y + 1)},
                             {double(x), double(y + 1)}};
  int left = 0, right = 0;
  for (const Point2& c : corners) {
    const int o = Orientation(a, b, c);
    left += o > 0;
    right += o < 0;
  }
  return left < 4 && right < 4;
}

// Exactly free: inside the map's open box and touching no blocked square.
bool SegmentFree(const OccupancyGrid& grid, const Point2& a, const Point2& b) {
  for (const Point2& p : {a, b}) {
    if (!(p.x > 0 && p.y > 0 && p.x < grid.width() && p.y < grid.height())) return false;
  }
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.Blocked(x, y) && MeetsSquare(a, b, x, y)) return false;
    }
  }
  return true;
}

// The oracle's shortest length from the centre of s to the centre of g,
// infinity when none; eta as the planner's.
double OracleLength(const OccupancyGrid& grid, GridCell s, GridCell g, double eta) {
  std::vector<Point2> nodes = {{s.x + 0.5, s.y + 0.5}, {g.x + 0.5, g.y + 0.5}};
  const double d = eta / std::sqrt(2.0);
  for (int y = 0; y <= grid.height(); ++y) {
    for (int x = 0; x <= grid.width(); ++x) {
      // A convex corner: exactly one of the four cells at (x, y) blocked; the
      // turning point lies off it in the diagonally opposite cell.
      int count = 0, bx = 0, by = 0;
      for (int dy = -1; dy <= 0; ++dy) {
        for (int dx = -1; dx <= 0; ++dx) {
          if (BlockedOrOff(grid, x + dx, y + dy)) ++count, bx = dx, by = dy;
        }
      }
      if (count == 1) nodes.push_back({x + (bx == 0 ? -d : d), y + (by == 0 ? -d : d)});
    }
  }
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<char> done(n, 0);
  dist[0] = 0;
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t u = n;
    for (std::size_t k = 0; k < n; ++k) {
      if (!done[k] && (u == n || dist[k] < dist[u])) u = k;
    }
    if (u == n || std::isinf(dist[u])) break;
    if (u == 1) return dist[1];
    done[u] = 1;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double w = std::hypot(nodes[u].x - nodes[v].x, nodes[u].y - nodes[v].y);
      if (dist[u] + w < dist[v] && SegmentFree(grid, nodes[u], nodes[v])) dist[v] = dist[u] + w;
    }
  }
  return std::numeric_limits<double>::infinity();
}

// A random free cell (the grid has one).
GridCell FreeCell(const OccupancyGrid& grid, std::mt19937& rng) {
  std::uniform_int_distribution<int> x(0, grid.width() - 1), y(0, grid.height() - 1);
  for (;;) {
    const GridCell c{x(rng), y(rng)};
    if (!grid.Blocked(c.x, c.y)) return c;
  }
}

bool HasFreeCell(const OccupancyGrid& grid) {
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (!grid.Blocked(x, y)) return true;
    }
  }
  return false;
}

TEST(BlockedPolygons, StandForTheirCells) {
  for (unsigned seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const OccupancyGrid grid = RandomGrid(rng, 0.1 + 0.1 * (seed % 5));
    const geometry::PolygonSet polygons = BlockedPolygons(grid);
    ASSERT_FALSE(polygons.empty());
    EXPECT_EQ(polygons[0].outer,
              (geometry::Ring{{-1, -1},
                              {double(grid.width() + 1), -1},
                              {double(grid.width() + 1), double(grid.height() + 1)},
                              {-1, double(grid.height() + 1)}}));
    // The area: every blocked cell and the ring around the map, once.
    double area = 0;
    std::size_t blocked = 0;
    for (const auto& polygon : polygons) {
      ASSERT_FALSE(polygon.outer.empty());
      area += geometry::SignedArea(polygon.outer);
      for (const auto& hole : polygon.holes) {
        EXPECT_LT(geometry::SignedArea(hole), 0);
        area += geometry::SignedArea(hole);
      }
      std::vector<const geometry::Ring*> rings = {&polygon.outer};
      for (const auto& hole : polygon.holes) rings.push_back(&hole);
      for (const geometry::Ring* ring : rings) {
        const std::size_t n = ring->size();
        for (std::size_t k = 0; k < n; ++k) {
          const Point2& a = (*ring)[k];
          EXPECT_EQ(a.x, std::floor(a.x));
          EXPECT_EQ(a.y, std::floor(a.y));
          EXPECT_NE(Orientation((*ring)[(k + n - 1) % n], a, (*ring)[(k + 1) % n]), 0);
        }
      }
    }
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) blocked += grid.Blocked(x, y);
    }
    std::size_t vertices = 0;
    for (const auto& polygon : polygons) {
      vertices += polygon.outer.size();
      for (const auto& hole : polygon.holes) vertices += hole.size();
    }
    EXPECT_EQ(BlockedPolygonVertices(grid), vertices);
    const double ring =
        double(grid.width() + 2) * (grid.height() + 2) - double(grid.width()) * grid.height();
    EXPECT_EQ(area, double(blocked) + ring);
    // Every cell's centre is free exactly when the cell is; so are the
    // points off the map's edges (blocked) and the lattice points (free only
    // where all four cells are).
    const FreeSpace2d free(polygons);
    for (int y = -1; y <= grid.height(); ++y) {
      for (int x = -1; x <= grid.width(); ++x) {
        EXPECT_EQ(free.Free({x + 0.5, y + 0.5}), !BlockedOrOff(grid, x, y)) << x << "," << y;
        const bool all_free = !BlockedOrOff(grid, x, y) && !BlockedOrOff(grid, x - 1, y) &&
                              !BlockedOrOff(grid, x, y - 1) && !BlockedOrOff(grid, x - 1, y - 1);
        EXPECT_EQ(free.Free({double(x), double(y)}), all_free) << x << "," << y;
      }
    }
  }
}

TEST(BlockedPolygons, JoinCellsThatTouchDiagonally) {
  // Two blocked cells that meet at a corner are one component, its ring
  // through that corner twice (reflex both times); the free cells around
  // them are one region, one hole of the surroundings.
  OccupancyGrid grid(4, 4);
  grid.SetBlocked(1, 1, true);
  grid.SetBlocked(2, 2, true);
  const geometry::PolygonSet polygons = BlockedPolygons(grid);
  ASSERT_EQ(polygons.size(), 2u);
  EXPECT_EQ(polygons[1].outer,
            (geometry::Ring{{1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 3}, {2, 3}, {2, 2}, {1, 2}}));
  EXPECT_TRUE(polygons[1].holes.empty());
  EXPECT_EQ(polygons[0].holes.size(), 1u);
  // A diagonal ring of four cells seals the cell it surrounds (no path
  // passes where two closed cells touch): that cell is a hole of its own.
  OccupancyGrid diamond(5, 5);
  for (const auto& [x, y] : {std::pair{2, 1}, {1, 2}, {3, 2}, {2, 3}})
    diamond.SetBlocked(x, y, true);
  const geometry::PolygonSet d = BlockedPolygons(diamond);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].holes.size(), 1u);  // the region around the diamond
  ASSERT_EQ(d[1].holes.size(), 1u);  // the sealed centre cell
  EXPECT_EQ(d[1].holes[0], (geometry::Ring{{2, 2}, {2, 3}, {3, 3}, {3, 2}}));
  const ShortestPaths2d paths(d);
  const PathPlan plan = Plan(GridPolygons2{diamond, paths}, {{2, 2}, {0, 0}, Search::kExact});
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  ASSERT_TRUE(plan.proof.has_value());
  EXPECT_TRUE(plan.proof->start_inside);
}

// A C-space grid's polygons are the lattice ones placed by the frame's own
// cell bounds: vertex for vertex, and of the set cells' area.
TEST(BlockedPolygons, OfABitGridInTheFramesUnits) {
  geometry::GridFrame frame;
  frame.origin = {-1.5, 2.25, 0};
  frame.cell = 0.1;
  frame.nx = 7;
  frame.ny = 5;
  geometry::BitGrid bits(frame);
  std::mt19937_64 rng(3);
  size_t inner = 0;  // set cells off the frame's edge
  for (int j = 0; j < frame.ny; ++j) {
    for (int i = 0; i < frame.nx; ++i) {
      if (rng() % 3 != 0) continue;
      bits.Set(i, j, 0);
      inner += i > 0 && j > 0 && i + 1 < frame.nx && j + 1 < frame.ny;
    }
  }
  const OccupancyGrid occupancy = OccupancyOfBits(bits);
  const geometry::PolygonSet lattice = BlockedPolygons(occupancy);
  const geometry::PolygonSet placed = BlockedPolygons(bits);
  ASSERT_EQ(placed.size(), lattice.size());
  for (size_t k = 0; k < placed.size(); ++k) {
    ASSERT_EQ(placed[k].outer.size(), lattice[k].outer.size());
    for (size_t v = 0; v < placed[k].outer.size(); ++v) {
      EXPECT_EQ(placed[k].outer[v].x, frame.X(static_cast<int>(lattice[k].outer[v].x)));
      EXPECT_EQ(placed[k].outer[v].y, frame.Y(static_cast<int>(lattice[k].outer[v].y)));
    }
  }
  // Polygons 1.. hold the set cells off the edge (the rest join polygon 0).
  double area = 0;
  for (size_t k = 1; k < placed.size(); ++k) area += geometry::Area(placed[k]);
  size_t cells_off_edge = 0;
  for (size_t k = 1; k < lattice.size(); ++k) {
    cells_off_edge += static_cast<size_t>(std::lround(geometry::Area(lattice[k])));
  }
  EXPECT_NEAR(area, cells_off_edge * 0.01, 1e-12);
  EXPECT_LE(cells_off_edge, inner);
  EXPECT_GT(cells_off_edge, 0u);
}

TEST(GridExact, NoPathExactlyWhenTheGridHasNone) {
  int separated = 0, joined = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const OccupancyGrid grid = RandomGrid(rng, 0.2 + 0.05 * (seed % 6));
    if (!HasFreeCell(grid)) continue;
    const ShortestPaths2d paths(BlockedPolygons(grid));
    for (int k = 0; k < 8; ++k) {
      const GridCell s = FreeCell(grid, rng), g = FreeCell(grid, rng);
      const GridPlan astar = Plan(grid, {s, g, Search::kAStar});
      for (const Search search : {Search::kAStar, Search::kAnyAngle, Search::kExact}) {
        const PathPlan plan = Plan(GridPolygons2{grid, paths}, {s, g, search});
        ASSERT_EQ(plan.status, astar.status) << SearchName(search);
        // Every no_path is proven, found before any search.
        EXPECT_EQ(plan.proof.has_value(), astar.status == PlanStatus::kNoPath);
        if (plan.status == PlanStatus::kFound) {
          for (std::size_t i = 1; i < plan.path.size(); ++i) {
            ASSERT_TRUE(SegmentFree(grid, plan.path[i - 1], plan.path[i]));
          }
        }
      }
      (astar.status == PlanStatus::kNoPath ? separated : joined) += 1;
    }
  }
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(separated, 40);
  EXPECT_GT(joined, 150);
}

TEST(GridExact, EqualsTheVisibilityGraphOptimum) {
  double worst_refined = 1.0;
  int compared = 0;
  for (unsigned seed = 1; seed <= 100; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(1000 + seed);
    const OccupancyGrid grid = RandomGrid(rng, 0.15 + 0.05 * (seed % 4));
    if (!HasFreeCell(grid)) continue;
    const ShortestPaths2d paths(BlockedPolygons(grid));
    // The search among growing ellipses (there from 4096 corners) too: on
    // random grids the optimum often winds far off the straight line.
    const ShortestPaths2d ellipses(BlockedPolygons(grid), ShortestPaths2d::kKeepCorners, 0);
    const GridCell s = FreeCell(grid, rng), g = FreeCell(grid, rng);
    const PathPlan exact = Plan(GridPolygons2{grid, paths}, {s, g, Search::kExact});
    const PathPlan exact_ellipses = Plan(GridPolygons2{grid, ellipses}, {s, g, Search::kExact});
    const double oracle = OracleLength(grid, s, g, paths.tolerance());
    if (std::isinf(oracle)) {
      EXPECT_EQ(exact.status, PlanStatus::kNoPath);
      EXPECT_EQ(exact_ellipses.status, PlanStatus::kNoPath);
      continue;
    }
    ASSERT_EQ(exact.status, PlanStatus::kFound);
    ASSERT_EQ(exact_ellipses.status, PlanStatus::kFound);
    EXPECT_NEAR(exact.length, oracle, 1e-9);
    EXPECT_NEAR(exact_ellipses.length, oracle, 1e-9);
    ASSERT_GE(exact.path.size(), 2u);
    EXPECT_EQ(exact.path.front(), (Point2{s.x + 0.5, s.y + 0.5}));
    EXPECT_EQ(exact.path.back(), (Point2{g.x + 0.5, g.y + 0.5}));
    for (std::size_t i = 1; i < exact.path.size(); ++i) {
      ASSERT_TRUE(SegmentFree(grid, exact.path[i - 1], exact.path[i]));
    }
    // The grid searches, raw and tightened: never shorter than the optimum;
    // tightening never lengthens a path.
    for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
      PlanQuery<GridCell> raw{s, g, search};
      raw.refine = false;
      const PathPlan loose = Plan(GridPolygons2{grid, paths}, raw);
      const PathPlan taut = Plan(GridPolygons2{grid, paths}, {s, g, search});
      ASSERT_EQ(taut.status, PlanStatus::kFound);
      EXPECT_GE(loose.length, oracle - 1e-9);
      EXPECT_GE(taut.length, oracle - 1e-9);
      EXPECT_LE(taut.length, loose.length + 1e-12);
      for (std::size_t i = 1; i < taut.path.size(); ++i) {
        ASSERT_TRUE(SegmentFree(grid, taut.path[i - 1], taut.path[i]));
      }
      if (search == Search::kAnyAngle)
        worst_refined = std::max(worst_refined, taut.length / oracle);
    }
    ++compared;
  }
  EXPECT_GT(compared, 60);
  std::printf("refined any-angle / exact, worst of %d: %.6f\n", compared, worst_refined);
}

}  // namespace
}  // namespace cspace::planner
