// The responses of every route hold to the JSON Schemas in proto/.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.h"
#include "cspace/server/api.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/metrics.h"
#include "cspace/server/route_table.h"
#include "cspace/server/scene_store.h"
#include "json_schema_check.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;

// An answer's body, parsed: the failure shows the body as well.
void ExpectConforms(const std::string& schema, const std::string& body) {
  const auto errors = Schemas().Check(schema, Json::parse(body));
  EXPECT_TRUE(errors.empty()) << schema << ": " << (errors.empty() ? "" : errors[0]) << "\n"
                              << body;
}

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return Json::parse(in);
}

// "METHOD path" of every operation in proto/openapi.yaml: a path is a line
// "  /...:" under "paths:", an operation a line "    get:" (or post, ...) under it.
std::set<std::string> OpenApiOperations() {
  std::ifstream in(std::string(CSPACE_PROTO_DIR) + "/openapi.yaml");
  std::set<std::string> out;
  std::string line, path;
  bool in_paths = false;
  while (std::getline(in, line)) {
    if (line == "paths:") {
      in_paths = true;
      continue;
    }
    if (!in_paths) continue;
    if (!line.empty() && line[0] != ' ') break;  // the next top-level key
    if (line.size() > 3 && line.compare(0, 3, "  /") == 0 && line.back() == ':') {
      path = line.substr(2, line.size() - 3);
      continue;
    }
    for (const char* m : {"get", "post", "put", "delete", "patch"}) {
      if (line == std::string("    ") + m + ":") {
        std::string method = m;
        for (char& c : method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        out.insert(method + " " + path);
      }
    }
  }
  return out;
}

TEST(Contract, OpenApiListsExactlyTheRouteTable) {
  std::set<std::string> table;
  for (const RouteInfo& r : Routes()) {
    EXPECT_TRUE(table.insert(std::string(r.method) + " " + std::string(r.path)).second)
        << "twice in the table: " << r.method << " " << r.path;
  }
  const std::set<std::string> documented = OpenApiOperations();
  ASSERT_FALSE(documented.empty());
  for (const std::string& op : table) EXPECT_TRUE(documented.count(op)) << "not in openapi: " << op;
  for (const std::string& op : documented) EXPECT_TRUE(table.count(op)) << "no route: " << op;
}

TEST(Contract, MetricsLabelsAreTheTableTemplates) {
  EXPECT_EQ(RouteLabel("/v1/health"), "/v1/health");
  EXPECT_EQ(RouteLabel("/index.html"), "/");
  EXPECT_EQ(RouteLabel("/v1/scenes"), "/v1/scenes");
  EXPECT_EQ(RouteLabel("/v1/scenes/ab12"), "/v1/scenes/{id}");
  EXPECT_EQ(RouteLabel("/v1/scenes/ab12/render.svg"), "/v1/scenes/{id}/render.svg");
  EXPECT_EQ(RouteLabel("/v1/scenes/ab12/plan"), "/v1/scenes/{id}/plan");
  EXPECT_EQ(RouteLabel("/v1/scenes/ab12/frobnicate"), "");
  EXPECT_EQ(RouteLabel("/v1/scenes/ab12/plan/x"), "");
  EXPECT_EQ(RouteLabel("/v1/health/"), "");
  EXPECT_EQ(RouteLabel("v1/health"), "");
}

// The offline CLI answers the stateless routes; its subcommands are theirs.
TEST(Contract, CliCommandsAreTheStatelessRoutes) {
  std::set<std::string> commands;
  for (const RouteInfo& r : Routes()) {
    if (r.command.empty()) continue;
    EXPECT_TRUE(commands.insert(std::string(r.command)).second) << r.command;
    EXPECT_EQ(r.path.find('{'), std::string_view::npos) << r.path;
  }
  EXPECT_EQ(commands, (std::set<std::string>{"minkowski2d", "cspace2d", "plan2d", "cspacese2",
                                             "planse2", "minkowski3d", "cspace3d", "plan3d",
                                             "cspacegrid", "minkowskiimplicit"}));
}

TEST(Contract, CheckerRejectsWhatTheSchemaForbids) {
  const Json square = {{"outer", {{0, 0}, {1, 0}, {1, 1}}}};
  EXPECT_TRUE(
      Schemas().Check("minkowski2d.request.schema.json", {{"a", square}, {"b", square}}).empty());
  EXPECT_FALSE(Schemas().Check("minkowski2d.request.schema.json", {{"a", square}}).empty());
  EXPECT_FALSE(Schemas()
                   .Check("minkowski2d.request.schema.json",
                          {{"a", square}, {"b", {{"outer", {{0, 0}, {1, 0}}}}}})
                   .empty());
  EXPECT_FALSE(
      Schemas()
          .Check("minkowski2d.request.schema.json", {{"a", square}, {"b", square}, {"x", 1}})
          .empty());
}

TEST(Contract, ExampleRequestsMatchTheRequestSchema) {
  const Json body =
      ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/minkowski2d_hexagon_square.json");
  EXPECT_TRUE(Schemas().Check("minkowski2d.request.schema.json", body).empty());
}

TEST(Contract, ResponsesMatchTheResponseSchemas) {
  const Api api;
  ExpectConforms("health.response.schema.json", api.Handle({"GET", "/v1/health", ""}).body);
  const std::string version = api.Handle({"GET", "/v1/version", ""}).body;
  ExpectConforms("version.response.schema.json", version);
  EXPECT_EQ(Json::parse(version)["routes"].size(), Routes().size());
  const Json body =
      ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/minkowski2d_hexagon_square.json");
  const ApiResponse r = api.Handle({"POST", "/v1/minkowski/2d", body.dump()});
  ASSERT_EQ(r.status, 200);
  ExpectConforms("minkowski2d.response.schema.json", r.body);
}

TEST(Contract, CspaceRequestAndResponseMatchTheirSchemas) {
  const Json body = ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/cspace2d_l_and_box.json");
  EXPECT_TRUE(Schemas().Check("cspace2d.request.schema.json", body).empty());
  const ApiResponse r = Api().Handle({"POST", "/v1/cspace/2d", body.dump()});
  ASSERT_EQ(r.status, 200) << r.body;
  ExpectConforms("cspace2d.response.schema.json", r.body);
  // The non-convex path's stats are in the schema too.
  const Json l_shape = {{"outer", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}};
  const ApiResponse m =
      Api().Handle({"POST", "/v1/minkowski/2d", Json{{"a", l_shape}, {"b", l_shape}}.dump()});
  ExpectConforms("minkowski2d.response.schema.json", m.body);
}

TEST(Contract, PlanRequestsAndResponsesMatchTheirSchemas) {
  const Json grid_body = {{"grid", {{"width", 3}, {"height", 1}, {"rows", {"..."}}}},
                          {"robot", {{"radius", 0.5}}},
                          {"start", {0, 0}},
                          {"goal", {2, 0}}};
  const Json box = {{"outer", {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}};
  const Json poly_body = {{"obstacles", {box}}, {"robot", box},
                          {"start", {-3, 0}},   {"goal", {3, 0}},
                          {"resolution", 0.25}, {"bounds", {{"min", {-5, -5}}, {"max", {5, 5}}}}};
  Json exact_body = poly_body;  // no resolution: the exact search needs none
  exact_body.erase("resolution");
  exact_body["search"] = "exact";
  Json walled = poly_body;  // no path: the answer states complete_to
  walled["obstacles"] = {{{"outer", {{-1, -9}, {1, -9}, {1, 9}, {-1, 9}}}}};
  walled["refine"] = false;
  Json enclosed = poly_body;  // the goal in a courtyard: no_path with a proof
  enclosed["obstacles"] = {{{"outer", {{0, -4.5}, {8, -4.5}, {8, 4.5}, {0, 4.5}}},
                            {"holes", {{{1, -3.5}, {1, 3.5}, {7, 3.5}, {7, -3.5}}}}}};
  enclosed["goal"] = {4, 0};
  Json across = walled;  // the wall reaches past the bounds: proven by them
  across.erase("refine");
  Json coarse_enough = across;  // the grid's no_path is as complete as asked
  coarse_enough["complete_to"] = 1.0;
  Json grid_exact = grid_body;  // points in map units
  grid_exact["search"] = "exact";
  grid_exact.erase("robot");
  Json grid_sealed = {
      {"grid",
       {{"width", 5}, {"height", 5}, {"rows", {".....", "..@..", ".@.@.", "..@..", "....."}}}},
      {"start", {2, 2}},
      {"goal", {0, 0}},
      {"refine", true}};  // the centre cell sealed at four corners
  for (const Json& body : {grid_body, poly_body, exact_body, walled, enclosed, across,
                           coarse_enough, grid_exact, grid_sealed}) {
    const auto errors = Schemas().Check("plan2d.request.schema.json", body);
    EXPECT_TRUE(errors.empty()) << errors[0];
    const ApiResponse r = Api().Handle({"POST", "/v1/plan/2d", body.dump()});
    ASSERT_EQ(r.status, 200) << r.body;
    ExpectConforms("plan2d.response.schema.json", r.body);
  }
  EXPECT_TRUE(
      Json::parse(Api().Handle({"POST", "/v1/plan/2d", enclosed.dump()}).body).contains("proof"));
  const Json by_bounds = Json::parse(Api().Handle({"POST", "/v1/plan/2d", across.dump()}).body);
  EXPECT_EQ(by_bounds["status"], "no_path");
  EXPECT_EQ(by_bounds["complete_to"], 0.0);
  // The start's region: x in [-5, -2] (the wall grown by the robot), y in [-5, 5].
  ASSERT_TRUE(by_bounds.contains("proof")) << by_bounds;
  EXPECT_EQ(by_bounds["proof"]["enclosed"], "start");
  EXPECT_EQ(by_bounds["proof"]["region"].size(), 4u) << by_bounds["proof"];
  for (const Json& p : by_bounds["proof"]["region"]) {
    EXPECT_TRUE(p[0] == -5.0 || p[0] == -2.0) << p;
    EXPECT_EQ(std::abs(p[1].get<double>()), 5.0) << p;
  }
  const Json sealed = Json::parse(Api().Handle({"POST", "/v1/plan/2d", grid_sealed.dump()}).body);
  EXPECT_EQ(sealed["proof"], Json({{"region", {{2.0, 2.0}, {2.0, 3.0}, {3.0, 3.0}, {3.0, 2.0}}},
                                   {"enclosed", "start"}}));
  const Json grid_only =
      Json::parse(Api().Handle({"POST", "/v1/plan/2d", coarse_enough.dump()}).body);
  EXPECT_EQ(grid_only["answered_by"], "astar");
  EXPECT_NEAR(grid_only["complete_to"].get<double>(), 2 * std::sqrt(2.0) * 0.25, 1e-6);
  EXPECT_FALSE(grid_only.contains("proof"));
  coarse_enough["complete_to"] = -1;
  EXPECT_FALSE(Schemas().Check("plan2d.request.schema.json", coarse_enough).empty());
  EXPECT_EQ(Api().Handle({"POST", "/v1/plan/2d", coarse_enough.dump()}).status, 422);
  Json both = poly_body;
  both["grid"] = grid_body["grid"];
  EXPECT_FALSE(Schemas().Check("plan2d.request.schema.json", both).empty());
  // Without a resolution only the exact search is a valid request.
  Json grid_search = exact_body;
  grid_search["search"] = "any_angle";
  EXPECT_FALSE(Schemas().Check("plan2d.request.schema.json", grid_search).empty());
  EXPECT_EQ(Api().Handle({"POST", "/v1/plan/2d", grid_search.dump()}).status, 422);
}

TEST(Contract, ThreeDRequestsAndResponsesMatchTheirSchemas) {
  const Json m = ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/minkowski3d_cube_octahedron.json");
  EXPECT_TRUE(Schemas().Check("minkowski3d.request.schema.json", m).empty());
  const ApiResponse r = Api().Handle({"POST", "/v1/minkowski/3d", m.dump()});
  ASSERT_EQ(r.status, 200) << r.body;
  ExpectConforms("minkowski3d.response.schema.json", r.body);
  Json parts = m;
  parts["b"] = {{"parts", {m["b"], m["b"]}}};
  EXPECT_TRUE(Schemas().Check("minkowski3d.request.schema.json", parts).empty());
  const ApiResponse rp = Api().Handle({"POST", "/v1/minkowski/3d", parts.dump()});
  ASSERT_EQ(rp.status, 200) << rp.body;
  ExpectConforms("minkowski3d.response.schema.json", rp.body);
  EXPECT_EQ(Json::parse(rp.body)["parts"].size(), 2u);

  const Json c = ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/cspace3d_boxes.json");
  EXPECT_TRUE(Schemas().Check("cspace3d.request.schema.json", c).empty());
  const ApiResponse rc = Api().Handle({"POST", "/v1/cspace/3d", c.dump()});
  ASSERT_EQ(rc.status, 200) << rc.body;
  ExpectConforms("cspace3d.response.schema.json", rc.body);
  const Json plan = ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/plan3d_wall.json");
  EXPECT_TRUE(Schemas().Check("plan3d.request.schema.json", plan).empty());
  const ApiResponse rplan = Api().Handle({"POST", "/v1/plan/3d", plan.dump()});
  ASSERT_EQ(rplan.status, 200) << rplan.body;
  ExpectConforms("plan3d.response.schema.json", rplan.body);
  Json bad = m;
  bad["a"]["extra"] = 1;
  EXPECT_FALSE(Schemas().Check("minkowski3d.request.schema.json", bad).empty());
}

// The grid routes' example files (README, CLI) and their answers.
TEST(Contract, GridRequestsAndResponsesMatchTheirSchemas) {
  for (const auto& [file, route, schema] :
       {std::tuple{"cspacegrid_room.json", "/v1/cspace/grid", "cspacegrid"},
        std::tuple{"minkowskiimplicit_fig8c.json", "/v1/minkowski/implicit",
                   "minkowskiimplicit"}}) {
    const Json body = ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/" + file);
    const auto errors = Schemas().Check(std::string(schema) + ".request.schema.json", body);
    EXPECT_TRUE(errors.empty()) << file << ": " << (errors.empty() ? "" : errors[0]);
    const ApiResponse r = Api().Handle({"POST", route, body.dump()});
    ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
    ExpectConforms(std::string(schema) + ".response.schema.json", r.body);
  }
  Json bad = ReadJson(std::string(CSPACE_TEST_DATA_DIR) + "/minkowskiimplicit_fig8c.json");
  bad["a"]["periodic"]["family"] = "Q";
  EXPECT_FALSE(Schemas().Check("minkowskiimplicit.request.schema.json", bad).empty());
  bad["a"] = {{"periodic", {{"family", "G"}}}, {"sphere", {{"center", {0, 0}}, {"radius", 1}}}};
  EXPECT_FALSE(Schemas().Check("minkowskiimplicit.request.schema.json", bad).empty());
}

TEST(Contract, SceneRoutesMatchTheirSchemas) {
  const SceneApi scenes("cspace-contract-scenes", 1 << 20);
  ASSERT_TRUE(scenes.store);
  const Api& api = *scenes.api;
  const Json box = {{"outer", {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}};
  const Json scene = {{"name", "box"}, {"dimension", 2}, {"obstacles", {box}}};
  EXPECT_TRUE(Schemas().Check("scene.request.schema.json", scene).empty());
  const ApiResponse created = api.Handle({"POST", "/v1/scenes", scene.dump()});
  ASSERT_EQ(created.status, 201) << created.body;
  ExpectConforms("scene.response.schema.json", created.body);
  const std::string id = Json::parse(created.body)["id"];
  ExpectConforms("scene.response.schema.json", api.Handle({"GET", "/v1/scenes/" + id, ""}).body);
  ExpectConforms("scenes.response.schema.json", api.Handle({"GET", "/v1/scenes", ""}).body);
  const Json cs = {{"robot", box}};
  EXPECT_TRUE(Schemas().Check("scene_cspace.request.schema.json", cs).empty());
  ExpectConforms("scene_cspace.response.schema.json",
                 api.Handle({"POST", "/v1/scenes/" + id + "/cspace", cs.dump()}).body);
  const Json q = {{"robot", box}, {"points", {{0, 0}, {5, 5}}}};
  EXPECT_TRUE(Schemas().Check("scene_query.request.schema.json", q).empty());
  ExpectConforms("scene_query.response.schema.json",
                 api.Handle({"POST", "/v1/scenes/" + id + "/query", q.dump()}).body);
  const Json plan = {{"robot", box},
                     {"start", {-3, 0}},
                     {"goal", {3, 0}},
                     {"resolution", 0.25},
                     {"bounds", {{"min", {-5, -5}}, {"max", {5, 5}}}}};
  ExpectConforms("plan2d.response.schema.json",
                 api.Handle({"POST", "/v1/scenes/" + id + "/plan", plan.dump()}).body);
  const ApiResponse m = api.Handle({"GET", "/metrics", ""});
  EXPECT_EQ(m.status, 200);
  EXPECT_NE(m.body.find("cspace_scenes_stored 1"), std::string::npos);
  ExpectConforms("health.response.schema.json", api.Handle({"GET", "/v1/health", ""}).body);
  ExpectConforms("health.response.schema.json", api.Handle({"GET", "/v1/health/live", ""}).body);
  // An answer without a body claims no media type (found by fuzz_api: a 304
  // said application/json with an empty body).
  ApiRequest unchanged{"GET", "/v1/scenes/" + id, ""};
  unchanged.if_none_match = "W/\"1\", \"2\", *";
  const ApiResponse r304 = api.Handle(unchanged);
  EXPECT_EQ(r304.status, 304);
  EXPECT_TRUE(r304.body.empty());
  EXPECT_EQ(r304.content_type, "");
  const ApiResponse r204 = api.Handle({"DELETE", "/v1/scenes/" + id, ""});
  EXPECT_EQ(r204.status, 204);
  EXPECT_EQ(r204.content_type, "");
}

// openapi.yaml names only schema files that exist, and every route.
TEST(Contract, OpenApiReferencesExistingSchemasAndEveryRoute) {
  std::ifstream in(std::string(CSPACE_PROTO_DIR) + "/openapi.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(yaml.find("openapi: 3.1.0"), std::string::npos);
  std::size_t refs = 0;
  for (std::size_t at = yaml.find("$ref: '"); at != std::string::npos;
       at = yaml.find("$ref: '", at + 1)) {
    const std::size_t begin = at + 7, end = yaml.find('\'', begin);
    const std::string target = yaml.substr(begin, end - begin);
    if (target[0] == '#') continue;
    ++refs;
    EXPECT_TRUE(std::filesystem::exists(std::string(CSPACE_PROTO_DIR) + "/" + target)) << target;
  }
  EXPECT_GT(refs, 20u);
  for (const char* route :
       {"/v1/health:", "/metrics:", "/v1/minkowski/2d:", "/v1/cspace/2d:", "/v1/plan/2d:",
        "/v1/minkowski/3d:", "/v1/cspace/3d:", "/v1/plan/3d:", "/v1/scenes:", "/v1/scenes/{id}:",
        "/v1/scenes/{id}/cspace:", "/v1/scenes/{id}/plan:", "/v1/scenes/{id}/query:"}) {
    EXPECT_NE(yaml.find(std::string("  ") + route), std::string::npos) << route;
  }
}

TEST(Contract, EveryErrorIsAProblemDocument) {
  const Api api;
  for (const ApiRequest& req : std::vector<ApiRequest>{
           {"POST", "/v1/minkowski/2d", "{"},
           {"POST", "/v1/minkowski/2d", "{\"a\": 1}"},
           {"POST", "/v1/minkowski/2d",
            R"({"a": {"outer": [[0,0],[1,1],[1,0],[0,1]]}, "b": {"outer": [[0,0],[1,0],[0,1]]}})"},
           {"POST", "/v1/minkowski/3d",
            R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}, "b": 1})"},
           {"POST", "/v1/cspace/3d", R"({"obstacles": [], "robot": {"parts": []}})"},
           {"GET", "/missing", ""},
           {"PUT", "/v1/health", ""}}) {
    const ApiResponse r = api.Handle(req);
    EXPECT_GE(r.status, 400);
    ExpectConforms("problem.schema.json", r.body);
  }
}

}  // namespace
}  // namespace cspace::server
