// A battery of bad requests against the real server: each is answered by a
// 4xx application/problem+json document and the server stays up.
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;

struct Bad {
  const char* what;
  const char* method;
  std::string path;
  std::string body;
};

std::string Nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::vector<Bad> Battery(const std::string& scene) {
  const std::string sq = R"({"outer": [[0,0],[1,0],[1,1],[0,1]]})";
  const std::string cube =
      R"({"vertices": [[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,0,1],[1,0,1],[0,1,1],[1,1,1]]})";
  const std::string m2 = "/v1/minkowski/2d", m3 = "/v1/minkowski/3d", c2 = "/v1/cspace/2d",
                    c3 = "/v1/cspace/3d", p2 = "/v1/plan/2d", p3 = "/v1/plan/3d";
  const std::string plan2_tail =
      R"("start": [-3,0], "goal": [3,0], "resolution": 0.25, "bounds": {"min": [-5,-5], "max": [5,5]})";
  std::string huge = "{\"a\": {\"outer\": [";
  for (int i = 0; i < 90000; ++i) huge += (i ? ",[" : "[") + std::to_string(i) + ",0]";
  huge += "]}, \"b\": " + sq + "}";
  return {
      {"empty body", "POST", m2, ""},
      {"not json", "POST", m2, "hello"},
      {"truncated", "POST", m2, "{\"a\": {\"outer\": [[0,0],"},
      {"trailing garbage", "POST", m2, "{} x"},
      {"NaN literal", "POST", m2, R"({"a": {"outer": [[NaN,0],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"Infinity literal", "POST", m2,
       R"({"a": {"outer": [[Infinity,0],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"1e400", "POST", m2, R"({"a": {"outer": [[1e400,0],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"-1e400", "POST", m3,
       R"({"a": {"vertices": [[-1e400,0,0],[1,0,0],[0,1,0],[0,0,1]]}, "b": )" + cube + "}"},
      {"deep nesting", "POST", m2, Nested(100000)},
      {"deep object nesting", "POST", c2, std::string(5000, '{') + std::string(5000, '}')},
      {"array body", "POST", m2, "[]"},
      {"string body", "POST", m2, "\"a\""},
      {"null body", "POST", p2, "null"},
      {"missing b", "POST", m2, "{\"a\": " + sq + "}"},
      {"a is a number", "POST", m2, "{\"a\": 1, \"b\": " + sq + "}"},
      {"outer is an object", "POST", m2, R"({"a": {"outer": {}}, "b": )" + sq + "}"},
      {"point with 3 numbers", "POST", m2,
       R"({"a": {"outer": [[0,0,0],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"point of strings", "POST", m2,
       R"({"a": {"outer": [["0","0"],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"empty ring", "POST", m2, R"({"a": {"outer": []}, "b": )" + sq + "}"},
      {"two vertices", "POST", m2, R"({"a": {"outer": [[0,0],[1,0]]}, "b": )" + sq + "}"},
      {"repeated vertices only", "POST", m2,
       R"({"a": {"outer": [[0,0],[0,0],[0,0]]}, "b": )" + sq + "}"},
      {"collinear ring", "POST", m2, R"({"a": {"outer": [[0,0],[1,0],[2,0]]}, "b": )" + sq + "}"},
      {"self-intersecting ring", "POST", m2,
       R"({"a": {"outer": [[0,0],[1,1],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"hole outside", "POST", m2,
       R"({"a": {"outer": [[0,0],[1,0],[1,1],[0,1]], "holes": [[[5,5],[6,5],[6,6]]]}, "b": )" + sq +
           "}"},
      {"holes crossing", "POST", m2,
       R"({"a": {"outer": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[1,1],[5,1],[5,5],[1,5]],[[3,3],[7,3],[7,7],[3,7]]]}, "b": )" +
           sq + "}"},
      {"coordinate above 1e100", "POST", m2,
       R"({"a": {"outer": [[1e101,0],[1,0],[0,1]]}, "b": )" + sq + "}"},
      {"unknown top-level field", "POST", m2, "{\"a\": " + sq + ", \"b\": " + sq + ", \"c\": 1}"},
      {"unknown polygon field", "POST", m2,
       R"({"a": {"outer": [[0,0],[1,0],[0,1]], "inner": []}, "b": )" + sq + "}"},
      {"reflect_b not a bool", "POST", m2,
       "{\"a\": " + sq + ", \"b\": " + sq + ", \"reflect_b\": 1}"},
      {"negative timeout", "POST", m2,
       "{\"a\": " + sq + ", \"b\": " + sq + ", \"timeout_ms\": -5}"},
      {"timeout above the ceiling", "POST", m2,
       "{\"a\": " + sq + ", \"b\": " + sq + ", \"timeout_ms\": 1e9}"},
      {"huge ring over the body limit", "POST", m2, huge},
      {"obstacles not an array", "POST", c2, "{\"obstacles\": 1, \"robot\": " + sq + "}"},
      {"cspace without robot", "POST", c2, "{\"obstacles\": []}"},
      {"plan2d without bounds", "POST", p2,
       "{\"obstacles\": [], \"robot\": " + sq +
           R"(, "start": [0,0], "goal": [1,1], "resolution": 1})"},
      {"plan2d zero resolution", "POST", p2,
       "{\"obstacles\": [], \"robot\": " + sq +
           R"(, "start": [-3,0], "goal": [3,0], "resolution": 0, "bounds": {"min": [-5,-5], "max": [5,5]}})"},
      {"plan2d too many cells", "POST", p2,
       "{\"obstacles\": [], \"robot\": " + sq +
           R"(, "start": [-3,0], "goal": [3,0], "resolution": 1e-6, "bounds": {"min": [-5,-5], "max": [5,5]}})"},
      {"plan2d inverted bounds", "POST", p2,
       "{\"obstacles\": [], \"robot\": " + sq +
           R"(, "start": [-3,0], "goal": [3,0], "resolution": 1, "bounds": {"min": [5,5], "max": [-5,-5]}})"},
      {"plan2d bad search", "POST", p2,
       "{\"obstacles\": [], \"robot\": " + sq + ", \"search\": \"bfs\", " + plan2_tail + "}"},
      {"grid rows of wrong width", "POST", p2,
       R"({"grid": {"width": 3, "height": 2, "rows": ["...", ".."]}, "start": [0,0], "goal": [2,0]})"},
      {"grid with a bad character", "POST", p2,
       R"({"grid": {"width": 3, "height": 1, "rows": [".x."]}, "start": [0,0], "goal": [2,0]})"},
      {"grid negative radius", "POST", p2,
       R"({"grid": {"width": 3, "height": 1, "rows": ["..."]}, "robot": {"radius": -1}, "start": [0,0], "goal": [2,0]})"},
      {"grid too large", "POST", p2,
       R"({"grid": {"width": 100000, "height": 100000, "rows": []}, "start": [0,0], "goal": [2,0]})"},
      {"3d too few vertices", "POST", m3,
       R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0]]}, "b": )" + cube + "}"},
      {"3d flat body", "POST", m3,
       R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}, "b": )" + cube + "}"},
      {"3d open surface", "POST", m3,
       R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,2,1],[0,1,3],[0,3,2]]}, "b": )" +
           cube + "}"},
      {"3d face index out of range", "POST", m3,
       R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,2,9],[0,1,3],[0,3,2],[1,2,3]]}, "b": )" +
           cube + "}"},
      {"3d fractional face index", "POST", m3,
       R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,2,1.5],[0,1,3],[0,3,2],[1,2,3]]}, "b": )" +
           cube + "}"},
      {"3d inside-out tetrahedron", "POST", m3,
       R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]}, "b": )" +
           cube + "}"},
      {"3d empty parts", "POST", m3, R"({"a": {"parts": []}, "b": )" + cube + "}"},
      {"3d bad format", "POST", m3,
       "{\"a\": " + cube + ", \"b\": " + cube + ", \"format\": \"stl\"}"},
      {"3d point of 2", "POST", c3,
       R"({"obstacles": [{"vertices": [[0,0],[1,0,0],[0,1,0],[0,0,1]]}], "robot": )" + cube + "}"},
      {"plan3d zero voxel", "POST", p3,
       "{\"obstacles\": [], \"robot\": " + cube +
           R"(, "start": [0,0,0], "goal": [1,1,1], "voxel": 0, "bounds": {"min": [-5,-5,-5], "max": [5,5,5]}})"},
      {"plan3d too many voxels", "POST", p3,
       "{\"obstacles\": [], \"robot\": " + cube +
           R"(, "start": [0,0,0], "goal": [1,1,1], "voxel": 1e-3, "bounds": {"min": [-5,-5,-5], "max": [5,5,5]}})"},
      {"scene without name", "POST", "/v1/scenes", R"({"dimension": 2, "obstacles": []})"},
      {"scene with empty name", "POST", "/v1/scenes",
       R"({"name": "", "dimension": 2, "obstacles": []})"},
      {"scene dimension 4", "POST", "/v1/scenes",
       R"({"name": "x", "dimension": 4, "obstacles": []})"},
      {"scene with a bad polygon", "POST", "/v1/scenes",
       R"({"name": "x", "dimension": 2, "obstacles": [{"outer": [[0,0],[1,1],[1,0],[0,1]]}]})"},
      {"scene 3d with a 2d obstacle", "POST", "/v1/scenes",
       "{\"name\": \"x\", \"dimension\": 3, \"obstacles\": [" + sq + "]}"},
      {"replace a missing scene", "PUT", "/v1/scenes/0000000000000000",
       R"({"name": "x", "dimension": 2, "obstacles": []})"},
      {"get a missing scene", "GET", "/v1/scenes/ffffffffffffffff", ""},
      {"negative offset", "GET", "/v1/scenes?offset=-1", ""},
      {"limit not a number", "GET", "/v1/scenes?limit=abc", ""},
      {"query points not an array", "POST", "/v1/scenes/" + scene + "/query",
       "{\"robot\": " + sq + ", \"points\": 3}"},
      {"query point of strings", "POST", "/v1/scenes/" + scene + "/query",
       "{\"robot\": " + sq + ", \"points\": [[\"a\", 0]]}"},
      {"scene cspace without robot", "POST", "/v1/scenes/" + scene + "/cspace", "{}"},
      {"unknown scene action", "POST", "/v1/scenes/" + scene + "/explode", "{}"},
      {"wrong method on a route", "DELETE", m2, ""},
      {"unknown route", "GET", "/v1/nothing", ""},
      {"format on a json-only route", "POST", m2 + "?format=obj",
       "{\"a\": " + sq + ", \"b\": " + sq + "}"},
  };
}

