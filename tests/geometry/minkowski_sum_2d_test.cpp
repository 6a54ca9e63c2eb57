#include "cspace/geometry/minkowski_sum_2d.h"

#include <random>

#include <gtest/gtest.h>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::geometry {
namespace {

PolygonWithHoles Valid(const PolygonWithHoles& p) {
  auto r = ValidatePolygon(p);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.value();
}

TEST(MinkowskiSum, LShapePlusSquare) {
  const PolygonWithHoles l = Valid({{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {}});
  const PolygonWithHoles sq = Valid(testing::Rectangle(0, 0, 1, 1));
  auto s = MinkowskiSum(l, sq);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().area, 8.0);
  ASSERT_EQ(s.value().polygons.size(), 1u);
  EXPECT_EQ(s.value().polygons[0].outer.size(), 6u);
  EXPECT_FALSE(s.value().stats.convex_path);
}

TEST(MinkowskiSum, SquareRingPlusSquareThatClosesTheHole) {
  const PolygonWithHoles ring = Valid(testing::SquareWithHoles(1, 4.0, 2.0));  // hole [1,3]^2
  auto closed = MinkowskiSum(ring, Valid(testing::Rectangle(0, 0, 2, 2)));
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(closed.value().area, 36.0);
  EXPECT_TRUE(closed.value().polygons[0].holes.empty());
  auto open = MinkowskiSum(ring, Valid(testing::Rectangle(0, 0, 1, 1)));
  ASSERT_TRUE(open.ok());
  EXPECT_EQ(open.value().area, 24.0);  // [0,5]^2 minus the hole (2,3)^2
  ASSERT_EQ(open.value().polygons[0].holes.size(), 1u);
}

TEST(MinkowskiSum, SizeLimitAndDeadlineAreErrorsNotHangs) {
  std::mt19937_64 rng(5);
  const PolygonWithHoles a = Valid(testing::RandomStar(rng, 4000, 1.0, 0.5, {0, 0}));
  const PolygonWithHoles b = Valid(testing::RandomStar(rng, 4000, 1.0, 0.5, {0, 0}));
  MinkowskiOptions small;
  small.max_convolution_segments = 10000;
  auto r = MinkowskiSum(a, b, small);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kLimitExceeded);
  MinkowskiOptions expired;
  expired.deadline = Deadline::In(std::chrono::milliseconds(0));
  auto t = MinkowskiSum(a, b, expired);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().status, Status::kCancelled);
}

// The interior pruning splits its grid into bands of rows certified on their
// own threads from 32 768 reduced segments: the sum must be the same region, vertex for vertex, as
// on one thread (each output vertex is an exact arrangement vertex rounded, and collinear ones are
// dropped, so equal regions give equal rings). Bands against no pruning at all: internals_test; one
// thread against CGAL: minkowski_sum_cgal_test.
TEST(MinkowskiSum, ThreadsChangeNoVertex) {
  std::mt19937_64 rng(17);
  const PolygonWithHoles a = Valid(testing::RandomStar(rng, 840, 1.0, 0.7, {0, 0}));
  const PolygonWithHoles b = Valid(testing::RandomStar(rng, 160, 0.3, 0.6, {0.1, 0}));
  MinkowskiOptions two;
  two.threads = 2;
  auto s1 = MinkowskiSum(a, b), s2 = MinkowskiSum(a, b, two);
  ASSERT_TRUE(s1.ok() && s2.ok());
  ASSERT_GE(s1.value().stats.convolution_segments, 32768u);  // two bands
  EXPECT_GT(s2.value().stats.pruned_segments, s2.value().stats.convolution_segments / 2);
  EXPECT_EQ(testing::CanonicalRings(s2.value().polygons),
            testing::CanonicalRings(s1.value().polygons));
  EXPECT_EQ(s2.value().area, s1.value().area);
}

TEST(UnionPolygons, OverlappingAndDisjoint) {
  auto u = UnionPolygons({testing::Rectangle(0, 0, 2, 2), testing::Rectangle(1, 1, 3, 3),
                          testing::Rectangle(10, 10, 11, 11)});
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u.value().size(), 2u);
  EXPECT_EQ(Area(u.value()), 4.0 + 4.0 - 1.0 + 1.0);
  // A frame made of four bars has a hole.
  auto frame = UnionPolygons({testing::Rectangle(0, 0, 4, 1), testing::Rectangle(0, 3, 4, 4),
                              testing::Rectangle(0, 0, 1, 4), testing::Rectangle(3, 0, 4, 4)});
  ASSERT_TRUE(frame.ok());
  ASSERT_EQ(frame.value().size(), 1u);
  EXPECT_EQ(frame.value()[0].holes.size(), 1u);
  EXPECT_EQ(Area(frame.value()), 16.0 - 4.0);
}

}  // namespace
}  // namespace cspace::geometry
