#include "cspace/geometry/transform_2d.h"

#include <gtest/gtest.h>

#include "cspace/geometry/measure_2d.h"

namespace cspace::geometry {
namespace {

TEST(Transform, TranslateMovesEveryRing) {
  PolygonWithHoles p{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {1, 2}, {2, 2}}}};
  PolygonWithHoles t = Translate(p, {10, -3});
  EXPECT_EQ(t.outer[2], (Point2{14, 1}));
  EXPECT_EQ(t.holes[0][1], (Point2{11, -1}));
  EXPECT_DOUBLE_EQ(Area(t), Area(p));
}

TEST(Transform, ReflectAboutReferenceNegatesAndKeepsOrientation) {
  PolygonWithHoles robot{{{1, 0}, {3, 0}, {3, 1}}, {}};
  PolygonWithHoles r = ReflectAboutReference(robot, {0, 0});
  EXPECT_EQ(r.outer[0], (Point2{-1, 0}));
  EXPECT_EQ(r.outer[2], (Point2{-3, -1}));
  EXPECT_GT(SignedArea(r.outer), 0);  // still counter-clockwise

  // With reference point (2, 0): a robot whose reference sits at c covers
  // R - r + c, so its reflected body is r - R.
  PolygonWithHoles s = ReflectAboutReference(robot, {2, 0});
  EXPECT_EQ(s.outer[0], (Point2{1, 0}));
  EXPECT_EQ(s.outer[1], (Point2{-1, 0}));
}

}  // namespace
}  // namespace cspace::geometry
