// POST /v1/cspace/grid and /v1/minkowski/implicit through the request core:
// the planner's independent footprint dilation as the oracle for occupancy
// grids, analytic spheres, Wang's Fig. 8 (c) against the direct loop, the
// contract, and errors that name the member.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>

#include "api_test_support.h"
#include "cspace/geometry/grid_mesh.h"
#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/volume_translation.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/ros_map.h"
#include "cspace/server/api.h"
#include "cspace/server/base64.h"
#include "cspace/server/json_codec_grid.h"

namespace cspace::server {
namespace {

using Json = nlohmann::json;
namespace gm = cspace::geometry;

ApiResponse Post(const std::string& path, const Json& body) {
  return Api().Handle({"POST", path, body.dump()});
}

// The body as CBOR (byte strings stay bytes).
ApiResponse PostCbor(const std::string& path, const Json& body) {
  const std::vector<std::uint8_t> cbor = Json::to_cbor(body);
  ApiRequest request{"POST", path, std::string(cbor.begin(), cbor.end())};
  request.content_type = "application/cbor";
  return Api().Handle(request);
}

Json Ok(const std::string& path, const Json& body, const std::string& schema) {
  ExpectConforms(schema + ".request.schema.json", body);
  const ApiResponse r = Post(path, body);
  EXPECT_EQ(r.status, 200) << path << ": " << r.body.substr(0, 300);
  const Json j = Json::parse(r.body);
  if (r.status == 200) ExpectConforms(schema + ".response.schema.json", j);
  return j;
}

// The first error's pointer and the code of a 422.
std::pair<std::string, std::string> Unprocessable(const std::string& path, const Json& body) {
  const ApiResponse r = Post(path, body);
  EXPECT_EQ(r.status, 422) << r.body;
  const Json p = Json::parse(r.body);
  const std::string pointer =
      p.contains("errors") && !p["errors"].empty() ? p["errors"][0].value("pointer", "") : "";
  return {pointer, p.value("code", "")};
}

// The answer's cells, bit n of the decoded bytes per cell n.
std::vector<bool> Cells(const Json& answer) {
  std::size_t bad = 0;
  const auto bytes = Base64Decode(answer["cells"].get<std::string>(), &bad);
  EXPECT_TRUE(bytes.has_value());
  std::vector<bool> out;
  for (std::size_t n = 0; n < bytes->size() * 8; ++n) {
    out.push_back((static_cast<unsigned char>((*bytes)[n >> 3]) >> (n & 7)) & 1u);
  }
  return out;
}

// A random map and footprint: the answer equals planner::DilateByOffsets, a
// separate implementation (cells off the map blocked on both sides).
TEST(GridApi, OccupancyRowsMatchThePlannersFootprintDilation) {
  std::mt19937 rng(42);
  const int w = 150, h = 70;
  std::vector<std::string> rows(h, std::string(w, '.'));
  std::bernoulli_distribution wall(0.03);
  for (auto& row : rows) {
    for (char& c : row) c = wall(rng) ? '@' : '.';
  }
  std::vector<std::pair<int, int>> offsets;
  Json cells = Json::array();
  for (int dy = -3; dy <= 2; ++dy) {
    for (int dx = -9; dx <= 10; ++dx) {
      if ((dx + dy) % 3 == 0) continue;
      offsets.push_back({dx, dy});
      cells.push_back({dx, dy});
    }
  }
  const Json body = {{"frame", {{"origin", {0, 0}}, {"cell", 1}, {"size", {w, h}}}},
                     {"obstacle", {{"rows", rows}}},
                     {"robot", {{"cells", cells}}},
                     {"outside", "blocked"},
                     {"encoding", "rows"}};
  const Json j = Ok("/v1/cspace/grid", body, "cspacegrid");
  const auto map = planner::GridFromRows(w, h, rows, 1 << 20);
  ASSERT_TRUE(map.ok());
  const planner::OccupancyGrid oracle = planner::DilateByOffsets(map.value(), offsets);
  std::size_t blocked = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      ASSERT_EQ(j["cells"][y].get<std::string>()[x] == '@', oracle.Blocked(x, y)) << x << " " << y;
      blocked += oracle.Blocked(x, y);
    }
  }
  EXPECT_EQ(j["occupied"], blocked);
  EXPECT_EQ(j["robot"]["form"], "cells");
  // The same map as a Moving AI file answers the same cells.
  std::string text =
      "type octile\nheight " + std::to_string(h) + "\nwidth " + std::to_string(w) + "\nmap\n";
  for (const auto& row : rows) text += row + "\n";
  Json from_file = body;
  from_file["obstacle"] = {{"movingai", text}};
  EXPECT_EQ(Ok("/v1/cspace/grid", from_file, "cspacegrid")["cells"], j["cells"]);
  // A bad character is named by its line.
  text[text.find("map\n") + 4 + 3] = '?';
  from_file["obstacle"] = {{"movingai", text}};
  const ApiResponse bad = Post("/v1/cspace/grid", from_file);
  EXPECT_EQ(bad.status, 422);
  EXPECT_NE(bad.body.find("line 5"), std::string::npos) << bad.body;
  EXPECT_NE(bad.body.find("/obstacle/movingai"), std::string::npos) << bad.body;
}

