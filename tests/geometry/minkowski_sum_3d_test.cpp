// 3D convex Minkowski sums: analytic answers, degenerate slope diagrams,
// validation of given boundaries. The CGAL differential corpus is in
// minkowski_sum_3d_cgal_test.cpp.

#include "cspace/geometry/minkowski_sum_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <numbers>
#include <random>

#include "cspace/geometry/polytope_3d.h"
#include "polytope_checks.h"
#include "random_polytopes.h"

namespace cspace::geometry {
namespace {

using testing::BoxPoints;
using testing::CheckConvexBoundary;

Polytope3 Hull(const std::vector<Point3>& points) {
  Result<Polytope3> h = ConvexHull3(points);
  EXPECT_TRUE(h.ok()) << (h.ok() ? "" : h.error().message);
  return h.ok() ? h.value() : Polytope3{};
}

MinkowskiSum3 Sum(const Polytope3& a, const Polytope3& b) {
  Result<MinkowskiSum3> s = ConvexMinkowskiSum3(a, b);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  if (!s.ok()) return {};
  EXPECT_EQ(CheckConvexBoundary(s.value().polytope, 1e-9), "");
  return s.value();
}

TEST(ConvexHull3, MergesCoplanarTrianglesIntoFaces) {
  const Polytope3 cube = Hull(BoxPoints({0, 0, 0}, {1, 2, 3}));
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.faces.size(), 6u);
  for (const auto& f : cube.faces) EXPECT_EQ(f.size(), 4u);
  EXPECT_DOUBLE_EQ(Volume(cube), 6.0);
}

TEST(ConvexHull3, DropsPointsOnEdgesAndFaces) {
  std::vector<Point3> points = BoxPoints({0, 0, 0}, {2, 2, 2});
  points.push_back({1, 0, 0});  // on an edge
  points.push_back({1, 1, 0});  // on a face
  points.push_back({1, 1, 1});  // inside
  const Polytope3 cube = Hull(points);
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.faces.size(), 6u);
}

TEST(ConvexHull3, RejectsFlatAndTooFewAndNonFinite) {
  EXPECT_EQ(
      ConvexHull3(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).error().status,
      Status::kZeroVolume);
  EXPECT_EQ(ConvexHull3(std::vector<Point3>{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}).error().status,
            Status::kTooFewVertices);
  const Result<Polytope3> nan =
      ConvexHull3(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}, {0, 0, 1}});
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().status, Status::kNonFiniteCoordinate);
  EXPECT_EQ(nan.error().locations.at(0).vertex, 2);
  EXPECT_EQ(ConvexHull3(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, 1e41, 0}, {0, 0, 1}})
                .error()
                .status,
            Status::kCoordinateTooLarge);
}

TEST(ValidateConvexPolytope, AcceptsQuadAndTriangulatedCubes) {
  for (bool tri : {false, true}) {
    const Result<Polytope3> v =
        ValidateConvexPolytope(testing::CubeWithFaces({0, 0, 0}, {1, 1, 1}, tri));
    ASSERT_TRUE(v.ok()) << v.error().message;
    EXPECT_EQ(v.value().faces.size(), 6u);
  }
}

TEST(ValidateConvexPolytope, NamesTheOffendingFace) {
  const Polytope3 cube = testing::CubeWithFaces({0, 0, 0}, {1, 1, 1}, false);
  {
    Polytope3 open = cube;
    open.faces.pop_back();
    EXPECT_EQ(ValidateConvexPolytope(open).error().status, Status::kNotClosed);
  }
  {
    Polytope3 flipped = cube;
    std::reverse(flipped.faces[2].begin(), flipped.faces[2].end());
    const Error e = ValidateConvexPolytope(flipped).error();
    EXPECT_EQ(e.status, Status::kWrongOrientation);
    EXPECT_TRUE(e.locations.at(0).ring == 2 || e.message.find("face 2") != std::string::npos)
        << e.message;
  }
  {
    Polytope3 inside_out = cube;
    for (auto& f : inside_out.faces) std::reverse(f.begin(), f.end());
    EXPECT_EQ(ValidateConvexPolytope(inside_out).error().status, Status::kWrongOrientation);
  }
  {
    Polytope3 warped = cube;
    warped.vertices[7].z = 1.25;  // corner (1,1,1) lifted: its three quads stop being planar
    const Error e = ValidateConvexPolytope(warped).error();
    EXPECT_EQ(e.status, Status::kNonPlanarFace);
    const auto& face = warped.faces.at(e.locations.at(0).ring);
    EXPECT_NE(std::find(face.begin(), face.end(), 7), face.end()) << e.message;
  }
  {
    Polytope3 dented = testing::CubeWithFaces({0, 0, 0}, {1, 1, 1}, true);
    dented.vertices[7] = {0.75, 0.75, 0.75};  // pushed inside: reflex edges
    EXPECT_EQ(ValidateConvexPolytope(dented).error().status, Status::kNotConvex);
  }
  {
    Polytope3 bad_index = cube;
    bad_index.faces[0][1] = 99;
    const Error e = ValidateConvexPolytope(bad_index).error();
    EXPECT_EQ(e.status, Status::kTooFewVertices);
    EXPECT_EQ(e.locations.at(0).ring, 0);
  }
}

