// In-process tests of the 3D routes: sums, C-obstacles, OBJ output, errors
// with pointers to the offending face or vertex.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "api_test_support.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "cspace/server/api.h"
#include "prism_bodies.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;

Json Box(double x0, double y0, double z0, double x1, double y1, double z1) {
  Json v = Json::array();
  for (int i = 0; i < 8; ++i) v.push_back({i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0});
  return {{"vertices", v}};
}

ApiResponse Post(const std::string& path, const Json& body, const std::string& format = "") {
  return Api().Handle({"POST", path, body.dump(), format});
}

Json ExpectProblem(const ApiResponse& r, int status, const std::string& code) {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.content_type, "application/problem+json");
  const Json p = Json::parse(r.body);
  if (!code.empty()) {
    EXPECT_EQ(p.value("code", ""), code) << r.body;
  }
  return p;
}

std::string FirstPointer(const Json& problem) { return problem["errors"].at(0)["pointer"]; }

TEST(Api3d, BoxPlusBox) {
  const ApiResponse r =
      Post("/v1/minkowski/3d", {{"a", Box(0, 0, 0, 1, 1, 1)}, {"b", Box(0, 0, 0, 2, 3, 4)}});
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_DOUBLE_EQ(j["volume"].get<double>(), 60.0);
  EXPECT_EQ(j["vertices"].size(), 8u);
  EXPECT_EQ(j["faces"].size(), 6u);
  EXPECT_EQ(j["stats"]["coincident_nodes"], 6);
}

TEST(Api3d, ReflectB) {
  const Json body = {
      {"a", Box(0, 0, 0, 1, 1, 1)}, {"b", Box(0, 0, 0, 1, 1, 1)}, {"reflect_b", true}};
  const Json j = Json::parse(Post("/v1/minkowski/3d", body).body);
  EXPECT_DOUBLE_EQ(j["volume"].get<double>(), 8.0);
  for (const Json& v : j["vertices"]) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::fabs(v[k].get<double>()), 1.0);
  }
}

