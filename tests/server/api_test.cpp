// In-process tests of the request core: decoding, pointers, problem bodies.
#include "cspace/server/api.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "cspace/planner/rasterize_2d.h"
#include "cspace/server/cspace_cache.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;

const Json kSquare = {{"outer", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};

ApiResponse Post(const std::string& body, ApiLimits limits = {}) {
  return Api(limits).Handle({"POST", "/v1/minkowski/2d", body});
}

// Checks the RFC 9457 shape and returns the parsed problem.
Json ExpectProblem(const ApiResponse& r, int status) {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.content_type, "application/problem+json");
  Json p = Json::parse(r.body);
  EXPECT_EQ(p["status"], status);
  EXPECT_TRUE(p["type"].is_string());
  EXPECT_TRUE(p["title"].is_string());
  EXPECT_TRUE(p["detail"].is_string());
  EXPECT_TRUE(p["errors"].is_array());
  return p;
}

std::string FirstPointer(const Json& problem) { return problem["errors"].at(0)["pointer"]; }

TEST(Api, Health) {
  const ApiResponse r = Api().Handle({"GET", "/v1/health", ""});
  ASSERT_EQ(r.status, 200);
  const Json j = Json::parse(r.body);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["version"], Version());
}

TEST(Api, ConvexSum) {
  const Json body = {{"a", kSquare}, {"b", kSquare}};
  const ApiResponse r = Post(body.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 4.0);
  ASSERT_EQ(j["polygons"].size(), 1u);
  EXPECT_EQ(j["polygons"][0]["outer"].size(), 4u);
  EXPECT_TRUE(j["polygons"][0]["holes"].empty());
  EXPECT_GE(j["stats"]["elapsed_ms"].get<double>(), 0.0);
}

TEST(Api, ReflectB) {
  const Json tri = {{"outer", {{0, 0}, {2, 0}, {0, 1}}}};
  const Json body = {{"a", kSquare}, {"b", tri}, {"reflect_b", true}};
  const ApiResponse r = Post(body.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  // Square [0,1]^2 (+) the triangle (0,0),(-2,0),(0,-1): area 1 + 1 + 2 + 1 = 5.
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 5.0);
  double min_x = 1e9;
  for (const Json& p : j["polygons"][0]["outer"]) min_x = std::min(min_x, p[0].get<double>());
  EXPECT_EQ(min_x, -2.0);
}

TEST(Api, MalformedJsonIs400) {
  ExpectProblem(Post("{\"a\": [1, 2"), 400);
  ExpectProblem(Post(""), 400);
  ExpectProblem(Post("{\"a\": 1e400}"), 400);
}

TEST(Api, DeepNestingIs400) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  ExpectProblem(Post(deep), 400);
}

