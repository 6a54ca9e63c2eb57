#include "cspace/planner/rasterize_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/index_math.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/planner/edge_index_2d.h"
#include "cspace/planner/plan.h"
#include "graph_search.h"
#include "grid_join.h"

namespace cspace::planner {

using geometry::Point2;
using geometry::Ring;

namespace {

std::vector<const Ring*> AllRings(const geometry::PolygonSet& set) {
  std::vector<const Ring*> rings;
  for (const auto& p : set) {
    rings.push_back(&p.outer);
    for (const Ring& h : p.holes) rings.push_back(&h);
  }
  return rings;
}

using geometry::CeilIndex;
using geometry::FloorIndex;

// The slack that keeps rasterizing conservative: 1e-7 cells, plus the
// rounding of the interpolations at the magnitude of the coordinates (a
// C-obstacle reaching 3e12 has ulps far above a fine cell).
double Margin(const GridFrame& f, double magnitude) {
  return 1e-7 * f.resolution + geometry::RoundingSlack(magnitude);
}

double Magnitude(const Point2& p) { return std::max(std::fabs(p.x), std::fabs(p.y)); }

// Margin for the frame and every vertex of the set.
double MarginFor(const geometry::PolygonSet& set, const GridFrame& f) {
  double magnitude = std::max(Magnitude(f.origin), Magnitude(f.Center(f.width, f.height)));
  for (const Ring* ring : AllRings(set)) {
    for (const Point2& p : *ring) magnitude = std::max(magnitude, Magnitude(p));
  }
  return Margin(f, magnitude);
}

// The frame's cells as the geometry's bucket grid: cell (i, j) is the same
// closed square.
geometry::BucketGrid Buckets(const GridFrame& f) {
  return {f.origin.x, f.origin.y, f.resolution, f.resolution, f.width, f.height};
}

}  // namespace

OccupancyGrid RasterizeConservative(const geometry::PolygonSet& polygons, const GridFrame& f) {
  OccupancyGrid grid(f.width, f.height);
  const double r = f.resolution;
  auto row = [&](double y) { return FloorIndex((y - f.origin.y) / r, -1, f.height); };
  const double margin = MarginFor(polygons, f);
  const geometry::BucketGrid buckets = Buckets(f);
  std::vector<std::vector<double>> crossings(f.height);
  for (const Ring* ring : AllRings(polygons)) {
    const size_t n = ring->size();
    for (size_t k = 0; k < n; ++k) {
      const Point2& a = (*ring)[k];
      const Point2& b = (*ring)[(k + 1) % n];
      buckets.ForCellsNear(a, b, margin, margin, [&](int c, int j) {
        grid.SetBlocked(c, j, true);
        return true;
      });
      // Crossings with the rows' centre lines (half-open in y) for the fill.
      const double ylo = std::min(a.y, b.y), yhi = std::max(a.y, b.y);
      for (int j = std::max(0, row(ylo)), j1 = std::min(f.height - 1, row(yhi)); j <= j1; ++j) {
        const double yc = f.origin.y + (j + 0.5) * r;
        if (ylo <= yc && yc < yhi)
          crossings[j].push_back(a.x + (yc - a.y) / (b.y - a.y) * (b.x - a.x));
      }
    }
  }
  // Centres inside (even-odd over all rings of the disjoint polygons); each
  // span widened by the margin, since a crossing carries the interpolation's
  // rounding and a centre beside it need not be in a boundary cell when that
  // rounding exceeds half a cell.
  for (int j = 0; j < f.height; ++j) {
    std::vector<double>& xs = crossings[j];
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 = std::max(0, CeilIndex((xs[k] - margin - f.origin.x) / r - 0.5, -1, f.width));
      const int c1 = std::min(f.width - 1,
                              FloorIndex((xs[k + 1] + margin - f.origin.x) / r - 0.5, -1, f.width));
      for (int c = c0; c <= c1; ++c) grid.SetBlocked(c, j, true);
    }
  }
  return grid;
}

