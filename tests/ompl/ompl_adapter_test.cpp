// The OMPL adapter on seeded random scenes: RRTConnect with our checkers
// finds paths, and not one of them touches a C-obstacle under an exact check
// written here (every edge, no index); the same planner with OMPL's default
// discrete motion validator, on the same scenes, for comparison (its count of
// colliding paths is printed, not asserted: it is OMPL's behaviour).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <thread>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/ompl/validity_2d.h"
#include "random_polygons.h"

namespace cspace::ompl_adapter {
namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using geometry::Point2;

// The exact oracle: does the closed segment ab meet the closed polygon set?
bool Touches(Point2 a, Point2 b, const geometry::PolygonSet& set) {
  for (const auto& polygon : set) {
    std::vector<const geometry::Ring*> rings = {&polygon.outer};
    for (const auto& h : polygon.holes) rings.push_back(&h);
    for (const geometry::Ring* ring : rings) {
      for (std::size_t k = 0; k < ring->size(); ++k) {
        const Point2 p = (*ring)[k], q = (*ring)[(k + 1) % ring->size()];
        const bool hit =
            a == b ? geometry::OnSegment(a, p, q)
                   : geometry::ClassifySegments(a, b, p, q) != geometry::SegmentContact::kNone;
        if (hit) return true;
      }
    }
    bool inside = geometry::LocatePoint(a, polygon.outer) == geometry::PointLocation::kInside;
    for (const auto& h : polygon.holes) {
      inside &= geometry::LocatePoint(a, h) != geometry::PointLocation::kInside;
    }
    if (inside) return true;
  }
  return false;
}

struct RandomScene {
  geometry::PolygonSet c_obstacles;
  Point2 start, goal;
};

// 25 convex obstacles and 6 thin walls (0.06 wide) in a 20 x 20 room, a
// small convex robot; start and goal exactly free.
RandomScene MakeScene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 20.0), w(0.0, 1.0);
  std::vector<geometry::PolygonWithHoles> obstacles;
  for (int i = 0; i < 25; ++i) {
    obstacles.push_back(testing::RandomConvexPolygon(rng, 3 + static_cast<int>(rng() % 6),
                                                     0.3 + w(rng), 0.2 + w(rng), {u(rng), u(rng)}));
  }
  for (int i = 0; i < 6; ++i) {
    const double x = u(rng), y = u(rng);
    obstacles.push_back(i % 2 ? testing::Rectangle(x, y, x + 0.06, y + 3 + 3 * w(rng))
                              : testing::Rectangle(x, y, x + 3 + 3 * w(rng), y + 0.06));
  }
  const auto robot = testing::RandomConvexPolygon(rng, 5, 0.15, 0.1, {0, 0});
  auto cspace = geometry::BuildCspace2(obstacles, robot, {0, 0});
  EXPECT_TRUE(cspace.ok());
  RandomScene s{cspace.value().obstacles, {}, {}};
  do {
    s.start = {u(rng), u(rng)};
  } while (Touches(s.start, s.start, s.c_obstacles));
  do {
    s.goal = {u(rng), u(rng)};
  } while (Touches(s.goal, s.goal, s.c_obstacles));
  return s;
}

ob::SpaceInformationPtr DiscreteSpace(std::shared_ptr<const Cspace2dIndex> index) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0, 20);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker2d>(si, index));
  si->setup();  // OMPL's DiscreteMotionValidator at its default resolution
  return si;
}

// RRTConnect (then simplified) from start to goal; the waypoints, or empty.
std::vector<Point2> Plan(const ob::SpaceInformationPtr& si, const RandomScene& s) {
  return SolvePath(si, std::make_shared<og::RRTConnect>(si), s.start, s.goal, 1.0, true);
}

bool PathTouches(const std::vector<Point2>& path, const geometry::PolygonSet& set) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (Touches(path[k], path[k + 1], set)) return true;
  }
  return false;
}

