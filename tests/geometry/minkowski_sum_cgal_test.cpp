// Differential test of MinkowskiSum against CGAL::minkowski_sum_2 (exact
// kernel) on a seeded corpus: stars, combs, spirals, rectilinear rooms,
// polygons with holes and nearly degenerate pairs. Symmetric difference area
// from CGAL's exact Boolean operations.
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cgal_oracle.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::geometry {
namespace {

struct Pair {
  std::string name;
  PolygonWithHoles a, b;
};

PolygonWithHoles Valid(const PolygonWithHoles& p) {
  auto r = ValidatePolygon(p);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? r.value() : PolygonWithHoles{};
}

void ExpectMatchesCgal(const Pair& pair) {
  const PolygonWithHoles a = Valid(pair.a), b = Valid(pair.b);
  if (a.outer.empty() || b.outer.empty()) return;
  auto ours = MinkowskiSum(a, b);
  ASSERT_TRUE(ours.ok()) << pair.name << ": " << ours.error().message;
  for (const PolygonWithHoles& p : ours.value().polygons) {
    auto v = ValidatePolygon(p);
    ASSERT_TRUE(v.ok()) << pair.name << ": output invalid: " << v.error().message;
  }
  const testing::OracleComparison cgal = testing::CompareWithCgal(a, b, ours.value().polygons);
  EXPECT_LE(cgal.symmetric_difference_area, 1e-9 * cgal.cgal_area) << pair.name;
  EXPECT_NEAR(ours.value().area, cgal.cgal_area, 1e-9 * cgal.cgal_area) << pair.name;
  // Topology is exact, output coordinates are doubles: a hole or component
  // of CGAL's exact sum that collapses when its vertices are rounded (a
  // sliver narrower than an ulp, as where a comb's gaps equal the robot's
  // width) cannot be output, and is not counted.
  EXPECT_EQ(cgal.our_components, cgal.cgal_components - cgal.cgal_collapsed.first) << pair.name;
  EXPECT_EQ(cgal.our_holes, cgal.cgal_holes - cgal.cgal_collapsed.second) << pair.name;
}

std::vector<Pair> Corpus() {
  std::vector<Pair> out;
  std::mt19937_64 rng(20261213);
  std::uniform_int_distribution<int> small(3, 24);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 150; ++i) {
    const int n = small(rng), m = small(rng);
    out.push_back({"stars " + std::to_string(i),
                   testing::RandomStar(rng, n, 1.0, 0.6 * unit(rng), {unit(rng), unit(rng)}),
                   testing::RandomStar(rng, m, 0.5, 0.6 * unit(rng), {unit(rng), -unit(rng)})});
  }
  for (int i = 0; i < 80; ++i) {
    out.push_back({"star x convex " + std::to_string(i),
                   testing::RandomStar(rng, 4 + i % 40, 2.0, 0.7, {0, 0}, 0.3),
                   testing::RandomConvexPolygon(rng, 3 + i % 12, 0.3, 0.2, {0.1, 0.1})});
  }
  for (int i = 0; i < 40; ++i) {
    out.push_back({"comb " + std::to_string(i),
                   testing::Comb(2 + i % 20, 1.0, 2.0 + i % 3, 0.5 + 0.1 * (i % 7)),
                   testing::Rectangle(-0.2, -0.2, 0.2 + 0.05 * (i % 9), 0.2)});
  }
  for (int i = 0; i < 30; ++i) {
    out.push_back({"spiral " + std::to_string(i), testing::Spiral(1.0 + 0.25 * (i % 12), 16, 1.0),
                   testing::RegularPolygon(3 + i % 30, 0.3 + 0.05 * (i % 5), {0, 0})});
  }
  for (int i = 0; i < 60; ++i) {
    out.push_back({"rooms " + std::to_string(i), testing::RectilinearRoom(rng, 1 + i % 6, 10.0),
                   i % 2 == 0 ? testing::RectilinearRoom(rng, 1 + i % 3, 2.0)
                              : testing::Rectangle(0, 0, 0.5 + 0.1 * (i % 10), 1.0)});
  }
  for (int i = 0; i < 60; ++i) {
    const int k = 1 + i % 4;
    const double hole = 0.2 + 0.15 * (i % 5);
    out.push_back({"holes " + std::to_string(i), testing::SquareWithHoles(k, 4.0 * k, hole * 4.0),
                   i % 3 == 0
                       ? testing::RandomStar(rng, 6 + i % 8, 0.3 + 0.1 * (i % 4), 0.5, {0, 0})
                       : testing::Rectangle(0, 0, 0.2 * (1 + i % 6), 0.3)});
  }
  for (int i = 0; i < 40; ++i) {
    const PolygonWithHoles a = testing::RandomStar(rng, 5 + i % 15, 1.0, 0.5, {0.5, 0.5});
    const PolygonWithHoles va = Valid(a);
    out.push_back({"A+A " + std::to_string(i), a, a});
    out.push_back({"A-A " + std::to_string(i), a, ReflectAboutReference(va, {0, 0})});
  }
  return out;
}

TEST(MinkowskiSumVsCgal, SeededCorpus) {
  const std::vector<Pair> corpus = Corpus();
  ASSERT_GE(corpus.size(), 500u);
  for (const Pair& p : corpus) {
    SCOPED_TRACE(p.name);
    ExpectMatchesCgal(p);
  }
}

// Hand-written degenerate and extreme cases, each against CGAL.
TEST(MinkowskiSumVsCgal, DegenerateCases) {
  std::mt19937_64 rng(99);
  const PolygonWithHoles comb = testing::Comb(6, 1.0, 3.0, 1.0);
  const PolygonWithHoles room = testing::RectilinearRoom(rng, 4, 8.0);
  std::vector<Pair> cases = {
      {"comb + comb (collinear overlaps everywhere)", comb, comb},
      {"comb + reflected comb", comb, ReflectAboutReference(Valid(comb), {0, 0})},
      {"room + room", room, room},
      {"comb gap closes exactly", comb, testing::Rectangle(0, 0, 1.0, 0.5)},
      {"vertex of one on edges of the other",
       {{{0, 0}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}, {}},
       {{{0, 0}, {2, 0}, {1, 1}}, {}}},
      {"needle",
       {{{0, 0}, {10, 0}, {10, 1e-7}}, {}},
       testing::RandomStar(rng, 12, 1.0, 0.5, {0, 0})},
      {"near 1e6", testing::RandomStar(rng, 40, 1.0, 0.6, {1e6, 1e6}),
       testing::RandomStar(rng, 17, 0.5, 0.6, {1e6, -1e6})},
      {"near 1e-6", testing::RandomStar(rng, 40, 1e-6, 0.6, {1e-6, 2e-6}),
       testing::RandomStar(rng, 17, 5e-7, 0.6, {0, 0})},
      {"hole exactly the robot's size", testing::SquareWithHoles(1, 4.0, 2.0),
       testing::Rectangle(0, 0, 2, 2)},
      {"hole just larger than the robot", testing::SquareWithHoles(1, 4.0, 2.0),
       testing::Rectangle(0, 0, 1.5, 1.5)},
      {"holes in both", testing::SquareWithHoles(2, 8.0, 2.5),
       testing::SquareWithHoles(1, 1.0, 0.5)},
  };
  for (const Pair& p : cases) {
    SCOPED_TRACE(p.name);
    ExpectMatchesCgal(p);
  }
}

TEST(MinkowskiSumVsCgal, HundredThousandVertices) {
  std::mt19937_64 rng(100);
  ExpectMatchesCgal({"1e5-vertex star + triangle",
                     testing::RandomStar(rng, 100000, 1.0, 0.02, {0, 0}),
                     {{{0, 0}, {0.01, 0}, {0, 0.01}}, {}}});
}

// A (+) B = B (+) A, and translating A by t translates the sum by t.
TEST(MinkowskiSumMetamorphic, CommutesAndTranslates) {
  std::mt19937_64 rng(101);
  for (int i = 0; i < 40; ++i) {
    const PolygonWithHoles a = Valid(testing::RandomStar(rng, 5 + i, 1.0, 0.6, {0, 0}));
    const PolygonWithHoles b = Valid(i % 2 ? testing::RandomStar(rng, 4 + i % 9, 0.4, 0.5, {0.2, 0})
                                           : testing::Comb(2 + i % 4, 0.2, 0.5, 0.1));
    auto ab = MinkowskiSum(a, b), ba = MinkowskiSum(b, a);
    ASSERT_TRUE(ab.ok() && ba.ok());
    EXPECT_LE(testing::SymmetricDifferenceArea(ab.value().polygons, ba.value().polygons),
              1e-12 * ab.value().area)
        << i;
    // Integer translation of integer-free coordinates: shifts by powers of two are exact.
    const Vector2 t{8.0, -4.0};
    auto moved = MinkowskiSum(Translate(a, t), b);
    ASSERT_TRUE(moved.ok());
    PolygonSet shifted;
    for (const PolygonWithHoles& p : ab.value().polygons) shifted.push_back(Translate(p, t));
    EXPECT_LE(testing::SymmetricDifferenceArea(moved.value().polygons, shifted),
              1e-9 * ab.value().area)
        << i;
  }
}

}  // namespace
}  // namespace cspace::geometry
