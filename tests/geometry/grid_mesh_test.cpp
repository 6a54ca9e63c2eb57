// Marching cubes and tetrahedra (grid_mesh.h): closed and consistently oriented
// meshes, whose enclosed volume tends to the set cells'.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "cspace/geometry/grid_mesh.h"
#include "cspace/geometry/implicit_solid.h"

namespace cspace::geometry {
namespace {

// Every directed edge once and its reverse once; the signed volume.
double CheckClosed(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  double volume = 0;
  for (const auto& t : m.triangles) {
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
    const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    volume += (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
               a.z * (b.x * c.y - b.y * c.x)) /
              6;
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << " " << edge.second;
    const auto back = directed.find({edge.second, edge.first});
    EXPECT_TRUE(back != directed.end() && back->second == 1) << edge.first << " " << edge.second;
  }
  return volume;
}

// The 256 single-cube cases: closed and oriented, the signed volume positive.
TEST(MarchingCubes, EveryCubeCaseGivesAClosedOrientedMesh) {
  const GridFrame two{{0, 0, 0}, 1, 2, 2, 2};
  for (int set = 1; set < 256; ++set) {
    BitGrid g(two);
    for (int c = 0; c < 8; ++c) {
      if (set >> c & 1) g.Set(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    }
    const TriangleMesh m = MarchingCubes(g, 1 << 20).value();
    EXPECT_GT(CheckClosed(m), 0.0) << "case " << set;
  }
}

// One set cell: the surface is the octahedron through the midpoints to its
// six neighbours' centres (eight corner triangles, one per cube around it),
// of volume (4 / 3) (h / 2)^3.
TEST(MarchingCubes, OneCellIsAnOctahedron) {
  const GridFrame f{{0, 0, 0}, 2, 3, 3, 3};
  BitGrid g(f);
  g.Set(1, 1, 1);
  const TriangleMesh m = MarchingCubes(g, 100).value();
  EXPECT_EQ(m.triangles.size(), 8u);
  EXPECT_EQ(m.vertices.size(), 6u);
  EXPECT_NEAR(CheckClosed(m), 4.0 / 3.0, 1e-12);
}

// Random grids, both methods: closed and oriented, the signed volume positive.
TEST(GridMesh, RandomGridsGiveClosedOrientedMeshes) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const GridFrame f{{0.5, -1, 2}, 0.5, 6 + trial % 4, 5, 4 + trial % 3};
    BitGrid g(f);
    std::bernoulli_distribution on(0.1 + 0.04 * trial);
    for (int k = 0; k < f.nz; ++k) {
      for (int j = 0; j < f.ny; ++j) {
        for (int i = 0; i < f.nx; ++i) {
          if (on(rng)) g.Set(i, j, k);
        }
      }
    }
    for (const bool cubes : {true, false}) {
      const TriangleMesh m = (cubes ? MarchingCubes : MarchingTetrahedra)(g, 1 << 20).value();
      EXPECT_EQ(m.triangles.empty(), g.Count() == 0);
      EXPECT_GT(CheckClosed(m), g.Count() > 0 ? 0.0 : -1.0) << "trial " << trial << " " << cubes;
    }
  }
}

// A ball: both methods bound nearly the cells' volume; cubes with about half
// the triangles; the cap holds.
TEST(MarchingCubes, BallVolumeIsTheCellsVolumeWithFewerTriangles) {
  const GridFrame f{{-1, -1, -1}, 0.05, 40, 40, 40};
  const auto ball = RasterizeConservative(ImplicitSolid::Sphere({0.03, 0, -0.02}, 0.7), f, {});
  const TriangleMesh cubes = MarchingCubes(ball.value(), 1 << 22).value();
  const TriangleMesh tetrahedra = MarchingTetrahedra(ball.value(), 1 << 22).value();
  EXPECT_LT(cubes.triangles.size(), 0.6 * tetrahedra.triangles.size());
  const auto capped = MarchingCubes(ball.value(), 1000);
  ASSERT_FALSE(capped.ok());
  EXPECT_EQ(capped.error().limit, Limit::kGridCells);
  const double cells = ball.value().Count() * f.cell * f.cell * f.cell;
  const double volume = CheckClosed(cubes);
  EXPECT_GT(volume, 0.85 * cells);
  EXPECT_LT(volume, cells);
  EXPECT_NEAR(volume, CheckClosed(tetrahedra), 0.02 * cells);
}

TEST(MarchingTetrahedra, BallVolumeIsTheCellsVolume) {
  const GridFrame f{{-1, -1, -1}, 0.05, 40, 40, 40};
  const auto ball = RasterizeConservative(ImplicitSolid::Sphere({0.03, 0, -0.02}, 0.7), f, {});
  const TriangleMesh m = MarchingTetrahedra(ball.value(), 1 << 22).value();
  const auto capped = MarchingTetrahedra(ball.value(), 1000);
  ASSERT_FALSE(capped.ok());
  EXPECT_EQ(capped.error().limit, Limit::kGridCells);
  const double cells = ball.value().Count() * f.cell * f.cell * f.cell;
  const double volume = CheckClosed(m);
  // The surface runs half a cell inside the cells' boundary, less at edges.
  EXPECT_GT(volume, 0.85 * cells);
  EXPECT_LT(volume, cells);
  // Every vertex lies within a cell of the ball's sphere.
  for (const Point3& v : m.vertices) {
    const double r =
        std::sqrt((v.x - 0.03) * (v.x - 0.03) + v.y * v.y + (v.z + 0.02) * (v.z + 0.02));
    EXPECT_LT(std::abs(r - 0.7), 2 * f.cell);
  }
}

}  // namespace
}  // namespace cspace::geometry
