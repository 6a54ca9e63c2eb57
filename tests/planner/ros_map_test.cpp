#include "cspace/planner/ros_map.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "cspace/planner/plan_se2.h"
#include "random_polygons.h"
#include "test_files.h"

namespace cspace::planner {
namespace {

using geometry::Point2;
using geometry::Status;

constexpr double kPi = std::numbers::pi;

std::string ReadMapFile(const std::string& name) {
  return testing::ReadFileBytes(std::string(CSPACE_TEST_DATA_DIR) + "/maps/ros/" + name);
}

// Nav2's TurtleBot3 sandbox (tests/data/maps/ros): 384 x 384 at 0.05 m,
// origin (-10, -10), a # comment in the header; 254 free, 205 unknown
// (1 - 205 / 255 = 0.19608 > free_thresh 0.196), 0 occupied.
TEST(RosMap, TheTurtleBotSandboxReadsAsMapServerReadsIt) {
  const std::string pgm = ReadMapFile("tb3_sandbox.pgm");
  auto image = ParsePgm(pgm, 1u << 20);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image.value().width, 384);
  EXPECT_EQ(image.value().height, 384);
  EXPECT_EQ(image.value().max_value, 255);
  std::size_t counts[256] = {};
  for (const std::uint16_t v : image.value().pixels) ++counts[v];
  auto info = ParseRosMapYaml(ReadMapFile("tb3_sandbox.yaml"));
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(info.value().image, "tb3_sandbox.pgm");
  EXPECT_EQ(info.value().resolution, 0.05);
  EXPECT_EQ(info.value().origin, (Point2{-10, -10}));
  EXPECT_EQ(info.value().yaw, 0.0);
  EXPECT_FALSE(info.value().negate);
  EXPECT_EQ(info.value().mode, MapMode::kTrinary);
  const RosMap blocked = MakeRosMap(image.value(), info.value(), UnknownCells::kBlocked);
  EXPECT_EQ(blocked.occupied, counts[0]);
  EXPECT_EQ(blocked.unknown, counts[205]);
  EXPECT_EQ(counts[0] + counts[205] + counts[254], 384u * 384u);
  const RosMap open = MakeRosMap(image.value(), info.value(), UnknownCells::kFree);
  std::size_t blocked_cells = 0, open_cells = 0;
  for (int y = 0; y < 384; ++y) {
    for (int x = 0; x < 384; ++x) {
      // Row 0 of the grid is the image's last row.
      const std::uint16_t v = image.value().pixels[std::size_t(383 - y) * 384 + x];
      ASSERT_EQ(blocked.grid.Blocked(x, y), v != 254) << x << "," << y;
      ASSERT_EQ(open.grid.Blocked(x, y), v == 0) << x << "," << y;
      blocked_cells += blocked.grid.Blocked(x, y);
      open_cells += open.grid.Blocked(x, y);
    }
  }
  EXPECT_EQ(blocked_cells, counts[0] + counts[205]);
  EXPECT_EQ(open_cells, counts[0]);
  // Cell (0, 0)'s lower-left corner is the origin.
  EXPECT_EQ(blocked.frame.ToWorld({0, 0}), (Point2{-10, -10}));
  EXPECT_NEAR(blocked.frame.ToWorld({384, 384}).x, 9.2, 1e-12);
}

TEST(RosMap, PlainAndSixteenBitImagesNegationAndTheThresholds) {
  // Plain, with comments anywhere in the header; top row 0 (black), 255.
  auto plain = ParsePgm("P2 # plain\n2 # width\n2\n255\n0 255\n128\n 64\n", 100);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(plain.value().pixels, (std::vector<std::uint16_t>{0, 255, 128, 64}));
  // Two big-endian bytes per pixel above a maximum of 255.
  const std::string wide = std::string("P5\n2 1\n1000\n") + '\x03' + '\xe8' + '\x00' + '\x05';
  auto sixteen = ParsePgm(wide, 100);
  ASSERT_TRUE(sixteen.ok()) << sixteen.error().message;
  EXPECT_EQ(sixteen.value().pixels, (std::vector<std::uint16_t>{1000, 5}));

  RosMapInfo info;
  info.resolution = 1;
  info.occupied_thresh = 0.65;
  info.free_thresh = 0.25;
  // p = 1 - v / 255: 1, 0, 0.498, 0.749. At exactly a threshold counts.
  const RosMap m = MakeRosMap(plain.value(), info, UnknownCells::kBlocked);
  EXPECT_TRUE(m.grid.Blocked(0, 1));   // black, occupied (top row is y = 1)
  EXPECT_FALSE(m.grid.Blocked(1, 1));  // white, free
  EXPECT_TRUE(m.grid.Blocked(0, 0));   // 128: unknown, blocked as asked
  EXPECT_TRUE(m.grid.Blocked(1, 0));   // 64: occupied (0.749 >= 0.65)
  EXPECT_EQ(m.occupied, 2u);
  EXPECT_EQ(m.unknown, 1u);
  info.negate = true;  // p = v / 255: 0, 1, 0.502, 0.251
  const RosMap n = MakeRosMap(plain.value(), info, UnknownCells::kFree);
  EXPECT_FALSE(n.grid.Blocked(0, 1));
  EXPECT_TRUE(n.grid.Blocked(1, 1));
  EXPECT_FALSE(n.grid.Blocked(0, 0));  // unknown, free as asked
  EXPECT_FALSE(n.grid.Blocked(1, 0));  // 0.251: unknown
  EXPECT_EQ(n.unknown, 2u);
  GrayImage edge{2, 1, 100, {25, 65}};
  info.negate = true;  // p = 0.25 and 0.65 exactly
  const RosMap at = MakeRosMap(edge, info, UnknownCells::kBlocked);
  EXPECT_FALSE(at.grid.Blocked(0, 0));
  EXPECT_TRUE(at.grid.Blocked(1, 0));
  EXPECT_EQ(at.unknown, 0u);
  // Raw: the occupancy itself, above 100 unknown.
  info.mode = MapMode::kRaw;
  GrayImage raw{4, 1, 255, {0, 100, 40, 255}};
  const RosMap r = MakeRosMap(raw, info, UnknownCells::kFree);
  EXPECT_FALSE(r.grid.Blocked(0, 0));
  EXPECT_TRUE(r.grid.Blocked(1, 0));
  EXPECT_FALSE(r.grid.Blocked(2, 0));
  EXPECT_FALSE(r.grid.Blocked(3, 0));
  EXPECT_EQ(r.occupied, 1u);
  EXPECT_EQ(r.unknown, 2u);
}

TEST(RosMap, BadImagesNameTheLineOrTheByte) {
  struct Case {
    std::string bytes;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {"P6\n1 1\n255\nx", 1, "P5"},
      {"P5\n0 1\n255\nx", 2, "width"},
      {"P5\n1\n\n# c\n-1\n255\nx", 5, "height"},
      {"P5\n1 1\n70000\nx", 3, "maximum"},
      {"P5\n1 1 0\nx", 2, "maximum"},
      {"P5\n2 2\n255\nabc", 0, "need 4"},
      {"P5\n1 1\n255", 3, "whitespace byte"},
      {"P5\n1 1\n255\nab", 0, "after the last pixel"},
      {"P5\n1 1\n7\n\x08", 0, "above the maximum 7"},
      {"P2\n2 1\n9\n1 10\n", 0, "pixel 1"},
      {"P2\n2 1\n9\n1 \n", 0, "pixel 1"},
      {"P2\n3 1\n9\n1\n", 0, "too few for 3 pixels"},
      {"P2\n2 1\n9\n1 2x\n", 0, "pixel 1"},
  };
  for (const Case& c : cases) {
    auto r = ParsePgm(c.bytes, 100);
    ASSERT_FALSE(r.ok()) << c.bytes;
    EXPECT_EQ(r.error().status, Status::kMalformedText) << c.bytes;
    EXPECT_EQ(r.error().line, c.line) << c.bytes << ": " << r.error().message;
    EXPECT_NE(r.error().message.find(c.says), std::string::npos) << r.error().message;
  }
  auto big = ParsePgm("P5\n1000 1000\n255\n", 1u << 16);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().status, Status::kLimitExceeded);
  EXPECT_EQ(big.error().limit, geometry::Limit::kGridCells);
}