std::optional<std::vector<std::pair<int, int>>> FootprintOffsets(
    const geometry::PolygonWithHoles& footprint, int width, int height, std::size_t max_cells) {
  double extent = 0;
  for (const Point2& p : footprint.outer)
    extent = std::max({extent, std::fabs(p.x), std::fabs(p.y)});
  const int reach = CeilIndex(extent, 0, std::max(width, height)) + 1;
  const int kx = std::min(reach, width), ky = std::min(reach, height);
  if (double(2 * kx + 1) * double(2 * ky + 1) > double(max_cells)) return std::nullopt;
  const GridFrame frame{{-kx - 0.5, -ky - 0.5}, 1.0, 2 * kx + 1, 2 * ky + 1};
  const OccupancyGrid cells = RasterizeConservative({footprint}, frame);
  std::vector<std::pair<int, int>> offsets;
  for (int j = 0; j < cells.height(); ++j) {
    for (int i = 0; i < cells.width(); ++i) {
      if (cells.Blocked(i, j)) offsets.push_back({i - kx, j - ky});
    }
  }
  return offsets;
}

EdgeIndex2d FrameEdgeIndex(const geometry::PolygonSet& set, const GridFrame& f) {
  return EdgeIndex2d(set, Buckets(f), MarginFor(set, f));
}

namespace {

using detail::CellOf;
using detail::InFrame;
using detail::Join;
using detail::JoinCells;

// The C-obstacles' edges bucketed by the frame's cells, with the planner's
// scratch, for line of sight.
struct SightIndex {
  SightIndex(const geometry::PolygonSet& set, const GridFrame& f) : edges(FrameEdgeIndex(set, f)) {}
  // True when the closed segment pq meets no edge: from a free point, free.
  bool Visible(const Point2& p, const Point2& q) { return edges.Clear(p, q, &seen); }
  EdgeIndex2d edges;
  EdgeIndex2d::Seen seen;
};

}  // namespace

bool SegmentHitsPolygon(const Point2& p, const Point2& q, const geometry::PolygonWithHoles& poly) {
  auto hits_ring = [&](const Ring& ring) {
    const size_t n = ring.size();
    for (size_t k = 0; k < n; ++k) {
      const Point2& a = ring[k];
      const Point2& b = ring[(k + 1) % n];
      const bool hit =
          p == q ? geometry::OnSegment(p, a, b)
                 : geometry::ClassifySegments(p, q, a, b) != geometry::SegmentContact::kNone;
      if (hit) return true;
    }
    return false;
  };
  if (hits_ring(poly.outer)) return true;
  for (const Ring& h : poly.holes) {
    if (hits_ring(h)) return true;
  }
  // No boundary contact: the segment is wholly inside or outside; p decides.
  if (geometry::LocatePoint(p, poly.outer) != geometry::PointLocation::kInside) return false;
  for (const Ring& h : poly.holes) {
    if (geometry::LocatePoint(p, h) == geometry::PointLocation::kInside) return false;
  }
  return true;
}

bool SegmentHitsPolygons(const Point2& p, const Point2& q, const geometry::PolygonSet& set) {
  return std::any_of(set.begin(), set.end(), [&](const geometry::PolygonWithHoles& poly) {
    return SegmentHitsPolygon(p, q, poly);
  });
}

