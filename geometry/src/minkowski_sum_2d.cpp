#include "cspace/geometry/minkowski_sum_2d.h"

#include <algorithm>
#include <cmath>

#include "convolution_2d.h"
#include "cspace/geometry/convex_sum_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "interior_prune_2d.h"
#include "segment_arrangement_2d.h"
#include "winding_trim.h"

namespace cspace::geometry {
namespace {

// Collinear vertices carry no arc of the Gauss map; dropping them keeps the
// convolution free of zero-length arcs. Exact.
Ring WithoutCollinear(const Ring& r) {
  Ring out;
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    if (Orientation(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) != 0) out.push_back(r[i]);
  }
  return out;
}

PolygonWithHoles WithoutCollinear(const PolygonWithHoles& p) {
  PolygonWithHoles out{WithoutCollinear(p.outer), {}};
  for (const Ring& h : p.holes) out.holes.push_back(WithoutCollinear(h));
  return out;
}

// True when no translate of a region with outer ring `other` fits strictly
// inside `hole`: the other's box is at least as wide or as tall (exact), or
// its area is no smaller, up to a relative margin that only errs towards
// filling.
bool CannotContain(const Ring& hole, const Ring& other) {
  const Box2 h = BoundingBox(hole), o = BoundingBox(other);
  if (o.x1 - o.x0 >= h.x1 - h.x0 || o.y1 - o.y0 >= h.y1 - h.y0) return true;
  return std::fabs(SignedArea(hole)) <= std::fabs(SignedArea(other)) * (1.0 + 1e-9);
}

// Baram et al.: holes of p that cannot contain q change nothing in p (+) q.
PolygonWithHoles FillSmallHoles(const PolygonWithHoles& p, const Ring& q_outer, size_t* filled) {
  PolygonWithHoles out{p.outer, {}};
  for (const Ring& h : p.holes) {
    if (CannotContain(h, q_outer)) {
      ++*filled;
    } else {
      out.holes.push_back(h);
    }
  }
  return out;
}

std::vector<const Ring*> Rings(const PolygonWithHoles& p) {
  std::vector<const Ring*> rings = {&p.outer};
  for (const Ring& h : p.holes) rings.push_back(&h);
  return rings;
}

}  // namespace

Result<MinkowskiSum2> MinkowskiSum(const PolygonWithHoles& a, const PolygonWithHoles& b,
                                   const MinkowskiOptions& options) {
  MinkowskiSum2 out;
  if (a.holes.empty() && b.holes.empty() && IsConvex(a.outer) && IsConvex(b.outer)) {
    auto sum = ConvexMinkowskiSum(a, b);
    if (!sum.ok()) return sum.error();
    out.stats.convex_path = true;
    out.stats.convolution_segments = a.outer.size() + b.outer.size();
    out.area = Area(sum.value());
    out.polygons.push_back(std::move(sum).value());
    return out;
  }
  const PolygonWithHoles pa =
      FillSmallHoles(WithoutCollinear(a), WithoutCollinear(b.outer), &out.stats.filled_holes);
  const PolygonWithHoles pb =
      FillSmallHoles(WithoutCollinear(b), WithoutCollinear(a.outer), &out.stats.filled_holes);
  // The reduced convolution of every pair of rings but hole x hole (Baram et
  // al.: those never reach the boundary) builds the arrangement; the full
  // convolution of all pairs decides the faces the reduced one leaves open.
  std::vector<internal::OrientedSegment> reduced;
  internal::FullConvolution full;
  std::size_t full_count = 0;
  const std::vector<const Ring*> rings_a = Rings(pa), rings_b = Rings(pb);
  for (size_t i = 0; i < rings_a.size(); ++i) {
    for (size_t j = 0; j < rings_b.size(); ++j) {
      full.AddRings(*rings_a[i], *rings_b[j]);
      if (!internal::AppendReducedConvolution(*rings_a[i], *rings_b[j],
                                              options.max_convolution_segments, options.deadline,
                                              full_count, i > 0 && j > 0 ? nullptr : &reduced)) {
        if (options.deadline.Expired()) return Error{Status::kCancelled, "the deadline passed", {}};
        return Error{Status::kLimitExceeded,
                     "the convolution has more than " +
                         std::to_string(options.max_convolution_segments) + " segments",
                     {},
                     Limit::kConvolutionSegments};
      }
    }
  }
  // Counted once made: the segment budget bounds them meanwhile.
  const std::size_t bytes = reduced.size() * sizeof(internal::OrientedSegment);
  if (auto refused = TakeMemory(options.memory, bytes, options.deadline)) return *refused;
  out.stats.convolution_segments = reduced.size();
  out.stats.full_convolution_segments = full_count;
  out.stats.pruned_segments = internal::PruneInteriorSegments(
      rings_a, rings_b, options.prune_budget, options.deadline, reduced,
      internal::PruneBands(reduced.size(), options.threads));
  if (options.deadline.Expired()) return Error{Status::kCancelled, "the deadline passed", {}};
  auto set = internal::TrimSegments(reduced, &full, options, &out.stats);
  if (!set.ok()) return set.error();
  out.polygons = std::move(set).value();
  out.area = Area(out.polygons);
  return out;
}

namespace {

Result<PolygonSet> RegionOfCycles(const std::vector<const Ring*>& cycles,
                                  const MinkowskiOptions& options) {
  std::vector<internal::OrientedSegment> segments;
  for (const Ring* r : cycles) {
    for (size_t i = 0; i < r->size(); ++i) {
      const Point2& u = (*r)[i];
      const Point2& v = (*r)[(i + 1) % r->size()];
      if (!(u == v)) segments.push_back({internal::FromPoint(u), internal::FromPoint(v)});
    }
  }
  MinkowskiStats stats;
  return internal::TrimSegments(segments, nullptr, options, &stats);
}

}  // namespace

Result<PolygonSet> WindingRegion(const std::vector<Ring>& cycles, const MinkowskiOptions& options) {
  std::vector<const Ring*> rings;
  for (const Ring& r : cycles) rings.push_back(&r);
  return RegionOfCycles(rings, options);
}

Result<PolygonSet> UnionPolygons(const std::vector<PolygonWithHoles>& polygons,
                                 const MinkowskiOptions& options) {
  std::vector<const Ring*> rings;
  for (const PolygonWithHoles& p : polygons) {
    for (const Ring* r : Rings(p)) rings.push_back(r);
  }
  return RegionOfCycles(rings, options);
}

}  // namespace cspace::geometry
