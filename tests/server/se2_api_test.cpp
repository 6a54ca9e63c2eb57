// The SE(2) routes through the request core: a rod that turns a corridor
// corner, one too long to, the layers' statement, and errors naming fields.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "api_test_support.h"
#include "cspace/server/api.h"
#include "cspace/server/base64.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/metrics.h"
#include "cspace/server/scene_store.h"
#include "test_files.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;
constexpr double kPi = std::numbers::pi;

// An L corridor one unit wide (y in [0, 1] for x in [0, 10], then x in
// [9, 10] up to y = 10) and a rod 0.1 wide about its centre.
Json CorridorPlan(double rod, double start_x = 1.5) {
  return {{"obstacles",
           {Box(-1, -1, 11, 0), Box(-1, 1, 9, 11), Box(10, 0, 11, 11), Box(-1, 0, 0, 1),
            Box(9, 10, 10, 11)}},
          {"robot", Box(-rod / 2, -0.05, rod / 2, 0.05)},
          {"start", {start_x, 0.5, 0.0}},
          {"goal", {9.5, 8.0, kPi / 2}},
          {"bounds", {{"min", {-1, -1}}, {"max", {11, 11}}}},
          {"resolution", 0.1},
          {"headings", 36}};
}

ApiResponse Post(const std::string& path, const Json& body) {
  return Api().Handle({"POST", path, body.dump()});
}

// The problem a plan request answers, which must be a 422.
Json Unprocessable(const Json& body) {
  const ApiResponse r = Post("/v1/plan/se2", body);
  EXPECT_EQ(r.status, 422) << body.dump().substr(0, 60) << ": " << r.body;
  return Json::parse(r.body);
}

// A member of a problem's first error ("" without one).
std::string FirstError(const Json& problem, const char* member) {
  if (!problem.contains("errors") || problem["errors"].empty()) return "";
  return problem["errors"][0].value(member, "");
}

Json Ok(const std::string& path, const Json& body) {
  const ApiResponse r = Post(path, body);
  EXPECT_EQ(r.status, 200) << path << ": " << r.body;
  return Json::parse(r.body);
}

// A plan request and its answer checked against the contract; the answer.
Json ConformingPlan(const Json& body) {
  ExpectConforms("planse2.request.schema.json", body);
  const Json j = Ok("/v1/plan/se2", body);
  ExpectConforms("planse2.response.schema.json", j);
  return j;
}

TEST(Se2Api, ARodTurnsTheCornerAndTheAnswerSaysWhatItGuarantees) {
  const Json body = CorridorPlan(1.6);
  for (const char* search : {"astar", "any_angle"}) {
    Json b = body;
    b["search"] = search;
    const Json j = ConformingPlan(b);
    ASSERT_EQ(j["status"], "found") << search;
    EXPECT_EQ(j["search"], search);
    EXPECT_EQ(j["path"].front(), body["start"]);
    EXPECT_EQ(j["path"].back(), body["goal"]);
    const Json& layers = j["layers"];
    EXPECT_EQ(layers["headings"], 36);
    EXPECT_EQ(layers["conservative"], true);
    const double reach = std::hypot(0.8, 0.05);
    EXPECT_NEAR(layers["reach"].get<double>(), reach, 1e-12);
    EXPECT_NEAR(layers["sweep_radius"].get<double>(), 2 * reach * std::sin(2 * kPi / 36 / 4),
                1e-12);
    EXPECT_GE(layers["bound"].get<double>(), layers["sweep_radius"].get<double>());
    // The default turn cost is the reach, and the cost adds it up.
    EXPECT_DOUBLE_EQ(j["turn_cost"].get<double>(), layers["reach"].get<double>());
    EXPECT_NEAR(j["cost"].get<double>(),
                j["length"].get<double>() + reach * j["turning"].get<double>(), 1e-9);
    EXPECT_GE(j["turning"].get<double>(), kPi / 2 - 1e-9);
    for (std::size_t k = 1; k < j["path"].size(); ++k) {
      const Json &a = j["path"][k - 1], &c = j["path"][k];
      EXPECT_TRUE((a[0] == c[0] && a[1] == c[1]) || a[2] == c[2]) << "motion " << k;
    }
  }
}

TEST(Se2Api, ARodTooLongToTurnHasNoPath) {
  const Json j = Ok("/v1/plan/se2", CorridorPlan(3.0, 2.0));
  EXPECT_EQ(j["status"], "no_path");
  EXPECT_TRUE(j["path"].empty());
  ExpectConforms("planse2.response.schema.json", j);
}

