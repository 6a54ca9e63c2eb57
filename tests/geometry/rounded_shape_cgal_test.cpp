// Differential test of ConservativePolygon for polygon (+) disk against
// CGAL's approximated_offset_2 (exact kernel), which also contains the exact
// offset and lies within its eps of it: on a seeded corpus both areas lie
// above the exact area's lower bound, and within the two tolerances' bands
// of each other.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cgal_offset_oracle.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::geometry {
namespace {

TEST(RoundedShapeCgal, AreasAgreeWithApproximatedOffset) {
  const unsigned seed = 1216;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 24; ++i) {
    PolygonWithHoles p;
    switch (i % 4) {
      case 0:
        p = testing::RandomStar(rng, 10 + i, 1.0, 0.3, {0, 0}, 0.5);
        break;
      case 1:
        p = testing::Comb(3 + i % 5, 0.1, 0.8, 0.07);
        break;
      case 2:
        p = testing::Spiral(1.25, 16, 0.12);
        break;
      default:
        p = testing::RandomConvexPolygon(rng, 5 + i, 1.0, 0.4, {0.3, -0.2});
    }
    const auto valid = ValidatePolygon(p);
    ASSERT_TRUE(valid.ok()) << valid.error().message;
    const double r = 0.01 + 0.2 * u(rng);
    const double eps = r * std::pow(10.0, -2 - 2 * u(rng));
    const RoundedShape2 shape = MakeRoundedPolygon(valid.value(), r);
    auto ours = ConservativePolygon(shape, eps, 0, {}, 0);
    auto ref = ConservativePolygon(shape, r * 1e-7, 0, {}, 0);
    ASSERT_TRUE(ours.ok() && ref.ok()) << "seed " << seed << " case " << i;
    const testing::OracleOffset cgal = testing::CgalApproximatedOffset(valid.value(), r, eps);
    // The exact area lies in [ref - its perimeter x bound, ref].
    const double a_ref = Area(ref.value().polygon);
    const double exact_lo = a_ref - Perimeter(ref.value().polygon.outer) * ref.value().bound;
    const double a_ours = Area(ours.value().polygon);
    EXPECT_GE(a_ours, exact_lo) << "case " << i;
    EXPECT_GE(cgal.area, exact_lo * (1 - 1e-12)) << "case " << i;
    // Each lies within its eps of the exact offset: its area exceeds the
    // exact one by at most eps times a perimeter (ours bounds both).
    const double band = eps * Perimeter(ours.value().polygon.outer);
    EXPECT_LE(a_ours, a_ref + band) << "case " << i;
    EXPECT_LE(cgal.area, a_ref + band) << "case " << i;
    EXPECT_GT(cgal.curves, 0u);
  }
}

}  // namespace
}  // namespace cspace::geometry
