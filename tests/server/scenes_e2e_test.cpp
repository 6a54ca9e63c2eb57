// End-to-end tests of stored scenes against the real server, on each of its
// stores (a real SQLite file; a real PostgreSQL database): CRUD, entity tags
// and conditional writes, cache hits and invalidation, planning and point
// queries on scenes, persistence across SIGKILL, bearer-token auth, metrics.
#include <signal.h>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "postgres_db.h"
#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;

Json Square(double x0, double y0, double x1, double y1) {
  return {{"outer", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

const Json kRobot = Square(-0.5, -0.5, 0.5, 0.5);

// A box's eight corners, x fastest.
Json Box3(double x0, double y0, double z0, double x1, double y1, double z1) {
  Json v = Json::array();
  for (int i = 0; i < 8; ++i) v.push_back({i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0});
  return {{"vertices", v}};
}

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/cspace-scenes-" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

class Server {
 public:
  // store: the flags naming the store (ScenesE2e::FreshStore).
  explicit Server(std::vector<std::string> store, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = std::move(store);
    for (const char* flag : {"--no-access-log", "--no-demo-scene"}) args.push_back(flag);
    args.insert(args.end(), extra.begin(), extra.end());
    process_ = std::make_unique<ServerProcess>(CSPACE_SERVER_BIN, args);
  }
  bool ok() const { return process_->ok(); }
  ServerProcess& process() { return *process_; }
  httplib::Client Client() const {
    httplib::Client c("127.0.0.1", process_->port());
    c.set_read_timeout(30, 0);
    return c;
  }
  httplib::Result Post(const std::string& path, const Json& body, const std::string& token = "") {
    httplib::Headers h;
    if (!token.empty()) h.emplace("Authorization", "Bearer " + token);
    return Client().Post(path, h, body.dump(), "application/json");
  }

 private:
  std::unique_ptr<ServerProcess> process_;
};

Json Body(const httplib::Result& r) { return Json::parse(r->body); }

// Each test runs on SQLite and on PostgreSQL.
class ScenesE2e : public ::testing::TestWithParam<std::string> {
 protected:
  // The flags of a fresh, empty store of the parameter's kind.
  std::vector<std::string> FreshStore(const std::string& name) const {
    const std::string dir = FreshDir(name + "-" + GetParam());
    if (GetParam() == "sqlite") return {"--data-dir", dir};
    std::string error;
    const std::string uri = FreshPostgresDatabase("scenes_" + name, &error);
    EXPECT_FALSE(uri.empty()) << error;
    return {"--data-dir", dir, "--store", uri};
  }
};

TEST_P(ScenesE2e, CreateReadReplaceDelete) {
  Server s(FreshStore("crud"));
  ASSERT_TRUE(s.ok());
  const Json scene = {{"name", "two boxes"},
                      {"dimension", 2},
                      {"obstacles", {Square(0, 0, 2, 2), Square(5, 0, 6, 1)}}};
  auto r = s.Post("/v1/scenes", scene);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const std::string id = Body(r)["id"];
  EXPECT_EQ(r->get_header_value("Location"), "/v1/scenes/" + id);
  EXPECT_EQ(Body(r)["version"], 1);

  auto got = s.Client().Get("/v1/scenes/" + id);
  ASSERT_EQ(got->status, 200);
  EXPECT_EQ(Body(got)["obstacles"], scene["obstacles"]);
  EXPECT_EQ(Body(got)["name"], "two boxes");

  auto list = s.Client().Get("/v1/scenes?limit=10");
  ASSERT_EQ(list->status, 200);
  EXPECT_EQ(Body(list)["total"], 1);
  EXPECT_EQ(Body(list)["scenes"][0]["id"], id);

  Json replaced = scene;
  replaced["obstacles"] = {Square(0, 0, 1, 1)};
  httplib::Headers none;
  auto put = s.Client().Put("/v1/scenes/" + id, none, replaced.dump(), "application/json");
  ASSERT_EQ(put->status, 200) << put->body;
  EXPECT_EQ(Body(put)["version"], 2);
  EXPECT_EQ(Body(s.Client().Get("/v1/scenes/" + id))["obstacles"], replaced["obstacles"]);

  EXPECT_EQ(s.Client().Delete("/v1/scenes/" + id)->status, 204);
  EXPECT_EQ(s.Client().Get("/v1/scenes/" + id)->status, 404);
  EXPECT_EQ(s.Client().Delete("/v1/scenes/" + id)->status, 404);
  EXPECT_EQ(Body(s.Client().Get("/v1/scenes"))["total"], 0);

  // Bad scenes are refused with pointers and nothing is stored.
  Json bow = scene;
  bow["obstacles"][1] = {{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}};
  auto bad = s.Post("/v1/scenes", bow);
  ASSERT_EQ(bad->status, 422);
  EXPECT_EQ(Body(bad)["code"], "self_intersection");
  Json dim = scene;
  dim["dimension"] = 4;
  EXPECT_EQ(Body(s.Post("/v1/scenes", dim))["errors"][0]["pointer"], "/dimension");
  EXPECT_EQ(Body(s.Client().Get("/v1/scenes"))["total"], 0);
  EXPECT_EQ(s.Client().Get("/v1/scenes?limit=0")->status, 400);
  EXPECT_EQ(s.Client().Patch("/v1/scenes/" + id, "{}", "application/json")->status, 405);
}

// ETag is the version; If-Match guards PUT and DELETE (412 when stale, RFC
// 9110), a replace body's "version" does the same with 409; If-None-Match
// answers 304. The health route names the store.
TEST_P(ScenesE2e, EntityTagsAndConditionalWrites) {
  Server s(FreshStore("etag"));
  ASSERT_TRUE(s.ok());
  auto health = s.Client().Get("/v1/health");
  ASSERT_EQ(health->status, 200);
  EXPECT_EQ(Body(health)["store"], (Json{{"kind", GetParam()}, {"state", "ok"}}));
  EXPECT_EQ(s.Client().Get("/v1/health/live")->status, 200);

  Json scene = {{"name", "a"}, {"dimension", 2}, {"obstacles", {Square(0, 0, 1, 1)}}};
  auto created = s.Post("/v1/scenes", scene);
  ASSERT_EQ(created->status, 201);
  EXPECT_EQ(created->get_header_value("ETag"), "\"1\"");
  const std::string path = "/v1/scenes/" + Body(created)["id"].get<std::string>();
  auto got = s.Client().Get(path);
  EXPECT_EQ(got->get_header_value("ETag"), "\"1\"");
  auto same = s.Client().Get(path, {{"If-None-Match", "\"1\""}});
  EXPECT_EQ(same->status, 304);
  EXPECT_TRUE(same->body.empty());
  EXPECT_EQ(s.Client().Get(path, {{"If-None-Match", "W/\"1\", \"7\""}})->status, 304);
  EXPECT_EQ(s.Client().Get(path, {{"If-None-Match", "\"0\""}})->status, 200);

  scene["name"] = "b";
  auto put = s.Client().Put(path, {{"If-Match", "\"1\""}}, scene.dump(), "application/json");
  ASSERT_EQ(put->status, 200) << put->body;
  EXPECT_EQ(put->get_header_value("ETag"), "\"2\"");
  // The second writer that read version 1 loses, and learns the version there is.
  auto stale = s.Client().Put(path, {{"If-Match", "\"1\""}}, scene.dump(), "application/json");
  ASSERT_EQ(stale->status, 412) << stale->body;
  EXPECT_EQ(stale->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_EQ(stale->get_header_value("ETag"), "\"2\"");
  EXPECT_EQ(Body(stale)["code"], "stale_version");
  // The version read back in the body (read-modify-write of GET's document).
  Json echoed = scene;
  echoed["version"] = 1;
  auto conflict = s.Client().Put(path, {}, echoed.dump(), "application/json");
  ASSERT_EQ(conflict->status, 409) << conflict->body;
  EXPECT_EQ(Body(conflict)["code"], "stale_version");
  echoed["version"] = 2;
  auto fresh = s.Client().Put(path, {}, echoed.dump(), "application/json");
  ASSERT_EQ(fresh->status, 200) << fresh->body;
  EXPECT_EQ(Body(fresh)["version"], 3);
  echoed["version"] = "3";
  EXPECT_EQ(
      Body(s.Client().Put(path, {}, echoed.dump(), "application/json"))["errors"][0]["pointer"],
      "/version");
  // A weak or foreign tag never matches; a list is refused; * needs the scene.
  EXPECT_EQ(
      s.Client().Put(path, {{"If-Match", "W/\"3\""}}, scene.dump(), "application/json")->status,
      412);
  EXPECT_EQ(s.Client()
                .Put(path, {{"If-Match", "\"3\", \"4\""}}, scene.dump(), "application/json")
                ->status,
            400);
  EXPECT_EQ(s.Client().Get(path)->get_header_value("ETag"), "\"3\"");
  EXPECT_EQ(s.Client().Delete(path, {{"If-Match", "\"2\""}})->status, 412);
  EXPECT_EQ(s.Client().Delete(path, {{"If-Match", "*"}})->status, 204);
  EXPECT_EQ(s.Client().Delete(path, {{"If-Match", "*"}})->status, 412);
  EXPECT_EQ(s.Client().Delete(path)->status, 404);
  EXPECT_EQ(s.Client().Put(path, {}, scene.dump(), "application/json")->status, 404);
}

// A grid scene in each store, over HTTP: stored, replaced with a wall, and
// planned on for a disk robot before and after (its C-space grid cached per
// version).
TEST_P(ScenesE2e, GridSceneStoredReplacedAndPlannedOn) {
  Server s(FreshStore("grid"));
  ASSERT_TRUE(s.ok());
  const Json frame = {{"origin", {0, 0}}, {"cell", 0.25}, {"size", {20, 8}}};
  Json scene = {{"name", "grid"},
                {"dimension", 2},
                {"grid", {{"frame", frame}, {"obstacle", {{"values", Json::array()}}}}}};
  Json values = Json::array();
  for (int n = 0; n < 160; ++n) values.push_back(0);
  scene["grid"]["obstacle"]["values"] = values;
  auto created = s.Post("/v1/scenes", scene);
  ASSERT_EQ(created->status, 201) << created->body;
  const std::string path = "/v1/scenes/" + Body(created)["id"].get<std::string>();
  const Json plan = {{"robot", {{"solid", {{"sphere", {{"center", {0, 0}}, {"radius", 0.1}}}}}}},
                     {"start", {0.6, 1}},
                     {"goal", {4.4, 1}},
                     {"outside", "blocked"}};
  auto open_plan = s.Post(path + "/plan", plan);
  ASSERT_EQ(open_plan->status, 200) << open_plan->body;
  EXPECT_EQ(Body(open_plan)["status"], "found");
  EXPECT_EQ(Body(open_plan)["stats"]["cache"], "miss");
  EXPECT_EQ(Body(s.Post(path + "/plan", plan))["stats"]["cache"], "hit");
  // A wall across the whole height at x in [2.5, 2.75): no way round.
  for (int j = 0; j < 8; ++j) values[j * 20 + 10] = 1;
  scene["grid"]["obstacle"]["values"] = values;
  auto put = s.Client().Put(path, {{"If-Match", "\"1\""}}, scene.dump(), "application/json");
  ASSERT_EQ(put->status, 200) << put->body;
  auto walled = s.Post(path + "/plan", plan);
  ASSERT_EQ(walled->status, 200) << walled->body;
  EXPECT_EQ(Body(walled)["status"], "no_path");
  EXPECT_EQ(Body(walled)["stats"]["scene_version"], 2);
  EXPECT_EQ(Body(walled)["stats"]["cache"], "miss");  // the replaced scene's grid is computed
  EXPECT_EQ(Body(s.Client().Get(path))["grid"]["obstacle"]["values"][10], 1);
}

TEST_P(ScenesE2e, CspaceIsCachedAndInvalidatedByReplace) {
  Server s(FreshStore("cache"));
  ASSERT_TRUE(s.ok());
  auto r = s.Post("/v1/scenes",
                  {{"name", "box"}, {"dimension", 2}, {"obstacles", {Square(0, 0, 2, 2)}}});
  const std::string id = Body(r)["id"];
  const Json query = {{"robot", kRobot}};
  auto first = s.Post("/v1/scenes/" + id + "/cspace", query);
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_EQ(Body(first)["stats"]["cache"], "miss");
  EXPECT_DOUBLE_EQ(Body(first)["area"].get<double>(), 9.0);  // [-0.5, 2.5]^2
  auto second = s.Post("/v1/scenes/" + id + "/cspace", query);
  EXPECT_EQ(Body(second)["stats"]["cache"], "hit");
  EXPECT_EQ(Body(second)["obstacles"], Body(first)["obstacles"]);
  // Another robot is another entry.
  EXPECT_EQ(Body(s.Post("/v1/scenes/" + id + "/cspace",
                        {{"robot", Square(0, 0, 1, 1)}}))["stats"]["cache"],
            "miss");
  httplib::Headers none;
  s.Client().Put(
      "/v1/scenes/" + id, none,
      Json{{"name", "bigger"}, {"dimension", 2}, {"obstacles", {Square(0, 0, 4, 4)}}}.dump(),
      "application/json");
  auto third = s.Post("/v1/scenes/" + id + "/cspace", query);
  EXPECT_EQ(Body(third)["stats"]["cache"], "miss");
  EXPECT_DOUBLE_EQ(Body(third)["area"].get<double>(), 25.0);
  EXPECT_EQ(Body(third)["stats"]["scene_version"], 2);
}

TEST_P(ScenesE2e, PlanAndQueryOnAScene) {
  Server s(FreshStore("plan"));
  ASSERT_TRUE(s.ok());
  auto r = s.Post("/v1/scenes",
                  {{"name", "wall"}, {"dimension", 2}, {"obstacles", {Square(-1, -5, 1, 3)}}});
  const std::string id = Body(r)["id"];
  const Json plan = {
      {"robot", kRobot},       {"start", {-4, 0}},
      {"goal", {4, 0}},        {"resolution", 0.05},
      {"search", "any_angle"}, {"bounds", {{"min", {-6.013, -6.013}}, {"max", {6, 6}}}}};
  auto p = s.Post("/v1/scenes/" + id + "/plan", plan);
  ASSERT_EQ(p->status, 200) << p->body;
  EXPECT_EQ(Body(p)["status"], "found");
  // Around the C-obstacle [-1.5, 1.5] x [-5.5, 3.5]: over its top corners.
  const double shortest = 2 * std::hypot(2.5, 3.5) + 3.0;
  EXPECT_GE(Body(p)["length"].get<double>(), shortest - 1e-9);
  EXPECT_LE(Body(p)["length"].get<double>(), shortest * 1.01);
  auto q = s.Post("/v1/scenes/" + id + "/query",
                  {{"robot", kRobot}, {"points", {{0, 0}, {1.5, 0}, {3, 0}, {0, 5}}}});
  ASSERT_EQ(q->status, 200) << q->body;
  EXPECT_EQ(Body(q)["stats"]["cache"], "hit");  // the plan computed this C-space
  EXPECT_EQ(Body(q)["inside"], Json({true, true, false, false}));
  EXPECT_NEAR(Body(q)["distance"][0].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(Body(q)["distance"][1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(Body(q)["distance"][2].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(Body(q)["distance"][3].get<double>(), 1.5, 1e-12);
  EXPECT_EQ(s.Post("/v1/scenes/nope/plan", plan)->status, 404);

  // A 3D scene: plan works, point queries are 2D only.
  const Json box = Box3(-1, -5, -5, 1, 3, 5);
  auto r3 = s.Post("/v1/scenes", {{"name", "3d"}, {"dimension", 3}, {"obstacles", {box}}});
  ASSERT_EQ(r3->status, 201) << r3->body;
  const std::string id3 = Body(r3)["id"];
  const Json cube = Box3(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5);
  auto p3 = s.Post("/v1/scenes/" + id3 + "/plan",
                   {{"robot", cube},
                    {"start", {-4, 0, 0}},
                    {"goal", {4, 0, 0}},
                    {"voxel", 0.25},
                    {"bounds", {{"min", {-6, -6, -2}}, {"max", {6, 6, 2}}}}});
  ASSERT_EQ(p3->status, 200) << p3->body;
  EXPECT_EQ(Body(p3)["status"], "found");
  // Point queries in 3D: the C-obstacle is [-1.5, 1.5] x [-5.5, 3.5] x [-5.5, 5.5].
  auto q3 = s.Post("/v1/scenes/" + id3 + "/query",
                   {{"robot", cube}, {"points", {{0, 0, 0}, {3, 0, 0}, {3, 5.5, 0}, {1.5, 0, 0}}}});
  ASSERT_EQ(q3->status, 200) << q3->body;
  EXPECT_EQ(Body(q3)["inside"], Json({true, false, false, true}));
  EXPECT_NEAR(Body(q3)["distance"][0].get<double>(), 1.5, 1e-12);  // depth below x = +-1.5
  EXPECT_NEAR(Body(q3)["distance"][1].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(Body(q3)["distance"][2].get<double>(), std::hypot(1.5, 2.0), 1e-12);
  EXPECT_NEAR(Body(q3)["distance"][3].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(Body(q3)["stats"]["cache"], "hit");
}

// Raw points (issue 14): an application/octet-stream body of little-endian
// float64, its shape and robot in the query string, answered by the inside
// bits packed and the distances as float64: the same answers, bit for bit,
// as the JSON query on the same points (whose numbers round-trip). Bad
// shapes, lengths, parameters and coordinates are clear errors.
std::string RawQueryPath(const std::string& id, std::size_t n, int d, const Json& robot) {
  return "/v1/scenes/" + id + "/query?shape=" + std::to_string(n) + "," + std::to_string(d) +
         "&robot=" + httplib::detail::encode_query_param(robot.dump());
}

TEST_P(ScenesE2e, RawFloat64PointQueries) {
  Server s(FreshStore("raw"));
  ASSERT_TRUE(s.ok());
  auto r = s.Post("/v1/scenes", {{"name", "two boxes"},
                                 {"dimension", 2},
                                 {"obstacles", {Square(-1, -5, 1, 3), Square(3, 3, 5, 4)}}});
  ASSERT_EQ(r->status, 201) << r->body;
  const std::string id = Body(r)["id"];
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-7, 7);
  const std::size_t n = 1003;  // not a multiple of 8: the bitmask's last byte is partial
  std::vector<double> xy;
  Json points = Json::array();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = i == 0 ? 1.5 : u(rng), y = i == 0 ? 0.0 : u(rng);  // 0: on a boundary
    xy.insert(xy.end(), {x, y});
    points.push_back({x, y});
  }
  const std::string raw(reinterpret_cast<const char*>(xy.data()), xy.size() * sizeof(double));
  auto c = s.Client();
  auto q = c.Post(RawQueryPath(id, n, 2, kRobot), raw, "application/octet-stream");
  ASSERT_EQ(q->status, 200) << q->body;
  EXPECT_EQ(q->get_header_value("Content-Type"), "application/octet-stream");
  EXPECT_EQ(q->get_header_value("Cspace-Points"), std::to_string(n));
  EXPECT_EQ(q->get_header_value("Cspace-Cache"), "miss");
  const std::size_t mask = 128;  // ceil(1003 / 8) = 126, padded to a multiple of 8
  ASSERT_EQ(q->body.size(), mask + n * sizeof(double));
  auto j = s.Post("/v1/scenes/" + id + "/query", {{"robot", kRobot}, {"points", points}});
  ASSERT_EQ(j->status, 200) << j->body;
  EXPECT_EQ(Body(j)["stats"]["cache"], "hit");  // the raw query computed the C-space
  std::size_t inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool bit = (static_cast<unsigned char>(q->body[i / 8]) >> (i % 8)) & 1;
    ASSERT_EQ(bit, Body(j)["inside"][i].get<bool>()) << i;
    inside += bit;
    double d;
    std::memcpy(&d, q->body.data() + mask + i * sizeof(double), sizeof d);
    const double want = Body(j)["distance"][i].get<double>();
    ASSERT_EQ(std::memcmp(&d, &want, sizeof d), 0) << i << ": " << d << " vs " << want;
  }
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, n);
  for (std::size_t i = n; i < mask * 8; ++i) {
    EXPECT_EQ((static_cast<unsigned char>(q->body[i / 8]) >> (i % 8)) & 1, 0) << i;  // padding
  }

  // Errors: each names what is wrong.
  auto problem = [&](const std::string& path, const std::string& body) {
    auto p = c.Post(path, body, "application/octet-stream");
    EXPECT_EQ(p->get_header_value("Content-Type"), "application/problem+json");
    return std::make_pair(p->status, Json::parse(p->body));
  };
  const std::string base = "/v1/scenes/" + id + "/query";
  const std::string robot = "&robot=" + httplib::detail::encode_query_param(kRobot.dump());
  auto [st1, p1] = problem(base + "?shape=1002,2" + robot, raw);  // 16 bytes too many
  EXPECT_EQ(st1, 400);
  EXPECT_EQ(p1["type"].get<std::string>().find("bad-body") != std::string::npos, true) << p1;
  EXPECT_NE(p1["detail"].get<std::string>().find("16032 bytes"), std::string::npos) << p1;
  auto [st2, p2] = problem(base + "?shape=1003,3" + robot, raw);
  EXPECT_EQ(st2, 400);
  EXPECT_NE(p2["detail"].get<std::string>().find("shape must be N,2"), std::string::npos) << p2;
  auto [st3, p3] = problem(base + "?shape=1003,2", raw);  // no robot
  EXPECT_EQ(st3, 422);
  EXPECT_EQ(p3["errors"][0]["pointer"], "/robot") << p3;
  auto [st4, p4] = problem(base + "?shape=1003,2&robto=1" + robot, raw);
  EXPECT_EQ(st4, 400);
  EXPECT_NE(p4["detail"].get<std::string>().find("robto"), std::string::npos) << p4;
  auto [st5, p5] = problem(base + "?shape=1003,2&robot=%7B", raw);
  EXPECT_EQ(st5, 400);
  EXPECT_NE(p5["detail"].get<std::string>().find("robot must be JSON"), std::string::npos) << p5;
  std::string nan = raw;
  const double bad = std::nan("");
  std::memcpy(nan.data() + 5 * 16 + 8, &bad, sizeof bad);
  auto [st6, p6] = problem(base + "?shape=1003,2" + robot, nan);
  EXPECT_EQ(st6, 422);
  EXPECT_EQ(p6["errors"][0]["pointer"], "/points/5/1") << p6;
  auto [st7, p7] = problem(base + "?shape=2000000,2" + robot, std::string(32000000, '\0'));
  EXPECT_EQ(st7, 413) << p7;  // the body limit (16 MiB) before the point limit
  auto [st8, p8] = problem("/v1/minkowski/2d", raw);
  EXPECT_EQ(st8, 415);
  EXPECT_NE(p8["detail"].get<std::string>().find("/v1/minkowski/2d"), std::string::npos) << p8;
  auto empty = c.Post(base + "?shape=0,2" + robot, "", "application/octet-stream");
  EXPECT_EQ(empty->status, 200);  // no points: an empty answer
  EXPECT_EQ(empty->body.size(), 0u);

  // 3D: the same layout with three coordinates a point, against the JSON query.
  const Json box = Box3(-1, -5, -5, 1, 3, 5);
  auto r3 = s.Post("/v1/scenes", {{"name", "3d"}, {"dimension", 3}, {"obstacles", {box}}});
  ASSERT_EQ(r3->status, 201) << r3->body;
  const std::string id3 = Body(r3)["id"];
  const Json cube = Box3(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5);
  const std::vector<double> xyz = {0, 0, 0, 3, 0, 0, 3, 5.5, 0};
  auto q3 = c.Post(RawQueryPath(id3, 3, 3, cube),
                   std::string(reinterpret_cast<const char*>(xyz.data()), 72),
                   "application/octet-stream");
  ASSERT_EQ(q3->status, 200) << q3->body;
  ASSERT_EQ(q3->body.size(), 8u + 24u);
  EXPECT_EQ(static_cast<unsigned char>(q3->body[0]), 0b001);
  double d3[3];
  std::memcpy(d3, q3->body.data() + 8, sizeof d3);
  EXPECT_NEAR(d3[0], 1.5, 1e-12);
  EXPECT_NEAR(d3[1], 1.5, 1e-12);
  EXPECT_NEAR(d3[2], std::hypot(1.5, 2.0), 1e-12);
}

// Every acknowledged write is on disk: SIGKILL right after the last 201, restart, all there.
TEST_P(ScenesE2e, AcknowledgedScenesSurviveSigkill) {
  const std::vector<std::string> store = FreshStore("kill");
  std::vector<std::string> ids;
  {
    Server s(store);
    ASSERT_TRUE(s.ok());
    for (int i = 0; i < 25; ++i) {
      auto r = s.Post("/v1/scenes", {{"name", "scene " + std::to_string(i)},
                                     {"dimension", 2},
                                     {"obstacles", {Square(i, 0, i + 1, 1)}}});
      ASSERT_EQ(r->status, 201);
      ids.push_back(Body(r)["id"]);
    }
    s.process().Stop(SIGKILL);
  }
  Server again(store);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(Body(again.Client().Get("/v1/scenes?limit=100"))["total"], 25);
  for (int i = 0; i < 25; ++i) {
    auto g = again.Client().Get("/v1/scenes/" + ids[i]);
    ASSERT_EQ(g->status, 200);
    EXPECT_EQ(Body(g)["name"], "scene " + std::to_string(i));
  }
}

TEST_P(ScenesE2e, TokenGuardsTheMutatingRoutes) {
  Server s(FreshStore("auth"), {"--token", "s3cret"});
  ASSERT_TRUE(s.ok());
  const Json scene = {{"name", "x"}, {"dimension", 2}, {"obstacles", {Square(0, 0, 1, 1)}}};
  auto none = s.Post("/v1/scenes", scene);
  EXPECT_EQ(none->status, 401);
  EXPECT_EQ(none->get_header_value("WWW-Authenticate"), "Bearer");
  EXPECT_EQ(Body(none)["status"], 401);
  EXPECT_EQ(s.Post("/v1/scenes", scene, "wrong")->status, 401);
  auto ok = s.Post("/v1/scenes", scene, "s3cret");
  ASSERT_EQ(ok->status, 201);
  const std::string id = Body(ok)["id"];
  // Reading and computing need no token; deleting does.
  EXPECT_EQ(s.Client().Get("/v1/scenes/" + id)->status, 200);
  EXPECT_EQ(s.Post("/v1/scenes/" + id + "/cspace", {{"robot", kRobot}})->status, 200);
  EXPECT_EQ(s.Client().Delete("/v1/scenes/" + id)->status, 401);
  httplib::Headers auth = {{"Authorization", "Bearer s3cret"}};
  EXPECT_EQ(s.Client().Delete("/v1/scenes/" + id, auth)->status, 204);
}

TEST_P(ScenesE2e, MetricsCountRequestsAndScenes) {
  Server s(FreshStore("metrics"));
  ASSERT_TRUE(s.ok());
  s.Post("/v1/scenes", {{"name", "m"}, {"dimension", 2}, {"obstacles", {Square(0, 0, 1, 1)}}});
  s.Client().Get("/v1/health");
  s.Client().Get("/v1/nowhere/" + std::string(40, 'x'));
  auto m = s.Client().Get("/metrics");
  ASSERT_EQ(m->status, 200);
  const std::string& t = m->body;
  EXPECT_NE(t.find("cspace_requests_total{route=\"/v1/scenes\",status=\"201\"} 1"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("cspace_requests_total{route=\"/v1/health\",status=\"200\"} 1"),
            std::string::npos);
  EXPECT_NE(t.find("cspace_requests_total{route=\"unmatched\",status=\"404\"} 1"),
            std::string::npos);
  EXPECT_NE(t.find("cspace_request_duration_seconds_bucket{route=\"/v1/health\",le=\"+Inf\"} 1"),
            std::string::npos);
  EXPECT_NE(t.find("cspace_scenes_stored 1"), std::string::npos);
  EXPECT_NE(t.find("cspace_cache_hits_total 0"), std::string::npos);
}

TEST_P(ScenesE2e, DemoSceneOnAFreshStore) {
  std::vector<std::string> args = FreshStore("demo");
  args.push_back("--no-access-log");
  ServerProcess p(CSPACE_SERVER_BIN, args);
  ASSERT_TRUE(p.ok());
  httplib::Client c("127.0.0.1", p.port());
  auto list = c.Get("/v1/scenes");
  ASSERT_EQ(Json::parse(list->body)["total"], 1);
  const std::string id = Json::parse(list->body)["scenes"][0]["id"];
  auto cs =
      c.Post("/v1/scenes/" + id + "/cspace", Json{{"robot", kRobot}}.dump(), "application/json");
  EXPECT_EQ(cs->status, 200) << cs->body;
}

INSTANTIATE_TEST_SUITE_P(Stores, ScenesE2e, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace cspace::testing