TEST(BadInputE2e, EveryBadRequestGetsAProblemAndTheServerStaysUp) {
  const std::string dir = ::testing::TempDir() + "/cspace-bad-input";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", dir, "--max-body-mb", "1",
                                           "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(30, 0);
  auto created = c.Post(
      "/v1/scenes",
      R"({"name": "s", "dimension": 2, "obstacles": [{"outer": [[0,0],[1,0],[1,1],[0,1]]}]})",
      "application/json");
  ASSERT_EQ(created->status, 201);
  const std::string scene = Json::parse(created->body)["id"];
  const std::vector<Bad> battery = Battery(scene);
  ASSERT_GE(battery.size(), 50u);
  for (const Bad& b : battery) {
    SCOPED_TRACE(b.what);
    httplib::Result r = std::string(b.method) == "GET"      ? c.Get(b.path)
                        : std::string(b.method) == "DELETE" ? c.Delete(b.path)
                        : std::string(b.method) == "PUT"
                            ? c.Put(b.path, b.body, "application/json")
                            : c.Post(b.path, b.body, "application/json");
    ASSERT_TRUE(r) << "no response";
    EXPECT_GE(r->status, 400);
    EXPECT_LT(r->status, 500) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const Json p = Json::parse(r->body, nullptr, false);
    ASSERT_FALSE(p.is_discarded()) << r->body;
    EXPECT_EQ(p.value("status", 0), r->status);
    EXPECT_TRUE(p.contains("title") && p.contains("detail")) << r->body;
    ASSERT_TRUE(server.Alive());
    // The next request on a fresh connection works.
    auto h = httplib::Client("127.0.0.1", server.port()).Get("/v1/health");
    ASSERT_TRUE(h);
    ASSERT_EQ(h->status, 200);
  }
  // No bad request stored anything.
  EXPECT_EQ(Json::parse(c.Get("/v1/scenes")->body)["total"], 1);
}

