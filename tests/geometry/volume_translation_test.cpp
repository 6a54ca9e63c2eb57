// Volume translation on grids (volume_translation.h): the word-parallel
// dilation against Fig. 7's direct loop bit for bit, and the conservative
// C-space of solids against analytic sums (Wang 2009, §5.1; Fig. 8's cases).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/volume_translation.h"

namespace cspace::geometry {
namespace {

BitGrid RandomGrid(const GridFrame& f, double density, std::mt19937& rng) {
  BitGrid g(f);
  std::bernoulli_distribution on(density);
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i) {
        if (on(rng)) g.Set(i, j, k);
      }
    }
  }
  return g;
}

// Random robots: scattered cells and runs, reaching across word boundaries.
std::vector<CellOffset> RandomRobot(int dim, std::mt19937& rng) {
  std::uniform_int_distribution<int> dx(-70, 70), dyz(-4, 4), len(1, 40), count(1, 12);
  std::vector<CellOffset> out;
  for (int n = count(rng); n > 0; --n) {
    const CellOffset o{dx(rng), dyz(rng), dim == 3 ? dyz(rng) : 0};
    const int l = n % 3 == 0 ? len(rng) : 1;
    for (int t = 0; t < l; ++t) out.push_back({o.dx + t, o.dy, o.dz});
  }
  return out;
}

TEST(VolumeTranslation, FastEqualsTheDirectLoop) {
  const unsigned seed = 20261217;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> nx(1, 200), ny(1, 12), nz(1, 6);
  std::uniform_real_distribution<double> density(0.0, 0.3);
  for (int trial = 0; trial < 300; ++trial) {
    const int dim = trial % 2 == 0 ? 2 : 3;
    const GridFrame f{{0, 0, 0}, 1.0, nx(rng), ny(rng), dim == 3 ? nz(rng) : 1};
    const BitGrid obstacle = RandomGrid(f, density(rng), rng);
    const auto robot = RandomRobot(dim, rng);
    const Outside outside = trial % 4 < 2 ? Outside::kFree : Outside::kBlocked;
    const auto direct = DilateDirect(obstacle, robot, outside, {});
    const auto fast = Dilate(obstacle, robot, outside, {}, 1 + trial % 2);
    ASSERT_TRUE(direct.ok() && fast.ok());
    ASSERT_TRUE(fast.value() == direct.value())
        << "seed " << seed << " trial " << trial << ": " << fast.value().Count() << " cells vs "
        << direct.value().Count();
  }
}

TEST(VolumeTranslation, WindowDecidesOnlyItsCells) {
  std::mt19937 rng(3);
  const GridFrame f{{0, 0, 0}, 1.0, 90, 20, 10};
  const BitGrid obstacle = RandomGrid(f, 0.02, rng);
  const auto robot = RandomRobot(3, rng);
  const auto full = Dilate(obstacle, robot, Outside::kFree, {});
  const CellWindow w{{10, 3, 2}, {70, 15, 8}};
  const auto part = DilateDirect(obstacle, robot, Outside::kFree, {}, w);
  ASSERT_TRUE(full.ok() && part.ok());
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i) {
        const bool in = i >= 10 && i < 70 && j >= 3 && j < 15 && k >= 2 && k < 8;
        ASSERT_EQ(part.value().Get(i, j, k), in && full.value().Get(i, j, k));
      }
    }
  }
}

// The conservative C-space of a solid obstacle and robot on a frame.
BitGrid SolidCspace(const ImplicitSolid& obstacle, const ImplicitSolid& robot, const GridFrame& f) {
  const auto cells = RasterizeConservative(obstacle, f, {}, 2);
  const auto offsets = ConservativeOffsets(robot, f.cell, f.Dimension(), 1 << 22, {});
  EXPECT_TRUE(cells.ok() && offsets.ok());
  auto out = Dilate(cells.value(), offsets.value(), Outside::kFree, {}, 2);
  EXPECT_TRUE(out.ok());
  return out.value();
}

