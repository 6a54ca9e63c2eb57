// se2: our layered SE(2) planner (BuildCspaceSe2 + PlanSe2, 72 headings,
// cells of 0.1) against OMPL's RRTConnect over SE2StateSpace with an exact
// polygon collision checker (the robot placed at the state, exact segment
// predicates against the obstacles) and OMPL's own motion checking (states
// every 1 % of the space's extent, its default, and every 0.1 %), in the same run, on the same
// queries: piano-mover scenes of narrow doors, an L corridor and clutter.
//
// Both sides get 1 s a query. Our layer build is timed apart (a stored scene
// keeps it); a query is the endpoints' C-spaces plus the search. Every path
// of ours must be free under the bench's own check (translations swept
// exactly at their heading, turns sampled every 0.002 rad), or the run
// fails; OMPL's paths are checked the same way, sampled every 0.005 in
// position and 0.002 rad between its states, and the ones that collide
// between its checked states are counted.
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench.h"
#include "cspace/geometry/cspace_se2.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/ompl/validity_se2.h"
#include "cspace/planner/plan_se2.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using geometry::Point2;
using geometry::PolygonWithHoles;
constexpr double kPi = std::numbers::pi;

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Scene {
  std::string name;
  std::vector<PolygonWithHoles> obstacles;
  PolygonWithHoles robot;  // about its reference, heading 0
  Point2 lo, hi;
  // Where starts and goals are drawn (x ranges; y over the whole scene).
  double start_x0, start_x1, goal_x0, goal_x1;
};

// The robot at a pose meets an obstacle: exact predicates on the placed
// (rounded) polygon. Boxes first.
class Collision {
 public:
  explicit Collision(const Scene& scene) : scene_(scene) {
    for (const auto& o : scene.obstacles) boxes_.push_back(geometry::BoundingBox(o.outer));
  }
  bool Hits(double x, double y, double theta) const {
    const double c = std::cos(theta), s = std::sin(theta);
    geometry::Ring placed;
    for (const Point2& p : scene_.robot.outer)
      placed.push_back({x + c * p.x - s * p.y, y + s * p.x + c * p.y});
    const geometry::Box2 box = geometry::BoundingBox(placed);
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const geometry::Box2& b = boxes_[i];
      if (b.x0 > box.x1 || b.x1 < box.x0 || b.y0 > box.y1 || b.y1 < box.y0) continue;
      const PolygonWithHoles& o = scene_.obstacles[i];
      for (std::size_t k = 0; k < placed.size(); ++k) {
        if (planner::SegmentHitsPolygon(placed[k], placed[(k + 1) % placed.size()], o)) return true;
      }
      if (geometry::LocatePoint(o.outer[0], placed) != geometry::PointLocation::kOutside)
        return true;
    }
    return false;
  }

 private:
  const Scene& scene_;
  std::vector<geometry::Box2> boxes_;
};

// Poses (x, y, theta) of a motion sampled: position steps of at most dp,
// heading steps of at most da (the shorter way round).
template <class F>
bool SampledFree(const planner::Pose2& a, const planner::Pose2& b, double dp, double da, F&& hits) {
  const double turn = std::remainder(b.theta - a.theta, 2 * kPi);
  const double len = std::hypot(b.p.x - a.p.x, b.p.y - a.p.y);
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(len / dp, std::fabs(turn) / da))));
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    if (hits(a.p.x + t * (b.p.x - a.p.x), a.p.y + t * (b.p.y - a.p.y), a.theta + t * turn))
      return false;
  }
  return true;
}

std::vector<geometry::RoundedShape2> Shapes(const std::vector<PolygonWithHoles>& set) {
  std::vector<geometry::RoundedShape2> out;
  for (const auto& p : set) out.push_back(geometry::MakeRoundedPolygon(p, 0.0));
  return out;
}

