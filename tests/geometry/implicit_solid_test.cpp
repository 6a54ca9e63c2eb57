// Implicit solids (implicit_solid.h): the Lipschitz bound every conservative
// decision rests on, the periodic families of Wang (2009) Fig. 1, CSG and
// transforms, and the conservative rasterisation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cspace/geometry/implicit_solid.h"

namespace cspace::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

ImplicitSolid Family(PeriodicFamily f, double period = 1, double level = 4, double scale = 3) {
  return ImplicitSolid::Periodic(PeriodicFamilyTerms(f, period, level, scale));
}

// Every family equals its closed form at random points.
TEST(PeriodicFamilies, AreTheNodalFormulas) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int n = 0; n < 200; ++n) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const double X = 2 * kPi * x, Y = 2 * kPi * y, Z = 2 * kPi * z;
    const Point3 r{x, y, z};
    EXPECT_NEAR(Family(PeriodicFamily::kP).Value(r), std::cos(X) + std::cos(Y) + std::cos(Z),
                1e-12);
    EXPECT_NEAR(Family(PeriodicFamily::kD).Value(r),
                std::cos(X) * std::cos(Y) * std::cos(Z) - std::sin(X) * std::sin(Y) * std::sin(Z),
                1e-12);
    EXPECT_NEAR(Family(PeriodicFamily::kG).Value(r),
                std::sin(X) * std::cos(Y) + std::sin(Y) * std::cos(Z) + std::sin(Z) * std::cos(X),
                1e-12);
    EXPECT_NEAR(
        Family(PeriodicFamily::kIwp).Value(r),
        2 * (std::cos(X) * std::cos(Y) + std::cos(Y) * std::cos(Z) + std::cos(Z) * std::cos(X)) -
            (std::cos(2 * X) + std::cos(2 * Y) + std::cos(2 * Z)),
        1e-12);
    EXPECT_NEAR(Family(PeriodicFamily::kMicelle).Value(r),
                4 - 3 * (std::cos(X) + std::cos(Y) + std::cos(Z)), 1e-12);
    // A period of 2 stretches the cell: G(r) with period 2 is G(r / 2).
    EXPECT_NEAR(Family(PeriodicFamily::kG, 2).Value(r),
                Family(PeriodicFamily::kG).Value({x / 2, y / 2, z / 2}), 1e-12);
  }
  EXPECT_EQ(PeriodicFamilyByName("I-WP"), PeriodicFamily::kIwp);
  EXPECT_FALSE(PeriodicFamilyByName("gyroid").has_value());
}

// |psi(p) - psi(q)| <= L |p - q| on random close pairs, for each kind of
// node: the bound RasterizeConservative trusts.
TEST(ImplicitSolid, LipschitzBoundHolds) {
  Affine3 shear;
  shear.m[0][1] = 0.7;
  shear.m[2][2] = 0.5;
  shear.t[0] = 0.3;
  const ImplicitSolid box = ImplicitSolid::Box({-0.3, -0.2, -0.1}, {0.4, 0.3, 0.2});
  const std::vector<ImplicitSolid> solids = {
      ImplicitSolid::Sphere({0.1, 0.2, 0.3}, 0.4),
      box,
      ImplicitSolid::Cylinder(0.1, -0.1, 0.3, -0.2, 0.4),
      ImplicitSolid::HalfSpace({1, 2, -2}, 0.5),
      ImplicitSolid::Torus({0, 0, 0.1}, 0.5, 0.15),
      Family(PeriodicFamily::kG),
      Family(PeriodicFamily::kIwp, 0.7),
      Family(PeriodicFamily::kRods, 1.3, 1, 0.5),
      ImplicitSolid::Intersection(Family(PeriodicFamily::kD), box),
      ImplicitSolid::Difference(box, ImplicitSolid::Sphere({0, 0, 0}, 0.2)),
      ImplicitSolid::Transformed(Family(PeriodicFamily::kP), shear).value(),
      ImplicitSolid::Reflected(ImplicitSolid::Torus({0.2, 0, 0}, 0.5, 0.1)),
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), d(-0.05, 0.05);
  for (std::size_t s = 0; s < solids.size(); ++s) {
    const double L = solids[s].Lipschitz();
    for (int n = 0; n < 3000; ++n) {
      const Point3 p{u(rng), u(rng), u(rng)};
      const Point3 q{p.x + d(rng), p.y + d(rng), p.z + d(rng)};
      const double dist = std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) +
                                    (p.z - q.z) * (p.z - q.z));
      ASSERT_LE(std::abs(solids[s].Value(p) - solids[s].Value(q)), L * dist * (1 + 1e-12) + 1e-14)
          << "solid " << s;
    }
  }
  EXPECT_NEAR(Family(PeriodicFamily::kP).Lipschitz(), 3 * 2 * kPi, 1e-12);
}