TEST(Api, SchemaViolationsNameTheField) {
  EXPECT_EQ(FirstPointer(ExpectProblem(Post("[]"), 422)), "");
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(Json{{"b", kSquare}}.dump()), 422)), "/a");
  Json bad = {{"a", {{"outer", "square"}}}, {"b", kSquare}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/a/outer");
  bad = {{"a", kSquare}, {"b", {{"outer", {{0, 0}, {1, 0, 5}, {1, 1}}}}}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/b/outer/1");
  bad = {{"a", kSquare}, {"b", {{"outer", {{0, 0}, {1, "x"}, {1, 1}}}}}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/b/outer/1/1");
  bad = {{"a", kSquare}, {"b", kSquare}, {"colour", "red"}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/colour");
  bad = {{"a", kSquare}, {"b", kSquare}, {"reflect_b", "yes"}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/reflect_b");
  bad = {{"a", {{"outer", {{0, 0}, {1, 0}, {1, 1}}}, {"holes", {{{0, 0}}}}}}, {"b", kSquare}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/a/holes/0");
  bad = {{"a", kSquare}, {"b", {{"outer", {{0, 0}, {1, 0}, {1, 1}}}, {"a/b~", 1}}}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(bad.dump()), 422)), "/b/a~1b~0");
}

TEST(Api, InvalidGeometryNamesRingAndEdges) {
  const Json bowtie = {{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}};
  const Json p = ExpectProblem(Post(Json{{"a", kSquare}, {"b", bowtie}}.dump()), 422);
  EXPECT_EQ(p["code"], "self_intersection");
  ASSERT_EQ(p["errors"].size(), 2u);
  EXPECT_EQ(p["errors"][0]["pointer"], "/b/outer/0");
  EXPECT_EQ(p["errors"][1]["pointer"], "/b/outer/2");

  const Json holed = {{"outer", {{0, 0}, {9, 0}, {9, 9}, {0, 9}}},
                      {"holes", {{{1, 1}, {2, 1}, {2, 2}}, {{20, 20}, {21, 20}, {21, 21}}}}};
  const Json q = ExpectProblem(Post(Json{{"a", holed}, {"b", kSquare}}.dump()), 422);
  EXPECT_EQ(q["code"], "hole_not_inside");
  EXPECT_EQ(FirstPointer(q), "/a/holes/1");
}

TEST(Api, NonConvexSumLShapePlusSquare) {
  const Json l_shape = {{"outer", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}};
  const ApiResponse r = Post(Json{{"a", l_shape}, {"b", kSquare}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 8.0);
  ASSERT_EQ(j["polygons"].size(), 1u);
  EXPECT_EQ(j["polygons"][0]["outer"].size(), 6u);
  EXPECT_FALSE(j["stats"]["convex_path"].get<bool>());
}

TEST(Api, HoleThatTheRobotCannotEnterIsFilled) {
  const Json ring = {{"outer", {{0, 0}, {4, 0}, {4, 4}, {0, 4}}},
                     {"holes", {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}}};
  const Json big = {{"outer", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}}};
  Json j = Json::parse(Post(Json{{"a", ring}, {"b", big}}.dump()).body);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 36.0);
  EXPECT_TRUE(j["polygons"][0]["holes"].empty());
  // A unit square fits: the hole shrinks to (2,3)^2.
  j = Json::parse(Post(Json{{"a", ring}, {"b", kSquare}}.dump()).body);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 24.0);
  ASSERT_EQ(j["polygons"][0]["holes"].size(), 1u);
}

TEST(Api, CspaceUnionOfObstacles) {
  // Two unit squares 1.5 apart; a robot square of side 1.6 with its
  // reference at its centre dilates each by 0.8 on every side, so the two
  // C-obstacles overlap into one.
  const Json o1 = {{"outer", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};
  const Json o2 = {{"outer", {{2.5, 0}, {3.5, 0}, {3.5, 1}, {2.5, 1}}}};
  const Json robot = {{"outer", {{0, 0}, {1.6, 0}, {1.6, 1.6}, {0, 1.6}}}};
  const Json body = {{"obstacles", {o1, o2}}, {"robot", robot}, {"reference", {0.8, 0.8}}};
  const ApiResponse r = Api().Handle({"POST", "/v1/cspace/2d", body.dump()});
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  ASSERT_EQ(j["obstacles"].size(), 1u);
  // [-0.8, 4.3] x [-0.8, 1.8]
  EXPECT_NEAR(j["area"].get<double>(), 5.1 * 2.6, 1e-12);
  // The reference point matters: at the robot's corner the union moves.
  const Json corner = {{"obstacles", {o1}}, {"robot", robot}};
  const Json k = Json::parse(Api().Handle({"POST", "/v1/cspace/2d", corner.dump()}).body);
  double min_x = 1e9;
  for (const Json& p : k["obstacles"][0]["outer"]) min_x = std::min(min_x, p[0].get<double>());
  EXPECT_DOUBLE_EQ(min_x, -1.6);
}

TEST(Api, CspaceErrorsPointIntoTheObstacleList) {
  const Json bowtie = {{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}};
  const Json body = {{"obstacles", {kSquare, bowtie}}, {"robot", kSquare}};
  const Json p = ExpectProblem(Api().Handle({"POST", "/v1/cspace/2d", body.dump()}), 422);
  EXPECT_EQ(FirstPointer(p), "/obstacles/1/outer/0");
  const Json bad_robot = {{"obstacles", {kSquare}}, {"robot", bowtie}};
  EXPECT_EQ(
      FirstPointer(ExpectProblem(Api().Handle({"POST", "/v1/cspace/2d", bad_robot.dump()}), 422)),
      "/robot/outer/0");
  const Json bad_ref = {{"obstacles", {kSquare}}, {"robot", kSquare}, {"reference", {1}}};
  EXPECT_EQ(
      FirstPointer(ExpectProblem(Api().Handle({"POST", "/v1/cspace/2d", bad_ref.dump()}), 422)),
      "/reference");
}

ApiResponse Plan(const Json& body) { return Api().Handle({"POST", "/v1/plan/2d", body.dump()}); }

TEST(Api, PlanOnAGrid) {
  const Json grid = {{"width", 5}, {"height", 3}, {"rows", {".....", ".@@@.", "....."}}};
  Json r = Json::parse(Plan({{"grid", grid}, {"start", {0, 0}}, {"goal", {4, 2}}}).body);
  EXPECT_EQ(r["status"], "found");
  EXPECT_DOUBLE_EQ(r["length"].get<double>(), 6.0);
  EXPECT_EQ(r["path"].front(), Json({0, 0}));
  EXPECT_EQ(r["path"].back(), Json({4, 2}));
  // A disk robot of radius 1 at a map corner reaches past the map edge,
  // which counts as blocked.
  r = Json::parse(
      Plan({{"grid", grid}, {"robot", {{"radius", 1.0}}}, {"start", {0, 0}}, {"goal", {4, 2}}})
          .body);
  EXPECT_EQ(r["status"], "start_in_collision");
  r = Json::parse(Plan({{"grid", grid}, {"start", {2, 1}}, {"goal", {4, 2}}}).body);
  EXPECT_EQ(r["status"], "start_in_collision");
  r = Json::parse(Plan({{"grid", grid}, {"start", {0, 0}}, {"goal", {9, 2}}}).body);
  EXPECT_EQ(r["status"], "out_of_bounds");
  // A polygon footprint two cells wide (cell units): it fits the top and
  // bottom rows, but passing the wall's row needs two free cells side by
  // side and the only free cells there are the map's two edge cells.
  const Json bar = {{"outer", {{-0.4, -0.4}, {1.4, -0.4}, {1.4, 0.4}, {-0.4, 0.4}}}};
  r = Json::parse(Plan({{"grid", grid}, {"robot", bar}, {"start", {0, 0}}, {"goal", {3, 0}}}).body);
  EXPECT_EQ(r["status"], "found") << r.dump();
  EXPECT_DOUBLE_EQ(r["length"].get<double>(), 3.0);
  r = Json::parse(Plan({{"grid", grid}, {"robot", bar}, {"start", {0, 0}}, {"goal", {0, 2}}}).body);
  EXPECT_EQ(r["status"], "no_path") << r.dump();
  r = Json::parse(Plan({{"grid", grid}, {"robot", bar}, {"start", {4, 0}}, {"goal", {0, 2}}}).body);
  EXPECT_EQ(r["status"], "start_in_collision") << r.dump();
  const Json bad = {{"width", 3}, {"height", 2}, {"rows", {"...", ".x."}}};
  EXPECT_EQ(
      FirstPointer(ExpectProblem(Plan({{"grid", bad}, {"start", {0, 0}}, {"goal", {1, 0}}}), 422)),
      "/grid/rows/1");
}

// The same grid as a Moving AI .map file's text: the same answers, and a
// bad file names its line.
TEST(Api, PlanOnAMovingAiMapFile) {
  const Json rows = {{"width", 5}, {"height", 3}, {"rows", {".....", ".@@@.", "....."}}};
  const Json text = {{"movingai", "type octile\nheight 3\nwidth 5\nmap\n.....\n.@@@.\n.....\n"}};
  for (const Json& robot : {Json(nullptr), Json({{"radius", 1.0}})}) {
    Json a = {{"grid", rows}, {"start", {0, 0}}, {"goal", {4, 2}}};
    Json b = {{"grid", text}, {"start", {0, 0}}, {"goal", {4, 2}}};
    if (!robot.is_null()) a["robot"] = b["robot"] = robot;
    Json ra = Json::parse(Plan(a).body), rb = Json::parse(Plan(b).body);
    ra["stats"].erase("elapsed_ms");
    rb["stats"].erase("elapsed_ms");
    EXPECT_EQ(ra, rb);
    EXPECT_EQ(rb["status"], robot.is_null() ? "found" : "start_in_collision");
  }
  const Json bad = {{"movingai", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"}};
  const Json p = ExpectProblem(Plan({{"grid", bad}, {"start", {0, 0}}, {"goal", {1, 0}}}), 422);
  EXPECT_EQ(FirstPointer(p), "/grid/movingai");
  EXPECT_EQ(p["errors"][0]["message"], "line 6: row 1 column 1: 'x' is not one of . G S @ O T W");
  const Json extra = {{"movingai", "type octile\n"}, {"width", 3}};
  EXPECT_EQ(FirstPointer(
                ExpectProblem(Plan({{"grid", extra}, {"start", {0, 0}}, {"goal", {1, 0}}}), 422)),
            "/grid/width");
}

TEST(Api, PlanAmongPolygonsReturnsAFreePath) {
  const Json box = {{"outer", {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}};
  const Json robot = {{"outer", {{-0.25, -0.25}, {0.25, -0.25}, {0.25, 0.25}, {-0.25, 0.25}}}};
  const Json body = {{"obstacles", {box}},
                     {"robot", robot},
                     {"start", {-3, 0}},
                     {"goal", {3, 0}},
                     {"bounds", {{"min", {-5, -5}}, {"max", {5, 5}}}},
                     {"resolution", 0.05}};
  const ApiResponse res = Plan(body);
  ASSERT_EQ(res.status, 200) << res.body;
  const Json r = Json::parse(res.body);
  ASSERT_EQ(r["status"], "found");
  // Every segment misses the exact C-obstacle [-1.25, 1.25]^2.
  const geometry::PolygonSet c = {
      {{{-1.25, -1.25}, {1.25, -1.25}, {1.25, 1.25}, {-1.25, 1.25}}, {}}};
  const Json& path = r["path"];
  for (size_t k = 1; k < path.size(); ++k) {
    const geometry::Point2 a{path[k - 1][0].get<double>(), path[k - 1][1].get<double>()};
    const geometry::Point2 b{path[k][0].get<double>(), path[k][1].get<double>()};
    ASSERT_FALSE(planner::SegmentHitsPolygons(a, b, c)) << k;
  }
  const double shortest = 2 * std::hypot(1.75, 1.25) + 2.5;
  EXPECT_GE(r["length"].get<double>(), shortest);
  EXPECT_LE(r["length"].get<double>(), shortest * 1.0825 + 2 * std::sqrt(2.0) * 0.05);
  Json inside = body;
  inside["start"] = {0, 0};
  EXPECT_EQ(Json::parse(Plan(inside).body)["status"], "start_in_collision");
  Json coarse = body;
  coarse["resolution"] = 1e-6;
  EXPECT_EQ(ExpectProblem(Plan(coarse), 422)["code"], "too_many_cells");
  Json zero = body;
  zero["resolution"] = 0;
  EXPECT_EQ(FirstPointer(ExpectProblem(Plan(zero), 422)), "/resolution");
  // Any-angle: free, shorter than A*'s path and within 1 % of the shortest.
  Json any = body;
  any["search"] = "any_angle";
  const Json a = Json::parse(Plan(any).body);
  ASSERT_EQ(a["status"], "found");
  for (size_t k = 1; k < a["path"].size(); ++k) {
    const geometry::Point2 p0{a["path"][k - 1][0].get<double>(), a["path"][k - 1][1].get<double>()};
    const geometry::Point2 p1{a["path"][k][0].get<double>(), a["path"][k][1].get<double>()};
    ASSERT_FALSE(planner::SegmentHitsPolygons(p0, p1, c)) << k;
  }
  EXPECT_LE(a["length"].get<double>(), r["length"].get<double>());
  EXPECT_LE(a["length"].get<double>(), 1.01 * shortest);
  any["search"] = "dijkstra";
  EXPECT_EQ(FirstPointer(ExpectProblem(Plan(any), 422)), "/search");
}

TEST(Api, TimeoutIsValidated) {
  const Json body = {{"a", kSquare}, {"b", kSquare}, {"timeout_ms", -5}};
  EXPECT_EQ(FirstPointer(ExpectProblem(Post(body.dump()), 422)), "/timeout_ms");
}

TEST(Api, Limits) {
  ApiLimits small;
  small.max_vertices_per_polygon = 3;
  const Json p = ExpectProblem(Post(Json{{"a", kSquare}, {"b", kSquare}}.dump(), small), 422);
  EXPECT_EQ(p["code"], "too_many_vertices");
  EXPECT_EQ(FirstPointer(p), "/a/outer");

  ApiLimits tiny_body;
  tiny_body.max_body_bytes = 10;
  ExpectProblem(Post(Json{{"a", kSquare}, {"b", kSquare}}.dump(), tiny_body), 413);
}

// Each budget of the sums has its own code, so a client knows which one to
// raise or which input to simplify.
TEST(Api, EveryBudgetHasItsOwnCode) {
  const Json l_shape = {{"outer", {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}}};
  const std::string l_plus_l = Json{{"a", l_shape}, {"b", l_shape}}.dump();
  ASSERT_EQ(Post(l_plus_l).status, 200);

  ApiLimits segments;
  segments.max_convolution_segments = 4;
  Json p = ExpectProblem(Post(l_plus_l, segments), 422);
  EXPECT_EQ(p["code"], "too_many_convolution_segments") << p.dump();

  ApiLimits crossings;
  crossings.max_crossings = 1;
  p = ExpectProblem(Post(l_plus_l, crossings), 422);
  EXPECT_EQ(p["code"], "too_many_crossings") << p.dump();
  EXPECT_NE(p["detail"].get<std::string>().find("more than 1 crossings"), std::string::npos);

  // The broad phase counts its pairs in blocks of 2^20: a comb of 200 teeth
  // against itself has millions of candidate pairs.
  Json comb = Json::array();
  for (int i = 0; i < 200; ++i) {
    comb.push_back({2 * i, 0});
    comb.push_back({2 * i + 1, 50});
  }
  comb.push_back({400, -1});
  comb.push_back({0, -1});
  ApiLimits pairs;
  pairs.max_candidate_pairs = 1;
  const Json comb_body = {{"a", {{"outer", comb}}}, {"b", {{"outer", comb}}}};
  p = ExpectProblem(Post(comb_body.dump(), pairs), 422);
  EXPECT_EQ(p["code"], "too_many_candidate_pairs") << p.dump();

  ApiLimits edges;
  edges.max_overlay_edges_3d = 5;
  const Json cube = {
      {"vertices",
       {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}}}};
  p = ExpectProblem(
      Api(edges).Handle({"POST", "/v1/minkowski/3d", Json{{"a", cube}, {"b", cube}}.dump()}), 422);
  EXPECT_EQ(p["code"], "too_many_edges_3d") << p.dump();
}

TEST(Api, UnknownRouteAndWrongMethod) {
  ExpectProblem(Api().Handle({"GET", "/v1/nothing", ""}), 404);
  const ApiResponse r = Api().Handle({"GET", "/v1/minkowski/2d", ""});
  ExpectProblem(r, 405);
  EXPECT_EQ(r.allow, "POST");
}

// A 9x5 open grid: any-angle goes straight from (0, 0) to (8, 3) where
// 8-connected A* needs 5 + 3 sqrt 2.
TEST(Api, GridAnyAngle) {
  const Json body = {
      {"grid",
       {{"width", 9},
        {"height", 5},
        {"rows", {".........", ".........", ".........", ".........", "........."}}}},
      {"start", {0, 0}},
      {"goal", {8, 3}},
      {"search", "any_angle"}};
  const Json j = Json::parse(Api().Handle({"POST", "/v1/plan/2d", body.dump()}).body);
  ASSERT_EQ(j["status"], "found") << j.dump();
  EXPECT_NEAR(j["length"].get<double>(), std::hypot(8.0, 3.0), 1e-12);
  Json astar = body;
  astar["search"] = "astar";
  const Json a = Json::parse(Api().Handle({"POST", "/v1/plan/2d", astar.dump()}).body);
  EXPECT_NEAR(a["length"].get<double>(), 5 + 3 * std::sqrt(2.0), 1e-12);
}

// Issue 17's grid form: exact shortest paths among the closed blocked
// cells, tightened grid paths, proven no_path, all as points in map units.
TEST(Api, GridExactAndRefine) {
  // A 2x2 block: the optimum from (0.5, 0.5) to (5.5, 3.5) wraps the corner
  // (2, 3) (or, as long, (4, 1)).
  const Json grid = {
      {"width", 6}, {"height", 4}, {"rows", {"......", "..@@..", "..@@..", "......"}}};
  const double optimum = std::hypot(1.5, 2.5) + std::hypot(3.5, 0.5);
  Json body = {{"grid", grid}, {"start", {0, 0}}, {"goal", {5, 3}}, {"search", "exact"}};
  Json r = Json::parse(Plan(body).body);
  ASSERT_EQ(r["status"], "found") << r;
  EXPECT_EQ(r["answered_by"], "exact");
  EXPECT_NEAR(r["length"].get<double>(), optimum, 1e-9);
  EXPECT_GE(r["length"].get<double>(), optimum);
  EXPECT_EQ(r["path"].front(), Json({0.5, 0.5}));
  EXPECT_EQ(r["path"].back(), Json({5.5, 3.5}));
  EXPECT_EQ(r["stats"]["cells"], 24);
  // Any-angle between cell centres, then tightened: cells, then points.
  body["search"] = "any_angle";
  const Json cells = Json::parse(Plan(body).body);
  EXPECT_TRUE(cells["path"][0][0].is_number_integer()) << cells;
  EXPECT_FALSE(cells.contains("answered_by"));
  body["refine"] = true;
  r = Json::parse(Plan(body).body);
  ASSERT_EQ(r["status"], "found") << r;
  EXPECT_EQ(r["answered_by"], "any_angle");
  EXPECT_NEAR(r["length"].get<double>(), optimum, 1e-9);
  EXPECT_LT(r["length"].get<double>(), cells["length"].get<double>());
  // A robot grows the blocked cells first; the path is then among those.
  body["robot"] = {{"radius", 1.0}};
  body["start"] = {0, 3};
  r = Json::parse(Plan(body).body);
  EXPECT_EQ(r["status"], "start_in_collision") << r;
  // Walled off: the proof is the start's region of free cells.
  const Json walled = {{"width", 5}, {"height", 3}, {"rows", {"..@..", "..@..", "..@.."}}};
  r = Json::parse(
      Plan({{"grid", walled}, {"start", {0, 0}}, {"goal", {4, 2}}, {"search", "exact"}}).body);
  EXPECT_EQ(r["status"], "no_path");
  EXPECT_EQ(r["complete_to"], 0.0);
  EXPECT_EQ(r["proof"]["enclosed"], "start");
  EXPECT_EQ(r["proof"]["region"], Json({{0.0, 0.0}, {0.0, 3.0}, {2.0, 3.0}, {2.0, 0.0}}));
  // Bad refine, and a limit on the polygons' size.
  body["refine"] = 1;
  EXPECT_EQ(FirstPointer(ExpectProblem(Plan(body), 422)), "/refine");
  ApiLimits limits;
  limits.max_vertices_per_request = 11;  // the polygons have 12: 4 + 4 + 4
  body["refine"] = true;
  body.erase("robot");
  const ApiResponse big = Api(limits).Handle({"POST", "/v1/plan/2d", body.dump()});
  const Json p = ExpectProblem(big, 422);
  EXPECT_EQ(FirstPointer(p), "/grid");
  EXPECT_EQ(p["code"], "too_many_vertices");
}

// The grid form's polygons are cached under the whole grid: the same map
// again is a hit with the same answer; one cell changed is a miss with its
// own answer; a budget smaller than the grid keeps nothing.
TEST(Api, GridPolygonsAreCachedUnderTheWholeGrid) {
  CspaceCache cache(1 << 20);
  Service service;
  service.cache = &cache;
  const Api api({}, service);
  auto plan = [&](const Api& a, const std::vector<std::string>& rows) {
    const Json body = {{"grid", {{"width", 6}, {"height", 4}, {"rows", rows}}},
                       {"start", {0, 0}},
                       {"goal", {5, 3}},
                       {"search", "exact"}};
    const ApiResponse r = a.Handle({"POST", "/v1/plan/2d", body.dump()});
    EXPECT_EQ(r.status, 200) << r.body;
    return Json::parse(r.body);
  };
  const std::vector<std::string> block = {"......", "..@@..", "..@@..", "......"};
  const Json first = plan(api, block), again = plan(api, block);
  EXPECT_EQ(first["stats"]["cache"], "miss");
  EXPECT_EQ(again["stats"]["cache"], "hit");
  EXPECT_EQ(again["path"], first["path"]);
  EXPECT_EQ(again["length"], first["length"]);
  // Two cells more close column 2 from top to bottom.
  const Json walled = plan(api, {"..@...", "..@@..", "..@@..", "..@..."});
  EXPECT_EQ(walled["stats"]["cache"], "miss");
  EXPECT_EQ(first["status"], "found");
  EXPECT_EQ(walled["status"], "no_path");
  const CacheStats stats = cache.Stats();
  EXPECT_EQ(stats.entries, 2u);
  EXPECT_EQ(stats.hits, 1u);
  CspaceCache tiny(16);
  service.cache = &tiny;
  const Api small({}, service);
  EXPECT_EQ(plan(small, block)["stats"]["cache"], "miss");
  EXPECT_EQ(plan(small, block)["stats"]["cache"], "miss");
  EXPECT_EQ(tiny.Stats().entries, 0u);
}

}  // namespace
}  // namespace cspace::server