// Three walls across a 20 x 20 room, each with one door 0.55 wide, and 20
// convex obstacles away from the doors; a 1.2 x 0.3 robot must turn
// end-on to pass each door.
Scene Doors(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Scene s{"doors", {},  testing::Rectangle(-0.6, -0.15, 0.6, 0.15), {0, 0}, {20, 20}, 0.5, 4.0,
          16.0,    19.5};
  std::vector<Point2> doors;
  for (const double x : {5.0, 10.0, 15.0}) {
    const double y = 3 + 14 * u(rng);
    s.obstacles.push_back(testing::Rectangle(x - 0.2, 0, x + 0.2, y - 0.275));
    s.obstacles.push_back(testing::Rectangle(x - 0.2, y + 0.275, x + 0.2, 20));
    doors.push_back({x, y});
  }
  while (s.obstacles.size() < 26) {
    const Point2 c{1 + 18 * u(rng), 1 + 18 * u(rng)};
    bool near = false;
    for (const Point2& d : doors) near = near || std::hypot(c.x - d.x, c.y - d.y) < 2.5;
    for (const double x : {5.0, 10.0, 15.0}) near = near || std::fabs(c.x - x) < 1.0;
    if (near) continue;
    s.obstacles.push_back(testing::RandomConvexPolygon(rng, 5 + int(rng() % 4), 0.3 + 0.4 * u(rng),
                                                       0.2 + 0.3 * u(rng), c));
  }
  return s;
}

// An L corridor 1.2 wide (along the bottom, then up the right side) in walls
// of 20 blocks; a rod 2.2 x 0.1 must turn at the corner.
Scene LCorridor(std::mt19937_64&) {
  Scene s{"L-corridor", {},  testing::Rectangle(-1.1, -0.05, 1.1, 0.05), {0, 0}, {20, 20}, 1.0, 3.0,
          18.0,         19.9};
  s.obstacles.push_back(testing::Rectangle(0, 1.2, 18.8, 20));  // the inner block
  // The outer walls as blocks 4 long, a real map's wall segments.
  for (double x = 0; x < 20; x += 4) s.obstacles.push_back(testing::Rectangle(x, -1, x + 4, 0));
  for (double y = 0; y < 20; y += 4) s.obstacles.push_back(testing::Rectangle(20, y, 21, y + 4));
  s.obstacles.push_back(testing::Rectangle(-1, 0, 0, 1.2));
  return s;
}

// 100 convex obstacles in a 20 x 20 room; a 1.0 x 0.25 robot.
Scene Clutter(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Scene s{"clutter", {},  testing::Rectangle(-0.5, -0.125, 0.5, 0.125), {0, 0}, {20, 20}, 0.5, 5.0,
          15.0,      19.5};
  for (int i = 0; i < 100; ++i) {
    s.obstacles.push_back(testing::RandomConvexPolygon(rng, 4 + int(rng() % 5), 0.2 + 0.4 * u(rng),
                                                       0.15 + 0.25 * u(rng),
                                                       {0.5 + 19 * u(rng), 0.5 + 19 * u(rng)}));
  }
  return s;
}

// OMPL at one motion-checking resolution (a fraction of the space's extent).
struct OmplRuns {
  double resolution;
  int found = 0, colliding = 0;
  int only_ompl = 0;  // a collision-free path where our layered model has none
  std::vector<double> ms, len;
};

struct Totals {
  int queries = 0, ours_found = 0, ours_invalid = 0;
  std::vector<double> ours_ms, ours_len, build_ms;
  OmplRuns ompl[2] = {{0.01, 0, 0, 0, {}, {}}, {0.001, 0, 0, 0, {}, {}}};  // default, 10x finer
  OmplRuns on_layers{0, 0, 0, 0, {}, {}};  // RRTConnect on our layers (ompl_adapter)
  std::vector<double> on_layers_build_ms;
};