// A sphere obstacle and a sphere robot in 3D: the cells meeting the exact
// sum, a ball of the summed radii about c1 - c2, are all set, and no set
// cell's centre lies beyond 3 half cell diagonals of it (volume_translation.h).
TEST(GridApi, SpheresSumToTheSphereOfSummedRadii) {
  const Json body = {
      {"frame", {{"origin", {-1, -1, -1}}, {"cell", 0.05}, {"size", {40, 40, 40}}}},
      {"obstacle", {{"solid", {{"sphere", {{"center", {0.2, 0, 0}}, {"radius", 0.3}}}}}}},
      {"robot", {{"solid", {{"sphere", {{"center", {-0.1, 0.1, 0}}, {"radius", 0.2}}}}}}}};
  const Json j = Ok("/v1/cspace/grid", body, "cspacegrid");
  const std::vector<bool> cells = Cells(j);
  std::size_t set = 0;
  const double bound = 0.5 + 3 * 0.5 * 0.05 * std::sqrt(3.0);
  for (int k = 0; k < 40; ++k) {
    for (int jj = 0; jj < 40; ++jj) {
      for (int i = 0; i < 40; ++i) {
        const std::size_t n = i + 40 * (jj + 40 * std::size_t(k));
        set += cells[n];
        // Distance from the sum's centre (0.3, -0.1, 0) to the cell's box.
        const auto gap = [](double c, double lo) { return std::max({lo - c, 0.0, c - lo - 0.05}); };
        const double dx = gap(0.3, -1 + i * 0.05), dy = gap(-0.1, -1 + jj * 0.05),
                     dz = gap(0.0, -1 + k * 0.05);
        if (std::sqrt(dx * dx + dy * dy + dz * dz) < 0.5 - 1e-9) {
          ASSERT_TRUE(cells[n]) << i << " " << jj << " " << k;
        }
        const double cx = -1 + (i + 0.5) * 0.05 - 0.3, cy = -1 + (jj + 0.5) * 0.05 + 0.1,
                     cz = -1 + (k + 0.5) * 0.05;
        if (cells[n]) {
          ASSERT_LE(std::sqrt(cx * cx + cy * cy + cz * cz), bound + 1e-9) << i << " " << jj;
        }
      }
    }
  }
  EXPECT_EQ(j["occupied"], set);
  EXPECT_DOUBLE_EQ(j["volume"].get<double>(), set * 0.05 * 0.05 * 0.05);
}

// Wang's Fig. 8 (c): G surface (+) the sphere x^2 + y^2 + z^2 <= 0.0025 on 50^3
// over [-1, 0]^3, against the library's direct loop (Fig. 7).
TEST(GridApi, WangFigure8GSurfaceAndSphere) {
  const Json body = {{"frame", {{"origin", {-1, -1, -1}}, {"cell", 0.02}, {"size", {50, 50, 50}}}},
                     {"a", {{"periodic", {{"family", "G"}}}}},
                     {"b", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.05}}}}}};
  const Json j = Ok("/v1/minkowski/implicit", body, "minkowskiimplicit");
  const gm::GridFrame f{{-1, -1, -1}, 0.02, 50, 50, 50};
  const auto G =
      gm::ImplicitSolid::Periodic(gm::PeriodicFamilyTerms(gm::PeriodicFamily::kG, 1, 4, 3));
  const auto a = gm::RasterizeConservative(G, f, {});
  const auto robot = gm::ImplicitSolid::Reflected(gm::ImplicitSolid::Intersection(
      gm::ImplicitSolid::Sphere({0, 0, 0}, 0.05), gm::ImplicitSolid::Box({-1, -1, -1}, {0, 0, 0})));
  const auto offsets = gm::ConservativeOffsets(robot, 0.02, 3, 1 << 20, {});
  const auto direct = gm::DilateDirect(a.value(), offsets.value(), gm::Outside::kFree, {});
  EXPECT_EQ(j["occupied"], direct.value().Count());
  EXPECT_EQ(j["stats"]["obstacle_cells"], a.value().Count());
  EXPECT_LT(j["occupied"].get<std::size_t>(), f.Cells());
}