constexpr const char* kYaml =
    "---\n"
    "# a map\n"
    "image: 'my map.pgm'  # quoted\n"
    "mode: scale\n"
    "resolution: 0.025\n"
    "origin: [ -1.5, 2e1, 0.25 ]\n"
    "negate: true\n"
    "occupied_thresh: 0.7\n"
    "free_thresh: 0.2\n"
    "published_by: someone # an extra key, ignored\n";

TEST(RosMap, TheYamlFileReadsItsKeysAndNamesTheLineOfAnError) {
  auto info = ParseRosMapYaml(kYaml);
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(info.value().image, "my map.pgm");
  EXPECT_EQ(info.value().mode, MapMode::kScale);
  EXPECT_EQ(info.value().resolution, 0.025);
  EXPECT_EQ(info.value().origin, (Point2{-1.5, 20}));
  EXPECT_EQ(info.value().yaw, 0.25);
  EXPECT_TRUE(info.value().negate);
  EXPECT_EQ(info.value().occupied_thresh, 0.7);
  EXPECT_EQ(info.value().free_thresh, 0.2);

  auto replace = [](std::string key_line, std::string with) {
    std::string text = kYaml;
    const std::size_t at = text.find(key_line);
    EXPECT_NE(at, std::string::npos) << key_line;
    text.replace(at, text.find('\n', at) - at, with);
    return text;
  };
  struct Case {
    std::string text;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {replace("resolution:", "resolution: 0"), 5, "above 0"},
      {replace("resolution:", "resolution: .inf"), 5, "finite number"},
      {replace("resolution:", "resolution: 1e999"), 5, "finite number"},
      {replace("origin:", "origin: [1, 2]"), 6, "three finite"},
      {replace("origin:", "origin:\n  - 1"), 6, "three finite"},
      {replace("negate:", "negate: 1\n  nested: 2"), 8, "indented"},
      {replace("origin:", "origin: [1, 2, nan]"), 6, "three finite"},
      {replace("negate:", "negate: 2"), 7, "negate"},
      {replace("mode:", "mode: binary"), 4, "trinary, scale or raw"},
      {replace("image:", "image: \"a\\\"b\""), 3, "image"},
      {replace("image:", "image: 'open"), 3, "image"},
      {replace("image:", "image:"), 3, "image"},
      {replace("free_thresh:", "resolution: 1"), 9, "twice"},
      {replace("free_thresh:", "free_thresh 0.2"), 9, "key: value"},
      {replace("free_thresh:", "free_thresh:0.2"), 9, "key: value"},
      {replace("free_thresh:", "# no free_thresh"), 0, "no free_thresh"},
      {replace("free_thresh:", "free_thresh: 0.7"), 0, "below occupied_thresh"},
      {replace("occupied_thresh:", "occupied_thresh: 1.5"), 0, "from 0 to 1"},
      {replace("image:", "{image: x}"), 3, "key: value"},
  };
  for (const Case& c : cases) {
    auto r = ParseRosMapYaml(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().status, Status::kMalformedText);
    EXPECT_EQ(r.error().line, c.line) << c.text << "\n" << r.error().message;
    EXPECT_NE(r.error().message.find(c.says), std::string::npos) << r.error().message;
  }
}