double Distance(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

// Sphere (+) (-sphere) is the sphere of the summed radii about c1 - c2: every
// cell meeting it is marked, and marked cells' centres lie within 3 half
// cell diagonals of it (one for each rasterisation, one for the cell's
// offset e; volume_translation.h).
TEST(SolidCspace, SphereAndSphereIsTheSphereOfSummedRadii) {
  const Point3 c1{0.31, -0.12, 0.07}, c2{0.05, 0.11, -0.02};
  const double r1 = 0.43, r2 = 0.17, R = r1 + r2;
  const GridFrame f{{-1, -1, -1}, 0.04, 50, 50, 50};
  const BitGrid c = SolidCspace(ImplicitSolid::Sphere(c1, r1), ImplicitSolid::Sphere(c2, r2), f);
  const Point3 centre{c1.x - c2.x, c1.y - c2.y, c1.z - c2.z};
  const double rho = 0.5 * f.cell * std::sqrt(3.0);
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i) {
        const double dx = std::max({f.X(i) - centre.x, 0.0, centre.x - f.X(i + 1)});
        const double dy = std::max({f.Y(j) - centre.y, 0.0, centre.y - f.Y(j + 1)});
        const double dz = std::max({f.Z(k) - centre.z, 0.0, centre.z - f.Z(k + 1)});
        if (std::sqrt(dx * dx + dy * dy + dz * dz) < R) {
          ASSERT_TRUE(c.Get(i, j, k));
        }
        if (c.Get(i, j, k)) {
          ASSERT_LE(Distance(f.Center(i, j, k), centre), R + 3 * rho + 1e-9);
        }
      }
    }
  }
}

// Box (+) (-box) in 2D is the box of summed sizes; the same two assertions.
TEST(SolidCspace, BoxAndBoxIsTheBoxOfSummedSizes) {
  const Point3 lo{-0.4, -0.1, -1}, hi{0.2, 0.35, 1};      // obstacle
  const Point3 rlo{-0.13, -0.07, -1}, rhi{0.21, 0.1, 1};  // robot about its reference
  const GridFrame f{{-1, -1, 0}, 0.025, 80, 80, 1};
  const BitGrid c = SolidCspace(ImplicitSolid::Box(lo, hi), ImplicitSolid::Box(rlo, rhi), f);
  // O (+) (-R) = [lo - rhi, hi - rlo].
  const double x0 = lo.x - rhi.x, x1 = hi.x - rlo.x, y0 = lo.y - rhi.y, y1 = hi.y - rlo.y;
  const double rho = 0.5 * f.cell * std::sqrt(2.0);
  std::size_t inside = 0;
  for (int j = 0; j < f.ny; ++j) {
    for (int i = 0; i < f.nx; ++i) {
      // The open sum meets the half-open cell.
      if (f.X(i) < x1 && f.X(i + 1) > x0 && f.Y(j) < y1 && f.Y(j + 1) > y0) {
        ASSERT_TRUE(c.Get(i, j, 0)) << i << " " << j;
        ++inside;
      }
      if (c.Get(i, j, 0)) {
        const Point3 m = f.Center(i, j, 0);
        const double dx = std::max({x0 - m.x, 0.0, m.x - x1}),
                     dy = std::max({y0 - m.y, 0.0, m.y - y1});
        ASSERT_LE(std::sqrt(dx * dx + dy * dy), 3 * rho + 1e-9) << i << " " << j;
      }
    }
  }
  EXPECT_GT(inside, 500u);
}

// A G surface solid (clipped to a box) and a sphere robot: points o - r of the
// exact sum, drawn densely, all fall in marked cells.
TEST(SolidCspace, PeriodicSumIsNeverUnder) {
  const Point3 dlo{-0.5, -0.5, -0.5}, dhi{0, 0, 0};
  const ImplicitSolid g = ImplicitSolid::Intersection(
      ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kG, 1, 0, 0)),
      ImplicitSolid::Box(dlo, dhi));
  const double r = 0.06;
  const GridFrame f{{-0.6, -0.6, -0.6}, 0.02, 35, 35, 35};
  const BitGrid c = SolidCspace(g, ImplicitSolid::Sphere({0, 0, 0}, r), f);
  EXPECT_LT(c.Count(), f.Cells());
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.5, 0), v(-1, 1);
  int checked = 0;
  while (checked < 100000) {
    const Point3 o{u(rng), u(rng), u(rng)};
    if (g.Value(o) > 0) continue;
    Point3 d{v(rng), v(rng), v(rng)};
    if (d.x * d.x + d.y * d.y + d.z * d.z > 1) continue;
    const Point3 x{o.x - r * d.x, o.y - r * d.y, o.z - r * d.z};
    const int i = int(std::floor((x.x - f.origin.x) / f.cell)),
              j = int(std::floor((x.y - f.origin.y) / f.cell)),
              k = int(std::floor((x.z - f.origin.z) / f.cell));
    ++checked;
    ASSERT_TRUE(c.Inside(i, j, k));
    ASSERT_TRUE(c.Get(i, j, k)) << x.x << " " << x.y << " " << x.z;
  }
}