// format obj: a closed mesh of the set cells (every edge in two triangles),
// by marching cubes.
TEST(GridApi, ObjIsTheBoundaryMesh) {
  const Json body = {
      {"frame", {{"origin", {-1, -1, -1}}, {"cell", 0.1}, {"size", {20, 20, 20}}}},
      {"obstacle", {{"solid", {{"box", {{"min", {-0.3, -0.3, -0.3}}, {"max", {0.3, 0.3, 0.3}}}}}}}},
      {"robot", {{"cells", {{0, 0, 0}}}}},
      {"format", "obj"}};
  const ApiResponse r = Post("/v1/cspace/grid", body);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 200);
  EXPECT_EQ(r.content_type, "model/obj");
  std::size_t vertices = 0, faces = 0;
  std::map<std::pair<int, int>, int> edges;
  std::istringstream in(r.body);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) ++vertices;
    if (line.rfind("f ", 0) == 0) {
      ++faces;
      int a, b, c;
      ASSERT_EQ(std::sscanf(line.c_str(), "f %d %d %d", &a, &b, &c), 3);
      ++edges[{a, b}], ++edges[{b, c}], ++edges[{c, a}];
    }
  }
  EXPECT_GT(faces, 100u);
  EXPECT_GT(vertices, 50u);
  for (const auto& [e, n] : edges) ASSERT_EQ(edges.count({e.second, e.first}), 1u);
  // It is MarchingCubes' mesh of the answer's cells.
  Json as_json = body;
  as_json.erase("format");
  std::size_t bad = 0;
  const auto bytes =
      Base64Decode(Ok("/v1/cspace/grid", as_json, "cspacegrid")["cells"].get<std::string>(), &bad);
  ASSERT_TRUE(bytes.has_value());
  const gm::BitGrid grid =
      gm::BitGrid::FromPackedBytes(gm::GridFrame{{-1, -1, -1}, 0.1, 20, 20, 20}, *bytes);
  const gm::TriangleMesh mesh = gm::MarchingCubes(grid, 1 << 20).value();
  EXPECT_EQ(faces, mesh.triangles.size());
  EXPECT_EQ(vertices, mesh.vertices.size());
  Json flat = body;
  flat["frame"] = {{"origin", {-1, -1}}, {"cell", 0.1}, {"size", {20, 20}}};
  flat["robot"] = {{"cells", {{0, 0}}}};
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", flat).first, "/format");
}

// The cells of the SVG group `id`: its rectangles' widths in cells, summed.
std::size_t SvgCells(const std::string& svg, const std::string& id, double cell) {
  const std::size_t begin = svg.find("<g id=\"" + id + "\"");
  const std::size_t end = svg.find("</g>", begin);
  std::size_t cells = 0;
  for (std::size_t at = svg.find("width=\"", begin); at < end; at = svg.find("width=\"", at + 1)) {
    cells += static_cast<std::size_t>(std::lround(std::stod(svg.substr(at + 7)) / cell));
  }
  return cells;
}

// format svg: the slice's C-space cells over its obstacle cells, as many as
// the JSON answer counts (2D), and a chosen layer in 3D.
TEST(GridApi, SvgSliceDrawsTheCells) {
  Json body = {{"frame", {{"origin", {0, 0}}, {"cell", 0.5}, {"size", {30, 20}}}},
               {"obstacle", {{"solid", {{"sphere", {{"center", {7, 5}}, {"radius", 2}}}}}}},
               {"robot", {{"polygon", {{-1, -0.5}, {1, -0.5}, {1, 0.5}, {-1, 0.5}}}}}};
  const Json j = Ok("/v1/cspace/grid", body, "cspacegrid");
  body["format"] = "svg";
  ExpectConforms("cspacegrid.request.schema.json", body);
  const ApiResponse r = Post("/v1/cspace/grid", body);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 200);
  EXPECT_EQ(r.content_type, "image/svg+xml");
  EXPECT_EQ(SvgCells(r.body, "cspace", 0.5), j["occupied"].get<std::size_t>());
  EXPECT_EQ(SvgCells(r.body, "obstacle", 0.5), j["stats"]["obstacle_cells"].get<std::size_t>());
  Json three = {{"frame", {{"origin", {-1, -1, -1}}, {"cell", 0.1}, {"size", {20, 20, 20}}}},
                {"a", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.5}}}}},
                {"b", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.2}}}}},
                {"format", "svg"},
                {"slice", 19}};
  const ApiResponse top = Post("/v1/minkowski/implicit", three);
  ASSERT_EQ(top.status, 200) << top.body.substr(0, 200);
  EXPECT_NE(top.body.find("slice 19 of 20"), std::string::npos);
  EXPECT_EQ(SvgCells(top.body, "cspace", 0.1), 0u);  // z in [0.9, 1): beyond radius 0.7
  three["slice"] = 10;
  EXPECT_GT(SvgCells(Post("/v1/minkowski/implicit", three).body, "cspace", 0.1), 100u);
  three["slice"] = 20;
  EXPECT_EQ(Unprocessable("/v1/minkowski/implicit", three).first, "/slice");
  three.erase("format");
  EXPECT_EQ(Unprocessable("/v1/minkowski/implicit", three).first, "/slice");
}