// Every limit flag, each refused with its problem while smaller requests pass.
TEST(BadInputE2e, LimitFlags) {
  const std::string dir = ::testing::TempDir() + "/cspace-limits";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log", "--no-demo-scene",
                                           "--max-body-mb", "1", "--max-vertices", "100",
                                           "--max-cells", "10000", "--max-timeout-ms", "5000"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  auto ngon = [](int n) {
    Json ring = Json::array();
    for (int k = 0; k < n; ++k)
      ring.push_back({std::cos(6.283185307179586 * k / n), std::sin(6.283185307179586 * k / n)});
    return Json{{"outer", ring}};
  };
  auto post = [&](const std::string& path, const Json& body) {
    return c.Post(path, body.dump(), "application/json");
  };
  auto code = [](const httplib::Result& r) { return Json::parse(r->body).value("code", ""); };
  EXPECT_EQ(post("/v1/minkowski/2d", {{"a", ngon(40)}, {"b", ngon(40)}})->status, 200);
  auto many = post("/v1/minkowski/2d", {{"a", ngon(60)}, {"b", ngon(60)}});
  EXPECT_EQ(many->status, 422);
  EXPECT_EQ(code(many), "too_many_vertices");
  const Json plan = {{"obstacles", Json::array()},
                     {"robot", ngon(8)},
                     {"start", {-3, 0}},
                     {"goal", {3, 0}},
                     {"bounds", {{"min", {-5, -5}}, {"max", {5, 5}}}}};
  Json fine = plan, coarse = plan;
  fine["resolution"] = 0.05;  // 40 000 cells
  coarse["resolution"] = 0.25;
  EXPECT_EQ(code(post("/v1/plan/2d", fine)), "too_many_cells");
  EXPECT_EQ(post("/v1/plan/2d", coarse)->status, 200);
  Json slow = {{"a", ngon(8)}, {"b", ngon(8)}, {"timeout_ms", 6000}};
  auto t = post("/v1/minkowski/2d", slow);
  EXPECT_EQ(t->status, 422);
  EXPECT_EQ(Json::parse(t->body)["errors"][0]["pointer"], "/timeout_ms");
  slow["timeout_ms"] = 4000;
  EXPECT_EQ(post("/v1/minkowski/2d", slow)->status, 200);
  const std::string big(1100000, ' ');
  EXPECT_EQ(c.Post("/v1/minkowski/2d", "{\"a\": 1}" + big, "application/json")->status, 413);
  EXPECT_TRUE(server.Alive());
}

}  // namespace
}  // namespace cspace::testing