// OMPL RRTConnect on SE(2) with the exact placed-polygon checker; the
// simplified path's poses, or none.
std::vector<planner::Pose2> Rrt(const Scene& scene, const Collision& collision,
                                const planner::Pose2& a, const planner::Pose2& b, double resolution,
                                double* ms) {
  namespace ob = ::ompl::base;
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, scene.lo.x);
  bounds.setLow(1, scene.lo.y);
  bounds.setHigh(0, scene.hi.x);
  bounds.setHigh(1, scene.hi.y);
  space->setBounds(bounds);
  ::ompl::geometric::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* st) {
    const auto* s = st->as<ob::SE2StateSpace::StateType>();
    return !collision.Hits(s->getX(), s->getY(), s->getYaw());
  });
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(a.p.x, a.p.y);
  start->setYaw(a.theta);
  goal->setXY(b.p.x, b.p.y);
  goal->setYaw(b.theta);
  ss.setStartAndGoalStates(start, goal);
  ss.getSpaceInformation()->setStateValidityCheckingResolution(resolution);
  ss.setPlanner(std::make_shared<::ompl::geometric::RRTConnect>(ss.getSpaceInformation()));
  const auto t0 = std::chrono::steady_clock::now();
  const bool solved = ss.solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION;
  if (solved) ss.simplifySolution(0.2);
  *ms = Ms(t0);
  std::vector<planner::Pose2> out;
  if (!solved) return out;
  for (const ob::State* st : ss.getSolutionPath().getStates()) {
    const auto* s = st->as<ob::SE2StateSpace::StateType>();
    out.push_back({{s->getX(), s->getY()}, s->getYaw()});
  }
  return out;
}

// RRTConnect on our layers (ompl_adapter::Se2LayersIndex: states and
// motions exact against the conservative layers), simplified as above.
std::vector<planner::Pose2> RrtOnLayers(
    const Scene& scene, const std::shared_ptr<const ompl_adapter::Se2LayersIndex>& index,
    const planner::Pose2& a, const planner::Pose2& b, double* ms) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto si = ompl_adapter::MakeSpaceInformationSe2(index, scene.lo, scene.hi);
  auto path = ompl_adapter::SolvePathSe2(si, std::make_shared<::ompl::geometric::RRTConnect>(si), a,
                                         b, 1.0, true);
  *ms = Ms(t0);
  return path;
}

double TranslationLength(const std::vector<planner::Pose2>& path) {
  double l = 0;
  for (std::size_t k = 1; k < path.size(); ++k)
    l += std::hypot(path[k].p.x - path[k - 1].p.x, path[k].p.y - path[k - 1].p.y);
  return l;
}

