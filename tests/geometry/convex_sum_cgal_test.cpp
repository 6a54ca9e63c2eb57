// Differential test: ConvexMinkowskiSum against CGAL::minkowski_sum_2 with the
// exact kernel, on seeded random convex polygons of 3 to 5000 vertices.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "cgal_oracle.h"
#include "cspace/geometry/convex_sum_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::geometry {
namespace {

struct Case {
  int n, m;
  double scale;  // overall size; also the distance of the centers from the origin
};

class ConvexSumVsCgal : public ::testing::TestWithParam<Case> {};

TEST_P(ConvexSumVsCgal, SameAreaAndVertexCount) {
  const Case c = GetParam();
  const uint64_t seed = 1000003ull * c.n + c.m;
  std::mt19937_64 rng(seed);
  const PolygonWithHoles a = testing::RandomConvexPolygon(rng, c.n, c.scale, 0.3 * c.scale,
                                                          {0.7 * c.scale, -0.2 * c.scale});
  const PolygonWithHoles b = testing::RandomConvexPolygon(rng, c.m, 0.5 * c.scale, c.scale,
                                                          {-0.1 * c.scale, 0.4 * c.scale});
  auto va = ValidatePolygon(a);
  auto vb = ValidatePolygon(b);
  ASSERT_TRUE(va.ok() && vb.ok());
  auto ours = ConvexMinkowskiSum(va.value(), vb.value());
  ASSERT_TRUE(ours.ok()) << ours.error().message;
  const testing::OracleSum cgal = testing::CgalMinkowskiSum(va.value(), vb.value());
  EXPECT_EQ(cgal.components, 1u);
  EXPECT_EQ(cgal.holes, 0u);
  EXPECT_EQ(ours.value().outer.size(), cgal.outer_vertices) << "seed " << seed;
  EXPECT_NEAR(Area(ours.value()), cgal.area, 1e-12 * cgal.area) << "seed " << seed;
}

INSTANTIATE_TEST_SUITE_P(Seeded, ConvexSumVsCgal,
                         ::testing::Values(Case{3, 3, 1}, Case{3, 4, 1}, Case{4, 5, 10},
                                           Case{5, 3, 0.01}, Case{7, 11, 1}, Case{16, 3, 100},
                                           Case{32, 32, 1}, Case{64, 7, 1e-6}, Case{100, 100, 1e6},
                                           Case{256, 17, 1}, Case{500, 500, 3}, Case{1000, 40, 1},
                                           Case{2000, 2000, 1}, Case{5000, 5000, 1},
                                           Case{5000, 3, 1}, Case{3, 5000, 1e3}));

// Exactly parallel edges everywhere: a regular polygon with itself and with
// its reflection, rectangles with collinear vertices.
TEST(ConvexSumVsCgalDegenerate, ParallelEdges) {
  for (int n : {3, 4, 6, 50, 997}) {
    const PolygonWithHoles a = testing::RegularPolygon(n, 1.0, {0.5, 0.5});
    auto va = ValidatePolygon(a);
    ASSERT_TRUE(va.ok());
    for (const PolygonWithHoles& b :
         {va.value(), PolygonWithHoles{{{-2, -1}, {0, -1}, {2, -1}, {2, 1}, {-2, 1}}, {}}}) {
      auto vb = ValidatePolygon(b);
      ASSERT_TRUE(vb.ok());
      auto ours = ConvexMinkowskiSum(va.value(), vb.value());
      ASSERT_TRUE(ours.ok());
      const testing::OracleSum cgal = testing::CgalMinkowskiSum(va.value(), vb.value());
      EXPECT_EQ(ours.value().outer.size(), cgal.outer_vertices) << n;
      EXPECT_NEAR(Area(ours.value()), cgal.area, 1e-12 * cgal.area) << n;
    }
  }
}

}  // namespace
}  // namespace cspace::geometry