// Aligned boxes: every node coincides and every arc overlaps.
TEST(ConvexMinkowskiSum3, BoxPlusBoxIsABox) {
  const MinkowskiSum3 s =
      Sum(Hull(BoxPoints({0, 0, 0}, {1, 1, 1})), Hull(BoxPoints({-1, 0, 2}, {1, 3, 6})));
  EXPECT_DOUBLE_EQ(s.volume, 3.0 * 4.0 * 5.0);
  EXPECT_EQ(s.polytope.vertices.size(), 8u);
  EXPECT_EQ(s.polytope.faces.size(), 6u);
  EXPECT_EQ(s.stats.coincident_nodes, 6u);
  EXPECT_EQ(s.stats.overlapping_arcs, 12u);
  EXPECT_EQ(s.stats.crossings, 0u);
}

// Cube [-1,1]^3 (+) octahedron |x|+|y|+|z| <= 1: a small rhombicuboctahedron,
// 26 faces (6 + 8 + 12 crossings); volume 8 + 6*4 + 12*2*(1/2) + 8*(1/6).
TEST(ConvexMinkowskiSum3, CubePlusOctahedron) {
  const MinkowskiSum3 s =
      Sum(Hull(BoxPoints({-1, -1, -1}, {1, 1, 1})), Hull(testing::OctahedronPoints(1)));
  EXPECT_EQ(s.polytope.faces.size(), 26u);
  EXPECT_EQ(s.stats.crossings, 12u);
  EXPECT_EQ(s.polytope.vertices.size(), 24u);
  EXPECT_NEAR(s.volume, 8.0 + 24.0 + 12.0 + 8.0 / 6.0, 1e-12);
}

// T (+) (-T) for a regular tetrahedron is a cuboctahedron: 12 vertices a_i -
// a_j, 14 faces, volume 20 V(T) (the difference body of a simplex).
TEST(ConvexMinkowskiSum3, TetrahedronMinusItselfIsACuboctahedron) {
  const Polytope3 t = Hull(testing::TetrahedronPoints());
  const MinkowskiSum3 s = Sum(t, ReflectAboutReference3(t, {0, 0, 0}));
  EXPECT_EQ(s.polytope.vertices.size(), 12u);
  EXPECT_EQ(s.polytope.faces.size(), 14u);
  EXPECT_NEAR(s.volume, 20.0 * Volume(t), 1e-12);
}

// A normal of one on an arc of the other: a cube and a cube turned 45 degrees
// about z share the normals +-z, and the turned cube's side normals lie inside
// the equator arcs of the first. The sum is an octagonal prism.
TEST(ConvexMinkowskiSum3, NormalOnAnArcOfTheOther) {
  const double r = std::numbers::sqrt2;
  std::vector<Point3> turned;
  for (Point3 p : {Point3{r, 0, -1}, Point3{0, r, -1}, Point3{-r, 0, -1}, Point3{0, -r, -1}}) {
    turned.push_back(p);
    turned.push_back({p.x, p.y, 1});
  }
  const MinkowskiSum3 s = Sum(Hull(BoxPoints({-1, -1, -1}, {1, 1, 1})), Hull(turned));
  EXPECT_EQ(s.polytope.faces.size(), 10u);
  EXPECT_EQ(s.polytope.vertices.size(), 16u);
  EXPECT_EQ(s.stats.coincident_nodes, 2u);
  EXPECT_EQ(s.stats.nodes_on_arcs, 8u);
  EXPECT_NEAR(s.volume, (8.0 + 8.0 * r) * 4.0, 1e-12);
}

TEST(ConvexMinkowskiSum3, APlusAIsTwiceA) {
  std::mt19937_64 rng(7);
  const Polytope3 a = Hull(testing::EllipsoidPoints(rng, 300, 1.0, 2.0, 0.5, {0.3, -1.0, 2.0}));
  const MinkowskiSum3 s = Sum(a, a);
  EXPECT_EQ(s.polytope.vertices.size(), a.vertices.size());
  EXPECT_EQ(s.polytope.faces.size(), a.faces.size());
  EXPECT_EQ(s.stats.coincident_nodes, a.faces.size());
  EXPECT_EQ(s.stats.crossings, 0u);
  std::vector<Point3> twice;
  for (const Point3& p : a.vertices) twice.push_back({2 * p.x, 2 * p.y, 2 * p.z});
  EXPECT_EQ(testing::CompareVertexSets(s.polytope, twice, 0.0, false), "");
  EXPECT_NEAR(s.volume, 8.0 * Volume(a), 1e-12 * s.volume);
}

