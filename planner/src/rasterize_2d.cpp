#include "cspace/planner/rasterize_2d.h"

#include <algorithm>
#include <cmath>

#include "cspace/geometry/predicates_2d.h"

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

}  // namespace

OccupancyGrid RasterizeConservative(const geometry::PolygonSet& polygons, const GridFrame& f) {
  OccupancyGrid grid(f.width, f.height);
  const double r = f.resolution, margin = 1e-7 * r;
  auto col = [&](double x) { return static_cast<int>(std::floor((x - f.origin.x) / r)); };
  auto row = [&](double y) { return static_cast<int>(std::floor((y - f.origin.y) / r)); };
  std::vector<std::vector<double>> crossings(f.height);
  for (const Ring* ring : AllRings(polygons)) {
    const size_t n = ring->size();
    for (size_t k = 0; k < n; ++k) {
      const Point2& a = (*ring)[k];
      const Point2& b = (*ring)[(k + 1) % n];
      // Cells the edge may touch, column by column.
      const int c0 = std::max(0, col(std::min(a.x, b.x) - margin));
      const int c1 = std::min(f.width - 1, col(std::max(a.x, b.x) + margin));
      for (int c = c0; c <= c1; ++c) {
        double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
        if (a.x != b.x) {
          const double xa = std::max(f.origin.x + c * r - margin, std::min(a.x, b.x));
          const double xb = std::min(f.origin.x + (c + 1) * r + margin, std::max(a.x, b.x));
          if (xa > xb) continue;
          const double ya = a.y + (xa - a.x) / (b.x - a.x) * (b.y - a.y);
          const double yb = a.y + (xb - a.x) / (b.x - a.x) * (b.y - a.y);
          lo = std::max(lo, std::min(ya, yb));
          hi = std::min(hi, std::max(ya, yb));
        }
        for (int j = std::max(0, row(lo - margin)), j1 = std::min(f.height - 1, row(hi + margin));
             j <= j1; ++j) {
          grid.SetBlocked(c, j, true);
        }
      }
      // Crossings with the rows' centre lines (half-open in y) for the fill.
      const double ylo = std::min(a.y, b.y), yhi = std::max(a.y, b.y);
      for (int j = std::max(0, row(ylo)), j1 = std::min(f.height - 1, row(yhi)); j <= j1; ++j) {
        const double yc = f.origin.y + (j + 0.5) * r;
        if (ylo <= yc && yc < yhi)
          crossings[j].push_back(a.x + (yc - a.y) / (b.y - a.y) * (b.x - a.x));
      }
    }
  }
  // Centres inside (even-odd over all rings of the disjoint polygons).
  for (int j = 0; j < f.height; ++j) {
    std::vector<double>& xs = crossings[j];
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - f.origin.x) / r - 0.5)));
      const int c1 =
          std::min(f.width - 1, static_cast<int>(std::floor((xs[k + 1] - f.origin.x) / r - 0.5)));
      for (int c = c0; c <= c1; ++c) grid.SetBlocked(c, j, true);
    }
  }
  return grid;
}

bool SegmentHitsPolygons(const Point2& p, const Point2& q, const geometry::PolygonSet& set) {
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
  for (const auto& poly : set) {
    if (hits_ring(poly.outer)) return true;
    for (const Ring& h : poly.holes) {
      if (hits_ring(h)) return true;
    }
    // No boundary contact: the segment is wholly inside or outside; p decides.
    if (geometry::LocatePoint(p, poly.outer) != geometry::PointLocation::kInside) continue;
    bool in_hole = false;
    for (const Ring& h : poly.holes)
      in_hole |= geometry::LocatePoint(p, h) == geometry::PointLocation::kInside;
    if (!in_hole) return true;
  }
  return false;
}

PathPlan PlanOnCspaceGrid(const geometry::PolygonSet& c_obstacles, const OccupancyGrid& grid,
                          const GridFrame& f, Point2 start, Point2 goal,
                          const geometry::Deadline& deadline) {
  PathPlan out;
  out.cells = size_t(f.width) * f.height;
  auto cell_of = [&](const Point2& p) {
    return GridCell{static_cast<int>(std::floor((p.x - f.origin.x) / f.resolution)),
                    static_cast<int>(std::floor((p.y - f.origin.y) / f.resolution))};
  };
  const GridCell s = cell_of(start), g = cell_of(goal);
  if (!grid.Inside(s.x, s.y) || !grid.Inside(g.x, g.y)) {
    out.status = PlanStatus::kOutOfBounds;
    return out;
  }
  if (grid.Blocked(s.x, s.y) || SegmentHitsPolygons(start, start, c_obstacles)) {
    out.status = PlanStatus::kStartInCollision;
    return out;
  }
  if (grid.Blocked(g.x, g.y) || SegmentHitsPolygons(goal, goal, c_obstacles)) {
    out.status = PlanStatus::kGoalInCollision;
    return out;
  }
  const GridPlan plan = GridAStar(grid, s, g, deadline);
  out.status = plan.status;
  out.expanded = plan.expanded;
  if (plan.status != PlanStatus::kFound) return out;
  out.path.push_back(start);
  for (const GridCell& c : plan.path) out.path.push_back(f.Center(c.x, c.y));
  out.path.push_back(goal);
  out.path.erase(std::unique(out.path.begin(), out.path.end()), out.path.end());
  // Each segment stays in free closed cells, so it cannot meet a C-obstacle;
  // the exact check makes that a verified fact rather than an assumption.
  for (size_t k = 1; k < out.path.size(); ++k) {
    if (SegmentHitsPolygons(out.path[k - 1], out.path[k], c_obstacles)) {
      out.status = PlanStatus::kNoPath;
      out.path.clear();
      out.length = 0;
      return out;
    }
    out.length += std::hypot(out.path[k].x - out.path[k - 1].x, out.path[k].y - out.path[k - 1].y);
  }
  return out;
}

}  // namespace cspace::planner
