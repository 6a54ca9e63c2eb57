// cspace-bench e2e (issue 14): what a client waits for. The real
// cspace-server on loopback, one keep-alive client, each case sent as JSON
// and as CBOR; per case the medians of the answer's Server-Timing total and
// of the wall time on the client, beside the baseline run in this process in
// the same run (2D: CGAL's minkowski_sum_2, reduced convolution, exact
// kernel; 3D: CGAL's convex_hull_3 of all pairwise sums). Every answer is
// checked: the 2D area and component count against CGAL's, the 3D volume
// against the hull of sums, the raw point query against the same points
// asked as JSON. The targets are printed with whether they are met;
// the exit code says only whether every answer agreed.
#include <httplib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "bench.h"
#include "cgal_oracle.h"
#include "cgal_oracle_3d.h"
#include "random_polygons.h"
#include "random_polytopes.h"
#include "server_process.h"
#include "server_timing.h"

namespace cspace::bench {
namespace {

using Json = nlohmann::json;
using geometry::PolygonWithHoles;

Json RingJson(const geometry::Ring& ring) {
  Json out = Json::array();
  for (const geometry::Point2& p : ring) out.push_back({p.x, p.y});
  return out;
}

Json PolygonJson(const PolygonWithHoles& p) {
  Json holes = Json::array();
  for (const geometry::Ring& h : p.holes) holes.push_back(RingJson(h));
  return {{"outer", RingJson(p.outer)}, {"holes", holes}};
}

Json PointsJson(const std::vector<geometry::Point3>& points) {
  Json out = Json::array();
  for (const geometry::Point3& p : points) out.push_back({p.x, p.y, p.z});
  return out;
}

std::string Cbor(const Json& j) {
  const std::vector<std::uint8_t> bytes = Json::to_cbor(j);
  return std::string(bytes.begin(), bytes.end());
}

Json Decode(const Timing& t, bool cbor) {
  if (t.status != 200) return Json();
  return cbor ? Json::from_cbor(std::vector<std::uint8_t>(t.body.begin(), t.body.end()))
              : Json::parse(t.body);
}

const char* Met(bool met) { return met ? "met" : "NOT met"; }

}  // namespace

int RunE2e() {
  testing::ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", "/tmp/cspace-bench-e2e",
                                                    "--no-access-log", "--no-demo-scene"});
  if (!server.ok()) {
    std::printf("e2e: the server did not start\n");
    return 1;
  }
  httplib::Client client("127.0.0.1", server.port());
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);  // else Nagle holds the body behind the headers: +40 ms
  client.set_read_timeout(300, 0);
  int failures = 0;

  std::printf(
      "e2e: the real server on loopback, one keep-alive client; medians of 20 after 3 "
      "(Server-Timing "
      "total, wall on the client) beside CGAL minkowski_sum_2 (reduced convolution, Epeck) in this "
      "process\n");
  std::printf("%-30s %9s %9s %9s %9s %10s %9s %9s  %-6s %s\n", "2D case", "JSON tot", "JSON wall",
              "CBOR tot", "CBOR wall", "CGAL ms", "x JSON", "x CBOR", "agree",
              "CBOR parse/validate/compute/encode");
  struct Case2 {
    std::string name;
    PolygonWithHoles a, b;
  };
  std::mt19937_64 rng(77);
  const std::vector<Case2> cases2 = {
      {"convex 4096x4096", testing::RandomConvexPolygon(rng, 4096, 1.0, 1.0, {0, 0}),
       testing::RandomConvexPolygon(rng, 4096, 2.0, 1.0, {3, 1})},
      {"star 200 + star 50", testing::RandomStar(rng, 200, 1.0, 0.5, {0, 0}),
       testing::RandomStar(rng, 50, 0.3, 0.4, {0, 0})},
      {"comb 20 + square", testing::Comb(20, 1.0, 5.0, 1.0), testing::Rectangle(0, 0, 0.3, 0.3)},
      {"spiral 4 turns + 32-gon", testing::Spiral(4.0, 64, 1.0),
       testing::RegularPolygon(32, 0.4, {0, 0})},
      {"square 9 holes + square", testing::SquareWithHoles(3, 12.0, 2.0),
       testing::Rectangle(0, 0, 0.5, 0.5)},
      {"hexagon + triangle", testing::RegularPolygon(6, 1.0, {0, 0}),
       testing::RegularPolygon(3, 0.5, {0.1, 0})}};
  std::vector<double> ratios_json, ratios_cbor;
  double convex_json = NAN, convex_cbor = NAN;
  for (const Case2& c : cases2) {
    const Json doc = {{"a", PolygonJson(c.a)}, {"b", PolygonJson(c.b)}};
    const Timing tj = Measure(client, "/v1/minkowski/2d", doc.dump(), "application/json", 3, 20);
    const Timing tc = Measure(client, "/v1/minkowski/2d", Cbor(doc), "application/cbor", 3, 20);
    double cgal_s = INFINITY;
    testing::OracleSum oracle;
    for (int k = 0; k < 3; ++k) {
      double s = 0;
      oracle = testing::CgalMinkowskiSum(c.a, c.b, &s);
      cgal_s = std::min(cgal_s, s);
    }
    bool agree = true;
    for (const Json& answer : {Decode(tj, false), Decode(tc, true)}) {
      agree = agree && answer.is_object() &&
              std::fabs(answer["area"].get<double>() - oracle.area) <= 1e-9 * oracle.area &&
              answer["polygons"].size() == oracle.components;
    }
    failures += agree ? 0 : 1;
    const double rj = 1e3 * cgal_s / tj.total_ms, rc = 1e3 * cgal_s / tc.total_ms;
    ratios_json.push_back(rj);
    ratios_cbor.push_back(rc);
    if (c.name == "convex 4096x4096") convex_json = tj.total_ms, convex_cbor = tc.total_ms;
    std::printf("%-30s %9.3f %9.3f %9.3f %9.3f %10.3f %8.1fx %8.1fx  %-6s %s\n", c.name.c_str(),
                tj.total_ms, tj.wall_ms, tc.total_ms, tc.wall_ms, 1e3 * cgal_s, rj, rc,
                agree ? "yes" : "NO", tc.parts.c_str());
    std::fflush(stdout);
  }
  const double median_json = Median(ratios_json), median_cbor = Median(ratios_cbor);

  std::printf("\n%-30s %9s %9s %9s %9s %10s %9s %9s  %-6s %s\n",
              "3D case (points, hulls in server)", "JSON tot", "JSON wall", "CBOR tot", "CBOR wall",
              "sums ms", "x JSON", "x CBOR", "agree", "CBOR parse/validate/compute/encode");
  double sphere1000_json = NAN, sphere1000_cbor = NAN, sphere1000_ratio = NAN;
  for (const int n : {100, 1000}) {
    std::mt19937_64 r3(500 + n);
    const auto a = testing::EllipsoidPoints(r3, n, 1, 1, 1, {0, 0, 0});
    const auto b = testing::EllipsoidPoints(r3, n, 1, 1, 1, {2, -1, 0.5});
    const Json doc = {{"a", {{"vertices", PointsJson(a)}}}, {"b", {{"vertices", PointsJson(b)}}}};
    const Timing tj = Measure(client, "/v1/minkowski/3d", doc.dump(), "application/json", 3, 20);
    const Timing tc = Measure(client, "/v1/minkowski/3d", Cbor(doc), "application/cbor", 3, 20);
    const testing::HullOfSums hull = testing::CgalHullOfSums(a, b, false);
    bool agree = true;
    for (const Json& answer : {Decode(tj, false), Decode(tc, true)}) {
      agree = agree && answer.is_object() &&
              std::fabs(answer["volume"].get<double>() - hull.volume) <= 1e-9 * hull.volume;
    }
    failures += agree ? 0 : 1;
    const double rj = 1e3 * hull.seconds / tj.total_ms, rc = 1e3 * hull.seconds / tc.total_ms;
    if (n == 1000) sphere1000_json = tj.total_ms, sphere1000_cbor = tc.total_ms;
    if (n == 1000) sphere1000_ratio = std::max(rj, rc);
    std::printf("sphere %-23s %9.3f %9.3f %9.3f %9.3f %10.1f %8.0fx %8.0fx  %-6s %s\n",
                (std::to_string(n) + " x " + std::to_string(n)).c_str(), tj.total_ms, tj.wall_ms,
                tc.total_ms, tc.wall_ms, 1e3 * hull.seconds, rj, rc, agree ? "yes" : "NO",
                tc.parts.c_str());
    std::fflush(stdout);
  }

  // A million raw float64 points on a stored 100-obstacle scene: the time
  // beside the query's own (compute), and the answers against JSON's.
  std::ifstream in(std::string(CSPACE_TEST_DATA_DIR) + "/plan2d_100_obstacles.json");
  const Json scene = Json::parse(in);
  const auto created =
      client.Post("/v1/scenes",
                  Json{{"name", "e2e"}, {"dimension", 2}, {"obstacles", scene["obstacles"]}}.dump(),
                  "application/json");
  if (!created || created->status != 201) {
    std::printf("e2e: the scene was not stored\n");
    return 1;
  }
  const std::string id = Json::parse(created->body)["id"];
  const std::size_t n = 1000000;
  std::vector<double> xy(2 * n);
  std::mt19937_64 rq(9);
  std::uniform_real_distribution<double> ux(scene["bounds"]["min"][0].get<double>(),
                                            scene["bounds"]["max"][0].get<double>());
  std::uniform_real_distribution<double> uy(scene["bounds"]["min"][1].get<double>(),
                                            scene["bounds"]["max"][1].get<double>());
  for (std::size_t i = 0; i < n; ++i) xy[2 * i] = ux(rq), xy[2 * i + 1] = uy(rq);
  const std::string path = "/v1/scenes/" + id + "/query?shape=" + std::to_string(n) +
                           ",2&robot=" + httplib::detail::encode_query_param(scene["robot"].dump());
  const std::string raw(reinterpret_cast<const char*>(xy.data()), xy.size() * sizeof(double));
  const Timing tr = Measure(client, path, raw, "application/octet-stream", 1, 5);
  // The first 2000 points as JSON: the same bits and the same distances.
  Json some = Json::array();
  for (std::size_t i = 0; i < 2000; ++i) some.push_back({xy[2 * i], xy[2 * i + 1]});
  const auto sj =
      client.Post("/v1/scenes/" + id + "/query",
                  Json{{"robot", scene["robot"]}, {"points", some}}.dump(), "application/json");
  const std::size_t mask = ((n + 7) / 8 + 7) / 8 * 8;  // the bits, padded to 8 bytes
  bool raw_agree =
      tr.status == 200 && sj && sj->status == 200 && tr.body.size() == mask + n * sizeof(double);
  if (raw_agree) {
    const Json want = Json::parse(sj->body);
    for (std::size_t i = 0; i < 2000 && raw_agree; ++i) {
      const bool bit = (static_cast<unsigned char>(tr.body[i / 8]) >> (i % 8)) & 1;
      double d;
      std::memcpy(&d, tr.body.data() + mask + i * sizeof(double), sizeof d);
      raw_agree = bit == want["inside"][i].get<bool>() && d == want["distance"][i].get<double>();
    }
  }
  failures += raw_agree ? 0 : 1;
  const double raw_ratio = tr.total_ms / tr.compute_ms;
  std::printf(
      "\nraw query, 1 M points (16 MB in, 9.1 MB out): total %.1f ms, compute %.1f ms (%.3fx), "
      "wall %.1f ms  %s\n",
      tr.total_ms, tr.compute_ms, raw_ratio, tr.wall_ms, raw_agree ? "agree: yes" : "agree: NO");

  std::printf("\ntargets (issue 14, by Server-Timing total):\n");
  std::printf("  median over the 2D cases >= 50x CGAL: JSON %.1fx, CBOR %.1fx: %s\n", median_json,
              median_cbor, Met(std::max(median_json, median_cbor) >= 50));
  std::printf("  convex 4096^2 <= 1.5 ms: JSON %.3f ms, CBOR %.3f ms: %s\n", convex_json,
              convex_cbor, Met(std::min(convex_json, convex_cbor) <= 1.5));
  std::printf(
      "  3D sphere points 1000 x 1000 <= 5 ms and >= 200x the hull of sums: JSON %.3f ms, "
      "CBOR %.3f ms, %.0fx: %s\n",
      sphere1000_json, sphere1000_cbor, sphere1000_ratio,
      Met(std::min(sphere1000_json, sphere1000_cbor) <= 5 && sphere1000_ratio >= 200));
  std::printf("  1 M-point binary query <= 1.2x its compute time: %.3fx: %s\n", raw_ratio,
              Met(raw_ratio <= 1.2));
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
