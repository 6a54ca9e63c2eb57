// cspace: the same requests as the HTTP API, offline.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cspace/planner/grid_astar.h"
#include "cspace/planner/grid_polygons.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/ros_map.h"
#include "cspace/server/api.h"
#include "cspace/server/base64.h"
#include "cspace/server/http_server.h"
#include "cspace/server/route_table.h"

namespace {

// The routes whose requests take a map file (--map): a Moving AI .map on
// both, a ROS map's YAML on the SE(2) planner's.
constexpr std::string_view kPlanSe2 = "/v1/plan/se2";
constexpr std::string_view kPlan2d = "/v1/plan/2d";

// The request subcommands are the route table's (route_table.h); the usage
// text lists them from it.
std::string Usage() {
  std::string out = "usage:\n";
  for (const cspace::server::RouteInfo& r : cspace::server::Routes()) {
    if (r.command.empty()) continue;
    out += "  cspace " + std::string(r.command) + " --in FILE|-" +
           (r.obj ? " [--format obj]" : "") +
           (r.path == kPlanSe2  ? " [--map MAP.yaml|MAP.map]"
            : r.path == kPlan2d ? " [--map MAP.map]"
                                : "") +
           "\n      " + std::string(r.method) + " " + std::string(r.path) + ": " +
           std::string(r.summary) + "\n";
  }
  return out +
         "  cspace movingai MAP SCEN [--robot-radius R] [--search astar|any_angle|exact]\n"
         "                                   run a Moving AI scenario file; compare with its "
         "optimal lengths\n"
         "  cspace serve [server flags]      start the HTTP server (see cspace-server)\n"
         "  cspace version\n";
}

const cspace::server::RouteInfo* FindCommand(const std::string& name) {
  for (const cspace::server::RouteInfo& r : cspace::server::Routes()) {
    if (!r.command.empty() && r.command == name) return &r;
  }
  return nullptr;
}

bool ReadInput(const std::string& name, std::string* out) {
  if (name == "-") {
    out->assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return true;
  }
  std::ifstream in(name, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

// Puts the map file `path` names into the request: a Moving AI .map as
// "grid": {"movingai"}, else a ROS map (the YAML file and the image it
// names, beside it unless absolute) as "map": {"yaml", "pgm"}, keeping the
// request's other "map" members. False with *error otherwise.
bool AddMap(const std::string& path, bool ros_allowed, std::string* body, std::string* error) {
  std::string text, pgm;
  if (!ReadInput(path, &text)) {
    *error = "cannot read " + path + ": " + std::strerror(errno);
    return false;
  }
  nlohmann::json request = nlohmann::json::parse(*body, nullptr, /*allow_exceptions=*/false);
  if (!request.is_object()) {
    *error = "with --map the request must be a JSON object";
    return false;
  }
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".map") == 0) {
    request["grid"] = {{"movingai", text}};
    *body = request.dump();
    return true;
  }
  if (!ros_allowed) {
    *error = "--map takes a Moving AI .map file on this route";
    return false;
  }
  const auto info = cspace::planner::ParseRosMapYaml(text);
  if (!info.ok()) {
    *error = path + ":" + std::to_string(info.error().line) + ": " + info.error().message;
    return false;
  }
  std::string image = info.value().image;
  const std::size_t slash = path.rfind('/');
  if (image.front() != '/' && slash != std::string::npos) image = path.substr(0, slash + 1) + image;
  if (!ReadInput(image, &pgm)) {
    *error = "cannot read the map's image " + image + ": " + std::strerror(errno);
    return false;
  }
  if (!request["map"].is_object()) request["map"] = nlohmann::json::object();
  request["map"]["yaml"] = text;
  request["map"]["pgm"] = cspace::server::Base64Encode(pgm);
  *body = request.dump();
  return true;
}

// Prints the response body exactly as the server would send it. Exit code 0
// for a 2xx status, 1 otherwise (the body then holds the problem+json).
int RunRequest(const cspace::server::RouteInfo& route, int argc, char** argv) {
  const std::string name(route.command);
  std::string input, format, map;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--in") == 0 && i + 1 < argc) {
      input = argv[++i];
    } else if (std::strcmp(argv[i], "--map") == 0 && i + 1 < argc &&
               (route.path == kPlanSe2 || route.path == kPlan2d)) {
      map = argv[++i];
    } else if (std::strcmp(argv[i], "--format") == 0 && i + 1 < argc) {
      format = argv[++i];
    } else {
      std::fprintf(stderr, "cspace %s: unknown argument %s\n%s", name.c_str(), argv[i],
                   Usage().c_str());
      return 2;
    }
  }
  if (input.empty()) {
    std::fprintf(stderr, "cspace %s: --in FILE is required\n%s", name.c_str(), Usage().c_str());
    return 2;
  }
  std::string body;
  if (!ReadInput(input, &body)) {
    std::fprintf(stderr, "cspace %s: cannot read %s: %s\n", name.c_str(), input.c_str(),
                 std::strerror(errno));
    return 2;
  }
  std::string map_error;
  if (!map.empty() && !AddMap(map, route.path == kPlanSe2, &body, &map_error)) {
    std::fprintf(stderr, "cspace %s: %s\n", name.c_str(), map_error.c_str());
    return 2;
  }
  const cspace::server::Api api;
  const cspace::server::ApiResponse res =
      api.Handle({std::string(route.method), std::string(route.path), std::move(body), format});
  std::fwrite(res.body.data(), 1, res.body.size(), stdout);
  if (res.body.empty() || res.body.back() != '\n') std::fputc('\n', stdout);
  return res.status >= 200 && res.status < 300 ? 0 : 1;
}