// Wang's Fig. 8: A (+) B by volume translation on the domain's grid, B
// clipped to the domain (a bounded robot), fast and direct bit for bit.
BitGrid Fig8Sum(const ImplicitSolid& a, const ImplicitSolid& b, const GridFrame& f,
                const Point3& lo, const Point3& hi, std::size_t* direct_count) {
  const auto cells = RasterizeConservative(a, f, {}, 2);
  const ImplicitSolid robot =
      ImplicitSolid::Reflected(ImplicitSolid::Intersection(b, ImplicitSolid::Box(lo, hi)));
  const auto offsets = ConservativeOffsets(robot, f.cell, 3, 1 << 22, {});
  EXPECT_TRUE(cells.ok() && offsets.ok());
  const auto fast = Dilate(cells.value(), offsets.value(), Outside::kFree, {}, 2);
  const auto direct = DilateDirect(cells.value(), offsets.value(), Outside::kFree, {});
  EXPECT_TRUE(fast.value() == direct.value());
  *direct_count = direct.value().Count();
  return fast.value();
}

TEST(SolidCspace, WangFigure8Cases) {
  const Point3 lo{-1, -1, -1}, hi{0, 0, 0};
  const auto P = ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kP, 1, 0, 0));
  const auto G = ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kG, 1, 0, 0));
  // (a) The micelle as Fig. 8 prints it, 8 - cos - cos - cos, is positive
  // everywhere (>= 5): an empty solid, so its sum is empty. Example 2's
  // micelle 4 - 3 (cos + cos + cos) stands in for it.
  const auto printed =
      ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kMicelle, 1, 8, 1));
  const GridFrame f25{lo, 1.0 / 25, 25, 25, 25};
  std::size_t direct = 0;
  EXPECT_EQ(Fig8Sum(P, printed, f25, lo, hi, &direct).Count(), 0u);
  const auto micelle =
      ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kMicelle, 1, 4, 3));
  const BitGrid a = Fig8Sum(P, micelle, f25, lo, hi, &direct);
  EXPECT_EQ(a.Count(), direct);
  EXPECT_GT(a.Count(), RasterizeConservative(P, f25, {}).value().Count());
  // (c) G surface (+) sphere of radius 0.05 on 50^3.
  const GridFrame f50{lo, 1.0 / 50, 50, 50, 50};
  const BitGrid c = Fig8Sum(G, ImplicitSolid::Sphere({0, 0, 0}, 0.05), f50, lo, hi, &direct);
  EXPECT_EQ(c.Count(), direct);
  EXPECT_GT(c.Count(), RasterizeConservative(G, f50, {}).value().Count());
  EXPECT_LT(c.Count(), f50.Cells());
  std::printf("Fig. 8 (a) P (+) micelle 25^3: %zu cells, volume %.6f\n", a.Count(),
              a.Count() / 25.0 / 25 / 25);
  std::printf("Fig. 8 (c) G (+) sphere 50^3: %zu cells, volume %.6f\n", c.Count(),
              c.Count() / 50.0 / 50 / 50);
}

TEST(SolidCspace, UnboundedRobotIsAnError) {
  const auto r = ConservativeOffsets(
      ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kG, 1, 0, 0)), 0.1, 3, 1000, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kLimitExceeded);
  const auto big = ConservativeOffsets(ImplicitSolid::Sphere({0, 0, 0}, 10), 0.01, 3, 1000, {});
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().limit, Limit::kGridCells);
}

}  // namespace
}  // namespace cspace::geometry
