// Curved shapes through the request core: disks, capsules and rounded
// polygons in every 2D route, their errors' pointers, the "curved" member,
// and planning that never calls a colliding path free.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "admission.h"
#include "api_test_support.h"
#include "cspace/geometry/bspline_2d.h"
#include "cspace/geometry/curve_convolution_2d.h"
#include "cspace/server/api.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/metrics.h"
#include "cspace/server/scene_store.h"
#include "seed_curves.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;
constexpr double kPi = std::numbers::pi;

Json Ok(const Api& api, const std::string& path, const Json& body) {
  const ApiResponse r = api.Handle({"POST", path, body.dump()});
  EXPECT_EQ(r.status, 200) << path << ": " << r.body;
  return Json::parse(r.body);
}

// The first error pointer of a 422 answer.
std::string Pointer422(const std::string& path, const Json& body) {
  const ApiResponse r = Api().Handle({"POST", path, body.dump()});
  EXPECT_EQ(r.status, 422) << r.body;
  const Json p = Json::parse(r.body);
  return p["errors"].empty() ? "" : p["errors"][0]["pointer"].get<std::string>();
}

TEST(CurvedApi, DiskRobotCspaceIsTheOffsetWithinTheBound) {
  const Json body = {{"obstacles", {Box(0, 0, 1, 1)}}, {"robot", {{"disk", 0.25}}}};
  ExpectConforms("cspace2d.request.schema.json", body);
  const Json j = Ok(Api(), "/v1/cspace/2d", body);
  ExpectConforms("cspace2d.response.schema.json", j);
  ASSERT_TRUE(j.contains("curved"));
  EXPECT_EQ(j["curved"]["conservative"], true);
  // Default tolerance: 1e-6 of the shapes' extent, here [-0.25, 1] in x and y.
  EXPECT_DOUBLE_EQ(j["curved"]["tolerance"].get<double>(), 1.25e-6);
  const double bound = j["curved"]["bound"].get<double>();
  EXPECT_GT(bound, 0);
  EXPECT_LE(bound, 1.25e-6);
  // Steiner: 1 + 4 r + pi r^2 at most, at least; the polygon lies between.
  auto area = [](double r) { return 1 + 4 * r + kPi * r * r; };
  EXPECT_GE(j["area"].get<double>(), area(0.25));
  EXPECT_LE(j["area"].get<double>(), area(0.25 + bound));
}

TEST(CurvedApi, PolygonsOnlyHaveNoCurvedMember) {
  const Json j =
      Ok(Api(), "/v1/cspace/2d", {{"obstacles", {Box(0, 0, 1, 1)}}, {"robot", Box(0, 0, 1, 1)}});
  EXPECT_FALSE(j.contains("curved"));
}

TEST(CurvedApi, ShapesInTheMinkowskiRoute) {
  // Square (+) disk of radius 1: 1 + 4 + pi.
  const Json sum = Ok(Api(), "/v1/minkowski/2d",
                      {{"a", Box(0, 0, 1, 1)}, {"b", {{"disk", 1}}}, {"tolerance", 1e-4}});
  ExpectConforms("minkowski2d.response.schema.json", sum);
  EXPECT_GE(sum["area"].get<double>(), 5 + kPi);
  EXPECT_LE(sum["curved"]["bound"].get<double>(), 1e-4);
  // With reflect_b the disk about (3, 0) is -(3, 0) away: the sum's box
  // spans x in [-4 - bound, -1 + bound].
  const Json refl = Ok(Api(), "/v1/minkowski/2d",
                       {{"a", Box(0, 0, 1, 1)},
                        {"b", {{"disk", 1}, {"center", {3, 0}}}},
                        {"reflect_b", true},
                        {"tolerance", 1e-4}});
  double x0 = INFINITY, x1 = -INFINITY;
  for (const Json& p : refl["polygons"][0]["outer"]) {
    x0 = std::min(x0, p[0].get<double>());
    x1 = std::max(x1, p[0].get<double>());
  }
  EXPECT_LE(x0, -4.0);
  EXPECT_GE(x0, -4.0 - 1e-4);
  EXPECT_GE(x1, -1.0);
  EXPECT_LE(x1, -1.0 + 1e-4);
  // Capsule (+) capsule: both curved, the tolerance shared.
  const Json caps = Ok(Api(), "/v1/minkowski/2d",
                       {{"a", {{"capsule", {{0, 0}, {2, 0}}}, {"radius", 0.5}}},
                        {"b", {{"capsule", {{0, 0}, {0, 2}}}, {"radius", 0.5}}},
                        {"tolerance", 1e-3}});
  // [0,2] x [0,2] square offset by 1: 4 + 8 + pi.
  EXPECT_GE(caps["area"].get<double>(), 12 + kPi);
  EXPECT_LE(caps["area"].get<double>(), 4 + 8 * 1.001 + kPi * 1.001 * 1.001);
  ExpectConforms(
      "minkowski2d.request.schema.json",
      Json{{"a", {{"polygon", Box(0, 0, 1, 1)}, {"radius", 0.5}}}, {"b", Box(0, 0, 1, 1)}});
}