TEST(Api3d, PartsGiveThePairwiseSums) {
  const Json body = {{"a", {{"parts", {Box(0, 0, 0, 1, 1, 1), Box(1, 0, 0, 3, 1, 1)}}}},
                     {"b", Box(0, 0, 0, 1, 1, 1)}};
  const Json j = Json::parse(Post("/v1/minkowski/3d", body).body);
  ASSERT_EQ(j["parts"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["parts"][0]["volume"].get<double>(), 8.0);
  EXPECT_DOUBLE_EQ(j["parts"][1]["volume"].get<double>(), 12.0);
}

Json With(Json j, const char* key, const Json& value) {
  j[key] = value;
  return j;
}

TEST(Api3d, ObjFormatByQueryOrBody) {
  const Json body = {{"a", Box(0, 0, 0, 1, 1, 1)}, {"b", Box(0, 0, 0, 1, 1, 1)}};
  for (const ApiResponse& r : {Post("/v1/minkowski/3d", body, "obj"),
                               Post("/v1/minkowski/3d", With(body, "format", "obj"))}) {
    ASSERT_EQ(r.status, 200) << r.body;
    EXPECT_EQ(r.content_type, "model/obj");
    int v = 0, f = 0;
    for (std::size_t i = 0; i < r.body.size(); ++i) {
      if (i == 0 || r.body[i - 1] == '\n') {
        v += r.body.compare(i, 2, "v ") == 0;
        f += r.body.compare(i, 2, "f ") == 0;
      }
    }
    EXPECT_EQ(v, 8);
    EXPECT_EQ(f, 6);
  }
  ExpectProblem(Post("/v1/minkowski/3d", With(body, "format", "stl")), 422, "");
  ExpectProblem(Post("/v1/minkowski/3d", body, "stl"), 400, "");
  const Json square = {{"outer", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};
  ExpectProblem(Post("/v1/minkowski/2d", {{"a", square}, {"b", square}}, "obj"), 400, "");
}

TEST(Api3d, CspaceOfPartsNamesEachObstacle) {
  const Json body = {
      {"obstacles",
       {Box(0, 0, 0, 2, 2, 1), {{"parts", {Box(5, 0, 0, 6, 1, 3), Box(5, 1, 0, 8, 2, 1)}}}}},
      {"robot", Box(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5)},
      {"reference", {0.5, 0.5, 0.5}}};
  const ApiResponse r = Post("/v1/cspace/3d", body);
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  ASSERT_EQ(j["obstacles"].size(), 3u);
  EXPECT_EQ(j["obstacles"][0]["obstacle"], 0);
  EXPECT_EQ(j["obstacles"][1]["obstacle"], 1);
  EXPECT_EQ(j["obstacles"][2]["obstacle"], 1);
  // Box (+) (r - unit cube about 0) = box grown by 1 and moved by r: [0.5-1, ...].
  EXPECT_DOUBLE_EQ(j["obstacles"][0]["volume"].get<double>(), 3.0 * 3.0 * 2.0);
  double min_x = 1e9;
  for (const Json& v : j["obstacles"][0]["vertices"]) min_x = std::min(min_x, v[0].get<double>());
  EXPECT_DOUBLE_EQ(min_x, 0.0);
}

// Two large point sets are hulled on two threads: the answer is the
// sequential one, and of two bad bodies the error still names a's.
TEST(Api3d, LargePointSetsHulledTogetherAnswerAsOneAtATime) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g;
  auto sphere = [&](double cx) {
    Json v = Json::array();
    for (int i = 0; i < 800; ++i) {
      const double x = g(rng), y = g(rng), z = g(rng), r = std::sqrt(x * x + y * y + z * z);
      v.push_back({cx + x / r, y / r, z / r});
    }
    return Json{{"vertices", v}};
  };
  auto flat = [&] {
    Json v = Json::array();
    for (int i = 0; i < 800; ++i) v.push_back({g(rng), g(rng), 2.0});
    return Json{{"vertices", v}};
  };
  const Json a = sphere(0), b = sphere(3);
  const ApiResponse both = Post("/v1/minkowski/3d", {{"a", a}, {"b", b}});
  ASSERT_EQ(both.status, 200) << both.body;
  // The sum of the same hulls taken one after the other, in the library.
  auto hull = [](const Json& body) {
    std::vector<geometry::Point3> points;
    for (const Json& v : body["vertices"]) points.push_back({v[0], v[1], v[2]});
    return geometry::ConvexHull3(points).value();
  };
  const auto one_at_a_time = geometry::ConvexMinkowskiSum3(hull(a), hull(b)).value();
  const Json sum = Json::parse(both.body);
  EXPECT_EQ(sum["volume"].get<double>(), one_at_a_time.volume);
  EXPECT_EQ(sum["vertices"].size(), one_at_a_time.polytope.vertices.size());
  EXPECT_EQ(sum["faces"].size(), one_at_a_time.polytope.faces.size());
  Json p =
      ExpectProblem(Post("/v1/minkowski/3d", {{"a", flat()}, {"b", flat()}}), 422, "zero_volume");
  EXPECT_EQ(FirstPointer(p).rfind("/a", 0), 0u) << FirstPointer(p);
  p = ExpectProblem(Post("/v1/minkowski/3d", {{"a", a}, {"b", flat()}}), 422, "zero_volume");
  EXPECT_EQ(FirstPointer(p).rfind("/b", 0), 0u) << FirstPointer(p);
}

TEST(Api3d, ErrorsNameTheFaceOrVertex) {
  Json cube = {
      {"vertices",
       {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1.5}}},
      {"faces",
       {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}}};
  const Json box = Box(0, 0, 0, 1, 1, 1);
  Json p =
      ExpectProblem(Post("/v1/minkowski/3d", {{"a", box}, {"b", cube}}), 422, "non_planar_face");
  EXPECT_EQ(FirstPointer(p).rfind("/b/faces/", 0), 0u) << FirstPointer(p);

  Json open = Json::parse(
      R"({"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,2,1],[0,1,3],[0,3,2]]})");
  p = ExpectProblem(Post("/v1/minkowski/3d", {{"a", open}, {"b", box}}), 422, "");
  EXPECT_EQ(FirstPointer(p).rfind("/a", 0), 0u);

  const Json flat = {{"vertices", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}}};
  ExpectProblem(Post("/v1/minkowski/3d", {{"a", flat}, {"b", box}}), 422, "zero_volume");

  // 1e400 does not fit a double: refused by the parser as malformed JSON.
  ExpectProblem(
      Api().Handle(
          {"POST", "/v1/minkowski/3d",
           R"({"a": {"vertices": [[0,0,0],[1,0,0],[0,1e400,0],[0,0,1]]}, "b": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}})",
           ""}),
      400, "");
  const Json wrong_type = Json::parse(R"({"vertices": [[0,0,0],[1,0,0],[0,"y",0],[0,0,1]]})");
  p = ExpectProblem(Post("/v1/minkowski/3d", {{"a", wrong_type}, {"b", box}}), 422, "");
  EXPECT_EQ(FirstPointer(p), "/a/vertices/2/1");

  Json big = box;
  big["vertices"][3] = {1e41, 0, 0};
  p = ExpectProblem(Post("/v1/minkowski/3d", {{"a", box}, {"b", big}}), 422,
                    "coordinate_too_large");
  EXPECT_EQ(FirstPointer(p), "/b/vertices/3");

  Json bad_index = cube;
  bad_index["faces"][2][1] = 1.5;
  p = ExpectProblem(Post("/v1/minkowski/3d", {{"a", box}, {"b", bad_index}}), 422, "");
  EXPECT_EQ(FirstPointer(p), "/b/faces/2/1");

  p = ExpectProblem(
      Post("/v1/cspace/3d", {{"obstacles", {box}}, {"robot", {{"parts", Json::array()}}}}), 422,
      "");
  EXPECT_EQ(FirstPointer(p), "/robot/parts");
  p = ExpectProblem(Post("/v1/minkowski/3d", {{"a", box}, {"b", box}, {"c", 1}}), 422, "");
  EXPECT_EQ(FirstPointer(p), "/c");
}

