// ShortestPaths2d against an independent visibility graph written here: every
// vertex of every ring (reflex ones too, no tangent pruning), an edge kept when
// no piece of it between two boundary contacts lies inside a polygon, and
// Dijkstra over all pairs. It measures the infimum (paths may touch the
// C-obstacles); the planner's paths must be exactly free, never shorter, and
// longer by at most 1e-9 relative. Scenes: random convex and star-shaped
// polygons that may overlap, and walls with doors from -1e-3 to a few cells.
#include "cspace/planner/shortest_path_2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <tuple>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "random_polygons.h"

namespace cspace::planner {
namespace {

using geometry::Point2;
using geometry::PointLocation;
using geometry::PolygonSet;

double Dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Strictly inside the polygon (outside its holes and off every boundary).
bool Inside(const Point2& p, const geometry::PolygonWithHoles& poly) {
  if (geometry::LocatePoint(p, poly.outer) != PointLocation::kInside) return false;
  return std::none_of(poly.holes.begin(), poly.holes.end(), [&](const geometry::Ring& h) {
    return geometry::LocatePoint(p, h) != PointLocation::kOutside;
  });
}

struct Edge {
  Point2 c, d;
  std::size_t polygon;
};

// Every ring edge of the set, with the index of its polygon.
std::vector<Edge> Edges(const PolygonSet& set) {
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < set.size(); ++i) {
    auto ring = [&](const geometry::Ring& r) {
      for (std::size_t k = 0; k < r.size(); ++k) edges.push_back({r[k], r[(k + 1) % r.size()], i});
    };
    ring(set[i].outer);
    for (const auto& h : set[i].holes) ring(h);
  }
  return edges;
}

// Whether the segment uv stays out of every polygon's interior: split at every
// contact with an edge; each piece between contacts is inside or outside a
// polygon as a whole, and its midpoint says which (rounded, but far from the
// boundary in these scenes), except for a piece along an edge of the polygon,
// which is on its boundary.
bool Touches(const Point2& u, const Point2& v, const PolygonSet& set,
             const std::vector<Edge>& edges) {
  const double dx = v.x - u.x, dy = v.y - u.y, len2 = dx * dx + dy * dy;
  std::vector<double> ts = {0.0, 1.0};
  struct Along {
    double t0, t1;
    std::size_t polygon;
  };
  std::vector<Along> along;
  auto param = [&](const Point2& p) { return ((p.x - u.x) * dx + (p.y - u.y) * dy) / len2; };
  for (const auto& [c, d, polygon] : edges) {
    const geometry::SegmentContact k = geometry::ClassifySegments(u, v, c, d);
    if (k == geometry::SegmentContact::kNone) continue;
    if (k == geometry::SegmentContact::kOverlap) {
      ts.push_back(param(c));
      ts.push_back(param(d));
      along.push_back({std::min(param(c), param(d)), std::max(param(c), param(d)), polygon});
      continue;
    }
    const double ex = d.x - c.x, ey = d.y - c.y, den = dx * ey - dy * ex;
    ts.push_back(den == 0 ? param(c) : ((c.x - u.x) * ey - (c.y - u.y) * ex) / den);
  }
  std::sort(ts.begin(), ts.end());
  for (std::size_t k = 1; k < ts.size(); ++k) {
    const double a = std::clamp(ts[k - 1], 0.0, 1.0), b = std::clamp(ts[k], 0.0, 1.0);
    if (b - a < 1e-12) continue;
    const double m = 0.5 * (a + b);
    const Point2 mid{u.x + m * dx, u.y + m * dy};
    for (std::size_t i = 0; i < set.size(); ++i) {
      const bool on_edge = std::any_of(along.begin(), along.end(), [&](const Along& e) {
        return e.polygon == i && e.t0 <= m && m <= e.t1;
      });
      if (!on_edge && Inside(mid, set[i])) return false;
    }
  }
  return true;
}

// The infimum of the lengths of free paths from s to t inside box: Dijkstra
// on the full visibility graph. Infinity when there is none.
double OracleLength(const PolygonSet& set, const geometry::Box2& box, Point2 s, Point2 t) {
  std::vector<Point2> nodes = {s, t};
  auto in_box = [&](Point2 p) {
    return box.x0 <= p.x && p.x <= box.x1 && box.y0 <= p.y && p.y <= box.y1;
  };
  for (const auto& poly : set) {
    for (const Point2& p : poly.outer) {
      if (in_box(p)) nodes.push_back(p);
    }
    for (const auto& h : poly.holes) {
      for (const Point2& p : h) {
        if (in_box(p)) nodes.push_back(p);
      }
    }
  }
  const auto edges = Edges(set);
  const std::size_t n = nodes.size();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<char> done(n, 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[0] = 0;
  open.push({0, 0});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (done[i]) continue;
    done[i] = 1;
    if (i == 1) return d;
    for (std::size_t j = 0; j < n; ++j) {
      if (done[j] || nodes[i] == nodes[j]) continue;
      const double nd = d + Dist(nodes[i], nodes[j]);
      if (nd < g[j] && Touches(nodes[i], nodes[j], set, edges)) {
        g[j] = nd;
        open.push({nd, j});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// The test's own exact check of a returned path: every closed segment misses
// every closed polygon.
void ExpectExactlyFree(const std::vector<Point2>& path, const PolygonSet& set, int scene) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (const auto& poly : set) {
      for (const auto& [c, d, i] : Edges({poly})) {
        ASSERT_EQ(geometry::ClassifySegments(path[k - 1], path[k], c, d),
                  geometry::SegmentContact::kNone)
            << "scene " << scene << " segment " << k;
      }
      ASSERT_FALSE(Inside(path[k], poly)) << "scene " << scene << " point " << k;
    }
  }
}

struct Scene {
  PolygonSet set;
  Point2 start, goal;
  double door = 0;  // the width of the only gap through the wall; 0 when no wall
};

// Random polygons, overlapping at times, and a start and goal outside them.
Scene RandomScene(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene scene;
  const int count = 6 + index % 10;
  for (int i = 0; i < count; ++i) {
    const Point2 c{1 + 18 * u(rng), 1 + 18 * u(rng)};
    scene.set.push_back(
        i % 3 == 2 ? testing::RandomStar(rng, 6 + int(rng() % 8), 0.6 + 1.5 * u(rng), 0.5, c, 0.4)
                   : testing::RandomConvexPolygon(rng, 3 + int(rng() % 6), 0.4 + 2 * u(rng),
                                                  0.3 + u(rng), c));
  }
  auto free = [&](Point2 p) {
    return std::none_of(scene.set.begin(), scene.set.end(),
                        [&](const auto& poly) { return SegmentHitsPolygon(p, p, poly); });
  };
  do scene.start = {20 * u(rng), 20 * u(rng)};
  while (!free(scene.start));
  do scene.goal = {20 * u(rng), 20 * u(rng)};
  while (!free(scene.goal));
  return scene;
}

// A wall across the room at x = 10 with one door of the given width (below
// zero: the two halves overlap), and a few boxes on either side.
Scene DoorScene(std::mt19937_64& rng, double door) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene scene;
  const double y = 5 + 10 * u(rng);
  scene.set.push_back(testing::Rectangle(9.8, -1, 10.2, y));
  scene.set.push_back(testing::Rectangle(9.8 + 0.3 * u(rng), y + door, 10.3, 21));
  for (int i = 0; i < 4; ++i) {
    scene.set.push_back(
        testing::RandomConvexPolygon(rng, 4 + int(rng() % 4), 0.5 + u(rng), 0.4,
                                     {2 + 6 * u(rng) + (i % 2) * 10, 2 + 16 * u(rng)}));
  }
  scene.door = door;
  scene.start = {0.5, 0.5 + 19 * u(rng)};
  scene.goal = {19.5, 0.5 + 19 * u(rng)};
  for (const auto& poly : scene.set) {
    if (SegmentHitsPolygon(scene.start, scene.start, poly)) scene.start.x = 0.1;
    if (SegmentHitsPolygon(scene.goal, scene.goal, poly)) scene.goal.x = 19.9;
  }
  return scene;
}

const geometry::Box2 kBox{-0.5, -0.5, 20.5, 20.5};

TEST(ShortestPaths2d, EqualsTheFullVisibilityGraphOn100Scenes) {
  std::mt19937_64 rng(1717);
  int found = 0;
  for (int index = 0; index < 100; ++index) {
    const Scene scene = RandomScene(rng, index);
    const double want = OracleLength(scene.set, kBox, scene.start, scene.goal);
    // The search among every corner, and the one among the corners of
    // growing ellipses (there from 4096 corners; here made to run at once).
    const ShortestPaths2d paths(scene.set),
        ellipses(scene.set, ShortestPaths2d::kKeepCorners, /*ellipse_from=*/0);
    for (const ShortestPaths2d* p : {&paths, &ellipses}) {
      const ExactPath got = p->Shortest(kBox, scene.start, scene.goal, {});
      if (std::isinf(want)) {
        EXPECT_EQ(got.status, PlanStatus::kNoPath) << "scene " << index;
        continue;
      }
      ASSERT_EQ(got.status, PlanStatus::kFound) << "scene " << index;
      found += p == &paths ? 1 : 0;
      ASSERT_EQ(got.path.front(), scene.start);
      ASSERT_EQ(got.path.back(), scene.goal);
      ExpectExactlyFree(got.path, scene.set, index);
      EXPECT_GE(got.length, want * (1 - 1e-15)) << "scene " << index;
      EXPECT_LE(got.length, want * (1 + 1e-9)) << "scene " << index;
    }
  }
  EXPECT_GT(found, 90);
}

// Four walls across the line from start to goal leave a zigzag through
// gaps at y = -1 and 1, all of whose corners lie in the first ellipse
// (limit 1.04 |start goal| = 10.4), but the shortest path (12.67) goes over
// or under the walls, outside it; the zigzag is 13.37. The search must not
// stop at the zigzag.
TEST(ShortestPaths2d, EllipsesGrowPastAZigzagInsideThem) {
  const PolygonSet set = {testing::Rectangle(1.9, -1, 2.1, 3), testing::Rectangle(3.9, -3, 4.1, 1),
                          testing::Rectangle(5.9, -1, 6.1, 3), testing::Rectangle(7.9, -3, 8.1, 1)};
  const geometry::Box2 box{-1, -6, 11, 6};
  const Point2 start{0, 0}, goal{10, 0};
  const double want = OracleLength(set, box, start, goal);
  ASSERT_NEAR(want, std::hypot(1.9, 3) + 4.2 + std::hypot(3.9, 3), 1e-9);  // over the top
  const ShortestPaths2d every(set), ellipses(set, ShortestPaths2d::kKeepCorners, 0);
  for (const ShortestPaths2d* p : {&every, &ellipses}) {
    const ExactPath got = p->Shortest(box, start, goal, {});
    ASSERT_EQ(got.status, PlanStatus::kFound);
    ExpectExactlyFree(got.path, set, 0);
    EXPECT_GE(got.length, want * (1 - 1e-15));
    EXPECT_LE(got.length, want * (1 + 1e-9));
  }
}

// The corners' kept lists of mutually tangent corners change no answer:
// the same paths, bit for bit, with them (warm, after a first query) and
// without (every corner tested on every expansion).
TEST(ShortestPaths2d, KeptTangentListsChangeNoAnswer) {
  std::mt19937_64 rng(1721);
  for (int index = 0; index < 40; ++index) {
    const Scene scene = RandomScene(rng, index);
    // Every list kept, none, and (more corners than 12) lists kept only
    // while 36 entries hold them.
    const ShortestPaths2d kept(scene.set), unkept(scene.set, 0), budgeted(scene.set, 12);
    ASSERT_GT(kept.corners(), 12u);
    for (int round = 0; round < 2; ++round) {  // cold, then warm
      const ExactPath a = kept.Shortest(kBox, scene.start, scene.goal, {});
      for (const ShortestPaths2d* other : {&unkept, &budgeted}) {
        const ExactPath b = other->Shortest(kBox, scene.start, scene.goal, {});
        ASSERT_EQ(a.status, b.status) << index;
        EXPECT_EQ(a.path, b.path) << index;
        EXPECT_EQ(a.expanded, b.expanded) << index;
      }
    }
  }
}

TEST(ShortestPaths2d, FindsEveryDoorWiderThanCompleteTo) {
  std::mt19937_64 rng(1718);
  const double doors[] = {-1e-3, 0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.05, 0.2, 0.5};
  for (int index = 0; index < 45; ++index) {
    const double door = doors[index % 9];
    const Scene scene = DoorScene(rng, door);
    // Every corner, or ellipses first (the door can lie far off the line).
    const ShortestPaths2d paths(scene.set, ShortestPaths2d::kKeepCorners,
                                index % 2 == 0 ? ShortestPaths2d::kEllipseFrom : 0);
    const ExactPath got = paths.Shortest(kBox, scene.start, scene.goal, {});
    ASSERT_GT(got.complete_to, 0);
    ASSERT_LT(got.complete_to, 1e-9);
    if (got.status == PlanStatus::kFound) {
      ExpectExactlyFree(got.path, scene.set, index);
      EXPECT_GT(door, 0) << "scene " << index << ": a path through a closed wall";
      // Through a real door the infimum is the visibility graph's.
      if (door > 1e-9) {
        const double want = OracleLength(scene.set, kBox, scene.start, scene.goal);
        EXPECT_LE(got.length, want * (1 + 1e-9)) << "scene " << index;
        EXPECT_GE(got.length, want * (1 - 1e-15)) << "scene " << index;
      }
    } else {
      EXPECT_EQ(got.status, PlanStatus::kNoPath);
      EXPECT_LE(door, got.complete_to)
          << "scene " << index << ": no_path through a door of " << door;
    }
  }
}

// Degenerate contacts the closed C-obstacles make: two squares touching at a
// corner (a pinch, no way through), two sharing an edge, and a path that
// would graze an edge (start and goal on the line of a square's top). Every
// search returns exactly free paths; lengths are the analytic infima.
TEST(ShortestPaths2d, PinchesAbuttingEdgesAndGrazingStayExactlyFree) {
  const GridFrame frame{{-5, -5}, 0.1, 100, 100};
  auto run = [&](const PolygonSet& set, Point2 s, Point2 g, double infimum, const char* what) {
    const ShortestPaths2d paths(set);
    const OccupancyGrid grid = RasterizeConservative(set, frame);
    for (const Search search : {Search::kAStar, Search::kAnyAngle, Search::kExact}) {
      const PathPlan plan = Plan(PolygonGrid2{set, grid, frame, &paths}, {s, g, search});
      ASSERT_EQ(plan.status, PlanStatus::kFound) << what << " " << SearchName(search);
      ExpectExactlyFree(plan.path, set, 0);
      // Never shorter (a detour of eta round a corner may not show in the sum).
      EXPECT_GE(plan.length, infimum) << what << " " << SearchName(search);
      if (search == Search::kExact) {
        EXPECT_LT(plan.length, infimum * (1 + 1e-9)) << what;
      }
    }
  };
  // The pinch at (0, 0): from (-1, 1) to (1, -1) round three corners of a
  // square, 4 + 2 sqrt 2, not through the point the squares share (2 sqrt 2).
  run({testing::Rectangle(-2, -2, 0, 0), testing::Rectangle(0, 0, 2, 2)}, {-1, 1}, {1, -1},
      4 + 2 * std::sqrt(2.0), "pinch");
  // Two squares sharing the edge x = 0 form one wall 4 long: round its end.
  run({testing::Rectangle(-1, -2, 0, 2), testing::Rectangle(0, -2, 1, 2)}, {-3, 0}, {3, 0},
      2 * std::hypot(2.0, 2.0) + 2, "abutting");
  // Grazing: the straight line runs along the square's top edge.
  run({testing::Rectangle(-1, -1, 1, 1)}, {-3, 1}, {3, 1}, 6, "grazing");
}

// Grid paths tightened: still exactly free, never longer, never shorter than
// the optimum, and locally shortest (no turning point can be cut).
TEST(ShortestPaths2d, TightenedGridPathsAreFreeAndLocallyShortest) {
  std::mt19937_64 rng(1719);
  int tightened = 0, optimal = 0;
  for (int index = 0; index < 40; ++index) {
    const Scene scene = RandomScene(rng, index);
    const ShortestPaths2d paths(scene.set);
    const GridFrame frame{{-0.5, -0.5}, 0.25, 84, 84};
    const OccupancyGrid grid = RasterizeConservative(scene.set, frame);
    const double best = OracleLength(scene.set, kBox, scene.start, scene.goal);
    for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
      PlanQuery<Point2> q{scene.start, scene.goal, search};
      q.refine = false;
      const PathPlan raw = Plan(PolygonGrid2{scene.set, grid, frame, &paths}, q);
      if (raw.status != PlanStatus::kFound) continue;
      const std::vector<Point2> taut = paths.Tighten(raw.path, {});
      ASSERT_EQ(taut.front(), scene.start);
      ASSERT_EQ(taut.back(), scene.goal);
      ExpectExactlyFree(taut, scene.set, index);
      double length = 0;
      for (std::size_t k = 1; k < taut.size(); ++k) length += Dist(taut[k - 1], taut[k]);
      EXPECT_LE(length, raw.length * (1 + 1e-12)) << "scene " << index;
      EXPECT_GE(length, best * (1 - 1e-15)) << "scene " << index;
      tightened += length < raw.length;
      optimal += length <= best * (1 + 1e-9);
      for (std::size_t k = 1; k + 1 < taut.size(); ++k) {
        EXPECT_FALSE(paths.free_space().FreeMotion(taut[k - 1], taut[k + 1]))
            << "scene " << index << ": turning point " << k << " can be cut";
      }
      // Through Plan with refine, the same path comes back.
      q.refine = true;
      const PathPlan refined = Plan(PolygonGrid2{scene.set, grid, frame, &paths}, q);
      ASSERT_EQ(refined.status, PlanStatus::kFound);
      EXPECT_EQ(refined.path, taut);
      EXPECT_EQ(refined.length, length);
    }
  }
  EXPECT_GT(tightened, 40);
  EXPECT_GT(optimal, 40);
}

// Found on occupancy grids (issue 17): a corner that touches the shortcut ac
// of a turn a -> b -> c blocks ac but was left out of the turn's triangle
// (only corners strictly off ac were taken), so the turn stayed: a right
// angle round a unit square's corner kept length 2 where the taut path is
// sqrt 2 (and 2 eta). Regression file: issue17_grid_refine_corner_on_the_shortcut.
TEST(ShortestPaths2d, TightenWrapsACornerOnTheShortcut) {
  const PolygonSet set = {{{{4, 6}, {5, 6}, {5, 7}, {4, 7}}, {}}};
  const ShortestPaths2d paths(set);
  const std::vector<Point2> taut = paths.Tighten({{5.5, 6.5}, {5.5, 5.5}, {4.5, 5.5}}, {});
  ASSERT_EQ(taut.size(), 3u);
  ExpectExactlyFree(taut, set, 0);
  EXPECT_NEAR(Dist(taut[0], taut[1]) + Dist(taut[1], taut[2]), std::sqrt(2.0),
              4 * paths.tolerance());
}

// Found with the candidate heaps (issue 17): a run of failed edges never
// looked at the clock, only an expansion did, so on maze-like scenes a
// timed-out search went on through failures. The first edge taken, start
// to goal, is blocked: with the deadline already passed the search must
// stop there, before any expansion (it used to expand once first).
TEST(ShortestPaths2d, AFailedEdgeChecksTheDeadline) {
  const PolygonSet set = {{{{4, -1}, {6, -1}, {6, 1}, {4, 1}}, {}}};
  const ShortestPaths2d paths(set);
  const geometry::Deadline passed = geometry::Deadline::In(std::chrono::milliseconds(-1));
  const ExactPath timed_out = paths.Shortest(kBox, {0, 0}, {10, 0}, passed);
  EXPECT_EQ(timed_out.status, PlanStatus::kTimeout);
  EXPECT_EQ(timed_out.expanded, 0u);
  EXPECT_EQ(paths.Shortest(kBox, {0, 0}, {10, 0}, {}).status, PlanStatus::kFound);
}

// A door narrower than the grid can see: the grid answers no_path with
// complete_to two cell diagonals; refined, the exact search finds the door.
TEST(ShortestPaths2d, AGridNoPathIsRetriedExactly) {
  std::mt19937_64 rng(1720);
  const Scene scene = DoorScene(rng, 0.01);
  const ShortestPaths2d paths(scene.set);
  const GridFrame frame{{-0.5, -0.5}, 0.1, 210, 210};
  const OccupancyGrid grid = RasterizeConservative(scene.set, frame);
  for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
    PlanQuery<Point2> q{scene.start, scene.goal, search};
    q.refine = false;
    const PathPlan coarse = Plan(PolygonGrid2{scene.set, grid, frame, &paths}, q);
    ASSERT_EQ(coarse.status, PlanStatus::kNoPath);
    EXPECT_DOUBLE_EQ(coarse.complete_to, 2 * std::sqrt(2.0) * 0.1 * (1 + 1e-6));
    EXPECT_GT(coarse.complete_to, scene.door);
    q.refine = true;
    const PathPlan fine = Plan(PolygonGrid2{scene.set, grid, frame, &paths}, q);
    ASSERT_EQ(fine.status, PlanStatus::kFound);
    EXPECT_EQ(fine.answered_by, Search::kExact);
    ExpectExactlyFree(fine.path, scene.set, 0);
    // Asked to be complete only to gaps of 0.3, the grid's no_path (complete
    // to 0.283) is the answer; asked for 0.2, the exact search runs.
    q.complete_to = 0.3;
    const PathPlan enough = Plan(PolygonGrid2{scene.set, grid, frame, &paths}, q);
    EXPECT_EQ(enough.status, PlanStatus::kNoPath);
    EXPECT_EQ(enough.answered_by, search);
    EXPECT_EQ(enough.complete_to, coarse.complete_to);
    q.complete_to = 0.2;
    EXPECT_EQ(Plan(PolygonGrid2{scene.set, grid, frame, &paths}, q).status, PlanStatus::kFound);
  }
  // A closed wall across the frame: no_path from the exact search, proven
  // by the frame (the wall reaches both of its edges); without refine the
  // grid's no_path is only complete to its cells.
  const Scene closed = DoorScene(rng, 0.0);
  const ShortestPaths2d closed_paths(closed.set);
  const OccupancyGrid closed_grid = RasterizeConservative(closed.set, frame);
  const PathPlan none = Plan(PolygonGrid2{closed.set, closed_grid, frame, &closed_paths},
                             {closed.start, closed.goal});
  EXPECT_EQ(none.status, PlanStatus::kNoPath);
  EXPECT_EQ(none.answered_by, Search::kExact);
  EXPECT_EQ(none.complete_to, 0.0);
  ASSERT_TRUE(none.proof.has_value());
  EXPECT_EQ(none.proof->kind, Separation::Kind::kBounds);
  EXPECT_EQ(geometry::LocatePoint(closed.start, none.proof->region),
            geometry::PointLocation::kInside);
  EXPECT_EQ(geometry::LocatePoint(closed.goal, none.proof->region),
            geometry::PointLocation::kOutside);
}

