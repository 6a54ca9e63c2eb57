// SegmentMeetsBox (predicates_3d.h) against CGAL's exact do_intersect of a
// segment and an iso-cuboid, on random segments and on contacts built on a
// coarse dyadic lattice, where touching a corner, an edge or a face exactly
// is common.
#include <gtest/gtest.h>

#include <random>

#include "cgal_oracle_3d.h"
#include "cspace/geometry/predicates_3d.h"

namespace cspace::geometry {
namespace {

TEST(SegmentMeetsBoxCgal, RandomAndLatticeContacts) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::uniform_int_distribution<int> lattice(-8, 8);
  const Box3 box{{-0.5, -0.25, 0.0}, {0.75, 0.5, 1.0}};
  const auto on_lattice = [&] {
    return Point3{lattice(rng) / 4.0, lattice(rng) / 4.0, lattice(rng) / 4.0};
  };
  int meets = 0, misses = 0;
  for (int n = 0; n < 20000; ++n) {
    Point3 a, b;
    if (n % 2 == 0) {
      a = {u(rng), u(rng), u(rng)};
      b = {u(rng), u(rng), u(rng)};
    } else {
      a = on_lattice();
      b = on_lattice();
    }
    if (n % 10 == 1) b = a;  // points
    const bool expected = testing::CgalSegmentMeetsBox(a, b, box);
    ASSERT_EQ(SegmentMeetsBox(a, b, box), expected)
        << "seed 41, case " << n << ": (" << a.x << ", " << a.y << ", " << a.z << ") - (" << b.x
        << ", " << b.y << ", " << b.z << ")";
    (expected ? meets : misses)++;
  }
  EXPECT_GT(meets, 2500);
  EXPECT_GT(misses, 4000);
}

// A segment through the box's corner touches it; one ulp aside it does not.
TEST(SegmentMeetsBoxCgal, CornerTouchAndOneUlpAside) {
  const Box3 box{{0, 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(SegmentMeetsBox({2, 0, 1}, {0, 2, 1}, box));  // through the edge's end (1, 1, 1)
  EXPECT_TRUE(SegmentMeetsBox({2, 0, 0}, {0, 2, 2}, box));  // through the corner (1, 1, 1)
  const double up = std::nextafter(2.0, 3.0);
  EXPECT_FALSE(SegmentMeetsBox({up, 0, 0}, {0, up, 2}, box));
  EXPECT_FALSE(testing::CgalSegmentMeetsBox({up, 0, 0}, {0, up, 2}, box));
}

}  // namespace
}  // namespace cspace::geometry