// The wall of tests/data/plan3d_wall.json: a cube robot of half-size 0.25
// grows it to x in [-0.75, 0.75], y <= 1.75; the path must pass above it.
TEST(Api3d, PlanAroundAWall) {
  const Json wall = Box(-0.5, -7, -3, 0.5, 1.5, 3);
  const Json robot = Box(-0.25, -0.25, -0.25, 0.25, 0.25, 0.25);
  Json body = {{"obstacles", {wall}},
               {"robot", robot},
               {"start", {-5, 0, 0.1}},
               {"goal", {5, 0, 0.1}},
               {"bounds", {{"min", {-6, -5.97, -2}}, {"max", {6, 6.03, 2}}}},
               {"voxel", 0.125}};
  const double exact = 2 * std::hypot(4.25, 1.75) + 1.5;
  for (const char* search : {"astar", "any_angle"}) {
    body["search"] = search;
    const ApiResponse r = Post("/v1/plan/3d", body);
    ASSERT_EQ(r.status, 200) << r.body;
    const Json j = Json::parse(r.body);
    ASSERT_EQ(j["status"], "found") << search;
    EXPECT_GE(j["length"].get<double>(), exact - 1e-9);
    EXPECT_LE(j["length"].get<double>(),
              exact * (std::string(search) == "astar" ? 1.13 : 1.01) + 0.5);
    for (const Json& p : j["path"]) {
      const double x = p[0], y = p[1];
      EXPECT_TRUE(std::fabs(x) > 0.75 || y > 1.75) << p.dump();
    }
  }
  body["start"] = {0, 0, 0};
  EXPECT_EQ(Json::parse(Post("/v1/plan/3d", body).body)["status"], "start_in_collision");
  body["start"] = {-5, 0, 0.1};
  body["goal"] = {50, 0, 0};
  EXPECT_EQ(Json::parse(Post("/v1/plan/3d", body).body)["status"], "out_of_bounds");
  body["goal"] = {5, 0, 0.1};
  body["voxel"] = 0.0001;
  Json p = ExpectProblem(Post("/v1/plan/3d", body), 422, "too_many_cells");
  EXPECT_EQ(FirstPointer(p), "/voxel");
  body["voxel"] = -1;
  EXPECT_EQ(FirstPointer(ExpectProblem(Post("/v1/plan/3d", body), 422, "")), "/voxel");
  body["voxel"] = 0.125;
  body["search"] = "dijkstra";
  EXPECT_EQ(FirstPointer(ExpectProblem(Post("/v1/plan/3d", body), 422, "")), "/search");
}

