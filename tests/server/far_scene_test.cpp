// Property (issue 18): a scene translated far from the origin (obstacles and
// reference alike) has its C-obstacles translated with it, or the request is
// refused with a clear limit (422 precision_exceeded). Never silently emptied:
// before the scale check a reference of 1e16 made the C-obstacle vanish.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

#include "cspace/server/api.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;

// A random star-shaped obstacle around (cx, cy) and a random convex robot.
Json Star(std::mt19937_64& rng, double cx, double cy, double r, int n) {
  std::uniform_real_distribution<double> radius(0.4 * r, r);
  Json ring = Json::array();
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, rr = radius(rng);
    ring.push_back({cx + rr * std::cos(a), cy + rr * std::sin(a)});
  }
  return {{"outer", ring}};
}

Json Shifted(const Json& polygon, double dx, double dy) {
  Json out = polygon;
  for (Json& p : out["outer"]) p = {p[0].get<double>() + dx, p[1].get<double>() + dy};
  return out;
}

struct Answer {
  int status = 0;
  double area = 0;
  double min_x = INFINITY, min_y = INFINITY;
  std::string code;
};

Answer Cspace(const Json& obstacles, const Json& robot, double rx, double ry) {
  const Json body = {{"obstacles", obstacles}, {"robot", robot}, {"reference", {rx, ry}}};
  const ApiResponse r = Api().Handle({"POST", "/v1/cspace/2d", body.dump()});
  Answer a;
  a.status = r.status;
  const Json j = Json::parse(r.body);
  if (r.status != 200) {
    a.code = j.value("code", "");
    return a;
  }
  a.area = j["area"].get<double>();
  for (const Json& p : j["obstacles"]) {
    for (const Json& v : p["outer"]) {
      a.min_x = std::min(a.min_x, v[0].get<double>());
      a.min_y = std::min(a.min_y, v[1].get<double>());
    }
  }
  return a;
}

TEST(FarScene, CobstaclesTranslateWithTheScene2d) {
  std::mt19937_64 rng(20261216);
  for (int scene = 0; scene < 12; ++scene) {
    SCOPED_TRACE("seed 20261216, scene " + std::to_string(scene));
    Json obstacles = Json::array();
    for (int k = 0; k < 4; ++k) obstacles.push_back(Star(rng, 6.0 * k, 3.0 * (k % 2), 2.0, 9));
    const Json robot = Star(rng, 0, 0, 0.6, 5);
    const Answer base = Cspace(obstacles, robot, 0.3, -0.2);
    ASSERT_EQ(base.status, 200);
    ASSERT_GT(base.area, 0);
    // The obstacles moved by (t, -t), or the reference by (t, -t) (the robot
    // held that far from its frame's origin): either moves the C-obstacles by
    // (t, -t).
    for (const bool move_reference : {false, true}) {
      for (const double t : {1e6, 1e9, 1e12, 1e14, 1e16}) {
        SCOPED_TRACE((move_reference ? "reference" : "obstacles") + std::string(" moved by ") +
                     std::to_string(t));
        Json moved = Json::array();
        for (const Json& o : obstacles) moved.push_back(move_reference ? o : Shifted(o, t, -t));
        const Answer far = move_reference ? Cspace(obstacles, robot, 0.3 + t, -0.2 - t)
                                          : Cspace(moved, robot, 0.3, -0.2);
        if (far.status == 422) {
          EXPECT_EQ(far.code, "precision_exceeded");
          EXPECT_GE(t, 1e13) << "refused a scene the scale limit allows";
          continue;
        }
        ASSERT_EQ(far.status, 200);
        EXPECT_LT(t, 1e14) << "accepted a scene the scale limit refuses";
        // Vertices move by t to within the doubles' spacing there; the area
        // changes at most by that spacing times the perimeter (< 200 here).
        const double ulp = std::nextafter(t, INFINITY) - t;
        EXPECT_NEAR(far.min_x - t, base.min_x, 4 * ulp);
        EXPECT_NEAR(far.min_y + t, base.min_y, 4 * ulp);
        EXPECT_NEAR(far.area, base.area, 200 * 4 * ulp + 1e-9 * base.area);
      }
    }
  }
}

TEST(FarScene, CobstaclesTranslateWithTheScene3d) {
  const Json cube = {
      {"vertices",
       {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}}}};
  const Json tet = {{"vertices", {{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}}}};
  // The obstacle moved by t (x) and -t (z), with the reference by as much, or
  // only the reference moved (the case: the robot held far from its
  // frame's origin).
  auto cspace = [&](double t, bool only_reference, int* status, std::string* code) {
    Json moved = cube;
    if (!only_reference) {
      for (Json& v : moved["vertices"]) v = {v[0].get<double>() + t, v[1], v[2].get<double>() - t};
    }
    const Json body = {{"obstacles", {moved}}, {"robot", tet}, {"reference", {0.25 + t, 0.25, -t}}};
    const ApiResponse r = Api().Handle({"POST", "/v1/cspace/3d", body.dump()});
    *status = r.status;
    const Json j = Json::parse(r.body);
    *code = j.value("code", "");
    return r.status == 200 ? j["obstacles"][0]["volume"].get<double>() : 0.0;
  };
  int status = 0;
  std::string code;
  const double base = cspace(0, false, &status, &code);
  ASSERT_EQ(status, 200);
  ASSERT_GT(base, 1.0);  // it contains the cube
  for (const double t : {1e6, 1e9, 1e12}) {
    const double v = cspace(t, false, &status, &code);
    ASSERT_EQ(status, 200) << t;
    // Surface (< 10) times the vertices' rounding at t.
    const double ulp = std::nextafter(t, INFINITY) - t;
    EXPECT_NEAR(v, base, 10 * 4 * ulp + 1e-12) << "translated by " << t;
    EXPECT_NEAR(cspace(t, true, &status, &code), base, 10 * 4 * ulp + 1e-12)
        << "reference at " << t;
  }
  for (const double t : {1e14, 1e16, 1e40}) {
    cspace(t, true, &status, &code);
    EXPECT_EQ(status, 422) << "reference at " << t;
    EXPECT_EQ(code, "precision_exceeded") << "reference at " << t;
  }
}

}  // namespace
}  // namespace cspace::server
