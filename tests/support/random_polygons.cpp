#include "random_polygons.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cspace/geometry/convex_hull_2d.h"

namespace cspace::testing {

using geometry::Point2;
using geometry::Ring;

geometry::PolygonWithHoles RandomConvexPolygon(std::mt19937_64& rng, int n, double rx, double ry,
                                               Point2 center) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  const double rot = angle(rng);
  const double c = std::cos(rot), s = std::sin(rot);
  std::vector<Point2> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = angle(rng);
    const double x = rx * std::cos(t), y = ry * std::sin(t);
    pts.push_back({center.x + c * x - s * y, center.y + s * x + c * y});
  }
  return {geometry::ConvexHull2(std::move(pts)), {}};
}

geometry::PolygonWithHoles RegularPolygon(int n, double r, Point2 center, double phase) {
  geometry::PolygonWithHoles p;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2.0 * std::numbers::pi * i / n;
    p.outer.push_back({center.x + r * std::cos(t), center.y + r * std::sin(t)});
  }
  return p;
}

geometry::PolygonWithHoles Rectangle(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

geometry::PolygonWithHoles RandomStar(std::mt19937_64& rng, int n, double r, double jitter,
                                      Point2 center, double spike) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  geometry::PolygonWithHoles p;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    double radius = r * (1.0 - jitter * u(rng));
    if (i % 2 == 1) radius *= 1.0 - spike;
    p.outer.push_back({center.x + radius * std::cos(t), center.y + radius * std::sin(t)});
  }
  return p;
}

geometry::PolygonWithHoles Comb(int teeth, double w, double h, double gap) {
  geometry::PolygonWithHoles p;
  const double width = teeth * w + (teeth - 1) * gap;
  p.outer.push_back({0, 0});
  p.outer.push_back({width, 0});
  for (int t = teeth - 1; t >= 0; --t) {
    const double x1 = t * (w + gap) + w, x0 = t * (w + gap);
    p.outer.push_back({x1, 1.0 + h});
    p.outer.push_back({x0, 1.0 + h});
    if (t > 0) {
      p.outer.push_back({x0, 1.0});
      p.outer.push_back({x0 - gap, 1.0});
    }
  }
  // The first tooth's left edge runs down to the spine's corner.
  return p;
}

geometry::PolygonWithHoles Spiral(double turns, int per_turn, double width) {
  geometry::PolygonWithHoles p;
  const int n = static_cast<int>(turns * per_turn);
  const double pitch = 3.0 * width;
  geometry::Ring inner, outer;
  for (int i = 0; i <= n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / per_turn;
    const double r = pitch * (1.0 + t / (2.0 * std::numbers::pi));
    outer.push_back({(r + width) * std::cos(t), (r + width) * std::sin(t)});
    inner.push_back({r * std::cos(t), r * std::sin(t)});
  }
  p.outer = inner;
  for (int i = n; i >= 0; --i) p.outer.push_back(outer[i]);
  std::reverse(p.outer.begin(), p.outer.end());
  return p;
}

geometry::PolygonWithHoles RectilinearRoom(std::mt19937_64& rng, int k, double size) {
  // Notches on the bottom side only keep it simple to build and still
  // non-convex everywhere along one side; the other sides get one each.
  std::uniform_real_distribution<double> u(0.15, 0.85);
  geometry::PolygonWithHoles p;
  const double step = size / k;
  p.outer.push_back({0, 0});
  for (int i = 0; i < k; ++i) {
    const double x0 = i * step + 0.25 * step, x1 = i * step + 0.75 * step;
    const double depth = u(rng) * 0.4 * size;
    p.outer.push_back({x0, 0});
    p.outer.push_back({x0, depth});
    p.outer.push_back({x1, depth});
    p.outer.push_back({x1, 0});
  }
  p.outer.push_back({size, 0});
  p.outer.push_back({size, size});
  const double notch = u(rng) * 0.3 * size;
  p.outer.push_back({0.6 * size, size});
  p.outer.push_back({0.6 * size, size - notch});
  p.outer.push_back({0.4 * size, size - notch});
  p.outer.push_back({0.4 * size, size});
  p.outer.push_back({0, size});
  return p;
}

geometry::PolygonWithHoles SquareWithHoles(int k, double size, double hole) {
  geometry::PolygonWithHoles p{{{0, 0}, {size, 0}, {size, size}, {0, size}}, {}};
  const double cell = size / k;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const double cx = (i + 0.5) * cell, cy = (j + 0.5) * cell, h = hole / 2;
      p.holes.push_back({{cx - h, cy - h}, {cx - h, cy + h}, {cx + h, cy + h}, {cx + h, cy - h}});
    }
  }
  return p;
}

std::vector<Ring> CanonicalRings(const geometry::PolygonSet& set) {
  auto from_least = [](Ring r) {
    std::rotate(r.begin(), std::min_element(r.begin(), r.end(), geometry::LexLess), r.end());
    return r;
  };
  auto less = [](const Ring& a, const Ring& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), geometry::LexLess);
  };
  std::vector<std::vector<Ring>> polygons;
  for (const geometry::PolygonWithHoles& p : set) {
    std::vector<Ring> rings;
    for (const Ring& h : p.holes) rings.push_back(from_least(h));
    std::sort(rings.begin(), rings.end(), less);
    rings.insert(rings.begin(), from_least(p.outer));
    polygons.push_back(std::move(rings));
  }
  std::sort(polygons.begin(), polygons.end(),
            [&](const auto& a, const auto& b) { return less(a[0], b[0]); });
  std::vector<Ring> out;
  for (auto& p : polygons) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace cspace::testing
