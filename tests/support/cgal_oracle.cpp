#include "cgal_oracle.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include "cspace/geometry/ring_cleanup_2d.h"

#include <mpfr.h>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace cspace::testing {

int OracleCrossSign(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                    const geometry::Point2& d) {
  using FT = CGAL::Epeck::FT;
  const FT l = (FT(b.x) - FT(a.x)) * (FT(d.y) - FT(c.y));
  const FT r = (FT(b.y) - FT(a.y)) * (FT(d.x) - FT(c.x));
  return static_cast<int>(CGAL::sign(l - r));
}

int OracleOrient3d(const geometry::Point3& a, const geometry::Point3& b, const geometry::Point3& c,
                   const geometry::Point3& d) {
  using FT = CGAL::Epeck::FT;
  const FT ax = FT(b.x) - FT(a.x), ay = FT(b.y) - FT(a.y), az = FT(b.z) - FT(a.z);
  const FT bx = FT(c.x) - FT(a.x), by = FT(c.y) - FT(a.y), bz = FT(c.z) - FT(a.z);
  const FT cx = FT(d.x) - FT(a.x), cy = FT(d.y) - FT(a.y), cz = FT(d.z) - FT(a.z);
  return static_cast<int>(
      CGAL::sign(ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)));
}

int OracleDotSign(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                  const geometry::Point2& d) {
  using FT = CGAL::Epeck::FT;
  const FT l = (FT(b.x) - FT(a.x)) * (FT(d.x) - FT(c.x));
  const FT r = (FT(b.y) - FT(a.y)) * (FT(d.y) - FT(c.y));
  return static_cast<int>(CGAL::sign(l + r));
}
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonHoles = CGAL::Polygon_with_holes_2<Kernel>;

Polygon ToCgal(const geometry::Ring& ring) {
  Polygon p;
  for (const geometry::Point2& v : ring) p.push_back(Point(v.x, v.y));
  return p;
}

PolygonHoles ToCgal(const geometry::PolygonWithHoles& poly) {
  PolygonHoles out(ToCgal(poly.outer));
  for (const geometry::Ring& h : poly.holes) out.add_hole(ToCgal(h));
  return out;
}

std::size_t NonCollinearVertices(const Polygon& p) {
  const std::size_t n = p.size();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!CGAL::collinear(p[(i + n - 1) % n], p[i], p[(i + 1) % n])) ++count;
  }
  return count;
}

}  // namespace