// The area of a ring of {"line"} and {"arc"} pieces as the API writes them,
// computed here: the shoelace sum over the pieces' ends plus each arc's
// circular segment.
double PiecesArea(const Json& ring) {
  double twice = 0;
  auto end = [](const Json& piece, bool last) {
    if (piece.contains("line")) return piece["line"][last ? 1 : 0];
    const Json& a = piece["arc"];
    double t = a["start"].get<double>();
    if (last) t = a["end"].get<double>();
    const double r = a["radius"].get<double>();
    return Json{a["center"][0].get<double>() + r * std::cos(t),
                a["center"][1].get<double>() + r * std::sin(t)};
  };
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Json a = end(ring[i], false), b = end(ring[i], true);
    const Json next = end(ring[(i + 1) % ring.size()], false);
    twice += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
    twice +=
        b[0].get<double>() * next[1].get<double>() - next[0].get<double>() * b[1].get<double>();
    if (ring[i].contains("arc")) {
      const Json& arc = ring[i]["arc"];
      double sweep = arc["end"].get<double>() - arc["start"].get<double>();
      if (sweep <= 0) sweep += 2 * kPi;
      const double r = arc["radius"].get<double>();
      twice += r * r * (sweep - std::sin(sweep));
    }
  }
  return twice / 2;
}

TEST(CurvedApi, CurvesAnswerExactArcs) {
  // The L of 3 cells grown by 0.25: 3 + 8 r + (5 pi / 4 - 1) r^2; five
  // convex corners give five arcs, the six edges six lines.
  const Json l = {{"outer", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}};
  const Json body = {{"a", l}, {"b", {{"disk", 0.25}}}, {"curves", true}};
  ExpectConforms("minkowski2d.request.schema.json", body);
  const Json sum = Ok(Api(), "/v1/minkowski/2d", body);
  ExpectConforms("minkowski2d.response.schema.json", sum);
  const Json& curves = sum["curves"];
  EXPECT_EQ(curves["arcs"], 5);
  EXPECT_EQ(curves["lines"], 6);
  EXPECT_EQ(curves["line_rings"], 0);
  const double bound = curves["bound"].get<double>();
  EXPECT_LE(bound, 1e-12);
  auto area = [](double r) { return 3 + 8 * r + (5 * kPi / 4 - 1) * r * r; };
  const double got = PiecesArea(curves["polygons"][0]["outer"]);
  EXPECT_GE(got, area(0.25) * (1 - 1e-14));
  EXPECT_LE(got, area(0.25 + bound) * (1 + 1e-14));
  for (const Json& piece : curves["polygons"][0]["outer"]) {
    if (piece.contains("arc")) {
      EXPECT_GE(piece["arc"]["radius"].get<double>(), 0.25);
    }
  }
  // The disk first gives the same sum; the pieces read back as a shape.
  const Json flipped =
      Ok(Api(), "/v1/minkowski/2d", {{"a", {{"disk", 0.25}}}, {"b", l}, {"curves", true}});
  EXPECT_EQ(flipped["curves"]["arcs"], 5);
  EXPECT_EQ(flipped["stats"]["input_vertices"], Json({1, 6}));
  const Json again =
      Ok(Api(), "/v1/minkowski/2d",
         {{"a", curves["polygons"][0]}, {"b", Box(0, 0, 1, 1)}, {"tolerance", 1e-6}});
  // ... the same sum as the rounded polygon's, to the tolerances.
  const Json rounded =
      Ok(Api(), "/v1/minkowski/2d",
         {{"a", {{"polygon", l}, {"radius", 0.25}}}, {"b", Box(0, 0, 1, 1)}, {"tolerance", 1e-6}});
  EXPECT_NEAR(again["area"].get<double>(), rounded["area"].get<double>(), 1e-4);
  // Disk robot among obstacles: the C-space route too; polygons alone give
  // their own edges, bound 0.
  const Json cs = Ok(Api(), "/v1/cspace/2d",
                     {{"obstacles", {Box(0, 0, 1, 1), Box(1.2, 0, 2, 1)}},
                      {"robot", {{"disk", 0.25}}},
                      {"curves", true}});
  ExpectConforms("cspace2d.response.schema.json", cs);
  EXPECT_EQ(cs["curves"]["polygons"].size(), 1u);  // the two offsets overlap
  EXPECT_EQ(cs["curves"]["arcs"], 8);
  EXPECT_EQ(cs["curves"]["line_rings"], 0);
  // A capsule robot too: the unit box swept by the segment from (0, 0) to
  // (-1, 0) (the robot [0, 1] x {0} reflected), [-1, 1] x [0, 1], grown by
  // 0.25: four arcs and four lines, with the whole tolerance.
  const Json capsule = Ok(Api(), "/v1/cspace/2d",
                          {{"obstacles", {Box(0, 0, 1, 1)}},
                           {"robot", {{"capsule", {{0, 0}, {1, 0}}}, {"radius", 0.25}}},
                           {"tolerance", 1e-6},
                           {"curves", true}});
  ExpectConforms("cspace2d.response.schema.json", capsule);
  EXPECT_EQ(capsule["curves"]["arcs"], 4);
  EXPECT_EQ(capsule["curves"]["lines"], 4);
  EXPECT_EQ(capsule["curves"]["line_rings"], 0);
  EXPECT_LE(capsule["curves"]["bound"].get<double>(), 1e-12);
  const double swept = PiecesArea(capsule["curves"]["polygons"][0]["outer"]);
  EXPECT_NEAR(swept, 2 + 2 * (2 + 1) * 0.25 + kPi * 0.25 * 0.25, 1e-9);
  const Json exact = Ok(Api(), "/v1/minkowski/2d",
                        {{"a", Box(0, 0, 1, 1)}, {"b", Box(0, 0, 1, 1)}, {"curves", true}});
  ExpectConforms("minkowski2d.response.schema.json", exact);
  EXPECT_EQ(exact["curves"]["lines"], 4);
  EXPECT_EQ(exact["curves"]["bound"], 0.0);
  EXPECT_EQ(Pointer422("/v1/minkowski/2d", {{"a", l}, {"b", l}, {"curves", 1}}), "/curves");
}

