// ConvexHull3 (the library's exact quickhull) against CGAL's convex_hull_3
// with the same normal form (coplanar triangles merged, vertices on edges
// dropped): the same vertices and the same faces, exactly, on points in
// general position and on the degenerate sets a hull meets in practice
// (lattices, boxes with points on their faces and edges, duplicates, points
// on few planes, tiny and huge scales).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "cgal_oracle_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "polytope_checks.h"
#include "random_polytopes.h"

namespace cspace::geometry {
namespace {

using Key = std::tuple<double, double, double>;

Key KeyOf(const Point3& p) { return {p.x, p.y, p.z}; }

// Faces as sets of their vertices' coordinates: independent of numbering and
// of where each cycle starts.
std::set<std::set<Key>> FaceSets(const Polytope3& p) {
  std::set<std::set<Key>> out;
  for (const auto& f : p.faces) {
    std::set<Key> s;
    for (const int v : f) s.insert(KeyOf(p.vertices[v]));
    out.insert(s);
  }
  return out;
}

// tol: CheckConvexBoundary's (absolute, floating-point) planarity and
// convexity tolerance, for the scale of the points.
void ExpectSameHull(const std::vector<Point3>& points, const std::string& what, double tol = 1e-9) {
  SCOPED_TRACE(what);
  const Result<Polytope3> ours = ConvexHull3(points);
  ASSERT_TRUE(ours.ok()) << ours.error().message;
  const Polytope3 cgal = testing::CgalConvexHull3(points);
  std::set<Key> a, b;
  for (const Point3& p : ours.value().vertices) a.insert(KeyOf(p));
  for (const Point3& p : cgal.vertices) b.insert(KeyOf(p));
  EXPECT_EQ(a.size(), ours.value().vertices.size());  // no vertex twice
  ASSERT_EQ(a, b);
  EXPECT_EQ(FaceSets(ours.value()), FaceSets(cgal));
  EXPECT_EQ(testing::CheckConvexBoundary(ours.value(), tol), "");
}

TEST(ConvexHull3VsCgal, GeneralPositionAndDegenerateSets) {
  std::mt19937_64 rng(314);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const int n : {4, 5, 10, 100, 1000, 3000}) {
    ExpectSameHull(testing::EllipsoidPoints(rng, n, 1, 2, 3, {0.5, -1, 2}),
                   "ellipsoid " + std::to_string(n));
    std::vector<Point3> cube;
    for (int i = 0; i < n; ++i) cube.push_back({u(rng), u(rng), u(rng)});
    ExpectSameHull(cube, "random in a cube " + std::to_string(n));
  }
  for (const int k : {2, 3, 5, 8}) {  // a lattice: every point on a face or edge is coplanar
    std::vector<Point3> grid;
    for (int x = 0; x < k; ++x)
      for (int y = 0; y < k; ++y)
        for (int z = 0; z < k; ++z) grid.push_back({double(x), double(y), double(z)});
    std::shuffle(grid.begin(), grid.end(), rng);
    ExpectSameHull(grid, "lattice " + std::to_string(k));
  }
  for (int trial = 0; trial < 200; ++trial) {  // small integer sets: heavy degeneracy
    std::uniform_int_distribution<int> c(0, 3);
    std::vector<Point3> pts;
    const int n = 6 + trial % 40;
    for (int i = 0; i < n; ++i) pts.push_back({double(c(rng)), double(c(rng)), double(c(rng))});
    pts.push_back({0, 0, 0});
    pts.push_back({3, 0, 0});
    pts.push_back({0, 3, 0});
    pts.push_back({0, 0, 3});  // always spans
    ExpectSameHull(pts, "integers " + std::to_string(trial));
  }
  std::vector<Point3> box = testing::BoxPoints({0, 0, 0}, {2, 2, 2});
  for (int i = 0; i <= 4; ++i) {
    box.push_back({i * 0.5, 0, 0});         // on an edge
    box.push_back({i * 0.5, i * 0.25, 0});  // on a face
    box.push_back({1, 1, i * 0.5});         // inside and on faces
  }
  box.insert(box.end(), box.begin(), box.end());  // every point twice
  ExpectSameHull(box, "box with points on edges and faces, duplicated");
  for (const double s : {0x1p-300, 1e30, 1e-9}) {  // coordinates are refused above 1e40
    std::vector<Point3> scaled;
    for (const Point3& p : testing::EllipsoidPoints(rng, 300, 1, 1, 1, {0, 0, 0}))
      scaled.push_back({p.x * s, p.y * s, p.z * s});
    ExpectSameHull(scaled, "scaled ellipsoid", 1e-9 * s);
  }
  // Points on an octahedron's faces (rational barycentric combinations,
  // rounded: some on the planes, some a unit in the last place off).
  const std::vector<Point3> oct = testing::OctahedronPoints(1.0);
  std::vector<Point3> on_faces = oct;
  for (int i = 0; i < 500; ++i) {
    const Point3 &a = oct[rng() % oct.size()], &b = oct[rng() % oct.size()];
    const double t = (rng() % 8) / 8.0;
    on_faces.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
  }
  ExpectSameHull(on_faces, "octahedron with points on its edges");
  for (const int n : {3, 7, 64}) ExpectSameHull(testing::PrismPoints(n, 1.0, 2.0, 0.1), "prism");
}

}  // namespace
}  // namespace cspace::geometry