// Walls of several C-obstacles that reach the frame's edges, touching it
// and each other: the regions they cut are proven apart. A wall that stops
// a little short of the edge leaves a way round, and the exact search takes
// it.
TEST(ShortestPaths2d, WallsAcrossTheFrameAreProvenByIt) {
  const GridFrame frame{{0, 0}, 0.25, 40, 20};  // [0, 10] x [0, 5]
  // Two pieces touching at y = 2, the lower one ending on the frame's edge,
  // the upper one beyond it; a loose obstacle in the start's region.
  const PolygonSet wall = {testing::Rectangle(4, 0, 4.5, 2), testing::Rectangle(4.2, 2, 4.8, 6),
                           testing::Rectangle(1, 1, 1.5, 1.5)};
  // Short of the lower edge by 0.05.
  const PolygonSet gap = {testing::Rectangle(4, 0.05, 4.5, 2), testing::Rectangle(4.2, 2, 4.8, 6),
                          testing::Rectangle(1, 1, 1.5, 1.5)};
  for (const Search search : {Search::kAStar, Search::kAnyAngle, Search::kExact}) {
    for (const bool start_left : {true, false}) {
      const Point2 left{2, 2.5}, right{8, 2.5};
      const Point2 s = start_left ? left : right, g = start_left ? right : left;
      const ShortestPaths2d paths(wall);
      const OccupancyGrid grid = RasterizeConservative(wall, frame);
      const PathPlan plan = Plan(PolygonGrid2{wall, grid, frame, &paths}, {s, g, search});
      EXPECT_EQ(plan.status, PlanStatus::kNoPath) << SearchName(search);
      ASSERT_TRUE(plan.proof.has_value()) << SearchName(search);
      EXPECT_EQ(plan.proof->kind, Separation::Kind::kBounds);
      EXPECT_EQ(plan.complete_to, 0.0);
      EXPECT_EQ(geometry::LocatePoint(s, plan.proof->region), geometry::PointLocation::kInside);
      EXPECT_EQ(geometry::LocatePoint(g, plan.proof->region), geometry::PointLocation::kOutside);
      // The start's region is bounded by the frame's left part and the wall.
      const double area = std::abs(geometry::SignedArea(plan.proof->region));
      EXPECT_NEAR(area, start_left ? 4 * 2 + 4.2 * 3 : 5.5 * 2 + 5.2 * 3, 1e-12);

      const ShortestPaths2d gap_paths(gap);
      const OccupancyGrid gap_grid = RasterizeConservative(gap, frame);
      const PathPlan through = Plan(PolygonGrid2{gap, gap_grid, frame, &gap_paths}, {s, g, search});
      EXPECT_EQ(through.status, PlanStatus::kFound) << SearchName(search);
      EXPECT_FALSE(through.proof.has_value());
      ExpectExactlyFree(through.path, gap, 0);
    }
  }
}