TEST(CurvedApi, ErrorsNameTheField) {
  const Json square = Box(0, 0, 1, 1);
  auto cs = [&](const Json& obstacle, const Json& robot) {
    return Pointer422("/v1/cspace/2d", {{"obstacles", {square, obstacle}}, {"robot", robot}});
  };
  EXPECT_EQ(cs(square, {{"disk", -1}}), "/robot/disk");
  EXPECT_EQ(cs(square, {{"disk", 0}}), "/robot/disk");
  EXPECT_EQ(cs(square, {{"disk", 1}, {"centre", {0, 0}}}), "/robot/centre");
  EXPECT_EQ(cs(square, {{"circle", 1}}), "/robot");
  EXPECT_EQ(cs({{"capsule", {{0, 0}}}, {"radius", 1}}, square), "/obstacles/1/capsule");
  EXPECT_EQ(cs({{"capsule", {{0, 0}, {1, 1}}}}, square), "/obstacles/1/radius");
  EXPECT_EQ(cs({{"polygon", square}}, square), "/obstacles/1/radius");
  EXPECT_EQ(cs({{"polygon", square}, {"radius", 1e61}}, square), "/obstacles/1/radius");
  const Json bowtie = {{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}};
  EXPECT_EQ(cs({{"polygon", bowtie}, {"radius", 0.1}}, square), "/obstacles/1/polygon/outer/0");
  EXPECT_EQ(Pointer422("/v1/cspace/2d",
                       {{"obstacles", {square}}, {"robot", {{"disk", 1}}}, {"tolerance", -1}}),
            "/tolerance");
  // Doubles near 1e16 are 2 apart: a tolerance of 1e-3 cannot be kept there.
  const ApiResponse far = Api().Handle({"POST", "/v1/cspace/2d",
                                        Json{{"obstacles", {Box(1e16, 0, 1e16 + 64, 64)}},
                                             {"robot", {{"disk", 1}}},
                                             {"tolerance", 1e-3}}
                                            .dump()});
  ASSERT_EQ(far.status, 422) << far.body;
  const Json p = Json::parse(far.body);
  EXPECT_EQ(p["code"], "precision_exceeded");
  EXPECT_EQ(p["errors"][0]["pointer"], "/robot");
}

// The distance from p to the closed box [x0, x1] x [y0, y1].
double BoxDistance(double px, double py, const double b[4]) {
  const double dx = std::max({b[0] - px, 0.0, px - b[2]});
  const double dy = std::max({b[1] - py, 0.0, py - b[3]});
  return std::hypot(dx, dy);
}

// The distance from segment pq to the box, by dense sampling (the box is
// convex, so the distance along the segment is convex too: 1e-4 steps
// bound it well below the margins tested).
double SegmentBoxDistance(const Json& p, const Json& q, const double b[4]) {
  double d = INFINITY;
  for (int k = 0; k <= 10000; ++k) {
    const double t = k / 10000.0;
    const double x = p[0].get<double>() + t * (q[0].get<double>() - p[0].get<double>());
    const double y = p[1].get<double>() + t * (q[1].get<double>() - p[1].get<double>());
    d = std::min(d, BoxDistance(x, y, b));
  }
  return d;
}

