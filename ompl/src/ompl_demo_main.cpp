// cspace-ompl-demo: OMPL planning on our exact C-space, beside our own
// any-angle and exact planners, on one scene.
//
//   cspace-ompl-demo SCENE.json [--time S] [--seed N] [--server URL --scene ID] [--bench]
//
// SCENE.json is a POST /v1/plan/2d body (obstacles, robot, reference, bounds,
// start, goal, resolution). With --server and --scene the obstacles are the
// stored scene's (GET /v1/scenes/ID). Prints the C-space's build time, then
// RRTConnect (+ simplification) and RRT* with the exact checkers, then our
// any-angle plan (tightened) and our exact shortest path; every path is
// checked exactly. --bench adds validity checks
// per second, and with --server RRTConnect with a checker that asks the
// server about each state (POST /v1/scenes/ID/query), to show the difference.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/ompl/validity_2d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/shortest_path_2d.h"
#include "cspace/server/json_codec.h"

// Last: it brings <resolv.h>, whose macro _res breaks Eigen (inside OMPL) if it comes first.
#include <httplib.h>

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
namespace gm = cspace::geometry;
using cspace::server::Json;

struct Scene {
  gm::PolygonSet obstacles;
  gm::PolygonWithHoles robot;
  gm::Point2 reference{0, 0}, start, goal, lo, hi;
  double resolution = 0.1;
};

struct Flags {
  std::string file, server, scene_id;
  double seconds = 1.0;
  unsigned seed = 1;
  bool bench = false;
};

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

gm::PolygonSet DecodeObstacles(const Json& list) {
  gm::PolygonSet out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(
        cspace::server::DecodePolygon(list[i], "/obstacles/" + std::to_string(i), 1u << 20));
  }
  return out;
}

Scene ReadScene(const Flags& flags) {
  std::ifstream in(flags.file);
  if (!in) throw std::runtime_error("cannot read " + flags.file);
  const Json j = Json::parse(in);
  Scene s;
  s.robot = cspace::server::DecodePolygon(j.at("robot"), "/robot", 1u << 20);
  if (j.contains("reference"))
    s.reference = cspace::server::DecodePoint2(j["reference"], "/reference");
  s.start = cspace::server::DecodePoint2(j.at("start"), "/start");
  s.goal = cspace::server::DecodePoint2(j.at("goal"), "/goal");
  s.lo = cspace::server::DecodePoint2(j.at("bounds").at("min"), "/bounds/min");
  s.hi = cspace::server::DecodePoint2(j.at("bounds").at("max"), "/bounds/max");
  s.resolution = j.value("resolution", 0.1);
  if (flags.server.empty()) {
    s.obstacles = DecodeObstacles(j.at("obstacles"));
  } else {
    httplib::Client c(flags.server);
    const auto r = c.Get("/v1/scenes/" + flags.scene_id);
    if (!r || r->status != 200)
      throw std::runtime_error("cannot get the scene from " + flags.server);
    s.obstacles = DecodeObstacles(Json::parse(r->body).at("obstacles"));
  }
  return s;
}

// Every segment exactly free: an independent check over all C-obstacles.
bool ExactlyFree(const std::vector<gm::Point2>& path, const gm::PolygonSet& c_obstacles) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (cspace::planner::SegmentHitsPolygons(path[k], path[k + 1], c_obstacles)) return false;
  }
  return !path.empty();
}

double Length(const std::vector<gm::Point2>& path) {
  double l = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    l += std::hypot(path[k + 1].x - path[k].x, path[k + 1].y - path[k].y);
  }
  return l;
}

void Report(const char* name, const std::vector<gm::Point2>& path, double seconds,
            const gm::PolygonSet& c_obstacles) {
  if (path.empty()) {
    std::printf("%-28s no path in %.3f s\n", name, seconds);
    return;
  }
  std::printf("%-28s length %.4f  %zu waypoints  %.3f s  exactly free: %s\n", name, Length(path),
              path.size(), seconds, ExactlyFree(path, c_obstacles) ? "yes" : "NO");
}

// A checker that asks the server about each state, to compare with.
class HttpChecker : public ob::StateValidityChecker {
 public:
  HttpChecker(const ob::SpaceInformationPtr& si, const Flags& flags, const Scene& s)
      : ob::StateValidityChecker(si),
        client_(flags.server),
        path_("/v1/scenes/" + flags.scene_id + "/query") {
    robot_ = cspace::server::EncodePolygon(s.robot).dump();
    reference_ = Json::array({s.reference.x, s.reference.y}).dump();
  }
  bool isValid(const ob::State* state) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const std::string body = "{\"robot\":" + robot_ + ",\"reference\":" + reference_ +
                             ",\"points\":[" + Json::array({v->values[0], v->values[1]}).dump() +
                             "]}";
    const auto r = client_.Post(path_, body, "application/json");
    ++calls_;
    return r && r->status == 200 && !Json::parse(r->body)["inside"][0].get<bool>();
  }
  mutable std::size_t calls_ = 0;

 private:
  mutable httplib::Client client_;
  std::string path_, robot_, reference_;
};