TEST(Se2Api, LayersCoverTheirIntervalsAndADiskNeedsNoSweep) {
  const Json body = {{"obstacles", {Box(0, 0, 1, 1), Box(3, 0, 4, 2)}},
                     {"robot", Box(-0.5, -0.1, 0.5, 0.1)},
                     {"headings", 8}};
  ExpectConforms("cspacese2.request.schema.json", body);
  const Json j = Ok("/v1/cspace/se2", body);
  ExpectConforms("cspacese2.response.schema.json", j);
  ASSERT_EQ(j["layers"].size(), 8u);
  const Json flat =
      Ok("/v1/cspace/2d", {{"obstacles", body["obstacles"]}, {"robot", body["robot"]}});
  for (std::size_t i = 0; i < 8; ++i) {
    const Json& layer = j["layers"][i];
    EXPECT_NEAR(layer["heading"].get<double>(), 2 * kPi * i / 8, 1e-15);
    EXPECT_NEAR(layer["interval"][1].get<double>() - layer["interval"][0].get<double>(), kPi / 4,
                1e-15);
    // The layers about 0 and pi (the rod is symmetric) hold the heading-0
    // C-space, grown for the sweep.
    if (i % 4 == 0) {
      EXPECT_GT(layer["area"].get<double>(), flat["area"].get<double>());
    }
  }
  const Json disk =
      Ok("/v1/cspace/se2",
         {{"obstacles", body["obstacles"]}, {"robot", {{"disk", 0.3}}}, {"headings", 4}});
  EXPECT_EQ(disk["sweep_radius"], 0.0);
  const Json disk_flat =
      Ok("/v1/cspace/2d", {{"obstacles", body["obstacles"]}, {"robot", {{"disk", 0.3}}}});
  for (const Json& layer : disk["layers"]) EXPECT_EQ(layer["obstacles"], disk_flat["obstacles"]);
}

TEST(Se2Api, ErrorsNameTheField) {
  auto problem = [](const Json& body) {
    const Json p = Unprocessable(body);
    return std::pair<std::string, std::string>(FirstError(p, "pointer"), p.value("code", ""));
  };
  Json b = CorridorPlan(1.6);
  b["headings"] = 3;
  EXPECT_EQ(problem(b).first, "/headings");
  b = CorridorPlan(1.6);
  b["start"] = {1.5, 0.5};
  EXPECT_EQ(problem(b).first, "/start");
  b["start"] = {1.5, 0.5, "north"};
  EXPECT_EQ(problem(b).first, "/start/2");
  b = CorridorPlan(1.6);
  b["turn_cost"] = -1;
  EXPECT_EQ(problem(b).first, "/turn_cost");
  b = CorridorPlan(1.6);
  b["search"] = "exact";
  EXPECT_EQ(problem(b).first, "/search");
  b = CorridorPlan(1.6);
  b["resolution"] = 1e-3;  // 12 000^2 cells x 36 layers
  EXPECT_EQ(problem(b), (std::pair<std::string, std::string>("/resolution", "too_many_cells")));
  b = CorridorPlan(1.6);
  b["robot"] = {{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}};  // a bow tie
  EXPECT_EQ(problem(b).first.rfind("/robot", 0), 0u) << problem(b).first;
  b = CorridorPlan(1.6);
  b["start"] = {1.5, 0.5, kPi / 2};
  const Json j = Ok("/v1/plan/se2", b);
  EXPECT_EQ(j["status"], "start_in_collision");
}

// The occupancy-grid form: a 40 x 40 map with an L corridor 5 cells wide.
Json GridPlan(double rod) {
  Json rows = Json::array();
  for (int y = 0; y < 40; ++y) {
    std::string row;
    for (int x = 0; x < 40; ++x) {
      const bool free = (y >= 1 && y <= 5 && x >= 1 && x <= 38) || (x >= 34 && x <= 38 && y >= 1);
      row += free && y < 39 ? '.' : '@';
    }
    rows.push_back(row);
  }
  return {{"grid", {{"width", 40}, {"height", 40}, {"rows", rows}}},
          {"robot", Box(-rod / 2, -0.3, rod / 2, 0.3)},
          {"start", {8, 3, 0.0}},
          {"goal", {36, 30, kPi / 2}},
          {"headings", 72}};
}