TEST(ConvexMinkowskiSum3, APlusMinusAIsCentrallySymmetric) {
  std::mt19937_64 rng(11);
  const Polytope3 a = Hull(testing::EllipsoidPoints(rng, 200, 1.0, 1.5, 3.0, {5.0, 1.0, -2.0}));
  const MinkowskiSum3 s = Sum(a, ReflectAboutReference3(a, {0, 0, 0}));
  std::vector<Point3> mirrored;
  for (const Point3& p : s.polytope.vertices) mirrored.push_back({-p.x, -p.y, -p.z});
  EXPECT_EQ(testing::CompareVertexSets(s.polytope, mirrored, 0.0, false), "");
}

TEST(ConvexMinkowskiSum3, IsCommutative) {
  std::mt19937_64 rng(3);
  const Polytope3 a = Hull(testing::EllipsoidPoints(rng, 120, 1.0, 1.0, 1.0, {}));
  const Polytope3 b = Hull(testing::PrismPoints(7, 0.5, 2.0, 0.1));
  const MinkowskiSum3 ab = Sum(a, b), ba = Sum(b, a);
  EXPECT_EQ(ab.polytope.faces.size(), ba.polytope.faces.size());
  EXPECT_EQ(testing::CompareVertexSets(ab.polytope, ba.polytope.vertices, 0.0, false), "");
}

TEST(ConvexMinkowskiSum3, DeadlineCancels) {
  std::mt19937_64 rng(5);
  const Polytope3 a = Hull(testing::EllipsoidPoints(rng, 3000, 1, 1, 1, {}));
  Minkowski3Options options;
  options.deadline = Deadline(Deadline::Clock::now());
  const Result<MinkowskiSum3> s = ConvexMinkowskiSum3(a, a, options);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().status, Status::kCancelled);
}

// A grant that counts what it was asked for and refuses past `cap` bytes.
class CountingGrant : public MemoryGrant {
 public:
  explicit CountingGrant(std::size_t cap) : cap_(cap) {}
  bool Take(std::size_t bytes, const Deadline&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (taken_ + bytes > cap_) return false;
    taken_ += bytes;
    return true;
  }
  std::size_t taken() const { return taken_; }

 private:
  std::mutex mutex_;
  std::size_t cap_, taken_ = 0;
};

std::pair<Polytope3, Polytope3> CrossedPrisms(int n) {
  const auto [a, b] = testing::CrossedPrismPoints(n);
  return {Hull(a), Hull(b)};
}

TEST(ConvexMinkowskiSum3, AsksForTheMemoryOfItsEdgesAndARefusalIsItsOwnError) {
  const auto [a, b] = CrossedPrisms(400);  // 160 000 edges: both walks on their own threads
  CountingGrant enough(std::size_t{1} << 40);
  Minkowski3Options options;
  options.memory = &enough;
  const Result<MinkowskiSum3> s = ConvexMinkowskiSum3(a, b, options);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const std::size_t edges = s.value().stats.overlay_edges;
  EXPECT_GT(edges, 150000u);
  // Each walk asks for 2^16 edges at a time: together at least every edge,
  // at most two chunks more.
  EXPECT_GE(enough.taken(), edges * kSumBytesPerEdge3);
  EXPECT_LE(enough.taken(), (edges + 2 * 65536) * kSumBytesPerEdge3);
  CountingGrant scarce(16 << 20);
  options.memory = &scarce;
  const Result<MinkowskiSum3> refused = ConvexMinkowskiSum3(a, b, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().status, Status::kLimitExceeded);
  EXPECT_EQ(refused.error().limit, Limit::kWorkingMemory) << refused.error().message;
  EXPECT_NE(refused.error().message.find("Minkowski sum 3D"), std::string::npos);
}

TEST(ConvexMinkowskiSum3, OverlayEdgeLimit) {
  std::mt19937_64 rng(6);
  const Polytope3 a = Hull(testing::EllipsoidPoints(rng, 500, 1, 1, 1, {}));
  Minkowski3Options options;
  options.max_overlay_edges = 100;
  const Result<MinkowskiSum3> s = ConvexMinkowskiSum3(a, a, options);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().status, Status::kLimitExceeded);
}

}  // namespace
}  // namespace cspace::geometry