TEST(GridApi, SignedDistanceGridAndPolygonRobot) {
  // The SDF of a disk of radius 0.3 at the centre of [0, 1]^2, 20 x 20 cells.
  Json sdf = Json::array();
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      sdf.push_back(std::hypot((i + 0.5) / 20 - 0.5, (j + 0.5) / 20 - 0.5) - 0.3);
    }
  }
  const Json body = {{"frame", {{"origin", {0, 0}}, {"cell", 0.05}, {"size", {20, 20}}}},
                     {"obstacle", {{"sdf", sdf}}},
                     {"robot", {{"polygon", {{-0.1, -0.05}, {0.1, -0.05}, {0, 0.1}}}}},
                     {"encoding", "rows"}};
  const Json j = Ok("/v1/cspace/grid", body, "cspacegrid");
  // Centre blocked, corners free.
  EXPECT_EQ(j["cells"][10].get<std::string>()[10], '@');
  EXPECT_EQ(j["cells"][0].get<std::string>()[0], '.');
  EXPECT_EQ(j["robot"]["form"], "polygon");
  // The same map as 0/1 values (blocked where the SDF is at most half a diagonal).
  Json values = Json::array();
  for (const Json& d : sdf) values.push_back(d.get<double>() <= 0.05 * std::sqrt(0.5) ? 1 : 0);
  Json as_values = body;
  as_values["obstacle"] = {{"values", values}};
  EXPECT_EQ(Ok("/v1/cspace/grid", as_values, "cspacegrid")["cells"], j["cells"]);
  values[3] = 2;
  as_values["obstacle"] = {{"values", values}};
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", as_values).first, "/obstacle/values/3");
}

// The values' little-endian bytes (this test runs on little-endian hosts).
template <class T>
std::string LittleEndianBytes(const std::vector<T>& values) {
  static_assert(std::endian::native == std::endian::little);
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// The SDF as float64 or float32 bytes (base64 in JSON, a byte string in
// CBOR) gives the cells of the same values as an array; wrong lengths and
// non-finite values are refused at their pointer.
TEST(GridApi, SignedDistancesAsLittleEndianBytes) {
  std::vector<double> d64;
  std::vector<float> d32;
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 8; ++i) {
        d64.push_back(
            std::sqrt((i - 3.2) * (i - 3.2) + (j - 2.9) * (j - 2.9) + (k - 2.6) * (k - 2.6)) * 0.1 -
            0.2);
        d32.push_back(static_cast<float>(d64.back()));
      }
    }
  }
  Json body = {{"frame", {{"origin", {0, 0, 0}}, {"cell", 0.1}, {"size", {8, 7, 6}}}},
               {"obstacle", {{"sdf", d64}}},
               {"robot", {{"cells", {{0, 0, 0}}}}}};
  const Json as_array = Ok("/v1/cspace/grid", body, "cspacegrid");
  EXPECT_GT(as_array["occupied"].get<int>(), 20);
  body["obstacle"]["sdf"] = {{"float64", Base64Encode(LittleEndianBytes(d64))}};
  EXPECT_EQ(Ok("/v1/cspace/grid", body, "cspacegrid")["cells"], as_array["cells"]);
  // float32: the array of the rounded values is the reference.
  Json rounded = body;
  rounded["obstacle"]["sdf"] = Json::array();
  for (const float v : d32) rounded["obstacle"]["sdf"].push_back(double(v));
  const Json as_rounded = Ok("/v1/cspace/grid", rounded, "cspacegrid");
  body["obstacle"]["sdf"] = {{"float32", Base64Encode(LittleEndianBytes(d32))}};
  EXPECT_EQ(Ok("/v1/cspace/grid", body, "cspacegrid")["cells"], as_rounded["cells"]);
  // In CBOR, the bytes themselves.
  const std::string raw = LittleEndianBytes(d32);
  body["obstacle"]["sdf"] = {
      {"float32", Json::binary(std::vector<std::uint8_t>(raw.begin(), raw.end()))}};
  const ApiResponse r = PostCbor("/v1/cspace/grid", body);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 200);
  EXPECT_EQ(Json::parse(r.body)["cells"], as_rounded["cells"]);
  // Refusals.
  body["obstacle"]["sdf"] = {{"float32", Base64Encode(raw.substr(4))}};
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", body).first, "/obstacle/sdf/float32");
  d64[17] = std::nan("");
  body["obstacle"]["sdf"] = {{"float64", Base64Encode(LittleEndianBytes(d64))}};
  const ApiResponse nan = Post("/v1/cspace/grid", body);
  EXPECT_EQ(nan.status, 422);
  EXPECT_NE(nan.body.find("value 17 is not finite"), std::string::npos) << nan.body;
  body["obstacle"]["sdf"] = {{"float16", "AAAA"}};
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", body).first, "/obstacle/sdf");
}

