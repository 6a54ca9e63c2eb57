// SE(2) layers and paths against CGAL: the layers contain the C-obstacle at
// every sampled heading of their intervals, and every path a seeded corpus
// gets is free under an exact check that shares no code with the planner.
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "cgal_oracle.h"
#include "cspace/geometry/cspace_se2.h"
#include "cspace/planner/plan_se2.h"
#include "random_polygons.h"
#include "test_files.h"

namespace cspace::planner {
namespace {

using geometry::Point2;
using geometry::PolygonWithHoles;
using geometry::RoundedShape2;

constexpr double kPi = std::numbers::pi;

// An L-shaped robot about its reference (non-convex).
PolygonWithHoles LRobot(double size) {
  return {{{-size / 2, -size / 4},
           {size / 2, -size / 4},
           {size / 2, 0},
           {0, 0},
           {0, size / 2},
           {-size / 2, size / 2}},
          {}};
}

std::vector<RoundedShape2> Shapes(const geometry::PolygonSet& set) {
  std::vector<RoundedShape2> out;
  for (const auto& p : set) out.push_back(geometry::MakeRoundedPolygon(p, 0.0));
  return out;
}

geometry::PolygonSet RandomObstacles(std::mt19937_64& rng, int n, double size) {
  std::uniform_real_distribution<double> u(0.1 * size, 0.9 * size), r(0.04 * size, 0.12 * size);
  geometry::PolygonSet out;
  for (int i = 0; i < n; ++i) {
    const double rx = r(rng);
    out.push_back(testing::RandomConvexPolygon(rng, 5 + i % 4, rx, 0.6 * rx, {u(rng), u(rng)}));
  }
  return out;
}

TEST(CspaceSe2Oracle, EachLayerHoldsTheCspaceAtEverySampledHeadingOfItsInterval) {
  const std::uint64_t seed = 21;
  std::mt19937_64 rng(seed);
  const geometry::PolygonSet obstacles = RandomObstacles(rng, 5, 10.0);
  const PolygonWithHoles robot = LRobot(1.5);
  const std::size_t k = 8;
  auto layers = geometry::BuildCspaceSe2(
      Shapes(obstacles), geometry::MakeRoundedPolygon(robot, 0.0), {0, 0}, k, 1e-4, {}, 2);
  ASSERT_TRUE(layers.ok()) << layers.error().message;
  const double step = 2 * kPi / k;
  for (std::size_t i = 0; i < k; ++i) {
    const double centre = geometry::LayerHeading(i, k);
    for (int j = 0; j < 100; ++j) {
      // Both ends of the interval, and 98 headings drawn inside it.
      const double theta =
          j == 0   ? centre - step / 2
          : j == 1 ? centre + step / 2
                   : centre + step * (std::uniform_real_distribution<double>(-0.5, 0.5)(rng));
      auto exact = geometry::BuildCspace2(obstacles, testing::Turned(robot, theta), {0, 0});
      ASSERT_TRUE(exact.ok());
      ASSERT_EQ(
          testing::DifferenceArea(exact.value().obstacles, layers.value().layers[i].obstacles), 0.0)
          << "seed " << seed << " layer " << i << " heading " << theta;
    }
  }
  // The over-approximation stated: the sweep radius is 2 reach sin(step / 4).
  const double reach = geometry::CoreReach(geometry::MakeRoundedPolygon(robot, 0.0), {0, 0});
  EXPECT_NEAR(layers.value().sweep_radius, 2 * reach * std::sin(step / 4), 1e-12);
  EXPECT_GE(layers.value().bound, layers.value().sweep_radius);
  EXPECT_LE(layers.value().bound, layers.value().sweep_radius + 1e-4);
}

// Whether every motion of the path is free: translations swept exactly at
// their heading, turns by the robot at 24 headings between their ends and at
// both ends.
bool PathIsFree(const Se2Plan& plan, const PolygonWithHoles& robot,
                const geometry::PolygonSet& obstacles, std::string* why) {
  for (std::size_t k = 1; k < plan.path.size(); ++k) {
    const Pose2 &a = plan.path[k - 1], &b = plan.path[k];
    if (a.p != b.p) {
      if (a.theta != b.theta) {
        *why = "motion " + std::to_string(k) + " moves and turns at once";
        return false;
      }
      if (testing::CgalSweepMeets(testing::Turned(robot, a.theta), a.p, b.p, obstacles)) {
        *why = "translation " + std::to_string(k) + " collides";
        return false;
      }
      continue;
    }
    const double d = std::remainder(b.theta - a.theta, 2 * kPi);
    for (int j = 0; j <= 24; ++j) {
      if (testing::CgalPlacedMeets(testing::Turned(robot, a.theta + d * j / 24), a.p, obstacles)) {
        *why = "turn " + std::to_string(k) + " collides at sample " + std::to_string(j);
        return false;
      }
    }
  }
  return true;
}

TEST(PlanSe2Oracle, EveryPathOfASeededCorpusIsFreeUnderAnIndependentCheck) {
  const std::uint64_t seed = 5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.3, 9.7), angle(-kPi, kPi);
  const GridFrame frame{{0, 0}, 0.1, 100, 100};
  int found = 0, no_path = 0;
  for (int scene = 0; scene < 100; ++scene) {
    const geometry::PolygonSet obstacles = RandomObstacles(rng, 4 + scene % 5, 10.0);
    const PolygonWithHoles robot =
        scene % 2 ? LRobot(1.2) : testing::Rectangle(-0.7, -0.15, 0.7, 0.15);
    const RoundedShape2 shape = geometry::MakeRoundedPolygon(robot, 0.0);
    const std::size_t k = 8 + 4 * (scene % 4);
    auto layers = geometry::BuildCspaceSe2(Shapes(obstacles), shape, {0, 0}, k, 1e-3, {}, 2);
    ASSERT_TRUE(layers.ok()) << "seed " << seed << " scene " << scene;
    // Endpoints free by the oracle.
    Pose2 ends[2];
    for (Pose2& e : ends) {
      do {
        e = {{u(rng), u(rng)}, angle(rng)};
      } while (testing::CgalPlacedMeets(testing::Turned(robot, e.theta), e.p, obstacles));
    }
    auto s = geometry::CspaceAtHeading(Shapes(obstacles), shape, {0, 0}, ends[0].theta, 1e-3);
    auto g = geometry::CspaceAtHeading(Shapes(obstacles), shape, {0, 0}, ends[1].theta, 1e-3);
    ASSERT_TRUE(s.ok() && g.ok());
    std::vector<geometry::PolygonSet> sets;
    for (auto& layer : layers.value().layers) sets.push_back(std::move(layer.obstacles));
    const LayeredGrid2 space(std::move(sets), frame, 2);
    const FreeSpace2d start_space(s.value().obstacles), goal_space(g.value().obstacles);
    const Search search = scene % 3 == 0 ? Search::kAnyAngle : Search::kAStar;
    const Se2Plan plan =
        PlanSe2(space, start_space, goal_space, {ends[0], ends[1], search, layers.value().reach});
    // The endpoints' C-spaces of the obstacles near them only
    // (EndpointObstacles) give the same answer.
    auto near_space = [&](const Pose2& end) {
      std::vector<RoundedShape2> near;
      const auto all = Shapes(obstacles);
      for (std::size_t i : EndpointObstacles(all, shape, {0, 0}, 1e-3, end.p, frame))
        near.push_back(all[i]);
      return FreeSpace2d(
          geometry::CspaceAtHeading(near, shape, {0, 0}, end.theta, 1e-3).value().obstacles);
    };
    const Se2Plan local = PlanSe2(space, near_space(ends[0]), near_space(ends[1]),
                                  {ends[0], ends[1], search, layers.value().reach});
    EXPECT_EQ(local.status, plan.status) << "seed " << seed << " scene " << scene;
    EXPECT_EQ(local.path, plan.path) << "seed " << seed << " scene " << scene;
    ASSERT_TRUE(plan.status == PlanStatus::kFound || plan.status == PlanStatus::kNoPath)
        << "seed " << seed << " scene " << scene << ": " << PlanStatusName(plan.status);
    if (plan.status == PlanStatus::kNoPath) {
      ++no_path;
      continue;
    }
    ++found;
    EXPECT_EQ(plan.path.front(), ends[0]);
    EXPECT_EQ(plan.path.back(), ends[1]);
    std::string why;
    EXPECT_TRUE(PathIsFree(plan, robot, obstacles, &why))
        << "seed " << seed << " scene " << scene << " (" << SearchName(search) << "): " << why;
  }
  // The corpus must exercise the check: most scenes have a path.
  EXPECT_GE(found, 60) << "no_path in " << no_path;
  RecordProperty("found", found);
  RecordProperty("no_path", no_path);
}

// The blocked cells of a map (frame without yaw) near a box of the world,
// as world rectangles: one per run of blocked cells in a row.
geometry::PolygonSet BlockedNear(const RosMap& map, double x0, double y0, double x1, double y1) {
  const MapFrame& f = map.frame;
  const int c0 = std::max(0, int(std::floor((x0 - f.origin.x) / f.resolution)) - 1);
  const int c1 =
      std::min(map.grid.width() - 1, int(std::ceil((x1 - f.origin.x) / f.resolution)) + 1);
  const int r0 = std::max(0, int(std::floor((y0 - f.origin.y) / f.resolution)) - 1);
  const int r1 =
      std::min(map.grid.height() - 1, int(std::ceil((y1 - f.origin.y) / f.resolution)) + 1);
  geometry::PolygonSet out;
  for (int y = r0; y <= r1; ++y) {
    for (int x = c0; x <= c1; ++x) {
      if (!map.grid.Blocked(x, y)) continue;
      int end = x;
      while (end + 1 <= c1 && map.grid.Blocked(end + 1, y)) ++end;
      out.push_back(testing::Rectangle(f.origin.x + x * f.resolution, f.origin.y + y * f.resolution,
                                       f.origin.x + (end + 1) * f.resolution,
                                       f.origin.y + (y + 1) * f.resolution));
      x = end;
    }
  }
  return out;
}

std::string ReadRosMapFile(const std::string& name) {
  return testing::ReadFileBytes(std::string(CSPACE_TEST_DATA_DIR) + "/maps/ros/" + name);
}

// Paths in world units on Nav2's TurtleBot3 sandbox, checked against the
// map's blocked cells as world rectangles by the CGAL check above.
TEST(PlanSe2Oracle, EveryPathOnARosMapIsFreeAmongItsBlockedCellsInTheWorld) {
  auto image = ParsePgm(ReadRosMapFile("tb3_sandbox.pgm"), 1u << 20);
  auto info = ParseRosMapYaml(ReadRosMapFile("tb3_sandbox.yaml"));
  ASSERT_TRUE(image.ok() && info.ok());
  const RosMap map = MakeRosMap(image.value(), info.value(), UnknownCells::kBlocked);
  const std::uint64_t seed = 11;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2.5, 2.5), angle(-kPi, kPi);
  int found = 0, other = 0;
  for (int robot_kind = 0; robot_kind < 2; ++robot_kind) {
    const PolygonWithHoles robot =
        robot_kind ? LRobot(0.6) : testing::Rectangle(-0.4, -0.08, 0.4, 0.08);
    const RoundedShape2 shape = geometry::MakeRoundedPolygon(robot, 0.0);
    const MapFootprint cells = FootprintInCells(shape, map.frame, map.grid);
    auto layers = BuildFootprintLayers(map.grid, cells.shape, 36, 1e-3, 1u << 26, 2, cells.margin);
    ASSERT_TRUE(layers.ok());
    for (int query = 0; query < 12; ++query) {
      // Endpoints free by the oracle whose cells the layered model admits
      // (free in their layer: its clearance is a cell or two more).
      Pose2 ends[2];
      for (Pose2& e : ends) {
        auto admitted = [&] {
          const Point2 c = map.frame.ToCells(e.p);
          return !layers.value().grids[geometry::LayerOf(e.theta, 36)].Blocked(
              int(std::floor(c.x)), int(std::floor(c.y)));
        };
        do {
          e = {{u(rng), u(rng)}, angle(rng)};
        } while (!admitted() || testing::CgalPlacedMeets(testing::Turned(robot, e.theta), e.p,
                                                         BlockedNear(map, e.p.x - 0.5, e.p.y - 0.5,
                                                                     e.p.x + 0.5, e.p.y + 0.5)));
      }
      const Search search = query % 3 == 0 ? Search::kAnyAngle : Search::kAStar;
      const MapSe2Query q{ends[0], ends[1], search, layers.value().reach * 0.05, {}};
      auto plan = PlanSe2OnMap(map.grid, map.frame, cells.shape, layers.value(), 1e-3, q);
      ASSERT_TRUE(plan.ok());
      if (plan.value().status != PlanStatus::kFound) {
        ++other;
        continue;
      }
      ++found;
      double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
      for (const Pose2& p : plan.value().path) {
        x0 = std::min(x0, p.p.x), y0 = std::min(y0, p.p.y);
        x1 = std::max(x1, p.p.x), y1 = std::max(y1, p.p.y);
      }
      std::string why;
      EXPECT_TRUE(PathIsFree(plan.value(), robot,
                             BlockedNear(map, x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5), &why))
          << "seed " << seed << " robot " << robot_kind << " query " << query << ": " << why;
    }
  }
  EXPECT_GE(found, 20) << other << " queries had no path";
  RecordProperty("found", found);
}

}  // namespace
}  // namespace cspace::planner
