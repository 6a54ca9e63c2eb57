// Differential test of ConvexMinkowskiSum3 against Bekker & Roerdink's method 1
// computed by CGAL: convex_hull_3 of all pairwise vertex sums. Same vertex set
// to 1e-9 (relative to the sum's extent), same volume to 1e-9 relative.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cgal_oracle_3d.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "polytope_checks.h"
#include "random_polytopes.h"

namespace cspace::geometry {
namespace {

using testing::BoxPoints;
using testing::EllipsoidPoints;
using testing::PrismPoints;
using testing::RandomlyRotated;

double Extent(const Polytope3& p) {
  double m = 1.0;
  for (const Point3& v : p.vertices) {
    m = std::max({m, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  }
  return m;
}

// exact_oracle: degenerate pairs, where rounded sums would leave coplanar
// points off their faces; the oracle's vertices may then include points on
// faces and edges (convex_hull_3 keeps some), which must lie on our boundary.
void ExpectMatchesOracle(const std::vector<Point3>& pa, const std::vector<Point3>& pb,
                         bool exact_oracle, const std::string& label) {
  SCOPED_TRACE(label);
  const Result<Polytope3> a = ConvexHull3(pa);
  const Result<Polytope3> b = ConvexHull3(pb);
  ASSERT_TRUE(a.ok() && b.ok());
  const Result<MinkowskiSum3> s = ConvexMinkowskiSum3(a.value(), b.value());
  ASSERT_TRUE(s.ok()) << s.error().message;
  const Polytope3& c = s.value().polytope;
  const double tol = 1e-9 * Extent(c);
  EXPECT_EQ(testing::CheckConvexBoundary(c, tol), "");
  const testing::HullOfSums oracle =
      testing::CgalHullOfSums(a.value().vertices, b.value().vertices, exact_oracle);
  EXPECT_EQ(testing::CompareVertexSets(c, oracle.vertices, tol, exact_oracle), "");
  if (!exact_oracle) {
    EXPECT_EQ(c.vertices.size(), oracle.vertices.size());
  }
  EXPECT_NEAR(s.value().volume, oracle.volume, 1e-9 * oracle.volume);
}

TEST(ConvexMinkowskiSum3Cgal, SeededSpheresAndEllipsoids) {
  struct Case {
    int na, nb;
    double ra[3], rb[3];
  };
  const Case cases[] = {
      {4, 4, {1, 1, 1}, {1, 1, 1}},           {5, 9, {1, 1, 1}, {2, 2, 2}},
      {20, 20, {1, 2, 3}, {1, 1, 1}},         {60, 30, {1, 1, 1}, {0.5, 3, 1}},
      {200, 100, {1, 1, 1}, {1, 1, 1}},       {500, 200, {1, 1, 1}, {10, 1, 0.1}},
      {2000, 50, {1, 1, 1}, {1, 1, 1}},       {2000, 20, {1, 1, 1}, {1, 0.01, 1}},
      {300, 300, {1e6, 1e6, 1e6}, {1, 1, 1}}, {100, 100, {1e-6, 1e-6, 1e-6}, {1e-6, 2e-6, 1e-6}},
  };
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (const Case& k : cases) {
      std::mt19937_64 rng(seed * 1000 + k.na + k.nb);
      const auto pa = EllipsoidPoints(rng, k.na, k.ra[0], k.ra[1], k.ra[2], {0.5, -0.25, 1.0});
      const auto pb = EllipsoidPoints(rng, k.nb, k.rb[0], k.rb[1], k.rb[2], {-2.0, 0.0, 0.125});
      ExpectMatchesOracle(pa, pb, false,
                          "seed " + std::to_string(seed) + " sizes " + std::to_string(k.na) + "x" +
                              std::to_string(k.nb));
    }
  }
}

TEST(ConvexMinkowskiSum3Cgal, BoxesAndPrismsRandomlyRotated) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    const auto box = RandomlyRotated(rng, BoxPoints({-1, -2, -3}, {1, 2, 3}));
    const auto prism = RandomlyRotated(rng, PrismPoints(9, 1.0, 2.0));
    const auto ball = EllipsoidPoints(rng, 150, 1, 1, 1, {});
    ExpectMatchesOracle(box, prism, false, "box+prism " + std::to_string(seed));
    ExpectMatchesOracle(box, ball, false, "box+ball " + std::to_string(seed));
    ExpectMatchesOracle(prism, ball, false, "prism+ball " + std::to_string(seed));
  }
}

// Degenerate slope diagrams, decided exactly: parallel faces, overlapping arcs,
// normals on arcs and on nodes of the other diagram.
TEST(ConvexMinkowskiSum3Cgal, DegenerateCases) {
  std::mt19937_64 rng(42);
  const auto ball = EllipsoidPoints(rng, 150, 1, 2, 1, {});
  auto negated = [](std::vector<Point3> p) {
    for (Point3& v : p) v = {-v.x, -v.y, -v.z};
    return p;
  };
  ExpectMatchesOracle(ball, ball, true, "A+A");
  ExpectMatchesOracle(ball, negated(ball), true, "A-A");
  ExpectMatchesOracle(BoxPoints({0, 0, 0}, {1, 1, 1}), BoxPoints({0, 0, 0}, {1, 1, 1}), true,
                      "cube+cube");
  ExpectMatchesOracle(BoxPoints({0, 0, 0}, {1, 2, 3}), BoxPoints({-5, 1, 0}, {4, 2, 7}), true,
                      "aligned boxes");
  ExpectMatchesOracle(PrismPoints(12, 1, 1), PrismPoints(12, 2, 0.5), true, "same prisms");
  ExpectMatchesOracle(PrismPoints(12, 1, 1), PrismPoints(6, 2, 0.5), true, "12-prism+6-prism");
  ExpectMatchesOracle(PrismPoints(8, 1, 1), BoxPoints({0, 0, 0}, {1, 1, 1}), true, "prism+box");
  // Caps of high degree that coincide: the walks' node searches are binary.
  ExpectMatchesOracle(PrismPoints(100, 1, 1, 0.0), PrismPoints(100, 2, 0.5, 0.3), true,
                      "100-prism+100-prism");
  ExpectMatchesOracle(testing::OctahedronPoints(1), BoxPoints({0, 0, 0}, {1, 1, 1}), true,
                      "octahedron+cube");
  ExpectMatchesOracle(testing::TetrahedronPoints(), negated(testing::TetrahedronPoints()), true,
                      "T-T");
  ExpectMatchesOracle(testing::TetrahedronPoints(), testing::OctahedronPoints(2), true,
                      "tetrahedron+octahedron");
  // Integer polytopes give many exact coincidences.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 r(seed);
    std::uniform_int_distribution<int> coord(-3, 3);
    std::vector<Point3> pa, pb;
    for (int i = 0; i < 30; ++i)
      pa.push_back({double(coord(r)), double(coord(r)), double(coord(r))});
    for (int i = 0; i < 20; ++i)
      pb.push_back({double(coord(r)), double(coord(r)), double(coord(r))});
    ExpectMatchesOracle(pa, pb, true, "integer lattice " + std::to_string(seed));
  }
}

TEST(ConvexMinkowskiSum3Cgal, TenThousandVertices) {
  std::mt19937_64 rng(10000);
  const auto pa = EllipsoidPoints(rng, 10000, 1, 1, 1, {});
  const auto pb = EllipsoidPoints(rng, 12, 1, 2, 3, {});
  ExpectMatchesOracle(pa, pb, false, "10000x12");
}

}  // namespace
}  // namespace cspace::geometry
