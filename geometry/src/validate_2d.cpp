#include "cspace/geometry/validate_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/index_math.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "ring_sweep_2d.h"

namespace cspace::geometry {
namespace {

// A ring after duplicate removal, with each kept vertex's input index.
struct CleanRing {
  Ring points;
  std::vector<int> source;
};

std::string RingName(int ring) {
  return ring == Location::kOuterRing ? "outer ring" : "hole " + std::to_string(ring);
}

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Error MakeError(Status status, std::string message, std::vector<Location> where) {
  return Error{status, std::move(message), std::move(where)};
}

// Coordinates first: every later predicate assumes finite, bounded input.
std::optional<Error> CheckCoordinates(const Ring& ring, int ring_id, int input_id) {
  for (size_t i = 0; i < ring.size(); ++i) {
    for (double v : {ring[i].x, ring[i].y}) {
      if (!std::isfinite(v)) {
        return MakeError(
            Status::kNonFiniteCoordinate,
            RingName(ring_id) + ": vertex " + std::to_string(i) + " has a non-finite coordinate",
            {{input_id, ring_id, static_cast<int>(i)}});
      }
      if (std::fabs(v) > kMaxCoordinate) {
        return MakeError(Status::kCoordinateTooLarge,
                         RingName(ring_id) + ": vertex " + std::to_string(i) + " coordinate " +
                             Fmt(v) + " exceeds the limit 1e100 in magnitude",
                         {{input_id, ring_id, static_cast<int>(i)}});
      }
    }
  }
  return std::nullopt;
}

// Removes consecutive duplicates, cyclically (a repeated closing vertex too).
CleanRing RemoveDuplicates(const Ring& ring) {
  CleanRing out;
  out.points.reserve(ring.size());
  out.source.reserve(ring.size());
  for (size_t i = 0; i < ring.size(); ++i) {
    if (!out.points.empty() && out.points.back() == ring[i]) continue;
    out.points.push_back(ring[i]);
    out.source.push_back(static_cast<int>(i));
  }
  while (out.points.size() > 1 && out.points.back() == out.points.front()) {
    out.points.pop_back();
    out.source.pop_back();
  }
  return out;
}

std::optional<Error> CheckRingShape(const CleanRing& ring, int ring_id, int input_id) {
  if (ring.points.size() < 3) {
    return MakeError(Status::kTooFewVertices,
                     RingName(ring_id) + " has " + std::to_string(ring.points.size()) +
                         " distinct vertices; at least 3 are needed",
                     {{input_id, ring_id, -1}});
  }
  const Point2& p0 = ring.points[0];
  const Point2& p1 = ring.points[1];
  const bool collinear = std::all_of(ring.points.begin() + 2, ring.points.end(),
                                     [&](const Point2& p) { return Orientation(p0, p1, p) == 0; });
  if (collinear) {
    return MakeError(Status::kZeroArea,
                     RingName(ring_id) + " has zero area: all its vertices are collinear",
                     {{input_id, ring_id, -1}});
  }
  return std::nullopt;
}

std::string EdgeName(const CleanRing& ring, int edge) {
  const int n = static_cast<int>(ring.points.size());
  return "edge " + std::to_string(ring.source[edge]) + " (vertex " +
         std::to_string(ring.source[edge]) + " to " + std::to_string(ring.source[(edge + 1) % n]) +
         ")";
}

// ring_ids: -1 for the outer ring, then the hole indices.
std::optional<Error> CheckContacts(const std::vector<CleanRing>& rings, int input_id) {
  std::vector<internal::RingEdge> edges;
  std::size_t total = 0;
  for (const CleanRing& ring : rings) total += ring.points.size();
  edges.reserve(total);
  for (size_t r = 0; r < rings.size(); ++r) {
    const Ring& pts = rings[r].points;
    const int n = static_cast<int>(pts.size());
    for (int i = 0; i < n; ++i) {
      edges.push_back(
          internal::RingEdge::Of(pts[i], pts[(i + 1) % n], static_cast<int>(r) - 1, i, n));
    }
  }
  const auto hit = internal::FindForbiddenContact(edges);
  if (!hit) return std::nullopt;
  internal::RingEdge e = edges[hit->first];
  internal::RingEdge f = edges[hit->second];
  if (f.ring < e.ring) std::swap(e, f);  // the outer ring (-1) first
  const CleanRing& re = rings[e.ring + 1];
  const CleanRing& rf = rings[f.ring + 1];
  const char* how = hit->contact == SegmentContact::kCross     ? "cross"
                    : hit->contact == SegmentContact::kOverlap ? "overlap"
                                                               : "touch";
  std::vector<Location> where = {{input_id, e.ring, re.source[e.index]},
                                 {input_id, f.ring, rf.source[f.index]}};
  if (e.ring == f.ring) {
    return MakeError(Status::kSelfIntersection,
                     RingName(e.ring) + " is self-intersecting: " + EdgeName(re, e.index) +
                         " and " + EdgeName(rf, f.index) + " " + how,
                     std::move(where));
  }
  const Status status =
      e.ring == Location::kOuterRing ? Status::kHoleNotInside : Status::kHolesIntersect;
  return MakeError(status,
                   RingName(e.ring) + " " + EdgeName(re, e.index) + " and " + RingName(f.ring) +
                       " " + EdgeName(rf, f.index) + " " + how,
                   std::move(where));
}

// With no contacts left, rings are disjoint, so one vertex decides nesting.
std::optional<Error> CheckNesting(const std::vector<CleanRing>& rings, int input_id) {
  const Ring& outer = rings[0].points;
  // Horizontal slabs of the outer ring's edges: a point's winding number
  // only involves the edges that cross its slab.
  const size_t n = outer.size();
  const int slabs = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  double y0 = outer[0].y, y1 = outer[0].y;
  for (const Point2& p : outer) {
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double sh = (y1 - y0) / slabs;
  auto slab = [&](double y) { return sh > 0 ? FloorIndex((y - y0) / sh, 0, slabs - 1) : 0; };
  std::vector<Ring> slab_edges(slabs);  // pairs of points: edge i is [2i, 2i+1]
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = outer[i];
    const Point2& b = outer[(i + 1) % n];
    for (int k = slab(std::min(a.y, b.y)); k <= slab(std::max(a.y, b.y)); ++k) {
      slab_edges[k].push_back(a);
      slab_edges[k].push_back(b);
    }
  }
  auto inside_outer = [&](const Point2& p) {
    // Winding number over the slab's edges only (Sunday's crossing rule, exact).
    const Ring& e = slab_edges[slab(p.y)];
    int winding = 0;
    for (size_t i = 0; i + 1 < e.size(); i += 2) {
      const Point2& a = e[i];
      const Point2& b = e[i + 1];
      if (a.y <= p.y) {
        if (b.y > p.y && Orientation(a, b, p) > 0) ++winding;
      } else if (b.y <= p.y && Orientation(a, b, p) < 0) {
        --winding;
      }
    }
    return winding != 0;
  };
  for (size_t h = 1; h < rings.size(); ++h) {
    // No ring touches another here, so a hole vertex is never on the outer ring.
    if (!inside_outer(rings[h].points[0])) {
      const int hole = static_cast<int>(h) - 1;
      return MakeError(Status::kHoleNotInside, RingName(hole) + " lies outside the outer ring",
                       {{input_id, hole, -1}});
    }
  }
  // Hole h nests in hole k only if h's first vertex is in k's box: bucket the
  // boxes on a grid so that each hole is tested against few others.
  const size_t holes = rings.size() - 1;
  if (holes < 2) return std::nullopt;
  std::vector<Box2> boxes(holes);
  Box2 all{kMaxCoordinate, kMaxCoordinate, -kMaxCoordinate, -kMaxCoordinate};
  for (size_t h = 0; h < holes; ++h) {
    boxes[h] = BoundingBox(rings[h + 1].points);
    all = {std::min(all.x0, boxes[h].x0), std::min(all.y0, boxes[h].y0),
           std::max(all.x1, boxes[h].x1), std::max(all.y1, boxes[h].y1)};
  }
  const int g = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(holes))));
  const BucketGrid grid = BucketGrid::Over(all, g, g);
  std::vector<std::pair<uint32_t, uint32_t>> entries;
  for (size_t k = 0; k < holes; ++k) {
    grid.ForCellsOfBox(boxes[k], [&](int c, int r) {
      entries.push_back({static_cast<uint32_t>(grid.Cell(c, r)), static_cast<uint32_t>(k)});
    });
  }
  const CellBuckets cells(grid.Cells(), entries);
  for (size_t h = 0; h < holes; ++h) {
    const Point2& p = rings[h + 1].points[0];
    for (const uint32_t k : cells.Items(grid.Cell(grid.ColIn(p.x), grid.RowIn(p.y)))) {
      if (k == h || p.x < boxes[k].x0 || p.x > boxes[k].x1 || p.y < boxes[k].y0 ||
          p.y > boxes[k].y1 || LocatePoint(p, rings[k + 1].points) != PointLocation::kInside) {
        continue;
      }
      const int inner = static_cast<int>(h), outer_hole = static_cast<int>(k);
      return MakeError(Status::kHolesIntersect,
                       RingName(inner) + " lies inside " + RingName(outer_hole),
                       {{input_id, inner, -1}, {input_id, outer_hole, -1}});
    }
  }
  return std::nullopt;
}

}  // namespace

