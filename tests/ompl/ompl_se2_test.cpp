// The SE(2) OMPL adapter: motions the layers call free are free at every
// sampled heading under CGAL's exact placement check (random motions and
// RRTConnect paths on seeded scenes), and the motions OMPL's sampling
// validator lets through a thin wall are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cgal_oracle.h"
#include "cspace/ompl/validity_se2.h"
#include "random_polygons.h"

namespace cspace::ompl_adapter {
namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using geometry::Point2;
using geometry::PolygonWithHoles;
using planner::Pose2;

constexpr double kPi = std::numbers::pi;

// The motion as SE2StateSpace interpolates it, at 400 + 1 poses, each
// placed exactly by CGAL (the test's own turn and interpolation).
bool SampledMotionHits(const PolygonWithHoles& robot, const geometry::PolygonSet& obstacles,
                       const Pose2& a, const Pose2& b) {
  double d = b.theta - a.theta;
  if (std::fabs(d) > kPi) d = d > 0 ? d - 2 * kPi : d + 2 * kPi;
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 400.0;
    const Point2 p{a.p.x + (b.p.x - a.p.x) * t, a.p.y + (b.p.y - a.p.y) * t};
    if (testing::CgalPlacedMeets(testing::Turned(robot, a.theta + d * t), p, obstacles))
      return true;
  }
  return false;
}

struct Scene {
  geometry::PolygonSet obstacles;
  PolygonWithHoles robot;
  std::shared_ptr<const Se2LayersIndex> index;
};

// 14 convex obstacles and two thin walls in a 10 x 10 room; a rod or an L.
Scene MakeScene(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(0.5, 9.5), r(0.3, 0.9);
  Scene s;
  for (int i = 0; i < 14; ++i) {
    const double rx = r(rng);
    s.obstacles.push_back(
        testing::RandomConvexPolygon(rng, 4 + i % 4, rx, 0.6 * rx, {u(rng), u(rng)}));
  }
  s.obstacles.push_back(testing::Rectangle(3, 2, 3.04, 5));
  s.obstacles.push_back(testing::Rectangle(5, 6, 8, 6.04));
  s.robot =
      kind == 0
          ? testing::Rectangle(-0.6, -0.08, 0.6, 0.08)
          : PolygonWithHoles{
                {{-0.4, -0.1}, {0.4, -0.1}, {0.4, 0.1}, {0.1, 0.1}, {0.1, 0.4}, {-0.4, 0.4}}, {}};
  std::vector<geometry::RoundedShape2> shapes;
  for (const auto& o : s.obstacles) shapes.push_back(geometry::MakeRoundedPolygon(o, 0.0));
  auto index = Se2LayersIndex::Build(shapes, geometry::MakeRoundedPolygon(s.robot, 0.0), {0, 0}, 36,
                                     1e-3, {0, 0}, {10, 10}, 2);
  EXPECT_TRUE(index.ok());
  s.index = index.value();
  return s;
}

TEST(OmplAdapterSe2, MotionsTheLayersCallFreeAreFreeAtEverySampledHeading) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 10.0), angle(-kPi, kPi), step(-1.5, 1.5);
  int free = 0, refused = 0;
  for (int kind = 0; kind < 2; ++kind) {
    const Scene s = MakeScene(rng, kind);
    for (int i = 0; i < 300; ++i) {
      const Pose2 a{{u(rng), u(rng)}, angle(rng)};
      Pose2 b{{a.p.x + step(rng), a.p.y + step(rng)}, angle(rng)};
      if (i % 3 == 0) b.p = a.p;                                         // turns in place
      if (i % 3 == 1) b.theta = std::remainder(a.theta + 3.0, 2 * kPi);  // across +-pi
      if (!s.index->Free(a)) continue;
      if (!s.index->FreeMotion(a, b)) {
        ++refused;
        continue;
      }
      ++free;
      ASSERT_FALSE(SampledMotionHits(s.robot, s.obstacles, a, b))
          << "kind " << kind << " motion " << i << ": (" << a.p.x << ", " << a.p.y << ", "
          << a.theta << ") -> (" << b.p.x << ", " << b.p.y << ", " << b.theta << ")";
    }
  }
  // Both answers occur often enough to mean something.
  EXPECT_GT(free, 150);
  EXPECT_GT(refused, 50);
}