void Bench(const ob::SpaceInformationPtr& si, const Scene& s, const Flags& flags) {
  const auto checker = si->getStateValidityChecker();
  std::mt19937_64 rng(flags.seed);
  std::uniform_real_distribution<double> ux(s.lo.x, s.hi.x), uy(s.lo.y, s.hi.y);
  ob::ScopedState<ob::RealVectorStateSpace> st(si->getStateSpace());
  std::vector<std::pair<double, double>> samples(2000000);
  for (auto& p : samples) p = {ux(rng), uy(rng)};
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t valid = 0;
  for (const auto& [x, y] : samples) {
    st[0] = x;
    st[1] = y;
    valid += checker->isValid(st.get());
  }
  const double t = Seconds(t0);
  std::printf("validity checks (one core)   %.2f M states/s  (%zu of %zu valid)\n",
              samples.size() / t / 1e6, valid, samples.size());
  if (flags.server.empty()) return;
  auto space = si->getStateSpace();
  auto http_si = std::make_shared<ob::SpaceInformation>(space);
  auto http = std::make_shared<HttpChecker>(http_si, flags, s);
  http_si->setStateValidityChecker(http);
  http_si->setStateValidityCheckingResolution(0.01);
  http_si->setup();
  const auto t1 = std::chrono::steady_clock::now();
  const auto path = cspace::ompl_adapter::SolvePath(
      http_si, std::make_shared<og::RRTConnect>(http_si), s.start, s.goal, 120, false);
  std::printf("RRTConnect, per-state HTTP   %s in %.3f s, %zu server calls\n",
              path.empty() ? "no path" : "a path", Seconds(t1), http->calls_);
}

std::optional<Flags> ParseFlags(int argc, char** argv) {
  Flags f;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--time" && has_value) {
      f.seconds = std::stod(argv[++i]);
    } else if (a == "--seed" && has_value) {
      f.seed = static_cast<unsigned>(std::stoul(argv[++i]));
    } else if (a == "--server" && has_value) {
      f.server = argv[++i];
    } else if (a == "--scene" && has_value) {
      f.scene_id = argv[++i];
    } else if (a == "--bench") {
      f.bench = true;
    } else if (f.file.empty() && a[0] != '-') {
      f.file = a;
    } else {
      return std::nullopt;
    }
  }
  if (f.file.empty() || f.server.empty() != f.scene_id.empty()) return std::nullopt;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const auto flags = ParseFlags(argc, argv);
  if (!flags) {
    std::fprintf(stderr,
                 "usage: cspace-ompl-demo SCENE.json [--time S] [--seed N] "
                 "[--server URL --scene ID] [--bench]\n");
    return 2;
  }
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  ::ompl::RNG::setSeed(flags->seed);
  try {
    const Scene s = ReadScene(*flags);
    auto t0 = std::chrono::steady_clock::now();
    auto cspace = gm::BuildCspace2(s.obstacles, s.robot, s.reference);
    if (!cspace.ok()) throw std::runtime_error(cspace.error().message);
    const gm::PolygonSet& c = cspace.value().obstacles;
    auto index = std::make_shared<const cspace::ompl_adapter::Cspace2dIndex>(c);
    const auto si = cspace::ompl_adapter::MakeSpaceInformation(index, s.lo, s.hi);
    std::printf("C-space: %zu obstacles -> %zu C-obstacles, built with its indexes in %.3f s\n",
                s.obstacles.size(), c.size(), Seconds(t0));

    t0 = std::chrono::steady_clock::now();
    const auto connect = cspace::ompl_adapter::SolvePath(si, std::make_shared<og::RRTConnect>(si),
                                                         s.start, s.goal, flags->seconds, true);
    Report("OMPL RRTConnect + simplify", connect, Seconds(t0), c);
    t0 = std::chrono::steady_clock::now();
    const auto star = cspace::ompl_adapter::SolvePath(si, std::make_shared<og::RRTstar>(si),
                                                      s.start, s.goal, flags->seconds, false);
    Report("OMPL RRT* (all of --time)", star, Seconds(t0), c);
    t0 = std::chrono::steady_clock::now();
    const int w = static_cast<int>(std::ceil((s.hi.x - s.lo.x) / s.resolution));
    const int h = static_cast<int>(std::ceil((s.hi.y - s.lo.y) / s.resolution));
    const cspace::planner::GridFrame frame{s.lo, s.resolution, w, h};
    const auto grid = cspace::planner::RasterizeConservative(c, frame);
    const cspace::planner::ShortestPaths2d paths(c);
    const cspace::planner::PolygonGrid2 space{c, grid, frame, &paths};
    const auto plan =
        cspace::planner::Plan(space, {s.start, s.goal, cspace::planner::Search::kAnyAngle});
    const double planned = Seconds(t0);
    Report("cspace any-angle, tightened", plan.path, planned, c);
    t0 = std::chrono::steady_clock::now();
    const auto exact =
        cspace::planner::Plan(space, {s.start, s.goal, cspace::planner::Search::kExact});
    Report("cspace exact (shortest)", exact.path, Seconds(t0), c);
    if (flags->bench) Bench(si, s, *flags);
  } catch (const cspace::server::Problem& p) {
    std::fprintf(stderr, "cspace-ompl-demo: %s\n", p.Body().c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cspace-ompl-demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