TEST(Api3d, DeadlineGives503) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  Json points = Json::array();
  for (int i = 0; i < 4000; ++i) {
    const double x = g(rng), y = g(rng), z = g(rng), n = std::sqrt(x * x + y * y + z * z);
    points.push_back({x / n, y / n, z / n});
  }
  const Json ball = {{"vertices", points}};
  const ApiResponse r =
      Post("/v1/minkowski/3d", {{"a", ball}, {"b", ball}, {"reflect_b", true}, {"timeout_ms", 1}});
  ExpectProblem(r, 503, "timeout");
}

// A 3D sum asks for the memory its edges hold as the overlay makes them; with
// another computation holding 60 of 64 MB and a 100 ms wait, the 90 000-edge
// sum of two crossed 300-sided prisms (11 MB for the overlay, 7 MB for the
// answer) is refused: 503 overloaded with Retry-After, and every byte given
// back. Alone it is answered.
TEST(Api3d, ASumRefusedItsMemoryIsA503Overloaded) {
  BusyMemoryApi busy;
  const Api& api = *busy.api;
  const Json body = testing::CrossedPrisms(300);
  for (const char* path : {"/v1/minkowski/3d", "/v1/cspace/3d"}) {
    const Json request = std::string(path) == "/v1/minkowski/3d"
                             ? body
                             : Json{{"obstacles", {body["a"]}}, {"robot", body["b"]}};
    const ApiResponse r = api.Handle({"POST", path, request.dump()});
    EXPECT_EQ(r.status, 503) << path << ": " << r.body.substr(0, 300);
    EXPECT_EQ(Json::parse(r.body).value("code", ""), "overloaded") << path;
    // Refused while the overlay grew (its first ask is 8 MB), not later when
    // the answer was about to be encoded.
    EXPECT_EQ(Json::parse(r.body).value("detail", "").rfind("Minkowski sum 3D: ", 0), 0u) << r.body;
    EXPECT_NE(std::find(r.headers.begin(), r.headers.end(),
                        std::pair<std::string, std::string>{"Retry-After", "1"}),
              r.headers.end())
        << path;
    EXPECT_EQ(busy.admission.memory_in_use(), BusyMemoryApi::kOthers) << path;
  }
  busy.FreeTheOthers();
  const ApiResponse alone = api.Handle({"POST", "/v1/minkowski/3d", body.dump()});
  ASSERT_EQ(alone.status, 200) << alone.body.substr(0, 300);
  EXPECT_GT(Json::parse(alone.body)["stats"]["edges"].get<double>(), 80000);
  EXPECT_EQ(busy.admission.memory_in_use(), 0u);
}

}  // namespace
}  // namespace cspace::server