TEST(CurvedApi, ADiskRobotThroughAGapOfItsDiameterIsBlocked) {
  // A wall at x in [4.5, 5.5] with a gap in y of width w about y = 5; a disk
  // robot of radius 0.5. Touching is collision: at w = 2r no path exists.
  const double r = 0.5, eps = 0.05;
  auto body = [&](double w, const char* search) {
    return Json{{"obstacles", {Box(4.5, -1, 5.5, 5 - w / 2), Box(4.5, 5 + w / 2, 5.5, 11)}},
                {"robot", {{"disk", r}}},
                {"start", {2, 5}},
                {"goal", {8, 5}},
                {"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}},
                {"resolution", eps / 4},
                {"tolerance", eps / 2},
                {"search", search}};
  };
  for (const char* search : {"astar", "any_angle", "exact"}) {
    const Json blocked = Ok(Api(), "/v1/plan/2d", body(2 * r, search));
    EXPECT_EQ(blocked["status"], "no_path") << search;
    ExpectConforms("plan2d.response.schema.json", blocked);
    // 2 r + 2 eps: the C-space gap is at least 2 eps - 2 (eps / 2) wide.
    const Json open = Ok(Api(), "/v1/plan/2d", body(2 * r + 2 * eps, search));
    ASSERT_EQ(open["status"], "found") << search;
    EXPECT_LE(open["curved"]["bound"].get<double>(), eps / 2);
    // The disk along the path keeps clear of both boxes.
    const double lower[4] = {4.5, -1, 5.5, 5 - r - eps};
    const double upper[4] = {4.5, 5 + r + eps, 5.5, 11};
    const Json& path = open["path"];
    for (std::size_t k = 1; k < path.size(); ++k) {
      EXPECT_GT(SegmentBoxDistance(path[k - 1], path[k], lower), r) << search << " " << k;
      EXPECT_GT(SegmentBoxDistance(path[k - 1], path[k], upper), r) << search << " " << k;
    }
  }
}

TEST(CurvedApi, ScenesTakeCurvedObstaclesAndRobots) {
  const SceneApi scenes("cspace-curved-scenes");
  ASSERT_TRUE(scenes.store);
  const Api& api = *scenes.api;
  const Json scene = {
      {"name", "round"},
      {"dimension", 2},
      {"obstacles",
       {{{"disk", 1}, {"center", {0, 0}}}, {{"capsule", {{4, -2}, {4, 2}}}, {"radius", 0.5}}}}};
  ExpectConforms("scene.request.schema.json", scene);
  const ApiResponse created = api.Handle({"POST", "/v1/scenes", scene.dump()});
  ASSERT_EQ(created.status, 201) << created.body;
  const std::string id = Json::parse(created.body)["id"];
  const Json cs = {{"robot", {{"disk", 0.5}}}, {"tolerance", 1e-5}};
  ExpectConforms("scene_cspace.request.schema.json", cs);
  const Json c = Ok(api, "/v1/scenes/" + id + "/cspace", cs);
  ExpectConforms("scene_cspace.response.schema.json", c);
  EXPECT_EQ(c["curved"]["tolerance"], 1e-5);
  EXPECT_LE(c["curved"]["bound"].get<double>(), 1e-5);
  // Disk of radius 1.5 and the capsule of radius 1: area pi 1.5^2 + 4 * 2 + pi.
  // At most the same shapes' areas with both radii grown by the bound.
  auto area = [](double b) {
    return kPi * (1.5 + b) * (1.5 + b) + 4 * 2 * (1 + b) + kPi * (1 + b) * (1 + b);
  };
  EXPECT_GE(c["area"].get<double>(), area(0));
  EXPECT_LE(c["area"].get<double>(), area(c["curved"]["bound"].get<double>()));
  // Another tolerance is another C-space, not the cached one.
  Json other = cs;
  other["tolerance"] = 1e-3;
  const Json c2 = Ok(api, "/v1/scenes/" + id + "/cspace", other);
  EXPECT_EQ(c2["stats"]["cache"], "miss");
  EXPECT_EQ(c2["curved"]["tolerance"], 1e-3);
  EXPECT_EQ(Ok(api, "/v1/scenes/" + id + "/cspace", cs)["stats"]["cache"], "hit");
  // As lines and exact arcs, from the cached C-space: the disk one circle,
  // the capsule two lines and two half circles; the area the exact one's.
  Json arcs_body = cs;
  arcs_body["curves"] = true;
  ExpectConforms("scene_cspace.request.schema.json", arcs_body);
  const Json arcs = Ok(api, "/v1/scenes/" + id + "/cspace", arcs_body);
  ExpectConforms("scene_cspace.response.schema.json", arcs);
  EXPECT_EQ(arcs["stats"]["cache"], "hit");
  EXPECT_EQ(arcs["curves"]["arcs"], 3);
  EXPECT_EQ(arcs["curves"]["lines"], 2);
  EXPECT_EQ(arcs["curves"]["line_rings"], 0);
  double pieces_area = 0;
  for (const Json& p : arcs["curves"]["polygons"]) pieces_area += PiecesArea(p["outer"]);
  EXPECT_GE(pieces_area, area(0) * (1 - 1e-14));
  EXPECT_LE(pieces_area, area(arcs["curves"]["bound"].get<double>()) * (1 + 1e-14));
  EXPECT_LE(arcs["curves"]["bound"].get<double>(), 1e-12);
  // Point queries, over the exact arcs (the polygons' tolerance is 1e-5):
  // 1.5 from the disk's centre is contact (inside or on); 1.5 + 1e-9 is
  // outside, at 1e-9; 1.5 - 1e-9 inside; the capsule's end cap likewise.
  const Json q =
      Ok(api, "/v1/scenes/" + id + "/query",
         {{"robot", {{"disk", 0.5}}},
          {"tolerance", 1e-5},
          {"points",
           {{1.5, 0}, {0, -1.5}, {1.5 + 1e-9, 0}, {0, 1.5 - 1e-9}, {4, 2.99999}, {4, 3 + 1e-9}}}});
  EXPECT_EQ(q["inside"], Json({true, true, false, true, true, false}));
  EXPECT_NEAR(q["distance"][2].get<double>(), 1e-9, 1e-12);
  EXPECT_NEAR(q["distance"][5].get<double>(), 1e-9, 1e-12);
  // A scene with a bad curved obstacle is refused before it is stored.
  const Json bad = {{"name", "bad"}, {"dimension", 2}, {"obstacles", {{{"disk", -2}}}}};
  const ApiResponse refused = api.Handle({"POST", "/v1/scenes", bad.dump()});
  EXPECT_EQ(refused.status, 422);
  EXPECT_EQ(Json::parse(refused.body)["errors"][0]["pointer"], "/obstacles/0/disk");
  // The picture draws the curved obstacles exactly: the disk as a circle,
  // the capsule as its segment stroked 2 r wide with round caps.
  const ApiResponse svg = api.Handle({"GET", "/v1/scenes/" + id + "/render.svg", ""});
  EXPECT_EQ(svg.status, 200);
  EXPECT_NE(svg.body.find("<circle fill=\"#888\" cx=\"0\" cy=\"-0\" r=\"1\"/>"), std::string::npos)
      << svg.body;
  EXPECT_NE(svg.body.find("stroke-linecap=\"round\" stroke-width=\"1\" d=\"M4,2 L4,-2\""),
            std::string::npos)
      << svg.body;
  // With the robot, the C-obstacles are drawn with their exact arcs: the
  // disk of radius 1.5 as two half circles, the capsule of radius 1 as two
  // lines and two half circles, all counter-clockwise (SVG's sweep flag 0
  // in its y-down frame), and no polygon's chords.
  ApiRequest with_robot{"GET", "/v1/scenes/" + id + "/render.svg", ""};
  with_robot.query = {{"robot", cs["robot"].dump()}};
  const ApiResponse pictured = api.Handle(with_robot);
  ASSERT_EQ(pictured.status, 200);
  const std::size_t group = pictured.body.find("<g id=\"c-obstacles\">");
  ASSERT_NE(group, std::string::npos) << pictured.body;
  const std::string drawn = pictured.body.substr(group, pictured.body.find("</g>", group) - group);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = drawn.find(what); at != std::string::npos;
         at = drawn.find(what, at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count("<path"), 2) << drawn;
  EXPECT_EQ(count("A1.5,1.5 0 0 0 "), 2) << drawn;
  EXPECT_EQ(count("A1,1 0 0 0 "), 2) << drawn;
  EXPECT_EQ(count(" L"), 2) << drawn;
}

}  // namespace
}  // namespace cspace::server