struct BucketTally {
  int passed = 0, failed = 0;
  double ours = 0.0, optimal = 0.0;
};

// The statuses and length of a plan on cells (its path is not needed here).
cspace::planner::PathPlan AsPathPlan(const cspace::planner::GridPlan& plan) {
  cspace::planner::PathPlan out;
  out.status = plan.status;
  out.length = plan.length;
  return out;
}

// Runs every scenario of SCEN on MAP (A*, any-angle or the exact shortest
// path among the blocked cells). With radius 0 each A* path length must
// match the file's optimal length within 1e-4; with a robot radius the grid is
// dilated first and lengths are reported, not compared. Ends with the line
// "N passed, N failed"; exit code 0 when none failed.
int RunMovingAi(int argc, char** argv) {
  namespace pl = cspace::planner;
  if (argc < 4) {
    std::fputs(Usage().c_str(), stderr);
    return 2;
  }
  double radius = 0.0;
  pl::Search search_kind = pl::Search::kAStar;
  for (int i = 4; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--robot-radius" && i + 1 < argc) {
      radius = std::atof(argv[++i]);
    } else if (flag == "--search" && i + 1 < argc) {
      const std::string search = argv[++i];
      if (search != "astar" && search != "any_angle" && search != "exact") {
        std::fprintf(stderr,
                     "cspace movingai: --search must be astar, any_angle or exact, not %s\n",
                     search.c_str());
        return 2;
      }
      search_kind = search == "astar"       ? pl::Search::kAStar
                    : search == "any_angle" ? pl::Search::kAnyAngle
                                            : pl::Search::kExact;
    } else {
      std::fprintf(stderr, "cspace movingai: unknown argument %s\n%s", flag.c_str(),
                   Usage().c_str());
      return 2;
    }
  }
  std::string map_text, scen_text;
  if (!ReadInput(argv[2], &map_text) || !ReadInput(argv[3], &scen_text)) {
    std::fprintf(stderr, "cspace movingai: cannot read %s or %s\n", argv[2], argv[3]);
    return 2;
  }
  const auto map = pl::ParseMovingAiMap(map_text, cspace::server::ApiLimits{}.max_grid_cells);
  if (!map.ok()) {
    std::fprintf(stderr, "%s:%d: %s\n", argv[2], map.error().line, map.error().message.c_str());
    return 2;
  }
  const auto scen = pl::ParseScenarios(scen_text);
  if (!scen.ok()) {
    std::fprintf(stderr, "%s:%d: %s\n", argv[3], scen.error().line, scen.error().message.c_str());
    return 2;
  }
  const pl::OccupancyGrid grid = radius > 0 ? pl::DilateByDisk(map.value(), radius) : map.value();
  const bool any_angle = search_kind != pl::Search::kAStar;
  // The exact search's polygons, once for every scenario.
  std::optional<pl::ShortestPaths2d> paths;
  if (search_kind == pl::Search::kExact) paths.emplace(pl::BlockedPolygons(grid));
  std::vector<BucketTally> buckets;
  int passed = 0, failed = 0;
  const bool tty = isatty(STDERR_FILENO);
  const size_t total = scen.value().size();
  for (size_t i = 0; i < total; ++i) {
    const pl::Scenario& s = scen.value()[i];
    const pl::PathPlan plan =
        paths ? pl::Plan(pl::GridPolygons2{grid, *paths}, {s.start, s.goal, search_kind})
              : AsPathPlan(pl::Plan(grid, {s.start, s.goal, search_kind}));
    bool ok;
    if (radius > 0) {
      ok = plan.status == pl::PlanStatus::kFound || plan.status == pl::PlanStatus::kNoPath ||
           plan.status == pl::PlanStatus::kStartInCollision ||
           plan.status == pl::PlanStatus::kGoalInCollision;
    } else if (any_angle) {
      // Any-angle paths may only be shorter than the 8-connected optimum, never
      // shorter than the straight line.
      const double straight =
          std::hypot(double(s.start.x - s.goal.x), double(s.start.y - s.goal.y));
      ok = plan.status == pl::PlanStatus::kFound && plan.length <= s.optimal + 1e-4 &&
           plan.length >= straight - 1e-9;
    } else {
      ok = plan.status == pl::PlanStatus::kFound && std::fabs(plan.length - s.optimal) <= 1e-4;
    }
    if (!ok) {
      std::fprintf(stderr,
                   "%sscenario %zu (bucket %d, %d,%d -> %d,%d): %s, length %.8f, optimal %.8f\n",
                   tty ? "\r" : "", i + 1, s.bucket, s.start.x, s.start.y, s.goal.x, s.goal.y,
                   pl::PlanStatusName(plan.status), plan.length, s.optimal);
    }
    if (s.bucket >= 0) {
      if (buckets.size() <= size_t(s.bucket)) buckets.resize(s.bucket + 1);
      BucketTally& b = buckets[s.bucket];
      (ok ? b.passed : b.failed)++;
      b.ours += plan.length;
      b.optimal += s.optimal;
    }
    (ok ? passed : failed)++;
    if (tty && (i % 64 == 0 || i + 1 == total)) {
      const int width = 40, done = static_cast<int>(width * (i + 1) / std::max<size_t>(total, 1));
      std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(done, '#').c_str(),
                   std::string(width - done, ' ').c_str(), i + 1, total);
    }
  }
  if (tty) std::fputc('\n', stderr);
  std::printf("%-8s %8s %8s %14s %14s\n", "bucket", "passed", "failed", "sum length",
              "sum optimal");
  for (size_t b = 0; b < buckets.size(); ++b) {
    if (buckets[b].passed + buckets[b].failed == 0) continue;
    std::printf("%-8zu %8d %8d %14.4f %14.4f\n", b, buckets[b].passed, buckets[b].failed,
                buckets[b].ours, buckets[b].optimal);
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(Usage().c_str(), stderr);
    return 2;
  }
  const std::string sub = argv[1];
  if (sub == "serve") {
    cspace::server::ServerOptions options;
    if (auto err = cspace::server::ParseServerFlags(argc, argv, 2, &options)) {
      std::fprintf(stderr, "cspace serve: %s\n", err->c_str());
      return 2;
    }
    return cspace::server::RunServer(options);
  }
  if (sub == "movingai") return RunMovingAi(argc, argv);
  if (sub == "version" || sub == "--version") {
    std::printf("cspace %s\n", cspace::server::Version());
    return 0;
  }
  if (const cspace::server::RouteInfo* route = FindCommand(sub)) {
    return RunRequest(*route, argc, argv);
  }
  std::fprintf(stderr, "cspace: unknown command %s\n%s", sub.c_str(), Usage().c_str());
  return 2;
}