// A goal in a courtyard (a hole of a C-obstacle): no search runs, the
// answer is the ring that separates it; both endpoints inside get a path.
TEST(ShortestPaths2d, AnEnclosedEndpointIsProvenUnreachable) {
  geometry::PolygonWithHoles yard = testing::Rectangle(0, 0, 10, 10);
  yard.holes.push_back({{2, 2}, {2, 8}, {8, 8}, {8, 2}});
  const PolygonSet set = {testing::Rectangle(-4, -4, -3, -3), yard};
  const ShortestPaths2d paths(set);
  const GridFrame frame{{-5, -5}, 0.5, 32, 32};
  const OccupancyGrid grid = RasterizeConservative(set, frame);
  for (const Search search : {Search::kAStar, Search::kAnyAngle, Search::kExact}) {
    for (const auto& [s, g, inside] : {std::tuple{Point2{-2, 5}, Point2{5, 5}, false},
                                       std::tuple{Point2{5, 5}, Point2{-2, 5}, true}}) {
      const PathPlan plan = Plan(PolygonGrid2{set, grid, frame, &paths}, {s, g, search});
      EXPECT_EQ(plan.status, PlanStatus::kNoPath);
      ASSERT_TRUE(plan.proof.has_value());
      EXPECT_EQ(plan.proof->c_obstacle, 1u);
      EXPECT_EQ(plan.proof->hole, 0u);
      EXPECT_EQ(plan.proof->start_inside, inside);
      EXPECT_EQ(plan.expanded, 0u);
    }
    const PathPlan within = Plan(PolygonGrid2{set, grid, frame, &paths}, {{3, 3}, {7, 6}, search});
    EXPECT_EQ(within.status, PlanStatus::kFound);
    EXPECT_FALSE(within.proof.has_value());
  }
  // Without refine the grid answers as before, with no proof.
  PlanQuery<Point2> raw{{-2, 5}, {5, 5}, Search::kAStar};
  raw.refine = false;
  const PathPlan plan = Plan(PolygonGrid2{set, grid, frame, &paths}, raw);
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_FALSE(plan.proof.has_value());
  EXPECT_GT(plan.expanded, 0u);
}

