#include "cspace/geometry/convex_sum_2d.h"

#include <cstdio>
#include <optional>
#include <string>

#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"

namespace cspace::geometry {
namespace {

// The lowest vertex, leftmost among the lowest: its outgoing edge has the
// smallest polar angle of a counter-clockwise convex ring.
size_t BottomLeft(const Ring& r) {
  size_t best = 0;
  for (size_t i = 1; i < r.size(); ++i) {
    if (r[i].y < r[best].y || (r[i].y == r[best].y && r[i].x < r[best].x)) best = i;
  }
  return best;
}

std::optional<Error> CheckConvex(const PolygonWithHoles& p, int input) {
  if (!p.holes.empty()) {
    return Error{Status::kNotConvex,
                 "polygon has holes, so it is not convex",
                 {{input, Location::kOuterRing, -1}}};
  }
  const Ring& r = p.outer;
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    if (Orientation(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) < 0) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "polygon is not convex: reflex vertex at (%.17g, %.17g)",
                    r[i].x, r[i].y);
      return Error{Status::kNotConvex, msg, {{input, Location::kOuterRing, -1}}};
    }
  }
  return std::nullopt;
}

}  // namespace

Result<PolygonWithHoles> ConvexMinkowskiSum(const PolygonWithHoles& a, const PolygonWithHoles& b) {
  if (auto err = CheckConvex(a, 0)) return *err;
  if (auto err = CheckConvex(b, 1)) return *err;
  const Ring& p = a.outer;
  const Ring& q = b.outer;
  const size_t n = p.size(), m = q.size();
  const size_t sp = BottomLeft(p), sq = BottomLeft(q);
  auto P = [&](size_t i) -> const Point2& { return p[(sp + i) % n]; };
  auto Q = [&](size_t j) -> const Point2& { return q[(sq + j) % m]; };
  // Sum vertices are formed from input vertices, never accumulated, so no
  // rounding error builds up along the ring.
  auto vertex = [&](size_t i, size_t j) { return Point2{P(i).x + Q(j).x, P(i).y + Q(j).y}; };

  Ring out;
  out.reserve(n + m);
  out.push_back(vertex(0, 0));
  size_t i = 0, j = 0;
  Point2 last_from, last_to;
  bool have_last = false;
  while (i < n || j < m) {
    const int c = i == n ? 1 : j == m ? -1 : ComparePolarAngle(P(i), P(i + 1), Q(j), Q(j + 1));
    const Point2 from = c <= 0 ? P(i) : Q(j);
    const Point2 to = c <= 0 ? P(i + 1) : Q(j + 1);
    if (c <= 0) ++i;
    if (c >= 0) ++j;
    // Parallel edges taken one after another form one output edge.
    const bool collinear = have_last && ComparePolarAngle(last_from, last_to, from, to) == 0;
    if (collinear) {
      out.back() = vertex(i, j);
    } else {
      out.push_back(vertex(i, j));
    }
    last_from = from;
    last_to = to;
    have_last = true;
  }
  out.pop_back();  // the walk ends where it started
  return PolygonWithHoles{std::move(out), {}};
}

}  // namespace cspace::geometry