TEST(RosMap, TheFrameTakesCellsToTheWorldAndBack) {
  const MapFrame frame{0.05, {3, -2}, kPi / 2};
  // Turned a quarter: the cells' x axis is the world's y.
  const Point2 w = frame.ToWorld({10, 0});
  EXPECT_NEAR(w.x, 3, 1e-15);
  EXPECT_NEAR(w.y, -1.5, 1e-15);
  const Point2 back = frame.ToCells({2.5, -1.5});
  EXPECT_NEAR(back.x, 10, 1e-12);
  EXPECT_NEAR(back.y, 10, 1e-12);
  for (const Point2 p : {Point2{0.3, 0.7}, Point2{-40.25, 17}, Point2{1e3, -1e3}}) {
    const Point2 q = frame.ToWorld(frame.ToCells(p));
    EXPECT_NEAR(q.x, p.x, 1e-12);
    EXPECT_NEAR(q.y, p.y, 1e-12);
  }
}

// --- Planning in world units on a ROS map ----------------------------------

struct MapProblem {
  RosMap map;
  geometry::RoundedShape2 robot;  // in metres
  std::size_t headings = 72;
};

Se2Plan PlanOnMap(const MapProblem& p, Pose2 start, Pose2 goal, Search search = Search::kAStar) {
  const MapFootprint cells = FootprintInCells(p.robot, p.map.frame, p.map.grid);
  auto layers =
      BuildFootprintLayers(p.map.grid, cells.shape, p.headings, 1e-3, 1u << 26, 2, cells.margin);
  EXPECT_TRUE(layers.ok());
  MapSe2Query q{start, goal, search, layers.value().reach * p.map.frame.resolution, {}};
  auto plan = PlanSe2OnMap(p.map.grid, p.map.frame, cells.shape, layers.value(), 1e-3, q);
  EXPECT_TRUE(plan.ok());
  return plan.value();
}

