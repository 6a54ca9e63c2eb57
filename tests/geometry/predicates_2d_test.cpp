#include "cspace/geometry/predicates_2d.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace cspace::geometry {
namespace {

__extension__ typedef __int128 Int128;  // exact products of 52-bit integers

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Orientation, BasicTurns) {
  EXPECT_EQ(Orientation({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(Orientation({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(Orientation({0, 0}, {1, 1}, {2, 2}), 0);
}

// Points one ulp off the line y = x: plain double evaluation of the
// determinant loses the sign here; the filter must fall back to exact.
TEST(Orientation, OneUlpOffALineIsDecidedExactly) {
  const Point2 a{0.5, 0.5}, b{12.0, 12.0};
  for (double x : {24.0, 17.300000000000001, 1e6 + 0.1, 3.0e-7}) {
    const Point2 on{x, x};
    const Point2 above{x, std::nextafter(x, kInf)};
    const Point2 below{x, std::nextafter(x, -kInf)};
    EXPECT_EQ(Orientation(a, b, on), 0) << x;
    EXPECT_EQ(Orientation(a, b, above), 1) << x;
    EXPECT_EQ(Orientation(a, b, below), -1) << x;
  }
}

// Integer coordinates below 2^50: 128-bit integers give the exact determinant.
TEST(CrossSign, MatchesInt128OnLargeIntegerCoordinates) {
  const uint64_t seed = 20261213;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int64_t> big(-(int64_t{1} << 50), int64_t{1} << 50);
  std::uniform_int_distribution<int64_t> small(-3, 3);
  for (int trial = 0; trial < 20000; ++trial) {
    // Nearly parallel pairs so that many determinants are 0 or tiny.
    const int64_t ax = big(rng), ay = big(rng), dx = big(rng) / 1024, dy = big(rng) / 1024;
    const int64_t cx = big(rng), cy = big(rng);
    const int64_t k = small(rng);
    const Point2 a{double(ax), double(ay)}, b{double(ax + dx), double(ay + dy)};
    const Point2 c{double(cx), double(cy)};
    const Point2 d{double(cx + k * dx + small(rng)), double(cy + k * dy + small(rng))};
    const Int128 ex = (Int128(int64_t(b.x) - int64_t(a.x)) * (int64_t(d.y) - int64_t(c.y))) -
                      (Int128(int64_t(b.y) - int64_t(a.y)) * (int64_t(d.x) - int64_t(c.x)));
    const int expected = ex > 0 ? 1 : ex < 0 ? -1 : 0;
    ASSERT_EQ(CrossSign(a, b, c, d), expected) << "seed " << seed << " trial " << trial;
    const Int128 dot = (Int128(int64_t(b.x) - int64_t(a.x)) * (int64_t(d.x) - int64_t(c.x))) +
                       (Int128(int64_t(b.y) - int64_t(a.y)) * (int64_t(d.y) - int64_t(c.y)));
    ASSERT_EQ(DotSign(a, b, c, d), dot > 0 ? 1 : dot < 0 ? -1 : 0) << "trial " << trial;
  }
}

TEST(Orientation, TinyCoordinatesAreNotFlushedToZero) {
  const Point2 a{1e-300, 1e-300}, b{2e-300, 2e-300};
  EXPECT_EQ(Orientation(a, b, {3e-300, 3e-300}), 0);
  EXPECT_EQ(Orientation(a, b, {3e-300, 3.0000000000001e-300}), 1);
}

TEST(ClassifySegments, AllContactKinds) {
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 2}, {0, 2}, {2, 0}), SegmentContact::kCross);
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 2}, {1, 1}, {2, 0}), SegmentContact::kTouch);
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 0}, {2, 0}, {3, 0}), SegmentContact::kTouch);
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 0}, {1, 0}, {3, 0}), SegmentContact::kOverlap);
  EXPECT_EQ(ClassifySegments({0, 0}, {0, 2}, {0, 1}, {0, 5}), SegmentContact::kOverlap);
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 0}, {3, 0}, {4, 0}), SegmentContact::kNone);
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 0}, {0, 1}, {2, 1}), SegmentContact::kNone);
  EXPECT_EQ(ClassifySegments({0, 0}, {2, 2}, {3, 3}, {4, 0}), SegmentContact::kNone);
}

TEST(LocatePoint, InsideOutsideBoundary) {
  const Ring square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_EQ(LocatePoint({2, 2}, square), PointLocation::kInside);
  EXPECT_EQ(LocatePoint({5, 2}, square), PointLocation::kOutside);
  EXPECT_EQ(LocatePoint({4, 2}, square), PointLocation::kBoundary);
  EXPECT_EQ(LocatePoint({2, 0}, square), PointLocation::kBoundary);
  EXPECT_EQ(LocatePoint({0, 0}, square), PointLocation::kBoundary);
  EXPECT_EQ(LocatePoint({4, 4}, square), PointLocation::kBoundary);
  EXPECT_EQ(LocatePoint({-1, 0}, square), PointLocation::kOutside);
  EXPECT_EQ(LocatePoint({-1, 4}, square), PointLocation::kOutside);
  const Ring clockwise(square.rbegin(), square.rend());
  EXPECT_EQ(LocatePoint({2, 2}, clockwise), PointLocation::kInside);
  EXPECT_EQ(LocatePoint({0, 3}, clockwise), PointLocation::kBoundary);
}

}  // namespace
}  // namespace cspace::geometry
