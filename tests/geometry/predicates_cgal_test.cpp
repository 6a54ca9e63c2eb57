// The exact predicates against CGAL's exact rationals on the inputs that
// defeat the floating-point filter: parallel and nearly parallel edges,
// points on and one unit in the last place off lines, edges of regular
// polygons summed with themselves, at magnitudes from near underflow to near
// overflow, where the differences are doubles and where they are not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cgal_oracle.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/predicates_3d.h"

namespace cspace::geometry {
namespace {

using testing::OracleCrossSign;
using testing::OracleDotSign;
using testing::OracleOrient3d;

Point2 Scaled(Point2 p, double s) { return {p.x * s, p.y * s}; }
Point2 NextUp(Point2 p, int k) {
  return {k & 1 ? std::nextafter(p.x, INFINITY) : p.x,
          k & 2 ? std::nextafter(p.y, -INFINITY) : p.y};
}

TEST(PredicatesVsCgal, DegenerateCrossAndDotSignsAreExact) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> scales = {1.0,       0x1p-30,   0x1p30,   0x1p-500, 0x1p500,
                                0x1p-1000, 0x1p-1060, 0x1p1000, 0x1p1020};
  std::size_t cases = 0, zeros = 0;
  auto check = [&](Point2 a, Point2 b, Point2 c, Point2 d) {
    ++cases;
    const int want = OracleCrossSign(a, b, c, d);
    zeros += want == 0;
    ASSERT_EQ(CrossSign(a, b, c, d), want) << a.x << "," << a.y << " " << b.x << "," << b.y << " "
                                           << c.x << "," << c.y << " " << d.x << "," << d.y;
    ASSERT_EQ(DotSign(a, b, c, d), OracleDotSign(a, b, c, d));
    // A dot product's degenerate case: perpendicular directions.
    const Point2 perpendicular{c.x - (b.y - a.y), c.y + (b.x - a.x)};
    ASSERT_EQ(DotSign(a, b, c, perpendicular), OracleDotSign(a, b, c, perpendicular));
  };
  for (const double s : scales) {
    for (int trial = 0; trial < 2000; ++trial) {
      const Point2 a = Scaled({u(rng), u(rng)}, s), b = Scaled({u(rng), u(rng)}, s);
      const Point2 c = Scaled({u(rng), u(rng)}, s);
      // Parallel: d - c a power-of-two multiple of b - a (exact when the
      // differences are), then a unit in the last place off.
      const double k = std::ldexp(1.0, static_cast<int>(rng() % 5) - 2);
      const Point2 d{c.x + k * (b.x - a.x), c.y + k * (b.y - a.y)};
      for (int off = 0; off < 4; ++off) check(a, b, c, NextUp(d, off));
      // On the line through a and b, rounded, and one unit off.
      const double t = u(rng);
      const Point2 on{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      for (int off = 0; off < 4; ++off) check(a, b, a, NextUp(on, off));
      // Neighbouring vertices (their differences are doubles, Sterbenz).
      const Point2 near{a.x + s * 1e-9 * u(rng), a.y + s * 1e-9 * u(rng)};
      check(a, near, a, NextUp(near, static_cast<int>(rng() % 4)));
    }
  }
  // A regular 4096-gon's edges against themselves and their neighbours: the
  // convex sum of a polygon with itself compares every edge with its twin.
  const int n = 4096;
  std::vector<Point2> ring;
  for (int i = 0; i < n; ++i)
    ring.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)});
  for (int i = 0; i < n; ++i) {
    const Point2 &a = ring[i], &b = ring[(i + 1) % n];
    for (int j : {i, (i + 1) % n, (i + n / 2) % n}) check(a, b, ring[j], ring[(j + 1) % n]);
  }
  // Lattice points an ulp off or not: axis-parallel segments, differences
  // that vanish, and products whose signs agree, differ or cancel.
  std::uniform_int_distribution<int> k(-2, 2);
  for (const double s : scales) {
    auto lattice = [&] {
      const Point2 p{s * 0.1 * k(rng), s * 0.3 * k(rng)};
      return NextUp(p, static_cast<int>(rng() % 8));  // 4..7: as it is
    };
    for (int trial = 0; trial < 2000; ++trial) check(lattice(), lattice(), lattice(), lattice());
  }
  EXPECT_GT(zeros, cases / 20);  // the degenerate answers were exercised
}

// Orient3d where the filter cannot decide: lattice points (coplanar and
// not), points rounded onto a plane and one unit in the last place off,
// at scales from 2^-400 to 2^400, where the differences are doubles and
// where they are not.
TEST(PredicatesVsCgal, DegenerateOrient3dIsExact) {
  std::mt19937_64 rng(2027);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> lattice(-3, 3);
  std::size_t cases = 0, zeros = 0;
  auto check = [&](Point3 a, Point3 b, Point3 c, Point3 d) {
    ++cases;
    const int want = OracleOrient3d(a, b, c, d);
    zeros += want == 0;
    ASSERT_EQ(Orient3d(a, b, c, d), want)
        << a.x << "," << a.y << "," << a.z << " " << b.x << "," << b.y << "," << b.z << " " << c.x
        << "," << c.y << "," << c.z << " " << d.x << "," << d.y << "," << d.z;
  };
  auto scaled = [](Point3 p, double s) { return Point3{p.x * s, p.y * s, p.z * s}; };
  for (const double s : {1.0, 0x1p-40, 0x1p40, 0x1p-400, 0x1p400, 0.1, 3.0}) {
    for (int trial = 0; trial < 3000; ++trial) {
      auto l = [&] {
        return scaled({double(lattice(rng)), double(lattice(rng)), double(lattice(rng))}, s);
      };
      check(l(), l(), l(), l());
      // On the plane through a, b, c (rounded), and one unit in the last place off.
      const Point3 a = scaled({u(rng), u(rng), u(rng)}, s), b = scaled({u(rng), u(rng), u(rng)}, s),
                   c = scaled({u(rng), u(rng), u(rng)}, s);
      const double p = u(rng), q = u(rng);
      const Point3 on{a.x + p * (b.x - a.x) + q * (c.x - a.x),
                      a.y + p * (b.y - a.y) + q * (c.y - a.y),
                      a.z + p * (b.z - a.z) + q * (c.z - a.z)};
      check(a, b, c, on);
      check(a, b, c, {std::nextafter(on.x, INFINITY), on.y, on.z});
      // Neighbours: differences that are doubles.
      const Point3 n1{a.x + s * 1e-7 * u(rng), a.y, a.z}, n2{a.x, a.y + s * 1e-7 * u(rng), a.z};
      check(a, n1, n2, {a.x + (n1.x - a.x), a.y + (n2.y - a.y), a.z});
    }
  }
  EXPECT_GT(zeros, cases / 10);
}

}  // namespace
}  // namespace cspace::geometry
