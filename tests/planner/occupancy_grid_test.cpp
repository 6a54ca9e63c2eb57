#include "cspace/planner/occupancy_grid.h"

#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

namespace cspace::planner {
namespace {

std::string ReadMap(const std::string& name) {
  std::ifstream in(std::string(CSPACE_TEST_DATA_DIR) + "/maps/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MovingAiMap, ParsesEveryCellKind) {
  const auto parsed = ParseMovingAiMap(ReadMap("corridor.map"), 1000);
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  const OccupancyGrid* grid = &parsed.value();
  EXPECT_EQ(grid->width(), 7);
  EXPECT_EQ(grid->height(), 3);
  EXPECT_TRUE(grid->Blocked(0, 0));   // T
  EXPECT_FALSE(grid->Blocked(0, 1));  // S
  EXPECT_FALSE(grid->Blocked(6, 1));  // G
  EXPECT_TRUE(grid->Blocked(3, 2));   // W
}

TEST(MovingAiMap, ErrorsNameTheLine) {
  EXPECT_EQ(ParseMovingAiMap("type grid\nheight 1\nwidth 1\nmap\n.\n", 10).error().line, 1);
  EXPECT_EQ(ParseMovingAiMap("type octile\nheight x\nwidth 1\nmap\n.\n", 10).error().line, 2);
  EXPECT_EQ(ParseMovingAiMap("type octile\nheight 2\nwidth 2\nmap\n..\n.#\n", 10).error().line, 6);
  EXPECT_EQ(ParseMovingAiMap("type octile\nheight 2\nwidth 2\nmap\n..\n", 10).error().line, 6);
  EXPECT_EQ(ParseMovingAiMap("type octile\nheight 2\nwidth 2\nmap\n...\n..\n", 10).error().line, 5);
  const auto big = ParseMovingAiMap("type octile\nheight 1000\nwidth 1000\nmap\n", 999999);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().limit, geometry::Limit::kGridCells);
  EXPECT_NE(big.error().message.find("limit"), std::string::npos);
  // Windows line ends are fine.
  EXPECT_TRUE(ParseMovingAiMap("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n", 10).ok());
}

TEST(GridRows, BadCharacterNamesRowAndColumn) {
  const auto p = GridFromRows(3, 2, {"...", ".x."}, 100);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().status, geometry::Status::kMalformedText);
  EXPECT_EQ(p.error().line, 1);
  EXPECT_NE(p.error().message.find("column 1"), std::string::npos);
}

OccupancyGrid RandomGrid(std::mt19937_64& rng, int w, int h, double density) {
  OccupancyGrid g(w, h);
  std::bernoulli_distribution blocked(density);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g.SetBlocked(x, y, blocked(rng));
  }
  return g;
}

// The definition: cell c is blocked when a blocked cell, or a cell off the
// grid, lies within radius.
OccupancyGrid NaiveDisk(const OccupancyGrid& g, double r) {
  OccupancyGrid out(g.width(), g.height());
  const int k = static_cast<int>(std::ceil(r));
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      bool hit = false;
      for (int dy = -k; dy <= k && !hit; ++dy) {
        for (int dx = -k; dx <= k && !hit; ++dx) {
          hit = dx * dx + dy * dy <= r * r &&
                (!g.Inside(x + dx, y + dy) || g.Blocked(x + dx, y + dy));
        }
      }
      out.SetBlocked(x, y, hit);
    }
  }
  return out;
}

TEST(Dilation, DiskEqualsNaiveDefinition) {
  const uint64_t seed = 42;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> size(1, 70);
  std::uniform_real_distribution<double> radius(0.0, 9.0);
  std::uniform_real_distribution<double> density(0.0, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const OccupancyGrid g = RandomGrid(rng, size(rng), size(rng), density(rng));
    const double r = trial % 10 == 0 ? std::floor(radius(rng)) : radius(rng);  // integer radii too
    ASSERT_EQ(DilateByDisk(g, r), NaiveDisk(g, r))
        << "seed " << seed << " trial " << trial << " r " << r;
  }
}

TEST(Dilation, OffsetsEqualNaiveDefinition) {
  std::mt19937_64 rng(43);
  std::uniform_int_distribution<int> size(1, 150), off(-70, 70), count(1, 12);
  for (int trial = 0; trial < 100; ++trial) {
    const OccupancyGrid g = RandomGrid(rng, size(rng), size(rng), 0.05);
    std::vector<std::pair<int, int>> offsets;
    for (int k = count(rng); k > 0; --k) offsets.push_back({off(rng), off(rng) / 4});
    OccupancyGrid naive(g.width(), g.height());
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        bool hit = false;
        for (const auto& [dx, dy] : offsets)
          hit |= !g.Inside(x + dx, y + dy) || g.Blocked(x + dx, y + dy);
        naive.SetBlocked(x, y, hit);
      }
    }
    ASSERT_EQ(DilateByOffsets(g, offsets), naive) << "trial " << trial;
  }
}

}  // namespace
}  // namespace cspace::planner
