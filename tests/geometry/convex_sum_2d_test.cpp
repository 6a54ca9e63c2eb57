#include "cspace/geometry/convex_sum_2d.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::geometry {
namespace {

using testing::Rectangle;
using testing::RegularPolygon;

PolygonWithHoles Valid(const PolygonWithHoles& p) {
  auto r = ValidatePolygon(p);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.value();
}

PolygonWithHoles Sum(const PolygonWithHoles& a, const PolygonWithHoles& b) {
  auto r = ConvexMinkowskiSum(Valid(a), Valid(b));
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? r.value() : PolygonWithHoles{};
}

// Rings are equal up to the choice of first vertex.
bool SameRing(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  auto it = std::find(b.begin(), b.end(), a[0]);
  if (it == b.end()) return false;
  Ring rotated(it, b.end());
  rotated.insert(rotated.end(), b.begin(), it);
  return rotated == a;
}

TEST(ConvexSum, RectanglePlusRectangleIsARectangle) {
  const PolygonWithHoles s = Sum(Rectangle(0, 0, 3, 1), Rectangle(-1, -2, 1, 2));
  EXPECT_TRUE(SameRing(s.outer, {{-1, -2}, {4, -2}, {4, 3}, {-1, 3}}));
  EXPECT_DOUBLE_EQ(Area(s), 5.0 * 5.0);
}

TEST(ConvexSum, SquarePlusTriangle) {
  // Unit square (+) triangle (0,0),(1,0),(0,1): a pentagon of area 1 + 0.5 + 2 * 1 * ... = 3.5.
  const PolygonWithHoles s = Sum(Rectangle(0, 0, 1, 1), {{{0, 0}, {1, 0}, {0, 1}}, {}});
  EXPECT_TRUE(SameRing(s.outer, {{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}}));
  EXPECT_DOUBLE_EQ(Area(s), 3.5);
}

TEST(ConvexSum, ParallelEdgesAndInputCollinearVerticesMerge) {
  // A rectangle with extra collinear vertices on every side.
  PolygonWithHoles a{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}, {}};
  const PolygonWithHoles s = Sum(a, a);
  EXPECT_TRUE(SameRing(s.outer, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
}

TEST(ConvexSum, RegularPolygonPlusItselfKeepsItsVertexCount) {
  for (int n : {3, 5, 8, 64, 1000}) {
    const PolygonWithHoles a = RegularPolygon(n, 1.0, {0.25, -0.5});
    const PolygonWithHoles s = Sum(a, a);
    EXPECT_EQ(s.outer.size(), static_cast<size_t>(n)) << n;
    EXPECT_NEAR(Area(s), 4.0 * Area(Valid(a)), 1e-12 * Area(s)) << n;
  }
}

TEST(ConvexSum, SumWithReflectionIsCentrallySymmetric) {
  std::mt19937_64 rng(11);
  const PolygonWithHoles a = testing::RandomConvexPolygon(rng, 40, 2.0, 1.0, {0.5, 0.25});
  const PolygonWithHoles s = Sum(a, ReflectAboutReference(Valid(a), {0, 0}));
  // Symmetric about the origin: -v is a vertex for every vertex v, exactly.
  for (const Point2& v : s.outer) {
    EXPECT_NE(std::find(s.outer.begin(), s.outer.end(), Point2{-v.x, -v.y}), s.outer.end());
  }
}

TEST(ConvexSum, IsCommutative) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const PolygonWithHoles a = testing::RandomConvexPolygon(rng, 3 + trial, 1.0, 3.0, {1, 2});
    const PolygonWithHoles b = testing::RandomConvexPolygon(rng, 60 - trial, 2.0, 0.5, {-1, 0});
    EXPECT_TRUE(SameRing(Sum(a, b).outer, Sum(b, a).outer)) << trial;
  }
}

TEST(ConvexSum, TranslatingAnOperandTranslatesTheSum) {
  std::mt19937_64 rng(13);
  // Integer-valued coordinates keep every sum exact, so equality is exact.
  PolygonWithHoles a{{{0, 0}, {4, 1}, {5, 3}, {1, 4}}, {}};
  PolygonWithHoles b{{{0, 0}, {2, 0}, {1, 2}}, {}};
  const PolygonWithHoles moved = Sum(Translate(a, {7, -9}), b);
  EXPECT_TRUE(SameRing(moved.outer, Translate(Sum(a, b), {7, -9}).outer));
}

TEST(ConvexSum, RefusesNonConvexAndHoles) {
  const PolygonWithHoles square = Valid(Rectangle(0, 0, 1, 1));
  const PolygonWithHoles notch = Valid({{{0, 0}, {4, 0}, {1, 1}, {0, 4}}, {}});
  auto r = ConvexMinkowskiSum(square, notch);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kNotConvex);
  EXPECT_EQ(r.error().locations.at(0).input, 1);
  EXPECT_NE(r.error().message.find("(1, 1)"), std::string::npos) << r.error().message;

  const PolygonWithHoles ring = Valid({Rectangle(0, 0, 4, 4).outer, {{{1, 1}, {1, 2}, {2, 2}}}});
  auto h = ConvexMinkowskiSum(ring, square);
  ASSERT_FALSE(h.ok());
  EXPECT_EQ(h.error().locations.at(0).input, 0);
}

TEST(ConvexSum, OutputHasNoCollinearVertices) {
  std::mt19937_64 rng(14);
  for (int trial = 0; trial < 30; ++trial) {
    const PolygonWithHoles a = testing::RandomConvexPolygon(rng, 200, 1.0, 1.0, {0, 0});
    const PolygonWithHoles s = Sum(a, Rectangle(0, 0, 1, 2));
    const size_t n = s.outer.size();
    for (size_t i = 0; i < n; ++i) {
      ASSERT_EQ(Orientation(s.outer[(i + n - 1) % n], s.outer[i], s.outer[(i + 1) % n]), 1);
    }
  }
}

}  // namespace
}  // namespace cspace::geometry