void RunScene(const Scene& scene, std::mt19937_64& rng, int queries, Totals& totals) {
  const std::size_t k = 72;
  const double tolerance = 1e-4, res = 0.1;
  const auto shapes = Shapes(scene.obstacles);
  const auto robot = geometry::MakeRoundedPolygon(scene.robot, 0.0);
  auto t0 = std::chrono::steady_clock::now();
  auto layers = geometry::BuildCspaceSe2(shapes, robot, {0, 0}, k, tolerance, {}, 2);
  if (!layers.ok()) {
    std::printf("  %s: layers failed: %s\n", scene.name.c_str(), layers.error().message.c_str());
    ++totals.ours_invalid;
    return;
  }
  const double reach = layers.value().reach;
  std::vector<geometry::PolygonSet> sets;
  for (auto& layer : layers.value().layers) sets.push_back(std::move(layer.obstacles));
  const planner::GridFrame frame{scene.lo, res, int(std::ceil((scene.hi.x - scene.lo.x) / res)),
                                 int(std::ceil((scene.hi.y - scene.lo.y) / res))};
  const planner::LayeredGrid2 space(std::move(sets), frame, 2);
  const double build = Ms(t0);
  totals.build_ms.push_back(build);
  const Collision collision(scene);
  t0 = std::chrono::steady_clock::now();
  auto on_layers = ompl_adapter::Se2LayersIndex::Build(shapes, robot, {0, 0}, k, tolerance,
                                                       scene.lo, scene.hi, 2);
  totals.on_layers_build_ms.push_back(Ms(t0));
  auto hits = [&](double x, double y, double th) { return collision.Hits(x, y, th); };
  std::uniform_real_distribution<double> u(0, 1), angle(-kPi, kPi);
  int found = 0, scene_ompl_found[2] = {0, 0}, scene_colliding[2] = {0, 0};
  std::vector<double> ours_ms, ends_ms, scene_ompl_ms[2];
  for (int q = 0; q < queries; ++q) {
    planner::Pose2 ends[2];
    for (int e = 0; e < 2; ++e) {
      const double x0 = e == 0 ? scene.start_x0 : scene.goal_x0;
      const double x1 = e == 0 ? scene.start_x1 : scene.goal_x1;
      do {
        ends[e] = {{x0 + (x1 - x0) * u(rng), scene.lo.y + (scene.hi.y - scene.lo.y) * u(rng)},
                   angle(rng)};
      } while (collision.Hits(ends[e].p.x, ends[e].p.y, ends[e].theta));
    }
    ++totals.queries;
    t0 = std::chrono::steady_clock::now();
    // Of the obstacles near each endpoint, as the server builds them.
    auto near = [&](const planner::Pose2& end) {
      std::vector<geometry::RoundedShape2> out;
      for (std::size_t i :
           planner::EndpointObstacles(shapes, robot, {0, 0}, tolerance, end.p, frame))
        out.push_back(shapes[i]);
      return out;
    };
    auto s = geometry::CspaceAtHeading(near(ends[0]), robot, {0, 0}, ends[0].theta, tolerance);
    auto g = geometry::CspaceAtHeading(near(ends[1]), robot, {0, 0}, ends[1].theta, tolerance);
    const planner::FreeSpace2d start_space(s.value().obstacles), goal_space(g.value().obstacles);
    ends_ms.push_back(Ms(t0));
    planner::Se2Query query{ends[0], ends[1], planner::Search::kAStar, reach};
    query.deadline = geometry::Deadline::In(std::chrono::milliseconds(1000));
    const planner::Se2Plan plan = planner::PlanSe2(space, start_space, goal_space, query);
    const double ours = Ms(t0);
    ours_ms.push_back(ours);
    const bool ours_ok = plan.status == planner::PlanStatus::kFound;
    if (ours_ok) {
      ++found;
      totals.ours_len.push_back(plan.length);
      // Free under the bench's check: translations exactly, at their heading.
      std::map<double, geometry::PolygonSet> at_heading;
      bool free = true;
      for (std::size_t m = 1; free && m < plan.path.size(); ++m) {
        const planner::Pose2 &a = plan.path[m - 1], &b = plan.path[m];
        if (a.p == b.p) {
          free = SampledFree(a, b, 1.0, 0.002, hits);
        } else {
          auto it = at_heading.find(a.theta);
          if (it == at_heading.end()) {
            auto at = geometry::CspaceAtHeading(shapes, robot, {0, 0}, a.theta, tolerance);
            it = at_heading.emplace(a.theta, std::move(at.value().obstacles)).first;
          }
          free = !planner::SegmentHitsPolygons(a.p, b.p, it->second);
        }
      }
      if (!free) {
        ++totals.ours_invalid;
        std::printf("  INVALID: %s query %d: our path collides\n", scene.name.c_str(), q);
      }
    }
    for (int o = 0; o < 2; ++o) {
      OmplRuns& runs = totals.ompl[o];
      double rrt_ms = 0;
      const auto rrt = Rrt(scene, collision, ends[0], ends[1], runs.resolution, &rrt_ms);
      runs.ms.push_back(rrt_ms);
      scene_ompl_ms[o].push_back(rrt_ms);
      if (rrt.empty()) continue;
      ++runs.found;
      ++scene_ompl_found[o];
      runs.len.push_back(TranslationLength(rrt));
      bool free = true;
      for (std::size_t m = 1; free && m < rrt.size(); ++m)
        free = SampledFree(rrt[m - 1], rrt[m], 0.005, 0.002, hits);
      runs.colliding += !free;
      scene_colliding[o] += !free;
      if (!ours_ok && free) ++runs.only_ompl;
    }
    // Timed only where both endpoints are free in their layers: elsewhere
    // there is nothing to plan in the layered model.
    if (on_layers.ok() && on_layers.value()->Free(ends[0]) && on_layers.value()->Free(ends[1])) {
      OmplRuns& runs = totals.on_layers;
      double rrt_ms = 0;
      const auto rrt = RrtOnLayers(scene, on_layers.value(), ends[0], ends[1], &rrt_ms);
      runs.ms.push_back(rrt_ms);
      if (!rrt.empty()) {
        ++runs.found;
        runs.len.push_back(TranslationLength(rrt));
        bool free = true;
        for (std::size_t m = 1; free && m < rrt.size(); ++m)
          free = SampledFree(rrt[m - 1], rrt[m], 0.005, 0.002, hits);
        runs.colliding += !free;
      }
    }
  }
  totals.ours_found += found;
  totals.ours_ms.insert(totals.ours_ms.end(), ours_ms.begin(), ours_ms.end());
  std::printf("%-11s %9zu %8.1f | %3d/%-3d %8.2f %6.2f", scene.name.c_str(), scene.obstacles.size(),
              build, found, queries, Median(ours_ms), Median(ends_ms));
  for (int o = 0; o < 2; ++o) {
    std::printf(" | %3d/%-3d %8.2f %7d", scene_ompl_found[o], queries, Median(scene_ompl_ms[o]),
                scene_colliding[o]);
  }
  std::printf("\n");
}

}  // namespace

