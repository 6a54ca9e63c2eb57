#include "cspace/planner/grid_astar.h"
#include "cspace/planner/plan.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace cspace::planner {
namespace {

OccupancyGrid Map(const std::string& name) {
  std::ifstream in(std::string(CSPACE_TEST_DATA_DIR) + "/maps/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto p = ParseMovingAiMap(ss.str(), 1 << 20);
  EXPECT_TRUE(p.ok()) << name << ": " << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : OccupancyGrid();
}

constexpr double kSqrt2 = 1.4142135623730951;

TEST(GridAStar, OpenGridIsOctile) {
  const OccupancyGrid g = Map("open5.map");
  EXPECT_NEAR(Plan(g, {{0, 0}, {4, 4}, Search::kAStar}).length, 4 * kSqrt2, 1e-12);
  EXPECT_NEAR(Plan(g, {{0, 0}, {4, 0}, Search::kAStar}).length, 4.0, 1e-12);
  EXPECT_NEAR(Plan(g, {{0, 0}, {4, 2}, Search::kAStar}).length, 2 + 2 * kSqrt2, 1e-12);
  const GridPlan same = Plan(g, {{2, 2}, {2, 2}, Search::kAStar});
  EXPECT_EQ(same.status, PlanStatus::kFound);
  EXPECT_EQ(same.length, 0.0);
  EXPECT_EQ(same.path.size(), 1u);
}

TEST(GridAStar, NoCornerCutting) {
  const OccupancyGrid g = Map("corner.map");
  // With corner cutting (0,0)->(4,2) would be 3 + sqrt(2) + 1.
  const GridPlan p = Plan(g, {{0, 0}, {4, 2}, Search::kAStar});
  ASSERT_EQ(p.status, PlanStatus::kFound);
  EXPECT_NEAR(p.length, 6.0, 1e-12);
  // Every step is a legal move on free cells.
  for (size_t i = 1; i < p.path.size(); ++i) {
    const GridCell a = p.path[i - 1], b = p.path[i];
    ASSERT_LE(std::abs(a.x - b.x), 1);
    ASSERT_LE(std::abs(a.y - b.y), 1);
    ASSERT_FALSE(g.Blocked(b.x, b.y));
    if (a.x != b.x && a.y != b.y) {
      ASSERT_FALSE(g.Blocked(b.x, a.y));
      ASSERT_FALSE(g.Blocked(a.x, b.y));
    }
  }
}

TEST(GridAStar, DiagonalSqueezeIsRefused) {
  EXPECT_EQ(Plan(Map("squeeze.map"), {{0, 0}, {1, 1}, Search::kAStar}).status, PlanStatus::kNoPath);
}

TEST(GridAStar, OneCellCorridor) {
  const GridPlan p = Plan(Map("corridor.map"), {{0, 1}, {6, 1}, Search::kAStar});
  ASSERT_EQ(p.status, PlanStatus::kFound);
  EXPECT_EQ(p.length, 6.0);
  EXPECT_EQ(p.path.size(), 7u);
}

TEST(GridAStar, StatusesForImpossibleQueries) {
  const OccupancyGrid g = Map("wall.map");
  EXPECT_EQ(Plan(g, {{0, 0}, {4, 0}, Search::kAStar}).status, PlanStatus::kNoPath);
  EXPECT_EQ(Plan(g, {{0, 0}, {2, 1}, Search::kAStar}).status, PlanStatus::kGoalInCollision);
  EXPECT_EQ(Plan(g, {{2, 0}, {0, 0}, Search::kAStar}).status, PlanStatus::kStartInCollision);
  EXPECT_EQ(Plan(g, {{0, 0}, {5, 0}, Search::kAStar}).status, PlanStatus::kOutOfBounds);
  EXPECT_EQ(Plan(g, {{-1, 0}, {0, 0}, Search::kAStar}).status, PlanStatus::kOutOfBounds);
}

TEST(GridAStar, DeadlineStopsTheSearch) {
  OccupancyGrid big(2000, 2000);
  const GridPlan p = Plan(
      big,
      {{0, 0}, {1999, 1999}, Search::kAStar, geometry::Deadline::In(std::chrono::milliseconds(0))});
  // An octile-perfect straight run may finish before the first check; any
  // other outcome must be a timeout.
  if (p.status != PlanStatus::kFound) {
    EXPECT_EQ(p.status, PlanStatus::kTimeout);
  }
  OccupancyGrid maze(2000, 2000);
  for (int y = 1; y < 2000; y += 2) {
    for (int x = 0; x < 1999; ++x) maze.SetBlocked((y / 2) % 2 ? x + 1 : x, y, true);
  }
  EXPECT_EQ(
      Plan(
          maze,
          {{0, 0}, {0, 1998}, Search::kAStar, geometry::Deadline::In(std::chrono::milliseconds(0))})
          .status,
      PlanStatus::kTimeout);
}

TEST(Scenarios, ParseAndErrors) {
  const auto ok = ParseScenarios("version 1\n0\tm.map\t5\t3\t0\t0\t4\t2\t6.0\n");
  ASSERT_TRUE(ok.ok());
  ASSERT_EQ(ok.value().size(), 1u);
  EXPECT_EQ(ok.value()[0].goal, (GridCell{4, 2}));
  EXPECT_EQ(ParseScenarios("version 1\n0 m.map 5 3 0 0 4\n").error().line, 2);
  EXPECT_EQ(ParseScenarios("version 1\n0 m.map 5 3 0 0 4\n").error().status,
            geometry::Status::kMalformedText);
}

}  // namespace
}  // namespace cspace::planner
