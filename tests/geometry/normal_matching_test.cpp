// Normal matching (normal_matching.h; Wang 2009, §4.1): §4's classification
// of model pairs, and points with a given normal on a P surface, where they
// are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "cspace/geometry/normal_matching.h"

namespace cspace::geometry {
namespace {

using Kind = NormalMatchingCase::Kind;

std::vector<PeriodicTerm> Cosines(std::vector<std::array<double, 3>> basis) {
  std::vector<PeriodicTerm> out;
  for (const auto& p : basis) out.push_back({1, 1, p[0], p[1], p[2], 0});
  return out;
}

TEST(NormalMatching, ClassifiesTheSeedsSpecialCases) {
  const auto lz = Cosines({{0, 0, 1}}), lx = Cosines({{1, 0, 0}}), lz2 = Cosines({{0, 0, 2}});
  const auto prism = Cosines({{1, 0, 0}, {0, 1, 0}});
  const auto P = PeriodicFamilyTerms(PeriodicFamily::kP, 1, 0, 0);
  const auto G = PeriodicFamilyTerms(PeriodicFamily::kG, 1, 0, 0);
  EXPECT_EQ(ClassifyNormalMatching(lz, lz2).kind, Kind::kLamellar);
  EXPECT_EQ(ClassifyNormalMatching(lz, lx).kind, Kind::kNoConvolution);
  // M1 = 1, M2 = 2: p1 . (p2 x p2') must vanish.
  EXPECT_EQ(ClassifyNormalMatching(lz, prism).kind, Kind::kNoConvolution);
  EXPECT_EQ(ClassifyNormalMatching(prism, lx).kind, Kind::kLamellar);
  EXPECT_EQ(ClassifyNormalMatching(lx, P).kind, Kind::kLamellar);
  EXPECT_EQ(ClassifyNormalMatching(P, G).kind, Kind::kGeneral);
  // A micelle's constant term has no basis vector; a constant model has no normal.
  EXPECT_EQ(ClassifyNormalMatching({{4, 0, 0, 0, 0, 0}}, P).kind, Kind::kDegenerate);
  EXPECT_EQ(ClassifyNormalMatching(PeriodicFamilyTerms(PeriodicFamily::kMicelle, 1, 4, 3), G).kind,
            Kind::kGeneral);
}

// On P = cos 2 pi x + cos 2 pi y + cos 2 pi z in [0.5, 1]^3 the normal
// (1, 1, 1) is met only at (3/4, 3/4, 3/4); every answer is on the surface
// with that normal.
TEST(NormalMatching, PointsWithNormalOnThePSurface) {
  const auto P = PeriodicFamilyTerms(PeriodicFamily::kP, 1, 0, 0);
  const Box3 box{{0.5, 0.5, 0.5}, {1, 1, 1}};
  const auto points = PointsWithNormal(P, box, {1, 1, 1});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x, 0.75, 1e-9);
  EXPECT_NEAR(points[0].y, 0.75, 1e-9);
  EXPECT_NEAR(points[0].z, 0.75, 1e-9);
  // Direction (1, 0, 0): (3/4, 1/2, 1) and (3/4, 1, 1/2), on the box's faces.
  const auto side = PointsWithNormal(P, box, {1, 0, 0}, 8);
  EXPECT_FALSE(side.empty());
  const ImplicitSolid solid = ImplicitSolid::Periodic(P);
  for (const Point3& p : side) {
    EXPECT_NEAR(solid.Value(p), 0, 1e-9);
    EXPECT_NEAR(p.x, 0.75, 1e-7);
    EXPECT_NEAR(std::abs(p.y - p.z), 0.5, 1e-7);
  }
  // In [0, 0.5]^3 the gradient -2 pi sin(2 pi x_i) points the other way.
  EXPECT_TRUE(PointsWithNormal(P, {{0, 0, 0}, {0.5, 0.5, 0.5}}, {1, 1, 1}).empty());
}

TEST(NormalMatching, SumPointsAndRefusedPairs) {
  const auto P = PeriodicFamilyTerms(PeriodicFamily::kP, 1, 0, 0);
  const Box3 box{{0.5, 0.5, 0.5}, {1, 1, 1}};
  const auto m = MatchNormal(P, box, P, box, {1, 1, 1});
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m.value().sums.size(), 1u);
  EXPECT_NEAR(m.value().sums[0].x, 1.5, 1e-9);
  const auto refused = MatchNormal(Cosines({{0, 0, 1}}), box, Cosines({{1, 0, 0}}), box, {0, 0, 1});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("no convolution"), std::string::npos);
}

}  // namespace
}  // namespace cspace::geometry