namespace {

// Whether the closed segment pq (a point when p == q) meets a C-obstacle:
// exact either way, through the space's FreeSpace2d index when it has one
// (its C-obstacles are the same), else against every polygon.
bool Hits(const PolygonGrid2& space, const Point2& p, const Point2& q) {
  if (space.paths != nullptr) return !space.paths->free_space().FreeMotion(p, q);
  return SegmentHitsPolygons(p, q, space.c_obstacles);
}

// Start and goal checks shared by every search, by the frame and the exact
// C-obstacles (the conservative grid may block the cell of a free endpoint):
// false (with out.status set) when the query ends here.
bool Begin(const PolygonGrid2& space, const Point2& start, const Point2& goal, PathPlan& out) {
  const GridFrame& f = space.frame;
  if (!InFrame(f, CellOf(f, start)) || !InFrame(f, CellOf(f, goal))) {
    out.status = PlanStatus::kOutOfBounds;
  } else if (Hits(space, start, start)) {
    out.status = PlanStatus::kStartInCollision;
  } else if (Hits(space, goal, goal)) {
    out.status = PlanStatus::kGoalInCollision;
  } else {
    return true;
  }
  return false;
}

// Verifies every segment exactly and measures the path; on a failed check
// (a bug, never expected) the plan is dropped.
void Finish(const PolygonGrid2& space, PathPlan& out) {
  out.path.erase(std::unique(out.path.begin(), out.path.end()), out.path.end());
  out.length = 0;
  for (size_t k = 1; k < out.path.size(); ++k) {
    if (Hits(space, out.path[k - 1], out.path[k])) {
      out.status = PlanStatus::kNoPath;
      out.path.clear();
      out.length = 0;
      return;
    }
    out.length += std::hypot(out.path[k].x - out.path[k - 1].x, out.path[k].y - out.path[k - 1].y);
  }
}

// What a grid no_path guarantees: a path with more clearance than a cell's
// diagonal only visits free cells (and starts in one), so none has.
double GridCompleteTo(const GridFrame& f) { return 2 * kSqrt2 * f.resolution * (1 + 1e-6); }

// The search on the grid (Plan's contract without paths or refine).
// Precondition: Begin passed on out.
PathPlan PlanOnGrid(const PolygonGrid2& space, const PlanQuery<Point2>& q, PathPlan out) {
  const geometry::PolygonSet& c_obstacles = space.c_obstacles;
  const OccupancyGrid& grid = space.grid;
  const GridFrame& f = space.frame;
  const GridCell s = CellOf(f, q.start), g = CellOf(f, q.goal);
  const bool any_angle = q.search == Search::kAnyAngle;
  // An endpoint is exactly free, but the conservative grid may block its
  // cell: it then becomes a node of its own, joined by exactly seen
  // segments to the free cells near it.
  const bool join_start = grid.Blocked(s.x, s.y), join_goal = grid.Blocked(g.x, g.y);
  // The any-angle search, and joining, look through the C-obstacles' edges.
  std::optional<SightIndex> index;
  if (any_angle || join_start || join_goal) index.emplace(c_obstacles, f);
  if ((join_start || join_goal) && index->Visible(q.start, q.goal)) {
    out.status = PlanStatus::kFound;
    out.path = {q.start, q.goal};
    Finish(space, out);
    return out;
  }
  const auto cells = static_cast<std::uint32_t>(std::size_t(f.width) * f.height);
  const std::uint32_t kStart = cells, kGoal = cells + 1;  // the joined endpoints' nodes
  auto seen_from = [&index](const Point2& p) {
    return [&index, p](const Point2& centre) { return index->Visible(p, centre); };
  };
  const Join entry = join_start ? JoinCells(grid, f, s, seen_from(q.start)) : Join{};
  const Join exit = join_goal ? JoinCells(grid, f, g, seen_from(q.goal)) : Join{};
  const std::vector<std::uint32_t>& entries = entry.cells;
  const std::vector<std::uint32_t>& exits = exit.cells;
  if ((join_start && entries.empty()) || (join_goal && exits.empty())) {
    out.complete_to = GridCompleteTo(f);
    return out;
  }
  const std::uint32_t source =
      join_start ? kStart : static_cast<std::uint32_t>(grid.Index(s.x, s.y));
  const std::uint32_t target = join_goal ? kGoal : static_cast<std::uint32_t>(grid.Index(g.x, g.y));
  auto cell = [&grid](std::uint32_t c) { return CellAt(grid, c); };
  auto pos = [&](std::uint32_t c) {
    if (c == source) return q.start;
    if (c == target) return q.goal;
    const GridCell k = cell(c);
    return f.Center(k.x, k.y);
  };
  auto cells_to = [&](std::uint32_t c, const Point2& p) {  // in the grid's cost unit
    const Point2 m = pos(c);
    return std::hypot(m.x - p.x, m.y - p.y) / f.resolution;
  };
  auto joined = [](const std::vector<std::uint32_t>& v, std::uint32_t c) {
    return std::binary_search(v.begin(), v.end(), c);
  };
  const detail::SearchOutcome search = detail::RunSearch(
      q.search, std::size_t(cells) + 2, source, target,
      [&](std::uint32_t c, auto&& visit) {
        if (c >= cells) {
          for (std::uint32_t e : c == kStart ? entries : exits) visit(e, cells_to(e, pos(c)));
          return;
        }
        ForEachGridMove(grid, cell(c), visit);
        if (join_start && joined(entries, c)) visit(kStart, cells_to(c, q.start));
        if (join_goal && joined(exits, c)) visit(kGoal, cells_to(c, q.goal));
      },
      // Octile to the goal's cell; with a joined goal the path may end at any
      // exit, up to sqrt 2 * exit.radius cells nearer: lowered by that, the
      // heuristic stays a consistent lower bound.
      [&](std::uint32_t c) {
        if (c >= cells) return 0.0;
        return std::max(0.0, Octile(cell(c), g) - kSqrt2 * exit.radius);
      },
      [&](std::uint32_t a, std::uint32_t b) {
        const Point2 p = pos(a), r = pos(b);
        return std::hypot(p.x - r.x, p.y - r.y);
      },
      [&](std::uint32_t a, std::uint32_t b) { return index->Visible(pos(a), pos(b)); }, q.deadline);
  out.status = search.status;
  out.expanded = search.expanded;
  if (search.status == PlanStatus::kNoPath) {
    out.complete_to = GridCompleteTo(f);
    return out;
  }
  if (search.status != PlanStatus::kFound) return out;
  if (any_angle) {
    for (std::uint32_t c : search.path) out.path.push_back(pos(c));
  } else {
    // Each segment stays in free closed cells (or was seen exactly, to a
    // joined endpoint), so it cannot meet a C-obstacle; Finish makes that a
    // verified fact rather than an assumption.
    out.path.push_back(q.start);
    for (std::uint32_t c : search.path) {
      if (c < cells) out.path.push_back(f.Center(cell(c).x, cell(c).y));
    }
    out.path.push_back(q.goal);
  }
  Finish(space, out);
  return out;
}

geometry::Box2 FrameBox(const GridFrame& f) {
  return {f.origin.x, f.origin.y, f.origin.x + f.width * f.resolution,
          f.origin.y + f.height * f.resolution};
}

// The exact search inside the frame's box, as a PathPlan.
PathPlan PlanExact(const PolygonGrid2& space, const PlanQuery<Point2>& q, PathPlan out) {
  const ExactPath exact = space.paths->Shortest(FrameBox(space.frame), q.start, q.goal, q.deadline);
  out.answered_by = Search::kExact;
  out.status = exact.status;
  out.expanded += exact.expanded;
  out.path = exact.path;
  out.complete_to = exact.status == PlanStatus::kNoPath ? exact.complete_to : 0.0;
  Finish(space, out);
  return out;
}

// A proof that no path exists, when one ring does it: a hole of a
// C-obstacle that holds exactly one of the two (free) endpoints. Every path
// between them crosses that closed ring. O(n) point locations.
std::optional<Separation> Separate(const geometry::PolygonSet& c_obstacles, const Point2& start,
                                   const Point2& goal) {
  using geometry::PointLocation;
  for (std::size_t i = 0; i < c_obstacles.size(); ++i) {
    const auto& holes = c_obstacles[i].holes;
    for (std::size_t h = 0; h < holes.size(); ++h) {
      const bool s = geometry::LocatePoint(start, holes[h]) == PointLocation::kInside;
      const bool g = geometry::LocatePoint(goal, holes[h]) == PointLocation::kInside;
      if (s != g) return Separation{Separation::Kind::kHole, i, h, s, {}};
    }
  }
  return std::nullopt;
}

// A proof through the frame: the C-obstacles united with the ring between
// the frame's box and one twice its size, so that every C-obstacle reaching
// the box's edge joins that ring. The free space of the box lies in the
// holes of the joined polygon; endpoints strictly inside different holes
// are walled apart. On the union's failure (deadline, limits), no proof.
std::optional<Separation> SeparateByBounds(const geometry::PolygonSet& c_obstacles,
                                           const geometry::Box2& box, const Point2& start,
                                           const Point2& goal, const geometry::Deadline& deadline) {
  using geometry::PointLocation;
  const double m = std::max(box.x1 - box.x0, box.y1 - box.y0);
  geometry::PolygonWithHoles frame_ring{
      {{box.x0 - m, box.y0 - m},
       {box.x1 + m, box.y0 - m},
       {box.x1 + m, box.y1 + m},
       {box.x0 - m, box.y1 + m}},
      {{{box.x0, box.y0}, {box.x0, box.y1}, {box.x1, box.y1}, {box.x1, box.y0}}}};
  std::vector<geometry::PolygonWithHoles> all = c_obstacles;
  all.push_back(std::move(frame_ring));
  geometry::MinkowskiOptions options;
  options.deadline = deadline;
  const auto united = geometry::UnionPolygons(all, options);
  if (!united.ok()) return std::nullopt;
  const Point2 outside{box.x0 - m / 2, box.y0 - m / 2};
  for (const geometry::PolygonWithHoles& p : united.value()) {
    if (geometry::LocatePoint(outside, p.outer) != PointLocation::kInside) continue;
    int start_hole = -1, goal_hole = -1;
    for (std::size_t h = 0; h < p.holes.size(); ++h) {
      if (geometry::LocatePoint(start, p.holes[h]) == PointLocation::kInside) start_hole = int(h);
      if (geometry::LocatePoint(goal, p.holes[h]) == PointLocation::kInside) goal_hole = int(h);
    }
    if (start_hole < 0 || goal_hole < 0 || start_hole == goal_hole) return std::nullopt;
    Separation s;
    s.kind = Separation::Kind::kBounds;
    s.start_inside = true;
    s.region = p.holes[start_hole];
    return s;
  }
  return std::nullopt;
}

// A no_path of the exact search, proven when the frame walls the endpoints
// apart: complete_to gives way to the proof.
PathPlan ProveNoPath(const PolygonGrid2& space, const PlanQuery<Point2>& q, PathPlan out) {
  if (out.status != PlanStatus::kNoPath) return out;
  if (auto proof =
          SeparateByBounds(space.c_obstacles, FrameBox(space.frame), q.start, q.goal, q.deadline)) {
    out.proof = std::move(proof);
    out.complete_to = 0;
  }
  return out;
}

}  // namespace

PathPlan Plan(const PolygonGrid2& space, const PlanQuery<Point2>& q) {
  const GridFrame& f = space.frame;
  const bool exact = q.search == Search::kExact;
  PathPlan out;
  out.answered_by = q.search;
  out.cells = exact ? 0 : size_t(f.width) * f.height;
  if (exact && space.paths == nullptr) return out;
  if (!Begin(space, q.start, q.goal, out)) return out;
  if (space.paths != nullptr && (exact || q.refine)) {
    // Cheaper than any search, and it settles the question.
    if (auto proof = Separate(space.c_obstacles, q.start, q.goal)) {
      out.proof = proof;
      return out;
    }
  }
  if (exact) return ProveNoPath(space, q, PlanExact(space, q, out));
  out = PlanOnGrid(space, q, out);
  if (space.paths == nullptr || !q.refine) return out;
  if (out.status == PlanStatus::kNoPath) {
    if (out.complete_to <= q.complete_to) return out;  // as complete as asked
    return ProveNoPath(space, q, PlanExact(space, q, out));
  }
  if (out.status == PlanStatus::kFound) {
    out.path = space.paths->Tighten(std::move(out.path), q.deadline);
    Finish(space, out);
  }
  return out;
}

}  // namespace cspace::planner