// RangeRow's bounds hold on random points of each region (a box within a
// ball), for every kind of node, and for a periodic model on a small one
// they are far tighter than the Lipschitz bound alone.
TEST(ImplicitSolid, RangeBoundsHoldOnTheCell) {
  Affine3 shear;
  shear.m[0][1] = 0.7;
  shear.m[2][2] = 0.5;
  const ImplicitSolid box = ImplicitSolid::Box({-0.3, -0.2, -0.1}, {0.4, 0.3, 0.2});
  Affine3 turn;
  turn.m[0][0] = std::cos(0.5), turn.m[0][1] = -std::sin(0.5);
  turn.m[1][0] = std::sin(0.5), turn.m[1][1] = std::cos(0.5);
  const std::vector<ImplicitSolid> solids = {
      ImplicitSolid::Sphere({0.1, 0.2, 0.3}, 0.4),
      ImplicitSolid::Torus({0, 0, 0.1}, 0.5, 0.15),
      box,
      ImplicitSolid::HalfSpace({1, -2, 0.5}, 0.1),
      ImplicitSolid::Transformed(box, turn).value(),
      ImplicitSolid::Transformed(ImplicitSolid::HalfSpace({1, 0, 0}, 0.2), shear).value(),
      Family(PeriodicFamily::kG),
      Family(PeriodicFamily::kIwp, 0.7),
      ImplicitSolid::Intersection(Family(PeriodicFamily::kD), box),
      ImplicitSolid::Difference(box, Family(PeriodicFamily::kP, 0.3)),
      ImplicitSolid::Union(Family(PeriodicFamily::kG, 0.5), ImplicitSolid::Sphere({0, 0, 0}, 0.2)),
      ImplicitSolid::Transformed(Family(PeriodicFamily::kP), shear).value(),
  };
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1, 1), radius(0.001, 0.2);
  for (std::size_t s = 0; s < solids.size(); ++s) {
    for (int n = 0; n < 400; ++n) {
      const Point3 c{u(rng), u(rng), u(rng)}, step{0.013, 0, 0};
      const Point3 e{radius(rng), radius(rng), n % 4 == 0 ? 0.0 : radius(rng)};
      const double rho = std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
      double lo[4], hi[4];
      solids[s].RangeRow(c, step, 4, e, rho, lo, hi);
      std::uniform_real_distribution<double> w(-1, 1);
      for (int i = 0; i < 4; ++i) {
        for (int m = 0; m < 20; ++m) {
          // Corners and faces of the box too.
          const double fx = m % 5 == 0 ? (m % 2 ? 1 : -1) : w(rng), fy = w(rng),
                       fz = m % 3 == 0 ? -1 : w(rng);
          const Point3 p{c.x + i * step.x + fx * e.x, c.y + fy * e.y, c.z + fz * e.z};
          const double v = solids[s].Value(p);
          ASSERT_LE(lo[i], v + 1e-12) << "solid " << s;
          ASSERT_GE(hi[i], v - 1e-12) << "solid " << s;
        }
      }
    }
  }
  double lo = 0, hi = 0;
  const ImplicitSolid g = Family(PeriodicFamily::kG);
  g.RangeRow({0.1, 0.2, 0.3}, {0, 0, 0}, 1, {0.006, 0.006, 0.006}, 0.01, &lo, &hi);
  EXPECT_LT(hi - lo, 0.5 * 2 * g.Lipschitz() * 0.01);
}

// The row evaluation (an angle recurrence between exact cosines) agrees with
// the pointwise one far inside RasterizeConservative's slack of 1e-9 |mu|.
TEST(ImplicitSolid, RowValuesAreThePointValues) {
  Affine3 turn;
  turn.m[0][0] = std::cos(0.3), turn.m[0][1] = -std::sin(0.3);
  turn.m[1][0] = std::sin(0.3), turn.m[1][1] = std::cos(0.3);
  const ImplicitSolid solid = ImplicitSolid::Union(
      ImplicitSolid::Transformed(Family(PeriodicFamily::kG, 0.37), turn).value(),
      ImplicitSolid::Sphere({0.5, 0.5, 0.5}, 0.3));
  const Point3 start{-3.1, 0.7, 1.9}, step{0.0123, 0, 0};
  std::vector<double> row(1000);
  solid.ValueRow(start, step, 1000, row.data());
  for (int i = 0; i < 1000; ++i) {
    EXPECT_NEAR(row[i], solid.Value({start.x + i * step.x, start.y, start.z}), 1e-11) << i;
  }
}