TEST(OmplAdapter, RrtConnectPathsAreExactlyFree) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
  ::ompl::RNG::setSeed(7);
  std::mt19937_64 rng(2026);
  int scenes = 0, found = 0, colliding = 0, discrete_found = 0, discrete_colliding = 0;
  for (int i = 0; i < 30; ++i) {
    const RandomScene s = MakeScene(rng);
    auto index = std::make_shared<const Cspace2dIndex>(s.c_obstacles);
    ++scenes;
    const auto path = Plan(MakeSpaceInformation(index, {0, 0}, {20, 20}), s);
    if (!path.empty()) {
      ++found;
      colliding += PathTouches(path, s.c_obstacles);
    }
    const auto discrete = Plan(DiscreteSpace(index), s);
    if (!discrete.empty()) {
      ++discrete_found;
      discrete_colliding += PathTouches(discrete, s.c_obstacles);
    }
  }
  EXPECT_EQ(colliding, 0) << "paths through C-obstacles with the exact motion validator";
  // Random scenes may wall the goal off; most are open.
  EXPECT_GE(found, scenes * 2 / 3) << found << " of " << scenes;
  std::printf(
      "exact validator: %d of %d scenes solved, %d colliding paths; OMPL's discrete "
      "validator: %d solved, %d colliding paths\n",
      found, scenes, colliding, discrete_found, discrete_colliding);
  RecordProperty("discrete_colliding", discrete_colliding);
}

TEST(OmplAdapter, StatesMotionsAndClearanceAreExact) {
  std::mt19937_64 rng(5);
  const RandomScene s = MakeScene(rng);
  auto index = std::make_shared<const Cspace2dIndex>(s.c_obstacles);
  const auto si = MakeSpaceInformation(index, {0, 0}, {20, 20});
  const auto checker = si->getStateValidityChecker();
  const auto motion = si->getMotionValidator();
  ob::ScopedState<ob::RealVectorStateSpace> a(si->getStateSpace()), b(si->getStateSpace()),
      last(si->getStateSpace());
  std::uniform_real_distribution<double> u(0.0, 20.0);
  int invalid = 0, blocked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Point2 p{u(rng), u(rng)}, q{u(rng), u(rng)};
    a[0] = p.x, a[1] = p.y, b[0] = q.x, b[1] = q.y;
    const bool free = !Touches(p, p, s.c_obstacles);
    ASSERT_EQ(checker->isValid(a.get()), free);
    invalid += !free;
    const double c = checker->clearance(a.get());
    EXPECT_EQ(c > 0, free) << c;
    ASSERT_EQ(motion->checkMotion(a.get(), b.get()), !Touches(p, q, s.c_obstacles));
    std::pair<ob::State*, double> last_valid{last.get(), -1};
    if (!motion->checkMotion(a.get(), b.get(), last_valid)) {
      ++blocked;
      ASSERT_GE(last_valid.second, 0.0);
      ASSERT_LT(last_valid.second, 1.0);
      const Point2 l{last[0], last[1]};
      if (free) {
        EXPECT_FALSE(Touches(p, l, s.c_obstacles)) << "the prefix to last_valid is not free";
      }
    }
  }
  EXPECT_GT(invalid, 0);
  EXPECT_GT(blocked, invalid);
}

// OMPL may call the checkers from several planner threads at once: the
// answers must be those of one thread.
TEST(OmplAdapter, CheckersAnswerTheSameFromManyThreads) {
  std::mt19937_64 rng(9);
  const RandomScene s = MakeScene(rng);
  auto index = std::make_shared<const Cspace2dIndex>(s.c_obstacles);
  const auto si = MakeSpaceInformation(index, {0, 0}, {20, 20});
  std::uniform_real_distribution<double> u(0.0, 20.0);
  std::vector<Point2> points(4000);
  for (Point2& p : points) p = {u(rng), u(rng)};
  auto answers = [&] {
    ob::ScopedState<ob::RealVectorStateSpace> a(si->getStateSpace()), b(si->getStateSpace());
    std::vector<int> out;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      a[0] = points[i].x, a[1] = points[i].y, b[0] = points[i + 1].x, b[1] = points[i + 1].y;
      out.push_back(si->isValid(a.get()) + 2 * si->checkMotion(a.get(), b.get()) +
                    4 * (si->getStateValidityChecker()->clearance(a.get()) > 0));
    }
    return out;
  };
  const std::vector<int> alone = answers();
  std::vector<std::vector<int>> together(4);
  std::vector<std::thread> threads;
  for (auto& t : together) threads.emplace_back([&t, &answers] { t = answers(); });
  for (auto& t : threads) t.join();
  for (const auto& t : together) EXPECT_EQ(t, alone);
}

}  // namespace
}  // namespace cspace::ompl_adapter