int RunSe2() {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
  ::ompl::RNG::setSeed(12);
  std::printf(
      "se2: 20 x 20 piano-mover scenes; ours: 72 headings, cells of 0.1, A*; OMPL: RRTConnect on\n"
      "SE2StateSpace with an exact placed-polygon checker, simplified, its motions checked every\n"
      "1 %% (OMPL's default) or 0.1 %% of the space's extent; 1 s a query. Layer build apart (ms,\n"
      "two threads); query medians in ms (ends: of which the endpoints' C-spaces); collide = OMPL\n"
      "paths that hit an obstacle between their checked states (sampled every 0.005 / 0.002 rad)\n"
      "%-11s %9s %8s | %7s %8s %6s | %7s %8s %7s | %7s %8s %7s\n",
      "scene", "obstacles", "layers", "ours", "ms", "ends", "RRT 1%", "ms", "collide", "RRT .1%",
      "ms", "collide");
  Totals totals;
  std::mt19937_64 rng(2012);
  for (int rep = 0; rep < 3; ++rep) {
    RunScene(Doors(rng), rng, 8, totals);
    RunScene(LCorridor(rng), rng, 8, totals);
    RunScene(Clutter(rng), rng, 8, totals);
  }
  std::printf(
      "all %d queries: ours found %d, median %.2f ms a query (layers median %.1f ms), "
      "median translation length %.3f; our paths failing the check: %d\n",
      totals.queries, totals.ours_found, Median(totals.ours_ms), Median(totals.build_ms),
      Median(totals.ours_len), totals.ours_invalid);
  for (const OmplRuns& runs : totals.ompl) {
    std::printf(
        "  RRTConnect at %.1f %%: found %d, median %.2f ms (%.2fx ours), colliding "
        "between states %d, collision-free where our model has none %d, median "
        "translation length %.3f\n",
        100 * runs.resolution, runs.found, Median(runs.ms),
        Median(runs.ms) / std::max(Median(totals.ours_ms), 1e-9), runs.colliding, runs.only_ompl,
        Median(runs.len));
  }
  const OmplRuns& layered = totals.on_layers;
  std::printf(
      "  RRTConnect on our layers (ompl_adapter, exact motions): found %d of the %zu queries "
      "whose endpoints are free in their layers, median %.2f ms "
      "(%.2fx ours; its layers median %.1f ms), colliding between states %d, median translation "
      "length %.3f\n",
      layered.found, layered.ms.size(), Median(layered.ms),
      Median(layered.ms) / std::max(Median(totals.ours_ms), 1e-9),
      Median(totals.on_layers_build_ms), layered.colliding, Median(layered.len));
  return totals.ours_invalid == 0 && layered.colliding == 0 ? 0 : 1;
}

}  // namespace cspace::bench