double SegmentDistance2(double cx, double cy, const Json& a, const Json& b) {
  const double ax = a[0], ay = a[1], bx = b[0], by = b[1];
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((cx - ax) * dx + (cy - ay) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(ax + t * dx - cx, ay + t * dy - cy);
}

// /v1/plan/2d and /v1/plan/3d on a C-space grid: found, and every segment of
// the answer keeps out of the exact C-obstacle (a disk of the summed radii).
TEST(GridApi, PlansOnACspaceGrid) {
  const Json grid2 = {
      {"frame", {{"origin", {-1, -1}}, {"cell", 0.05}, {"size", {40, 40}}}},
      {"obstacle", {{"solid", {{"sphere", {{"center", {0.1, 0.05}}, {"radius", 0.4}}}}}}},
      {"robot", {{"solid", {{"sphere", {{"center", {0, 0}}, {"radius", 0.15}}}}}}}};
  std::vector<double> lengths;
  for (const char* search : {"astar", "any_angle", "exact"}) {
    const Json body = {
        {"cspace_grid", grid2}, {"start", {-0.9, -0.1}}, {"goal", {0.9, 0.2}}, {"search", search}};
    const Json j = Ok("/v1/plan/2d", body, "plan2d");
    ASSERT_EQ(j["status"], "found") << search;
    for (std::size_t k = 1; k < j["path"].size(); ++k) {
      EXPECT_GT(SegmentDistance2(0.1, 0.05, j["path"][k - 1], j["path"][k]), 0.55) << search;
    }
    EXPECT_NE(j["guarantee"].get<std::string>().find("free"), std::string::npos);
    lengths.push_back(j["length"]);
  }
  // Exact: the shortest among the same free cells the others keep to, from
  // the start itself to the goal itself, so no longer than either (and no
  // shorter than the straight line, which crosses the disk).
  EXPECT_LE(lengths[2], lengths[1] + 1e-12);
  EXPECT_LE(lengths[1], lengths[0] + 1e-12);
  EXPECT_GT(lengths[2], std::hypot(1.8, 0.3));
  EXPECT_EQ(
      Unprocessable(
          "/v1/plan/3d",
          {{"cspace_grid", grid2}, {"start", {0, 0, 0}}, {"goal", {1, 0, 0}}, {"search", "exact"}})
          .first,
      "/search");
  Json grid3 = grid2;
  grid3["frame"] = {{"origin", {-1, -1, -1}}, {"cell", 0.1}, {"size", {20, 20, 20}}};
  const Json j3 =
      Ok("/v1/plan/3d", {{"cspace_grid", grid3}, {"start", {-0.9, 0, 0}}, {"goal", {0.9, 0, 0}}},
         "plan3d");
  EXPECT_EQ(j3["status"], "found");
  EXPECT_EQ(j3["path"][0].size(), 3u);
  EXPECT_EQ(Unprocessable("/v1/plan/3d",
                          {{"cspace_grid", grid2}, {"start", {0, 0, 0}}, {"goal", {1, 0, 0}}})
                .first,
            "/cspace_grid/frame/size");
  Json bad = grid2;
  bad["robot"] = {{"solid", {{"sphere", {{"center", {0, 0}}, {"radius", -1}}}}}};
  EXPECT_EQ(
      Unprocessable("/v1/plan/2d", {{"cspace_grid", bad}, {"start", {0, 0}}, {"goal", {1, 0}}})
          .first,
      "/cspace_grid/robot/solid/sphere/radius");
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A ROS map (PGM + YAML) as the obstacle brings its frame; a cell robot's
// C-space equals the planner's footprint dilation of the same map.
TEST(GridApi, RosMapBringsItsFrame) {
  const std::string dir = std::string(CSPACE_TEST_DATA_DIR) + "/maps/ros/";
  const std::string pgm = ReadFileBytes(dir + "tb3_sandbox.pgm");
  const Json map = {{"yaml", ReadFileBytes(dir + "tb3_sandbox.yaml")}, {"pgm", Base64Encode(pgm)}};
  const Json body = {{"obstacle", {{"map", map}}},
                     {"robot", {{"cells", {{0, 0}, {1, 0}, {0, 1}, {-1, -1}}}}},
                     {"outside", "blocked"}};
  const Json j = Ok("/v1/cspace/grid", body, "cspacegrid");
  EXPECT_EQ(j["frame"]["cell"], 0.05);
  EXPECT_EQ(j["frame"]["origin"], Json::array({-10.0, -10.0}));
  const auto image = planner::ParsePgm(pgm, 1 << 24);
  const auto info = planner::ParseRosMapYaml(ReadFileBytes(dir + "tb3_sandbox.yaml"));
  ASSERT_TRUE(image.ok() && info.ok());
  const planner::RosMap ros =
      planner::MakeRosMap(image.value(), info.value(), planner::UnknownCells::kBlocked);
  EXPECT_EQ(j["frame"]["size"], Json::array({ros.grid.width(), ros.grid.height()}));
  const planner::OccupancyGrid oracle =
      planner::DilateByOffsets(ros.grid, {{0, 0}, {1, 0}, {0, 1}, {-1, -1}});
  const std::vector<bool> cells = Cells(j);
  std::size_t blocked = 0;
  for (int y = 0; y < ros.grid.height(); ++y) {
    for (int x = 0; x < ros.grid.width(); ++x) {
      ASSERT_EQ(cells[std::size_t(y) * ros.grid.width() + x], oracle.Blocked(x, y))
          << x << " " << y;
      blocked += oracle.Blocked(x, y);
    }
  }
  EXPECT_EQ(j["occupied"], blocked);
  Json framed = body;
  framed["frame"] = {{"origin", {0, 0}}, {"cell", 1}, {"size", {2, 2}}};
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", framed).first, "/frame");
  Json bad = body;
  bad["obstacle"]["map"]["yaml"] = "image: x.pgm\nresolution: [\n";
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", bad).first, "/obstacle/map/yaml");
}

// A scene holding a grid (the real SQLite store): stored and read back,
// its C-space and a plan for the robot each request names, the same as the
// stateless routes answer, and the routes that need shapes refused.
TEST(GridApi, GridScenes) {
  SceneApi s("cspace-grid-scenes");
  const Json grid = {
      {"frame", {{"origin", {0, 0}}, {"cell", 0.5}, {"size", {12, 10}}}},
      {"obstacle",
       {{"rows",
         {"............", "......@.....", "......@.....", "......@.....", "......@.....",
          "............", "............", "............", "............", "............"}}}}};
  const Json scene = {{"name", "grid room"}, {"dimension", 2}, {"grid", grid}};
  ExpectConforms("scene.request.schema.json", scene);
  const ApiResponse created = s.api->Handle({"POST", "/v1/scenes", scene.dump()});
  ASSERT_EQ(created.status, 201) << created.body;
  const Json stored = Json::parse(created.body);
  const std::string id = stored["id"];
  const Json got = Json::parse(s.api->Handle({"GET", "/v1/scenes/" + id, ""}).body);
  ExpectConforms("scene.response.schema.json", got);
  EXPECT_EQ(got["grid"], grid);
  EXPECT_FALSE(got.contains("obstacles"));
  const Json robot = {{"solid", {{"sphere", {{"center", {0, 0}}, {"radius", 0.2}}}}}};
  const Json cspace_body = {{"robot", robot}, {"encoding", "rows"}};
  ExpectConforms("scene_cspace.request.schema.json", cspace_body);
  const ApiResponse c = s.api->Handle({"POST", "/v1/scenes/" + id + "/cspace", cspace_body.dump()});
  ASSERT_EQ(c.status, 200) << c.body;
  const Json cj = Json::parse(c.body);
  ExpectConforms("scene_cspace.response.schema.json", cj);
  Json direct = grid;
  direct["robot"] = robot;
  direct["encoding"] = "rows";
  EXPECT_EQ(cj["cells"], Ok("/v1/cspace/grid", direct, "cspacegrid")["cells"]);
  EXPECT_EQ(cj["stats"]["scene_version"], 1);
  // Kept for the same robot and outside rule; computed again for another.
  EXPECT_EQ(cj["stats"]["cache"], "miss");
  const Json again =
      Json::parse(s.api->Handle({"POST", "/v1/scenes/" + id + "/cspace", cspace_body.dump()}).body);
  EXPECT_EQ(again["stats"]["cache"], "hit");
  EXPECT_EQ(again["cells"], cj["cells"]);
  Json blocked_outside = cspace_body;
  blocked_outside["outside"] = "blocked";
  const Json other = Json::parse(
      s.api->Handle({"POST", "/v1/scenes/" + id + "/cspace", blocked_outside.dump()}).body);
  EXPECT_EQ(other["stats"]["cache"], "miss");
  EXPECT_NE(other["cells"], cj["cells"]);
  const Json plan_body = {{"robot", robot}, {"start", {0.5, 1.5}}, {"goal", {5.5, 1.5}}};
  const ApiResponse p = s.api->Handle({"POST", "/v1/scenes/" + id + "/plan", plan_body.dump()});
  ASSERT_EQ(p.status, 200) << p.body;
  const Json pj = Json::parse(p.body);
  ExpectConforms("plan2d.response.schema.json", pj);
  EXPECT_EQ(pj["status"], "found");
  EXPECT_EQ(pj["stats"]["cache"], "hit");  // the grid the cspace request made
  for (const Json& q : pj["path"]) {
    // Around the wall x in [3, 3.5), y in [0.5, 2.5) grown by the robot: the path passes above.
    EXPECT_FALSE(q[0] > 2.7 && q[0] < 3.8 && q[1] < 2.7) << q;
  }
  // Exact among the cached grid's cells: over the same wall, no longer than A*.
  Json exact_body = plan_body;
  exact_body["search"] = "exact";
  for (int k = 0; k < 2; ++k) {
    const ApiResponse e = s.api->Handle({"POST", "/v1/scenes/" + id + "/plan", exact_body.dump()});
    ASSERT_EQ(e.status, 200) << e.body;
    const Json ej = Json::parse(e.body);
    ExpectConforms("plan2d.response.schema.json", ej);
    EXPECT_EQ(ej["status"], "found");
    EXPECT_EQ(ej["answered_by"], "exact");
    EXPECT_EQ(ej["stats"]["cache"], "hit");
    EXPECT_LE(ej["length"].get<double>(), pj["length"].get<double>() + 1e-12);
    EXPECT_EQ(ej["path"].front(), Json({0.5, 1.5}));
    EXPECT_EQ(ej["path"].back(), Json({5.5, 1.5}));
    for (const Json& q : ej["path"]) EXPECT_FALSE(q[0] > 2.7 && q[0] < 3.8 && q[1] < 2.7) << q;
  }
  EXPECT_EQ(s.api->Handle({"GET", "/v1/scenes/" + id + "/render.svg", ""}).status, 422);
  EXPECT_EQ(s.api
                ->Handle({"POST", "/v1/scenes/" + id + "/query",
                          Json({{"robot", robot}, {"points", {{0, 0}}}}).dump()})
                .status,
            422);
  Json both = scene;
  both["obstacles"] = Json::array();
  const ApiResponse r1 = s.api->Handle({"POST", "/v1/scenes", both.dump()});
  EXPECT_EQ(r1.status, 422);
  EXPECT_NE(r1.body.find("\"/grid\""), std::string::npos) << r1.body;
  Json wrong = scene;
  wrong["dimension"] = 3;
  const ApiResponse r2 = s.api->Handle({"POST", "/v1/scenes", wrong.dump()});
  EXPECT_EQ(r2.status, 422);
  EXPECT_NE(r2.body.find("dimension says 3"), std::string::npos) << r2.body;
}

// A CBOR body carries the obstacle's bits as a byte string (no base64): the
// same answer as the base64 text in JSON.
TEST(GridApi, CborBodyTakesBitsAsBytes) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> bytes(8 * 8 * 8 / 8);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() & rng() & 0xff);
  const Json frame = {{"origin", {0, 0, 0}}, {"cell", 1}, {"size", {8, 8, 8}}};
  const Json robot = {{"cells", {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}}};
  const Json as_text = {
      {"frame", frame},
      {"obstacle",
       {{"bits", Base64Encode(std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                               bytes.size()))}}},
      {"robot", robot}};
  const Json text_answer = Ok("/v1/cspace/grid", as_text, "cspacegrid");
  Json as_bytes = as_text;
  as_bytes["obstacle"]["bits"] = Json::binary(bytes);
  const ApiResponse r = PostCbor("/v1/cspace/grid", as_bytes);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 200);
  EXPECT_EQ(Json::parse(r.body)["cells"], text_answer["cells"]);
  as_bytes["obstacle"]["bits"] = Json::binary(std::vector<std::uint8_t>(3, 0));
  const ApiResponse bad = PostCbor("/v1/cspace/grid", as_bytes);
  EXPECT_EQ(bad.status, 422);
  EXPECT_NE(bad.body.find("/obstacle/bits"), std::string::npos) << bad.body;
}