int RingOrientation(const Ring& ring) {
  const size_t n = ring.size();
  size_t m = 0;
  for (size_t i = 1; i < n; ++i) {
    if (LexLess(ring[i], ring[m])) m = i;
  }
  return Orientation(ring[(m + n - 1) % n], ring[m], ring[(m + 1) % n]);
}

bool IsConvex(const Ring& ring) {
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    if (Orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) < 0) return false;
  }
  return true;
}

bool IsStrictlyConvexSimple(const Ring& ring) {
  const size_t n = ring.size();
  if (n < 3) return false;
  const int turn = Orientation(ring[n - 1], ring[0], ring[1]);
  if (turn == 0) return false;
  size_t wraps = 0;
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    const Point2& c = ring[(i + 2) % n];
    if (Orientation(a, b, c) != turn) return false;
    // Turning left by less than pi, the next edge's polar angle is larger
    // unless the turn crosses angle 0: each such wrap is one turn round.
    const int order = ComparePolarAngle(a, b, b, c);
    wraps += turn > 0 ? order > 0 : order < 0;
  }
  return wraps == 1;
}

Result<PolygonWithHoles> ValidatePolygon(const PolygonWithHoles& input, int input_id) {
  if (auto err = CheckCoordinates(input.outer, Location::kOuterRing, input_id)) return *err;
  for (size_t h = 0; h < input.holes.size(); ++h) {
    if (auto err = CheckCoordinates(input.holes[h], static_cast<int>(h), input_id)) return *err;
  }
  std::vector<CleanRing> rings;
  rings.reserve(input.holes.size() + 1);
  rings.push_back(RemoveDuplicates(input.outer));
  for (const Ring& hole : input.holes) rings.push_back(RemoveDuplicates(hole));
  for (size_t r = 0; r < rings.size(); ++r) {
    if (auto err = CheckRingShape(rings[r], static_cast<int>(r) - 1, input_id)) return *err;
  }
  // A lone strictly convex ring that goes round once is simple: no sweep.
  const bool convex = rings.size() == 1 && IsStrictlyConvexSimple(rings[0].points);
  if (!convex) {
    if (auto err = CheckContacts(rings, input_id)) return *err;
    if (auto err = CheckNesting(rings, input_id)) return *err;
  }

  PolygonWithHoles out;
  out.outer = std::move(rings[0].points);
  if (RingOrientation(out.outer) < 0) std::reverse(out.outer.begin(), out.outer.end());
  for (size_t r = 1; r < rings.size(); ++r) {
    Ring hole = std::move(rings[r].points);
    if (RingOrientation(hole) > 0) std::reverse(hole.begin(), hole.end());
    out.holes.push_back(std::move(hole));
  }
  return out;
}

}  // namespace cspace::geometry