TEST(ShortestPaths2d, ExactSearchThroughThePlanFrontEnd) {
  const PolygonSet set = {testing::Rectangle(-1, -1, 1, 1)};
  const ShortestPaths2d paths(set);
  const OccupancyGrid none;
  const GridFrame frame{{-5, -5}, 0.5, 20, 20};
  const PolygonGrid2 space{set, none, frame, &paths};
  const PathPlan plan = Plan(space, {{-3, 0}, {3, 0}, Search::kExact});
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  EXPECT_EQ(plan.answered_by, Search::kExact);
  ASSERT_EQ(plan.path.size(), 4u);  // over two corners of the box
  const double shortest = 2 * std::sqrt(5.0) + 2;
  EXPECT_GT(plan.length, shortest);
  EXPECT_LT(plan.length, shortest + 8 * paths.tolerance());
  EXPECT_EQ(Plan(space, {{0, 0}, {3, 0}, Search::kExact}).status, PlanStatus::kStartInCollision);
  EXPECT_EQ(Plan(space, {{3, 0}, {1, 1}, Search::kExact}).status, PlanStatus::kGoalInCollision);
  EXPECT_EQ(Plan(space, {{3, 0}, {6, 0}, Search::kExact}).status, PlanStatus::kOutOfBounds);
  const geometry::Deadline passed = geometry::Deadline::In(std::chrono::milliseconds(-1));
  EXPECT_EQ(Plan(space, {{-3, 0}, {3, 0}, Search::kExact, passed}).status, PlanStatus::kTimeout);
  // Corners outside the frame are not used: the box fills the frame's height.
  const PolygonSet wall = {testing::Rectangle(-1, -6, 1, 6)};
  const ShortestPaths2d wall_paths(wall);
  const PathPlan blocked =
      Plan(PolygonGrid2{wall, none, frame, &wall_paths}, {{-3, 0}, {3, 0}, Search::kExact});
  EXPECT_EQ(blocked.status, PlanStatus::kNoPath);
}

}  // namespace
}  // namespace cspace::planner