TEST(OmplAdapterSe2, AMotionThroughAThinWallIsRefusedThoughEverySampledStateIsValid) {
  std::mt19937_64 rng(3);
  const Scene s = MakeScene(rng, 0);
  // Upright rod crossing the wall x in [3, 3.04] at y = 3.5, heading pi / 2.
  const Pose2 a{{2.8, 3.5}, kPi / 2}, b{{3.24, 3.5}, kPi / 2};
  ASSERT_TRUE(s.index->Free(a));
  ASSERT_TRUE(s.index->Free(b));
  EXPECT_FALSE(s.index->FreeMotion(a, b));
  EXPECT_TRUE(SampledMotionHits(s.robot, s.obstacles, a, b));
  // OMPL's discrete validator at a resolution coarser than the wall passes it.
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0);
  bounds.setHigh(10);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityCheckerSe2>(si, s.index));
  si->setStateValidityCheckingResolution(0.05);
  si->setup();
  ob::ScopedState<ob::SE2StateSpace> sa(space), sb(space);
  sa->setXY(a.p.x, a.p.y), sa->setYaw(a.theta);
  sb->setXY(b.p.x, b.p.y), sb->setYaw(b.theta);
  const bool discrete = si->checkMotion(sa.get(), sb.get());
  const auto ours = MakeSpaceInformationSe2(s.index, {0, 0}, {10, 10});
  EXPECT_FALSE(ours->checkMotion(sa.get(), sb.get()));
  std::pair<ob::State*, double> last{ours->allocState(), -1};
  EXPECT_FALSE(ours->getMotionValidator()->checkMotion(sa.get(), sb.get(), last));
  EXPECT_GT(last.second, 0.0);
  EXPECT_LT(last.second, 0.5);
  const Pose2 l{{last.first->as<ob::SE2StateSpace::StateType>()->getX(),
                 last.first->as<ob::SE2StateSpace::StateType>()->getY()},
                kPi / 2};
  EXPECT_TRUE(s.index->FreeMotion(a, l));
  ours->freeState(last.first);
  std::printf("OMPL's discrete validator at 0.05 calls the motion through the wall %s\n",
              discrete ? "valid" : "invalid");
}

TEST(OmplAdapterSe2, RrtConnectPathsOnTheLayersAreFree) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
  ::ompl::RNG::setSeed(11);
  std::mt19937_64 rng(2027);
  std::uniform_real_distribution<double> u(0.3, 9.7), angle(-kPi, kPi);
  int found = 0, tried = 0;
  for (int scene = 0; scene < 8; ++scene) {
    const Scene s = MakeScene(rng, scene % 2);
    Pose2 ends[2];
    for (Pose2& e : ends) {
      do {
        e = {{u(rng), u(rng)}, angle(rng)};
      } while (!s.index->Free(e));
    }
    ++tried;
    const auto si = MakeSpaceInformationSe2(s.index, {0, 0}, {10, 10});
    const auto path =
        SolvePathSe2(si, std::make_shared<og::RRTConnect>(si), ends[0], ends[1], 1.0, true);
    if (path.empty()) continue;
    ++found;
    EXPECT_EQ(path.front(), ends[0]);
    for (std::size_t m = 1; m < path.size(); ++m) {
      ASSERT_TRUE(s.index->FreeMotion(path[m - 1], path[m]))
          << "scene " << scene << " motion " << m;
      ASSERT_FALSE(SampledMotionHits(s.robot, s.obstacles, path[m - 1], path[m]))
          << "scene " << scene << " motion " << m;
    }
  }
  EXPECT_GE(found, tried / 2) << found << " of " << tried;
}

}  // namespace
}  // namespace cspace::ompl_adapter