MapProblem Sandbox(MapFrame frame) {
  auto image = ParsePgm(ReadMapFile("tb3_sandbox.pgm"), 1u << 20);
  auto info = ParseRosMapYaml(ReadMapFile("tb3_sandbox.yaml"));
  MapProblem p{MakeRosMap(image.value(), info.value(), UnknownCells::kBlocked),
               geometry::MakeRoundedPolygon(testing::Rectangle(-0.4, -0.08, 0.4, 0.08), 0.0)};
  p.map.frame = frame;
  return p;
}

// Moved by the frame: the same pose relative to the map.
Pose2 InFrame(const MapFrame& frame, Pose2 pose) {
  return {frame.ToWorld({(pose.p.x + 10) / 0.05, (pose.p.y + 10) / 0.05}), pose.theta + frame.yaw};
}

TEST(PlanSe2OnMap, ARodCrossesTheSandboxBetweenItsPillarsInWorldUnits) {
  const MapProblem p = Sandbox({0.05, {-10, -10}, 0});
  const Pose2 start{{-1.63, -0.57}, 0.1}, goal{{1.58, 0.61}, kPi / 2};
  for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
    const Se2Plan plan = PlanOnMap(p, start, goal, search);
    ASSERT_EQ(plan.status, PlanStatus::kFound) << SearchName(search);
    ASSERT_GE(plan.path.size(), 4u);
    EXPECT_EQ(plan.path.front(), start);
    EXPECT_EQ(plan.path.back(), goal);
    // The joins: to the start cell's centre at the start's heading.
    EXPECT_EQ(plan.path[1].theta, start.theta);
    EXPECT_NEAR(plan.path[1].p.x, -10 + (std::floor((start.p.x + 10) / 0.05) + 0.5) * 0.05, 1e-12);
    double length = 0;
    for (std::size_t i = 1; i < plan.path.size(); ++i)
      length += std::hypot(plan.path[i].p.x - plan.path[i - 1].p.x,
                           plan.path[i].p.y - plan.path[i - 1].p.y);
    EXPECT_NEAR(plan.length, length, 1e-9);
    EXPECT_GE(plan.length, std::hypot(3.21, 1.18) - 1e-9);
    EXPECT_LE(plan.length, 6.0);
  }
  // A pose whose rod meets a pillar, and one off the map.
  EXPECT_EQ(PlanOnMap(p, {{0, 0}, 0}, goal).status, PlanStatus::kStartInCollision);
  EXPECT_EQ(PlanOnMap(p, start, {{9.3, 0}, 0}).status, PlanStatus::kOutOfBounds);
  // Outside the sandbox's wall the cells are unknown, so blocked.
  EXPECT_EQ(PlanOnMap(p, start, {{-8, -8}, 0}).status, PlanStatus::kGoalInCollision);
}

TEST(PlanSe2OnMap, TurningAndMovingTheMapsFrameMovesThePathWithIt) {
  const MapProblem flat = Sandbox({0.05, {-10, -10}, 0});
  const MapFrame turned{0.05, {4.5, -7.25}, 2.0};
  const MapProblem moved = Sandbox(turned);
  const Pose2 start{{-1.63, -0.57}, 0.1}, goal{{1.58, 0.61}, kPi / 2};
  const Se2Plan a = PlanOnMap(flat, start, goal);
  const Se2Plan b = PlanOnMap(moved, InFrame(turned, start), InFrame(turned, goal));
  ASSERT_EQ(a.status, PlanStatus::kFound);
  ASSERT_EQ(b.status, PlanStatus::kFound);
  EXPECT_NEAR(a.length, b.length, 1e-9);
  EXPECT_NEAR(a.turning, b.turning, 1e-9);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    const Pose2 expected = InFrame(turned, a.path[i]);
    EXPECT_NEAR(b.path[i].p.x, expected.p.x, 1e-9) << i;
    EXPECT_NEAR(b.path[i].p.y, expected.p.y, 1e-9) << i;
    EXPECT_NEAR(std::remainder(b.path[i].theta - expected.theta, 2 * kPi), 0, 1e-9) << i;
  }
}

}  // namespace
}  // namespace cspace::planner