TEST(Se2Api, AFootprintTurnsOnAnOccupancyGrid) {
  const Json body = GridPlan(5.0);
  const Json j = ConformingPlan(body);
  ASSERT_EQ(j["status"], "found");
  EXPECT_EQ(j["path"].front(), body["start"]);
  EXPECT_EQ(j["path"].back(), body["goal"]);
  EXPECT_GT(j["layers"]["growth"].get<double>(), std::sqrt(0.5));
  EXPECT_EQ(Ok("/v1/plan/se2", GridPlan(7.0))["status"], "no_path");
  Json bad = GridPlan(5.0);
  bad["grid"]["rows"][3] = std::string(40, '?');
  ApiResponse r = Post("/v1/plan/se2", bad);
  EXPECT_EQ(r.status, 422);
  EXPECT_EQ(Json::parse(r.body)["errors"][0]["pointer"], "/grid/rows/3");
  bad = GridPlan(5.0);
  bad["reference"] = {1, 0};
  r = Post("/v1/plan/se2", bad);
  EXPECT_EQ(Json::parse(r.body)["errors"][0]["pointer"], "/reference");
  // 1600 cells x 72 layers is over a limit of 100 000 cells.
  ApiLimits limits;
  limits.max_grid_cells = 100000;
  r = Api(limits).Handle({"POST", "/v1/plan/se2", GridPlan(5.0).dump()});
  ASSERT_EQ(r.status, 422) << r.body;
  EXPECT_EQ(Json::parse(r.body)["code"], "too_many_cells");
  EXPECT_EQ(Json::parse(r.body)["errors"][0]["pointer"], "/headings");
}

std::string ReadRosMapFile(const std::string& name) {
  return testing::ReadFileBytes(std::string(CSPACE_TEST_DATA_DIR) + "/maps/ros/" + name);
}

// Nav2's TurtleBot3 sandbox as a ROS map, a rod 0.8 m long in metres.
Json MapPlan() {
  return {{"map",
           {{"yaml", ReadRosMapFile("tb3_sandbox.yaml")},
            {"pgm", Base64Encode(ReadRosMapFile("tb3_sandbox.pgm"))}}},
          {"robot", Box(-0.4, -0.08, 0.4, 0.08)},
          {"start", {-1.63, -0.57, 0.1}},
          {"goal", {1.58, 0.61, kPi / 2}},
          {"headings", 36}};
}

TEST(Se2Api, ARodCrossesARosMapInMetres) {
  const Json body = MapPlan();
  const Json j = ConformingPlan(body);
  ASSERT_EQ(j["status"], "found");
  EXPECT_EQ(j["path"].front(), body["start"]);
  EXPECT_EQ(j["path"].back(), body["goal"]);
  double length = 0;
  for (std::size_t k = 1; k < j["path"].size(); ++k) {
    const Json &a = j["path"][k - 1], &c = j["path"][k];
    EXPECT_TRUE((a[0] == c[0] && a[1] == c[1]) || a[2] == c[2]) << "motion " << k;
    length += std::hypot(c[0].get<double>() - a[0].get<double>(),
                         c[1].get<double>() - a[1].get<double>());
  }
  EXPECT_NEAR(j["length"].get<double>(), length, 1e-9);
  // Metres: the layers' reach is the rod's half diagonal.
  EXPECT_NEAR(j["layers"]["reach"].get<double>(), std::hypot(0.4, 0.08), 1e-12);
  EXPECT_GT(j["layers"]["growth"].get<double>(), 0.05 * std::sqrt(0.5));
  const Json& map = j["map"];
  EXPECT_EQ(map["width"], 384);
  EXPECT_EQ(map["resolution"], 0.05);
  EXPECT_EQ(map["origin"], Json({-10.0, -10.0, 0.0}));
  EXPECT_EQ(map["unknown_cells"], "blocked");
  EXPECT_GT(map["unknown"].get<int>(), 100000);
  // Outside the sandbox's wall the cells are unknown: blocked, or free.
  Json outside = MapPlan();
  outside["goal"] = {-8, -8, 0};
  EXPECT_EQ(Ok("/v1/plan/se2", outside)["status"], "goal_in_collision");
  outside["map"]["unknown"] = "free";
  const Json open = Ok("/v1/plan/se2", outside);
  EXPECT_EQ(open["map"]["unknown_cells"], "free");
  EXPECT_EQ(open["status"], "no_path");  // walled in, but the goal itself is free
}