OracleSum CgalMinkowskiSum(const geometry::PolygonWithHoles& a, const geometry::PolygonWithHoles& b,
                           double* sum_seconds) {
  const PolygonHoles ca = ToCgal(a), cb = ToCgal(b);
  const auto start = std::chrono::steady_clock::now();
  const PolygonHoles sum = a.holes.empty() && b.holes.empty()
                               ? CGAL::minkowski_sum_2(ca.outer_boundary(), cb.outer_boundary())
                               : CGAL::minkowski_sum_2(ca, cb);
  if (sum_seconds != nullptr) {
    *sum_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  OracleSum out;
  out.components = 1;
  Kernel::FT area = sum.outer_boundary().area();
  out.outer_vertices = NonCollinearVertices(sum.outer_boundary());
  out.vertices = out.outer_vertices;
  for (auto h = sum.holes_begin(); h != sum.holes_end(); ++h) {
    area -= CGAL::abs(h->area());
    out.vertices += NonCollinearVertices(*h);
    ++out.holes;
  }
  out.area = CGAL::to_double(area);
  return out;
}

namespace {

double Nearest(const Kernel::FT& v) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, CGAL::exact(v).get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

// Whether the ring, its exact vertices rounded to nearest doubles, collapses.
template <class Ring>
bool Collapses(const Ring& ring) {
  geometry::Ring rounded;
  for (auto v = ring.vertices_begin(); v != ring.vertices_end(); ++v) {
    rounded.push_back({Nearest(v->x()), Nearest(v->y())});
  }
  return geometry::RemoveDegeneracies(rounded).size() < 3;
}

Kernel::FT SetArea(const CGAL::Polygon_set_2<Kernel>& set) {
  std::vector<PolygonHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  Kernel::FT area = 0;
  for (const PolygonHoles& p : parts) {
    area += CGAL::abs(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) area -= CGAL::abs(h->area());
  }
  return area;
}

}  // namespace

OracleComparison CompareWithCgal(const geometry::PolygonWithHoles& a,
                                 const geometry::PolygonWithHoles& b,
                                 const geometry::PolygonSet& ours) {
  OracleComparison out;
  const PolygonHoles ca = ToCgal(a), cb = ToCgal(b);
  const auto start = std::chrono::steady_clock::now();
  const PolygonHoles sum = CGAL::minkowski_sum_2(ca, cb);
  out.cgal_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cgal_components = 1;
  out.cgal_holes = sum.number_of_holes();
  CGAL::Polygon_set_2<Kernel> theirs(sum);
  out.cgal_area = CGAL::to_double(SetArea(theirs));
  out.cgal_collapsed.first = Collapses(sum.outer_boundary());
  for (auto h = sum.holes_begin(); h != sum.holes_end(); ++h)
    out.cgal_collapsed.second += Collapses(*h);
  CGAL::Polygon_set_2<Kernel> mine;
  std::vector<PolygonHoles> our_parts;
  for (const geometry::PolygonWithHoles& p : ours) {
    our_parts.push_back(ToCgal(p));
    mine.join(our_parts.back());
    out.our_holes += p.holes.size();
  }
  out.our_components = ours.size();
  theirs.symmetric_difference(mine);
  out.symmetric_difference_area = CGAL::to_double(SetArea(theirs));
  return out;
}

double SymmetricDifferenceArea(const geometry::PolygonSet& x, const geometry::PolygonSet& y) {
  CGAL::Polygon_set_2<Kernel> sx, sy;
  for (const geometry::PolygonWithHoles& p : x) sx.join(ToCgal(p));
  for (const geometry::PolygonWithHoles& p : y) sy.join(ToCgal(p));
  sx.symmetric_difference(sy);
  return CGAL::to_double(SetArea(sx));
}

bool CgalInSum(const geometry::PolygonWithHoles& a, const geometry::PolygonWithHoles& b,
               geometry::Point2 x) {
  // x - b, exactly: negate b's coordinates (exact) and translate in Epeck.
  const Kernel::Vector_2 shift(x.x, x.y);
  auto moved = [&](const geometry::Ring& ring) {
    Polygon p;
    for (const geometry::Point2& v : ring) p.push_back(Point(-v.x, -v.y) + shift);
    return p;
  };
  PolygonHoles xb(moved(b.outer));
  for (const geometry::Ring& h : b.holes) xb.add_hole(moved(h));
  // Negation reverses no orientation (a point reflection is a rotation).
  return CGAL::do_intersect(ToCgal(a), xb);
}

double DifferenceArea(const geometry::PolygonSet& x, const geometry::PolygonSet& y) {
  CGAL::Polygon_set_2<Kernel> sx, sy;
  for (const geometry::PolygonWithHoles& p : x) sx.join(ToCgal(p));
  for (const geometry::PolygonWithHoles& p : y) sy.join(ToCgal(p));
  sx.difference(sy);
  return CGAL::to_double(SetArea(sx));
}

namespace {

using Segment = Kernel::Segment_2;

// Closed membership: in or on the outer ring and in no hole's inside.
bool InClosed(const PolygonHoles& poly, const Point& x) {
  if (poly.outer_boundary().bounded_side(x) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (auto h = poly.holes_begin(); h != poly.holes_end(); ++h) {
    if (h->bounded_side(x) == CGAL::ON_BOUNDED_SIDE) return false;
  }
  return true;
}

std::vector<Segment> Edges(const PolygonHoles& poly) {
  std::vector<Segment> out;
  auto add = [&out](const Polygon& ring) {
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) out.push_back(*e);
  };
  add(poly.outer_boundary());
  for (auto h = poly.holes_begin(); h != poly.holes_end(); ++h) add(*h);
  return out;
}

bool Meet(const PolygonHoles& a, const PolygonHoles& b) {
  const std::vector<Segment> ea = Edges(a), eb = Edges(b);
  for (const Segment& s : ea) {
    for (const Segment& t : eb) {
      if (CGAL::do_intersect(s, t)) return true;
    }
  }
  return InClosed(b, ea.front().source()) || InClosed(a, eb.front().source());
}

bool SegmentMeets(const Segment& s, const PolygonHoles& poly) {
  for (const Segment& t : Edges(poly)) {
    if (CGAL::do_intersect(s, t)) return true;
  }
  return InClosed(poly, s.source());
}

PolygonHoles Placed(const geometry::PolygonWithHoles& robot, const Kernel::Vector_2& at) {
  auto ring = [&at](const geometry::Ring& r) {
    Polygon p;
    for (const geometry::Point2& v : r) p.push_back(Point(v.x, v.y) + at);
    return p;
  };
  PolygonHoles out(ring(robot.outer));
  for (const geometry::Ring& h : robot.holes) out.add_hole(ring(h));
  return out;
}

std::vector<PolygonHoles> ToCgal(const geometry::PolygonSet& set) {
  std::vector<PolygonHoles> out;
  for (const geometry::PolygonWithHoles& p : set) out.push_back(ToCgal(p));
  return out;
}

}  // namespace

bool CgalPlacedMeets(const geometry::PolygonWithHoles& robot, geometry::Point2 at,
                     const geometry::PolygonSet& obstacles) {
  const PolygonHoles placed = Placed(robot, Kernel::Vector_2(at.x, at.y));
  for (const PolygonHoles& o : ToCgal(obstacles)) {
    if (Meet(placed, o)) return true;
  }
  return false;
}

bool CgalSweepMeets(const geometry::PolygonWithHoles& robot, geometry::Point2 a, geometry::Point2 b,
                    const geometry::PolygonSet& obstacles) {
  const Kernel::Vector_2 va(a.x, a.y), vb(b.x, b.y), d = vb - va;
  const std::vector<PolygonHoles> obs = ToCgal(obstacles);
  const PolygonHoles at_a = Placed(robot, va), at_b = Placed(robot, vb);
  std::vector<PolygonHoles> pieces{at_a, at_b};
  std::vector<Segment> tracks;
  for (const Segment& e : Edges(at_a)) {
    tracks.push_back(Segment(e.source(), e.source() + d));
    if (CGAL::collinear(e.source(), e.target(), e.source() + d)) continue;
    Polygon p;
    for (const Point& v : {e.source(), e.target(), e.target() + d, e.source() + d}) p.push_back(v);
    pieces.push_back(PolygonHoles(p));
  }
  for (const PolygonHoles& o : obs) {
    for (const PolygonHoles& piece : pieces) {
      if (Meet(piece, o)) return true;
    }
    for (const Segment& t : tracks) {
      if (SegmentMeets(t, o)) return true;
    }
  }
  return false;
}

geometry::PolygonWithHoles Turned(const geometry::PolygonWithHoles& robot, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  geometry::PolygonWithHoles out;
  for (const geometry::Point2& p : robot.outer)
    out.outer.push_back({c * p.x - s * p.y, s * p.x + c * p.y});
  return out;
}

}  // namespace cspace::testing