namespace cspace::server {
namespace {

// A ring of pieces: a disk of radius r about (cx, cy) as one arc.
Json ArcDisk(double cx, double cy, double r) {
  return {{"outer", {{{"arc", {{"center", {cx, cy}}, {"radius", r}, {"start", 0}, {"end", 0}}}}}}};
}

// A stadium from lines and two half-circle arcs: [0, 4] x [0, 2] with round ends.
Json Stadium() {
  return {
      {"outer",
       {{{"line", {{1, 0}, {3, 0}}}},
        {{"arc", {{"center", {3, 1}}, {"radius", 1}, {"start", -kPi / 2}, {"end", kPi / 2}}}},
        {{"line", {{3, 2}, {1, 2}}}},
        {{"arc", {{"center", {1, 1}}, {"radius", 1}, {"start", kPi / 2}, {"end", 3 * kPi / 2}}}}}}};
}

TEST(CurvedApi, RingsOfPiecesInEveryRoute) {
  // An arc disk obstacle and a disk robot: the C-obstacle holds the disk of
  // the summed radii and lies within the bound of it.
  const Json body = {
      {"obstacles", {ArcDisk(5, 5, 1)}}, {"robot", {{"disk", 0.5}}}, {"tolerance", 1e-4}};
  ExpectConforms("cspace2d.request.schema.json", body);
  const Json j = Ok(Api(), "/v1/cspace/2d", body);
  ExpectConforms("cspace2d.response.schema.json", j);
  EXPECT_EQ(j["curved"]["conservative"], true);
  const double bound = j["curved"]["bound"].get<double>();
  EXPECT_LE(bound, 1e-4);
  EXPECT_GE(j["area"].get<double>(), kPi * 1.5 * 1.5);
  EXPECT_LE(j["area"].get<double>(), kPi * std::pow(1.5 + bound, 2));
  // The stadium (lines and arcs) as a Minkowski summand with a unit square.
  const Json sum = Ok(Api(), "/v1/minkowski/2d",
                      {{"a", Stadium()}, {"b", Box(0, 0, 1, 1)}, {"tolerance", 1e-5}});
  ExpectConforms("minkowski2d.response.schema.json", sum);
  // Convex K (+) the unit square has area A(K) + w_x(K) + w_y(K) + 1: the
  // stadium's area 4 + pi and widths 4 and 2 give 11 + pi. Within the bound b
  // of it, the answer is inside the sum grown by b: at most the area plus its
  // perimeter (8 + 2 pi) times b plus pi b^2.
  const double b = sum["curved"]["bound"].get<double>();
  EXPECT_LE(b, 1e-5);
  EXPECT_GE(sum["area"].get<double>(), 11 + kPi);
  EXPECT_LE(sum["area"].get<double>(), 11 + kPi + (8 + 2 * kPi) * b + kPi * b * b);
  // A B-spline robot (a cubic blob given clockwise: reversed) in a plan, and a
  // rounded curved obstacle.
  const Json blob = {
      {"outer",
       {{{"bspline",
          {{"degree", 3},
           {"knots", {0, 0, 0, 0, 1, 2, 3, 3, 3, 3}},
           {"points",
            {{0.3, 0}, {0.3, -0.3}, {-0.3, -0.3}, {-0.3, 0.3}, {0.3, 0.3}, {0.3, 0}}}}}}}}};
  const Json plan = {{"obstacles", {{{"polygon", ArcDisk(5, 5, 1)}, {"radius", 0.25}}}},
                     {"robot", blob},
                     {"start", {1, 5}},
                     {"goal", {9, 5}},
                     {"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}},
                     {"resolution", 0.1},
                     {"search", "exact"}};
  ExpectConforms("plan2d.request.schema.json", plan);
  const Json found = Ok(Api(), "/v1/plan/2d", plan);
  ExpectConforms("plan2d.response.schema.json", found);
  ASSERT_EQ(found["status"], "found");
  // The blob holds the disk of radius 0.1 about its reference (its curve
  // stays 0.248 or more from it, by 10^4 de Boor samples, and winds around
  // it), so along the path the reference keeps over 1.25 + 0.1 from the
  // obstacle's centre (checked at each vertex and edge midpoint).
  const Json& path = found["path"];
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_GT(std::hypot(path[k][0].get<double>() - 5, path[k][1].get<double>() - 5), 1.35);
    if (k == 0) continue;
    const double mx = (path[k][0].get<double>() + path[k - 1][0].get<double>()) / 2;
    const double my = (path[k][1].get<double>() + path[k - 1][1].get<double>()) / 2;
    EXPECT_GT(std::hypot(mx - 5, my - 5), 1.35);
  }
}

// A picture draws a cubic B-spline obstacle as SVG's cubic Bezier
// segments (one per knot span), not as chords, and an arc piece as an arc.
TEST(CurvedApi, PicturesDrawCurvedRingsExactly) {
  const SceneApi scenes("cspace-curved-picture");
  ASSERT_TRUE(scenes.store);
  const Json blob = {{"outer",
                      {{{"bspline",
                         {{"degree", 3},
                          {"knots", {0, 0, 0, 0, 1, 2, 3, 3, 3, 3}},
                          {"points", {{3, 0}, {3, 3}, {-3, 3}, {-3, -3}, {3, -3}, {3, 0}}}}}}}}};
  const Json scene = {{"name", "blob"}, {"dimension", 2}, {"obstacles", {blob, Stadium()}}};
  const ApiResponse created = scenes.api->Handle({"POST", "/v1/scenes", scene.dump()});
  ASSERT_EQ(created.status, 201) << created.body;
  const std::string id = Json::parse(created.body)["id"];
  const ApiResponse svg = scenes.api->Handle({"GET", "/v1/scenes/" + id + "/render.svg", ""});
  ASSERT_EQ(svg.status, 200);
  const std::size_t group = svg.body.find("<g id=\"obstacles\">");
  ASSERT_NE(group, std::string::npos) << svg.body;
  const std::string drawn = svg.body.substr(group, svg.body.find("</g>", group) - group);
  std::size_t cubics = 0, arcs = 0, lines = 0;
  for (char ch : drawn) cubics += ch == 'C', arcs += ch == 'A', lines += ch == 'L';
  EXPECT_EQ(cubics, 3) << drawn;
  EXPECT_EQ(arcs, 2) << drawn;   // the stadium's two half circles
  EXPECT_EQ(lines, 2) << drawn;  // and its two lines
}

// A ring of one B-spline piece, as the API takes it.
Json SplineRing(const geometry::BSpline2& c) {
  Json points = Json::array();
  for (const geometry::Point2& p : c.points) points.push_back({p.x, p.y});
  Json spline = {{"degree", c.degree}, {"knots", c.knots}, {"points", points}};
  if (!c.weights.empty()) spline["weights"] = c.weights;
  return {{"outer", {{{"bspline", spline}}}}};
}

// The seed's eight methods through /v1/minkowski/2d, on the ellipse
// (2 cos t, 3 sin t) (+) the unit disk: the convolution is the ellipse's
// offset by 1. Each answer is one closed B-spline within the method's
// estimate, its ends exact convolution points, and its points at 1 from the
// ellipse: to within the distance tolerance for the methods that take it,
// and for LRC, TMC and SRC (on the circle about the ellipse's points, their
// normal up to phi off: between the tangent line at r cos phi and r) to
// within 1 - cos(tolerance).
TEST(CurvedApi, ConvolutionByEveryMethod) {
  const Json a = SplineRing(testing::Ellipse({0, 0}, 2, 3));
  const Json b = {{"disk", 1}};
  for (const char* method : {"ctc", "lsc", "bic", "hic", "qac", "lrc", "tmc", "src"}) {
    geometry::CurveMethod m{};
    ASSERT_TRUE(geometry::ParseCurveMethod(method, &m));
    const bool distance = geometry::MeasureApplies(m, geometry::CurveErrorMeasure::kDistance);
    const double tolerance = distance ? 1e-3 : 2 * kPi / 180;
    const Json body = {
        {"a", a}, {"b", b}, {"convolution", {{"method", method}, {"tolerance", tolerance}}}};
    ExpectConforms("minkowski2d.request.schema.json", body);
    const Json r = Ok(Api(), "/v1/minkowski/2d", body);
    ExpectConforms("minkowski2d.response.schema.json", r);
    const Json& c = r["convolution"];
    EXPECT_EQ(c["method"], method);
    EXPECT_EQ(c["measure"], distance ? "distance" : "normal_deviation");
    EXPECT_LE(c["error"].get<double>(), tolerance) << method;
    EXPECT_EQ(c["conservative"], false);
    ASSERT_EQ(c["curves"].size(), 1u) << method;
    geometry::BSpline2 curve;
    const Json& s = c["curves"][0]["bspline"];
    curve.degree = s["degree"];
    curve.knots = s["knots"].get<std::vector<double>>();
    for (const Json& p : s["points"]) curve.points.push_back({p[0], p[1]});
    if (s.contains("weights")) curve.weights = s["weights"].get<std::vector<double>>();
    EXPECT_EQ(c["control_points"], curve.points.size());
    const geometry::Point2 first = curve.points.front(), last = curve.points.back();
    EXPECT_LT(std::hypot(first.x - last.x, first.y - last.y), 1e-9) << method;
    EXPECT_NEAR(testing::EllipseDistance(first, 2, 3), 1, 1e-9) << method;
    const double within = distance ? tolerance : 1 - std::cos(tolerance);
    double worst = 0;
    const double t0 = curve.knots.front(), t1 = curve.knots.back();
    for (int k = 0; k <= 1024; ++k) {
      const geometry::Point2 q = geometry::Evaluate(curve, t0 + (t1 - t0) * k / 1024);
      worst = std::max(worst, std::fabs(testing::EllipseDistance(q, 2, 3) - 1));
    }
    EXPECT_LE(worst, within) << method;
  }
}

TEST(CurvedApi, ConvolutionErrorsNameTheField) {
  const Json a = SplineRing(testing::Ellipse({0, 0}, 2, 3));
  auto with = [&](Json convolution, Json b = {{"disk", 1}}) {
    return Pointer422("/v1/minkowski/2d",
                      {{"a", a}, {"b", std::move(b)}, {"convolution", std::move(convolution)}});
  };
  EXPECT_EQ(with({{"method", "xyz"}}), "/convolution/method");
  EXPECT_EQ(with({{"tolerance", 1e-3}}), "/convolution/method");
  EXPECT_EQ(with({{"method", "tmc"}, {"measure", "distance"}}), "/convolution/measure");
  EXPECT_EQ(with({{"method", "lsc"}, {"measure", "angle"}}), "/convolution/measure");
  EXPECT_EQ(with({{"method", "lsc"}, {"tolerance", 0}}), "/convolution/tolerance");
  EXPECT_EQ(with({{"method", "lsc"}, {"extra", 1}}), "/convolution/extra");
  EXPECT_EQ(with(true), "/convolution");
  EXPECT_EQ(with({{"method", "lsc"}}, {{"polygon", Box(0, 0, 1, 1)}, {"radius", 0.5}}),
            "/b/radius");
}

TEST(CurvedApi, RingErrorsNameThePiece) {
  const Json square = Box(0, 0, 1, 1);
  auto cs = [&](const Json& obstacle) {
    return Pointer422("/v1/cspace/2d", {{"obstacles", {square, obstacle}}, {"robot", square}});
  };
  // A gap: the stadium with its second line moved up.
  Json gap = Stadium();
  gap["outer"][2]["line"] = {{3, 2.5}, {1, 2}};
  EXPECT_EQ(cs(gap), "/obstacles/1/outer/2");
  Json knots = {
      {"outer",
       {{{"bspline",
          {{"degree", 2}, {"knots", {0, 1, 0}}, {"points", {{0, 0}, {1, 1}, {0, 0}}}}}}}}};
  EXPECT_EQ(cs(knots), "/obstacles/1/outer/0");
  EXPECT_EQ(cs({{"outer", {{{"arc", {{"center", {0, 0}}, {"radius", 1}}}}}}}),
            "/obstacles/1/outer/0/arc/start");
  EXPECT_EQ(cs({{"outer", {{{"curve", 1}}}}}), "/obstacles/1/outer/0");
  EXPECT_EQ(cs({{"outer", {{{"line", {{0, 0}}}}}}}), "/obstacles/1/outer/0/line");
  EXPECT_EQ(cs({{"polygon", {{"outer", {{{"bspline", {{"degree", 0}}}}}}}}, {"radius", 1}}),
            "/obstacles/1/polygon/outer/0/bspline/degree");
}

// A sum whose memory grant finds the budget held by others for the whole
// wait: 503 overloaded with Retry-After, and every byte given back. A star of
// 100 sharp tips rounded by 1 at tolerance 1e-8 asks for about 20 MB for its
// offset curve; another computation holds 60 of the 64 MB.
TEST(CurvedApi, ASumRefusedItsMemoryIsA503Overloaded) {
  BusyMemoryApi busy;
  const Api& api = *busy.api;
  Json star = Json::array();
  for (int k = 0; k < 200; ++k) {
    const double r = k % 2 == 0 ? 1.0 : 0.3, t = k * std::numbers::pi / 100;
    star.push_back({r * std::cos(t), r * std::sin(t)});
  }
  const Json body = {{"obstacles", {{{"polygon", {{"outer", star}}}, {"radius", 1}}}},
                     {"robot", {{"disk", 0.01}, {"center", {0, 0}}}},
                     {"tolerance", 1e-8}};
  const ApiResponse r = api.Handle({"POST", "/v1/cspace/2d", body.dump()});
  EXPECT_EQ(r.status, 503) << r.body;
  EXPECT_EQ(Json::parse(r.body).value("code", ""), "overloaded");
  EXPECT_NE(std::find(r.headers.begin(), r.headers.end(),
                      std::pair<std::string, std::string>{"Retry-After", "1"}),
            r.headers.end());
  EXPECT_EQ(busy.admission.memory_in_use(), BusyMemoryApi::kOthers);
  busy.FreeTheOthers();
  // Alone, the same request may grow past the budget and is answered.
  const ApiResponse alone = api.Handle({"POST", "/v1/cspace/2d", body.dump()});
  EXPECT_EQ(alone.status, 200) << alone.body.substr(0, 300);
  EXPECT_EQ(busy.admission.memory_in_use(), 0u);
}

}  // namespace
}  // namespace cspace::server