TEST(ImplicitSolid, BoundsFollowTheTree) {
  const auto a = ImplicitSolid::Sphere({0, 0, 0}, 1), b = ImplicitSolid::Box({2, 2, 2}, {3, 4, 5});
  const auto u = ImplicitSolid::Union(a, b).Bounds();
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->lo.x, -1);
  EXPECT_EQ(u->hi.z, 5);
  EXPECT_FALSE(Family(PeriodicFamily::kG).Bounds().has_value());
  EXPECT_FALSE(ImplicitSolid::Union(a, Family(PeriodicFamily::kG)).Bounds().has_value());
  const auto clipped = ImplicitSolid::Intersection(Family(PeriodicFamily::kG), b).Bounds();
  ASSERT_TRUE(clipped.has_value());
  EXPECT_EQ(clipped->lo.y, 2);
  Affine3 twice;
  for (int i = 0; i < 3; ++i) twice.m[i][i] = 2;
  const auto moved = ImplicitSolid::Transformed(a, twice).value();
  EXPECT_DOUBLE_EQ(moved.Bounds()->hi.x, 2);
  EXPECT_DOUBLE_EQ(moved.Value({2, 0, 0}), 0);
  EXPECT_DOUBLE_EQ(moved.Lipschitz(), std::sqrt(3.0) / 2);
  Affine3 flat;
  flat.m[2][2] = 0;
  const auto singular = ImplicitSolid::Transformed(a, flat);
  ASSERT_FALSE(singular.ok());
  EXPECT_EQ(singular.error().status, Status::kZeroVolume);
}

// The distance from a point to a closed box (0 inside).
double BoxDistance(const Point3& p, const Point3& lo, const Point3& hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  const double dz = std::max({lo.z - p.z, 0.0, p.z - hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Every cell meeting the ball is set; every set cell's centre lies within the
// ball grown by half a cell diagonal (the distance primitive's bound).
TEST(Rasterize, SphereCellsAreTheMeetingCellsAndTheBound) {
  const Point3 c{0.137, -0.291, 0.05};
  const double R = 0.61;
  const GridFrame f{{-1, -1, -1}, 0.05, 40, 40, 40};
  const auto grid = RasterizeConservative(ImplicitSolid::Sphere(c, R), f, {}, 2);
  ASSERT_TRUE(grid.ok());
  const double rho = 0.5 * f.cell * std::sqrt(3.0);
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i) {
        const Point3 lo{f.X(i), f.Y(j), f.Z(k)}, hi{f.X(i + 1), f.Y(j + 1), f.Z(k + 1)};
        const Point3 m = f.Center(i, j, k);
        const double centre_distance = std::sqrt(
            (m.x - c.x) * (m.x - c.x) + (m.y - c.y) * (m.y - c.y) + (m.z - c.z) * (m.z - c.z));
        if (BoxDistance(c, lo, hi) < R) {
          EXPECT_TRUE(grid.value().Get(i, j, k)) << i << " " << j;
        }
        if (grid.value().Get(i, j, k)) {
          EXPECT_LE(centre_distance, R + rho * (1 + 1e-9));
        }
      }
    }
  }
}

// Points of a periodic solid (psi <= 0), drawn densely, all land in set cells,
// in 3D and on a 2D slice; the solid is not everything.
TEST(Rasterize, PeriodicSolidIsNeverUnder) {
  for (const int dim : {2, 3}) {
    const ImplicitSolid g = Family(PeriodicFamily::kG, 0.8);
    const GridFrame f{{-0.6, -0.4, -0.5}, 0.037, 37, 41, dim == 3 ? 29 : 1};
    const auto grid = RasterizeConservative(g, f, {}, 2);
    ASSERT_TRUE(grid.ok());
    EXPECT_LT(grid.value().Count(), f.Cells());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(0, f.nx * f.cell), uy(0, f.ny * f.cell),
        uz(0, f.nz * f.cell);
    int inside = 0;
    for (int n = 0; n < 200000; ++n) {
      const Point3 p{f.origin.x + ux(rng), f.origin.y + uy(rng),
                     dim == 3 ? f.origin.z + uz(rng) : 0.0};
      if (g.Value(p) > 0) continue;
      ++inside;
      const int i = int(std::floor((p.x - f.origin.x) / f.cell));
      const int j = int(std::floor((p.y - f.origin.y) / f.cell));
      const int k = dim == 3 ? int(std::floor((p.z - f.origin.z) / f.cell)) : 0;
      if (!grid.value().Inside(i, j, k)) continue;
      ASSERT_TRUE(grid.value().Get(i, j, k)) << "dim " << dim << " point " << p.x << " " << p.y;
    }
    EXPECT_GT(inside, 50000);
  }
}

// An axis-parallel box on the cells' lines: the cells whose closed boxes
// meet it, no ring more (the box's own bound, not the half diagonal's).
TEST(Rasterize, AlignedBoxIsItsClosedCells) {
  const GridFrame f{{0, 0, 0}, 0.125, 16, 16, 1};
  const auto g = RasterizeConservative(ImplicitSolid::Box({0.25, 0.5, -1}, {0.75, 1.0, 1}), f, {});
  ASSERT_TRUE(g.ok());
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      EXPECT_EQ(g.value().Get(i, j, 0), i >= 1 && i <= 6 && j >= 3 && j <= 8) << i << " " << j;
    }
  }
}

TEST(Rasterize, StopsAtTheDeadline) {
  std::atomic<bool> cancel{true};
  const auto r = RasterizeConservative(Family(PeriodicFamily::kG), {{0, 0, 0}, 0.01, 64, 64, 64},
                                       Deadline().WithCancel(&cancel));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kCancelled);
}

}  // namespace
}  // namespace cspace::geometry