// A long union (4000 spheres on a line) decodes, evaluates and rasterises to
// a band of cells. (The decoder pairs it into a balanced tree; the depth is
// not observable here, so this test does not claim it.)
TEST(GridApi, LongUnionsDecodeAndRasterise) {
  Json many = Json::array();
  for (int i = 0; i < 4000; ++i) {
    many.push_back({{"sphere", {{"center", {0.0005 * i, 0.5}}, {"radius", 0.05}}}});
  }
  const gm::ImplicitSolid u = DecodeSolid({{"union", many}}, "/u", 10000);
  EXPECT_EQ(u.Size(), 4000u + 3999u);
  EXPECT_LT(u.Value({1.0, 0.5, 0}), 0);
  EXPECT_GT(u.Value({1.0, 0.6, 0}), 0);
  const Json body = {{"frame", {{"origin", {0, 0}}, {"cell", 0.05}, {"size", {60, 20}}}},
                     {"obstacle", {{"solid", {{"union", many}}}}},
                     {"robot", {{"cells", {{0, 0}}}}}};
  const Json j = Ok("/v1/cspace/grid", body, "cspacegrid");
  EXPECT_GE(j["occupied"].get<int>(), 2 * 42);  // a band two or more cells high along [0, 2]
}

TEST(GridApi, ErrorsNameTheMember) {
  const Json frame = {{"origin", {0, 0}}, {"cell", 0.1}, {"size", {10, 10}}};
  const Json sphere = {{"sphere", {{"center", {0, 0}}, {"radius", 0.2}}}};
  const Json robot = {{"solid", sphere}};
  EXPECT_EQ(
      Unprocessable("/v1/cspace/grid",
                    {{"frame", frame}, {"obstacle", {{"solid", {{"blob", 1}}}}}, {"robot", robot}})
          .first,
      "/obstacle/solid/blob");
  EXPECT_EQ(
      Unprocessable("/v1/cspace/grid", {{"frame", frame},
                                        {"obstacle", {{"solid", sphere}}},
                                        {"robot", {{"solid", {{"periodic", {{"family", "G"}}}}}}}}),
      (std::pair<std::string, std::string>{"/robot/solid", "too_many_cells"}));
  EXPECT_EQ(Unprocessable("/v1/cspace/grid",
                          {{"frame", frame},
                           {"obstacle", {{"solid", sphere}}},
                           {"robot", {{"polygon", {{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}}}}}}),
            (std::pair<std::string, std::string>{"/robot/polygon", "not_convex"}));
  EXPECT_EQ(Unprocessable("/v1/cspace/grid",
                          {{"frame", frame}, {"obstacle", {{"bits", "AAAA"}}}, {"robot", robot}})
                .first,
            "/obstacle/bits");
  EXPECT_EQ(
      Unprocessable(
          "/v1/cspace/grid",
          {{"frame", {{"origin", {0, 0, 0}}, {"cell", 1e-3}, {"size", {1000000, 1000000, 1000}}}},
           {"obstacle", {{"solid", sphere}}},
           {"robot", robot}}),
      (std::pair<std::string, std::string>{"/frame/size", "too_many_cells"}));
  Json short_term = Json::object();
  short_term["mu"] = 1;
  short_term["p"] = {1, 0, 0};
  Json periodic = Json::object();
  periodic["periodic"]["terms"] = Json::array({short_term});
  EXPECT_EQ(Unprocessable("/v1/cspace/grid",
                          {{"frame", frame}, {"obstacle", {{"solid", periodic}}}, {"robot", robot}})
                .first,
            "/obstacle/solid/periodic/terms/0/p");
  EXPECT_EQ(
      Unprocessable(
          "/v1/minkowski/implicit",
          {{"frame", frame},
           {"a",
            {{"transform", {{"matrix", {{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}}, {"solid", sphere}}}}},
           {"b", sphere}}),
      (std::pair<std::string, std::string>{"/a/transform/matrix", "zero_volume"}));
  EXPECT_EQ(Unprocessable("/v1/cspace/grid", {{"frame", frame},
                                              {"obstacle", {{"solid", sphere}}},
                                              {"robot", robot},
                                              {"outside", "maybe"}})
                .first,
            "/outside");
  // Cells below 1e-7 of the coordinates.
  EXPECT_EQ(Unprocessable("/v1/cspace/grid",
                          {{"frame", {{"origin", {1e9, 0}}, {"cell", 1e-3}, {"size", {10, 10}}}},
                           {"obstacle", {{"solid", sphere}}},
                           {"robot", robot}}),
            (std::pair<std::string, std::string>{"/frame/cell", "precision_exceeded"}));
  // A union of 1200 spheres on 25 M cells: too many evaluations, refused before any.
  Json many = Json::array();
  for (int i = 0; i < 1200; ++i) {
    many.push_back({{"sphere", {{"center", {0.001 * i, 0, 0}}, {"radius", 0.1}}}});
  }
  EXPECT_EQ(
      Unprocessable("/v1/cspace/grid",
                    {{"frame", {{"origin", {0, 0, 0}}, {"cell", 0.01}, {"size", {500, 500, 100}}}},
                     {"obstacle", {{"solid", {{"union", many}}}}},
                     {"robot", robot}}),
      (std::pair<std::string, std::string>{"/obstacle/solid", "too_many_cells"}));
}

}  // namespace
}  // namespace cspace::server