TEST(Se2Api, ABadRosMapNamesItsPartAndLine) {
  auto problem = [](const Json& body) {
    const Json p = Unprocessable(body);
    return std::pair<std::string, std::string>(FirstError(p, "pointer"), FirstError(p, "message"));
  };
  Json b = MapPlan();
  b["map"]["yaml"] = "image: x.pgm\nresolution: -1\n";
  EXPECT_EQ(problem(b), (std::pair<std::string, std::string>(
                            "/map/yaml", "line 2: resolution must be above 0 (metres per cell)")));
  b = MapPlan();
  b["map"]["pgm"] = "UDUKMSAx*";
  EXPECT_EQ(problem(b).first, "/map/pgm");
  EXPECT_NE(problem(b).second.find("character 8"), std::string::npos) << problem(b).second;
  b["map"]["pgm"] = Base64Encode("P5\n2 2\n255\n\x01");
  EXPECT_EQ(problem(b).first, "/map/pgm");
  EXPECT_NE(problem(b).second.find("need 4"), std::string::npos) << problem(b).second;
  b["map"]["pgm"] = Base64Encode("P5\n2\n0 255\n");
  EXPECT_EQ(problem(b).second, "line 3: expected the height, 1 to 1000000");
  b = MapPlan();
  b["map"]["unknown"] = "maybe";
  EXPECT_EQ(problem(b).first, "/map/unknown");
  b = MapPlan();
  b["map"].erase("pgm");
  EXPECT_EQ(problem(b).first, "/map/pgm");
  b = MapPlan();
  b["start"] = {-1.63, -0.57};
  EXPECT_EQ(problem(b).first, "/start");
}

TEST(Base64, RoundTripsEveryByteAndNamesTheFirstBadCharacter) {
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
  for (std::size_t n = 0; n <= 6; ++n) {
    const std::string part = bytes.substr(0, 250 + n);
    std::size_t bad = 0;
    const std::string text = Base64Encode(part);
    EXPECT_EQ(text.size() % 4, 0u);
    EXPECT_EQ(Base64Decode(text, &bad), part) << n;
    // Padding is optional.
    const std::string bare = text.substr(0, text.find('='));
    EXPECT_EQ(Base64Decode(bare, &bad), part) << n;
  }
  EXPECT_EQ(Base64Encode("Man"), "TWFu");
  EXPECT_EQ(Base64Encode("Ma"), "TWE=");
  std::size_t bad = 0;
  for (const auto& [text, at] : std::vector<std::pair<std::string, std::size_t>>{
           {"TW\nFu", 2}, {"TWE==", 3}, {"T===", 1}, {"TWF", 2}, {"TWFuT", 4}, {"TW=u", 2}}) {
    EXPECT_FALSE(Base64Decode(text, &bad).has_value()) << text;
    EXPECT_EQ(bad, at) << text;
  }
}

// A stored scene plans a turning robot with its layers cached: the same
// answer as the stateless route, a miss then a hit, and another number of
// headings another entry.
TEST(Se2Api, AStoredSceneCachesItsLayers) {
  const SceneApi scenes("cspace-se2-scenes");
  ASSERT_TRUE(scenes.store);
  const Api& api = *scenes.api;
  Json body = CorridorPlan(1.6);
  const Json scene = {{"name", "corridor"}, {"dimension", 2}, {"obstacles", body["obstacles"]}};
  const ApiResponse created = api.Handle({"POST", "/v1/scenes", scene.dump()});
  ASSERT_EQ(created.status, 201) << created.body;
  const std::string path =
      "/v1/scenes/" + Json::parse(created.body)["id"].get<std::string>() + "/plan/se2";
  const Json stateless = Ok("/v1/plan/se2", body);
  body.erase("obstacles");
  auto plan = [&](const Json& b) {
    const ApiResponse r = api.Handle({"POST", path, b.dump()});
    EXPECT_EQ(r.status, 200) << r.body;
    return Json::parse(r.body);
  };
  const Json first = plan(body), second = plan(body);
  EXPECT_EQ(first["stats"]["cache"], "miss");
  EXPECT_EQ(second["stats"]["cache"], "hit");
  for (const Json* j : {&first, &second}) {
    ExpectConforms("planse2.response.schema.json", *j);
    EXPECT_EQ((*j)["status"], "found");
    EXPECT_EQ((*j)["path"], stateless["path"]);
    EXPECT_EQ((*j)["layers"], stateless["layers"]);
  }
  body["headings"] = 72;
  EXPECT_EQ(plan(body)["stats"]["cache"], "miss");
  body.erase("robot");
  const ApiResponse missing = api.Handle({"POST", path, body.dump()});
  EXPECT_EQ(missing.status, 422);
  EXPECT_EQ(Json::parse(missing.body)["errors"][0]["pointer"], "/robot");
}

}  // namespace
}  // namespace cspace::server
