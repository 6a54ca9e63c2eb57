// POST /v1/cspace/grid and POST /v1/minkowski/implicit: C-space grids by
// volume translation (volume_translation.h; Wang 2009, §5.1), for implicit
// solids, occupancy and signed-distance grids, and solid, polygon, polytope
// or voxel robots.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

#include "cspace/geometry/polytope_3d.h"
#include "cspace/geometry/validate_2d.h"
#include "cspace/geometry/volume_translation.h"
#include "cspace/planner/grid_polygons.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/shortest_path_2d.h"
#include "cspace/planner/voxel_3d.h"
#include "cspace/server/base64.h"
#include "cspace/server/json_codec_grid.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {
namespace {

namespace gm = cspace::geometry;
namespace pl = cspace::planner;

// Nodes and periodic terms of one solid.
constexpr std::size_t kMaxSolidNodes = 10000;
// Lattice cells of a solid robot's box (a 100^3 box; about 100 MB of offsets at worst).
constexpr std::size_t kMaxRobotCells = std::size_t{1} << 20;

gm::GridFrame ReadFrame(ObjectReader& reader, const std::string& prefix, const ApiLimits& limits) {
  const gm::GridFrame f = DecodeGridFrame(reader.Required("frame"), prefix + "/frame");
  if (static_cast<double>(f.nx) * f.ny * f.nz > static_cast<double>(limits.max_grid_cells)) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the frame has " + std::to_string(f.Cells()) + " cells; the limit is " +
                      std::to_string(limits.max_grid_cells),
                  {{prefix + "/frame/size", "too many cells"}}, "too_many_cells");
  }
  // Cells far smaller than the coordinates would round to nothing: the
  // rasterisation's slack of 1e-9 would no longer cover the rounding.
  const double far = std::max({std::abs(f.origin.x), std::abs(f.origin.y), std::abs(f.origin.z),
                               std::abs(f.X(f.nx)), std::abs(f.Y(f.ny)), std::abs(f.Z(f.nz))});
  if (!(f.cell >= 1e-7 * far)) {
    throw PrecisionProblem(prefix + "/frame/cell",
                           "a cell of " + std::to_string(f.cell) + " at coordinates up to " +
                               std::to_string(far) + " is below 1e-7 of them",
                           "cells too small for the frame's coordinates");
  }
  return f;
}

// Rasterising costs a solid's size (nodes and terms) per cell.
constexpr double kMaxRasterWork = 2e10;

void CheckRasterWork(double cells, const gm::ImplicitSolid& solid, const std::string& pointer) {
  const double work = cells * static_cast<double>(solid.Size());
  if (work <= kMaxRasterWork) return;
  throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                "rasterising " + std::to_string(static_cast<long long>(cells)) +
                    " cells of a solid of " + std::to_string(solid.Size()) +
                    " nodes and terms would take " + std::to_string(static_cast<long long>(work)) +
                    " evaluations; the limit is " +
                    std::to_string(static_cast<long long>(kMaxRasterWork)),
                {{pointer, "solid too large for this frame"}}, "too_many_cells");
}

gm::BitGrid Solved(gm::Result<gm::BitGrid> r, const std::string& pointer) {
  if (!r.ok()) ThrowComputationError(r.error(), {pointer});
  return std::move(r).value();
}

// Bytes given as base64 text or, in a CBOR or MessagePack body, as a byte
// string (no base64).
std::string BytesOf(const Json& j, const std::string& p) {
  if (j.is_binary() && !IsPackedPoints(j)) return {j.get_binary().begin(), j.get_binary().end()};
  if (!j.is_string()) {
    throw SchemaViolation(p, "expected a base64 string (or, in CBOR or MessagePack, bytes)");
  }
  std::size_t bad_at = 0;
  auto bytes = Base64Decode(j.get_ref<const std::string&>(), &bad_at);
  if (!bytes) throw SchemaViolation(p, "not base64: bad character at " + std::to_string(bad_at));
  return std::move(*bytes);
}

// {"bits": bytes}: the packed layout of BitGrid::PackedBytes.
gm::BitGrid GridFromBits(const Json& j, const std::string& p, const gm::GridFrame& f) {
  const std::string decoded = BytesOf(j, p);
  if (decoded.size() != (f.Cells() + 7) / 8) {
    throw SchemaViolation(p, "expected " + std::to_string((f.Cells() + 7) / 8) +
                                 " bytes (one bit per cell of the frame), got " +
                                 std::to_string(decoded.size()));
  }
  return gm::BitGrid::FromPackedBytes(f, decoded);
}

// An occupancy grid's blocked cells on a 2D frame of its size.
gm::BitGrid BitsOfOccupancy(const pl::OccupancyGrid& grid, const gm::GridFrame& f) {
  gm::BitGrid g(f);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.Blocked(x, y)) g.Set(x, y, 0);
    }
  }
  return g;
}

// {"rows": [...]} (2D): rows[j] is the row of cells (i, j), Moving AI's characters.
gm::BitGrid GridFromRows(const Json& j, const std::string& p, const gm::GridFrame& f,
                         const ApiLimits& limits) {
  if (f.Dimension() != 2) throw SchemaViolation(p, "rows describe a 2D frame only");
  if (!j.is_array()) throw SchemaViolation(p, "expected an array of strings");
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) throw SchemaViolation(p + "/" + std::to_string(i), "expected a string");
    rows.push_back(j[i].get<std::string>());
  }
  auto parsed = pl::GridFromRows(f.nx, f.ny, rows, limits.max_grid_cells);
  if (!parsed.ok()) {
    const gm::Error& e = parsed.error();
    ThrowGridError(e, p, p + "/" + std::to_string(e.line), e.message);
  }
  return BitsOfOccupancy(parsed.value(), f);
}

// {"values": [0 or 1, ...]}: one per cell of the frame, x fastest; 1 is blocked.
gm::BitGrid GridFromValues(const Json& j, const std::string& p, const gm::GridFrame& f) {
  if (!j.is_array() || j.size() != f.Cells()) {
    throw SchemaViolation(p, "expected " + std::to_string(f.Cells()) +
                                 " values (0 free, 1 blocked), one per cell of the frame");
  }
  gm::BitGrid g(f);
  std::size_t n = 0;
  for (int k = 0; k < f.nz; ++k) {
    for (int jj = 0; jj < f.ny; ++jj) {
      for (int i = 0; i < f.nx; ++i, ++n) {
        const Json& v = j[n];
        if (!v.is_number_integer() || (v.get<long long>() != 0 && v.get<long long>() != 1)) {
          throw SchemaViolation(p + "/" + std::to_string(n), "expected 0 (free) or 1 (blocked)");
        }
        if (v.get<long long>() == 1) g.Set(i, jj, k);
      }
    }
  }
  return g;
}

// {"movingai": text}: a Moving AI map of the frame's size; its row y is the
// row of cells (i, y), as for rows.
gm::BitGrid GridFromMovingAi(const Json& j, const std::string& p, const gm::GridFrame& f,
                             const ApiLimits& limits) {
  if (f.Dimension() != 2) throw SchemaViolation(p, "a Moving AI map is a 2D frame's");
  if (!j.is_string()) throw SchemaViolation(p, "expected the map's text");
  auto parsed = pl::ParseMovingAiMap(j.get_ref<const std::string&>(), limits.max_grid_cells);
  if (!parsed.ok()) {
    const gm::Error& e = parsed.error();
    ThrowGridError(e, p, p, WithLine(e));
  }
  const pl::OccupancyGrid& map = parsed.value();
  if (map.width() != f.nx || map.height() != f.ny) {
    throw SchemaViolation(p, "the map is " + std::to_string(map.width()) + " x " +
                                 std::to_string(map.height()) + " cells; the frame's size is " +
                                 std::to_string(f.nx) + " x " + std::to_string(f.ny));
  }
  return BitsOfOccupancy(map, f);
}

// Little-endian IEEE 754 values of `width` bytes (4 or 8) from bytes, one
// per cell of the frame; each must be finite.
std::vector<double> LittleEndianValues(const std::string& bytes, int width, std::size_t count,
                                       const std::string& p) {
  if (bytes.size() != count * width) {
    throw SchemaViolation(p, "expected " + std::to_string(count * width) + " bytes (" +
                                 std::to_string(count) + " values of " + std::to_string(width) +
                                 " bytes, one per cell of the frame), got " +
                                 std::to_string(bytes.size()));
  }
  std::vector<double> out(count);
  for (std::size_t n = 0; n < count; ++n) {
    std::uint64_t word = 0;
    for (int b = width; b-- > 0;) {
      word = word << 8 | static_cast<std::uint8_t>(bytes[n * width + b]);
    }
    out[n] = width == 4 ? double(std::bit_cast<float>(static_cast<std::uint32_t>(word)))
                        : std::bit_cast<double>(word);
    if (!std::isfinite(out[n])) {
      throw SchemaViolation(p, "value " + std::to_string(n) + " is not finite");
    }
  }
  return out;
}

// {"sdf": [v, ...]} or {"sdf": {"float32" or "float64": bytes}}: signed
// distances at the cell centres (x fastest). A distance is 1-Lipschitz, so a
// cell can meet {d <= 0} only when d(centre) <= its half diagonal: those
// cells are blocked.
gm::BitGrid GridFromSdf(const Json& j, const std::string& p, const gm::GridFrame& f) {
  std::vector<double> d;
  if (j.is_object()) {
    if (j.size() != 1 || (!j.contains("float32") && !j.contains("float64"))) {
      throw SchemaViolation(p, "expected {\"float32\": bytes} or {\"float64\": bytes}");
    }
    const bool f32 = j.contains("float32");
    const std::string q = p + (f32 ? "/float32" : "/float64");
    d = LittleEndianValues(BytesOf(j.begin().value(), q), f32 ? 4 : 8, f.Cells(), q);
  } else if (j.is_array() && j.size() == f.Cells()) {
    d.reserve(j.size());
    for (std::size_t n = 0; n < j.size(); ++n) {
      d.push_back(DecodeNumber(j[n], p + "/" + std::to_string(n)));
    }
  } else {
    throw SchemaViolation(p, "expected " + std::to_string(f.Cells()) +
                                 " distances, one per cell of the frame (an array, or "
                                 "{\"float32\" or \"float64\": little-endian bytes})");
  }
  const double rho = 0.5 * f.cell * std::sqrt(f.Dimension() == 2 ? 2.0 : 3.0);
  gm::BitGrid g(f);
  std::size_t n = 0;
  for (int k = 0; k < f.nz; ++k) {
    for (int jj = 0; jj < f.ny; ++jj) {
      for (int i = 0; i < f.nx; ++i, ++n) {
        if (d[n] <= rho * (1 + 1e-12)) g.Set(i, jj, k);
      }
    }
  }
  return g;
}

gm::BitGrid ReadObstacle(const Json& j, const std::string& p, const gm::GridFrame& f,
                         const ApiLimits& limits, const gm::Deadline& deadline) {
  if (!j.is_object() || j.size() != 1) {
    throw SchemaViolation(p, "expected one of solid, bits, values, rows, movingai or sdf");
  }
  const std::string kind = j.begin().key();
  const Json& v = j.begin().value();
  if (kind == "solid") {
    const gm::ImplicitSolid solid = DecodeSolid(v, p + "/solid", kMaxSolidNodes);
    CheckRasterWork(static_cast<double>(f.Cells()), solid, p + "/solid");
    return Solved(gm::RasterizeConservative(solid, f, deadline, RequestThreads()), p + "/solid");
  }
  if (kind == "bits") return GridFromBits(v, p + "/bits", f);
  if (kind == "movingai") return GridFromMovingAi(v, p + "/movingai", f, limits);
  if (kind == "rows") return GridFromRows(v, p + "/rows", f, limits);
  if (kind == "sdf") return GridFromSdf(v, p + "/sdf", f);
  if (kind == "values") return GridFromValues(v, p + "/values", f);
  throw SchemaViolation(
      p + "/" + kind, "unknown obstacle form; expected solid, bits, values, rows, movingai or sdf");
}

// The half-spaces n . r <= n . v0 of a convex polygon's edges (CCW), clipped
// to its bounding box (so the solid is bounded).
gm::ImplicitSolid ConvexPolygonSolid(const Json& j, const std::string& p) {
  const std::vector<gm::Point2> points = DecodePoints2(j, p);
  gm::Ring ring(points.begin(), points.end());
  if (ring.size() < 3) throw SchemaViolation(p, "a polygon needs at least 3 vertices");
  if (gm::RingOrientation(ring) < 0) std::reverse(ring.begin(), ring.end());
  if (!gm::IsStrictlyConvexSimple(ring)) {
    throw Problem(422, "invalid-geometry", "Invalid geometry",
                  "a polygon robot on a grid must be convex (give a non-convex one as cells)",
                  {{p, "not convex"}}, "not_convex");
  }
  gm::Point3 lo{ring[0].x, ring[0].y, -1}, hi{ring[0].x, ring[0].y, 1};
  for (const gm::Point2& q : ring) {
    lo.x = std::min(lo.x, q.x), lo.y = std::min(lo.y, q.y);
    hi.x = std::max(hi.x, q.x), hi.y = std::max(hi.y, q.y);
  }
  gm::ImplicitSolid solid = gm::ImplicitSolid::Box(lo, hi);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const gm::Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const gm::Point3 n{b.y - a.y, a.x - b.x, 0};  // outward for a CCW ring
    solid = gm::ImplicitSolid::Intersection(solid,
                                            gm::ImplicitSolid::HalfSpace(n, n.x * a.x + n.y * a.y));
  }
  return solid;
}

// The convex hull of the points as its faces' half-spaces, clipped to its box.
gm::ImplicitSolid PolytopeSolid(const Json& j, const std::string& p) {
  const std::vector<gm::Point3> points = DecodePoints3(j, p);
  const auto hull = gm::ConvexHull3(points);
  if (!hull.ok()) ThrowComputationError(hull.error(), {p});
  const gm::Polytope3& poly = hull.value();
  gm::Point3 lo = poly.vertices[0], hi = poly.vertices[0];
  for (const gm::Point3& v : poly.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  gm::ImplicitSolid solid = gm::ImplicitSolid::Box(lo, hi);
  for (const std::vector<int>& face : poly.faces) {
    const gm::Point3 &a = poly.vertices[face[0]], &b = poly.vertices[face[1]],
                     &c = poly.vertices[face[2]];
    const gm::Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, w{c.x - a.x, c.y - a.y, c.z - a.z};
    const gm::Point3 n{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
    solid = gm::ImplicitSolid::Intersection(
        solid, gm::ImplicitSolid::HalfSpace(n, n.x * a.x + n.y * a.y + n.z * a.z));
  }
  return solid;
}

// {"cells": [[dx, dy(, dz)], ...]}: whole cells, placed by whole-cell translations.
std::vector<gm::CellOffset> ReadCells(const Json& j, const std::string& p, int dimension,
                                      const ApiLimits& limits) {
  if (!j.is_array() && !IsPackedPoints(j)) throw SchemaViolation(p, "expected a list of cells");
  const std::size_t n = IsPackedPoints(j) ? PackedPointCount(j) : j.size();
  if (n == 0) throw SchemaViolation(p, "a robot needs at least one cell");
  if (n > limits.max_grid_cells) throw SchemaViolation(p, "too many cells");
  std::vector<gm::CellOffset> out;
  const auto whole = [&](double v, const std::string& at) {
    if (!(v == std::floor(v) && std::abs(v) <= 1e6)) {
      throw SchemaViolation(at, "expected a whole number of cells, at most 1e6 in magnitude");
    }
    return static_cast<int>(v);
  };
  if (dimension == 2) {
    const auto pts = DecodePoints2(j, p);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string at = p + "/" + std::to_string(i);
      out.push_back({whole(pts[i].x, at + "/0"), whole(pts[i].y, at + "/1"), 0});
    }
  } else {
    const auto pts = DecodePoints3(j, p);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string at = p + "/" + std::to_string(i);
      out.push_back(
          {whole(pts[i].x, at + "/0"), whole(pts[i].y, at + "/1"), whole(pts[i].z, at + "/2")});
    }
  }
  return out;
}

struct Robot {
  std::vector<gm::CellOffset> offsets;
  std::string form;          // solid, polygon, polytope or cells
  bool conservative = true;  // continuous placements (false: whole-cell translations)
};

std::vector<gm::CellOffset> OffsetsOf(const gm::ImplicitSolid& robot, const std::string& p,
                                      const gm::GridFrame& f, const ApiLimits& limits,
                                      const gm::Deadline& deadline) {
  // The robot's box in lattice cells: each kept cell becomes up to 2^d
  // offsets (12 bytes each) before they are merged.
  const std::size_t robot_cells = std::min<std::size_t>(limits.max_grid_cells, kMaxRobotCells);
  auto r = gm::ConservativeOffsets(robot, f.cell, f.Dimension(), robot_cells, deadline);
  if (!r.ok()) {
    if (r.error().status == gm::Status::kLimitExceeded) {
      throw Problem(422, "limit-exceeded", "Request exceeds a limit", r.error().message,
                    {{p, "the robot must be bounded and span at most 2^20 cells"}},
                    "too_many_cells");
    }
    ThrowComputationError(r.error(), {p});
  }
  return std::move(r).value();
}

Robot ReadRobot(const Json& j, const std::string& p, const gm::GridFrame& f,
                const ApiLimits& limits, const gm::Deadline& deadline) {
  if (!j.is_object() || j.size() != 1) {
    throw SchemaViolation(p, "expected one of solid, polygon, polytope or cells");
  }
  const std::string kind = j.begin().key();
  const Json& v = j.begin().value();
  const std::string at = p + "/" + kind;
  if (kind == "cells") return {ReadCells(v, at, f.Dimension(), limits), kind, false};
  if (kind == "solid") {
    return {OffsetsOf(DecodeSolid(v, at, kMaxSolidNodes), at, f, limits, deadline), kind};
  }
  if (kind == "polygon") {
    if (f.Dimension() != 2) throw SchemaViolation(at, "a polygon robot needs a 2D frame");
    return {OffsetsOf(ConvexPolygonSolid(v, at), at, f, limits, deadline), kind};
  }
  if (kind == "polytope") {
    if (f.Dimension() != 3) throw SchemaViolation(at, "a polytope robot needs a 3D frame");
    return {OffsetsOf(PolytopeSolid(v, at), at, f, limits, deadline), kind};
  }
  throw SchemaViolation(at, "unknown robot form; expected solid, polygon, polytope or cells");
}

gm::Outside ReadOutside(ObjectReader& reader, const std::string& prefix) {
  const Json* o = reader.Optional("outside");
  if (o == nullptr) return gm::Outside::kFree;
  if (o->is_string() && o->get<std::string>() == "free") return gm::Outside::kFree;
  if (o->is_string() && o->get<std::string>() == "blocked") return gm::Outside::kBlocked;
  throw SchemaViolation(prefix + "/outside", "expected \"free\" or \"blocked\"");
}

void CheckRowsEncoding(bool rows, const gm::GridFrame& f) {
  if (rows && f.Dimension() != 2) throw SchemaViolation("/encoding", "rows encode a 2D grid only");
}

Json EncodeCells(const gm::BitGrid& g, bool rows) {
  if (!rows) {
    const std::vector<std::uint8_t> bytes = g.PackedBytes();
    return Base64Encode(
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }
  Json out = Json::array();
  for (int j = 0; j < g.frame().ny; ++j) {
    std::string row(static_cast<std::size_t>(g.frame().nx), '.');
    for (int i = 0; i < g.frame().nx; ++i) {
      if (g.Get(i, j, 0)) row[static_cast<std::size_t>(i)] = '@';
    }
    out.push_back(std::move(row));
  }
  return out;
}

const char* Guarantee(bool conservative) {
  return conservative
             ? "conservative: every cell that meets the exact C-obstacle is set; a set cell's "
               "centre lies within 3 half cell diagonals of it for distance-like solids (sphere, "
               "box, cylinder, torus, half-space, polygon, polytope)"
             : "exact for whole-cell translations of the robot's cells";
}

Json GridDocument(const GridCspace& c, bool rows, std::chrono::steady_clock::time_point t0) {
  const gm::GridFrame& f = c.cells.frame();
  const std::size_t n = c.cells.Count();
  const double cell_measure = f.Dimension() == 2 ? f.cell * f.cell : f.cell * f.cell * f.cell;
  return {{"frame", EncodeGridFrame(f)},
          {"encoding", rows ? "rows" : "bits"},
          {"cells", EncodeCells(c.cells, rows)},
          {"occupied", n},
          {"volume", static_cast<double>(n) * cell_measure},
          {"guarantee", Guarantee(c.conservative)},
          {"robot", {{"form", c.robot_form}, {"offsets", c.robot_offsets}}},
          {"stats",
           {{"obstacle_cells", c.obstacle_cells},
            {"method", "word-parallel dilation"},
            {"elapsed_ms", ElapsedMs(t0)}}}};
}

}  // namespace

namespace {

// A ROS map's cells on the frame it brings (an axis-parallel one: yaw 0):
// row 0 of the grid at the bottom, as the map's world frame has it.
gm::BitGrid GridFromRosMap(const pl::RosMap& map, const std::string& prefix) {
  if (map.frame.yaw != 0) {
    throw SchemaViolation(prefix + "/obstacle/map/yaml",
                          "the map is rotated (origin yaw " + std::to_string(map.frame.yaw) +
                              "): a C-space grid's frame is axis-parallel");
  }
  return BitsOfOccupancy(map.grid, {{map.frame.origin.x, map.frame.origin.y, 0},
                                    map.frame.resolution,
                                    map.grid.width(),
                                    map.grid.height(),
                                    1});
}

}  // namespace

gm::BitGrid ReadObstacleGrid(ObjectReader& reader, const std::string& prefix,
                             const RequestContext& ctx, const gm::Deadline& deadline) {
  const Json& obstacle_json = reader.Required("obstacle");
  if (obstacle_json.is_object() && obstacle_json.size() == 1 && obstacle_json.contains("map")) {
    // A ROS map brings its frame: resolution, origin and image size.
    if (reader.Optional("frame") != nullptr) {
      throw SchemaViolation(prefix + "/frame",
                            "a ROS map obstacle brings its own frame: leave frame out");
    }
    ObjectReader obstacle_reader(obstacle_json, prefix + "/obstacle");
    gm::BitGrid g = GridFromRosMap(ReadRosMap(obstacle_reader, ctx, prefix + "/obstacle"), prefix);
    obstacle_reader.Finish();
    return g;
  }
  const gm::GridFrame f = ReadFrame(reader, prefix, ctx.limits);
  return ReadObstacle(obstacle_json, prefix + "/obstacle", f, ctx.limits, deadline);
}

GridCspace CspaceOfGrid(gm::BitGrid obstacle, ObjectReader& reader, const std::string& prefix,
                        const RequestContext& ctx, const gm::Deadline& deadline) {
  const gm::GridFrame f = obstacle.frame();
  const gm::Outside outside = ReadOutside(reader, prefix);
  Robot robot = ReadRobot(reader.Required("robot"), prefix + "/robot", f, ctx.limits, deadline);
  CheckDilationWork(gm::DilationWords(f, robot.offsets), robot.offsets.size(), "robot",
                    prefix + "/robot");
  gm::BitGrid out = Solved(gm::Dilate(obstacle, robot.offsets, outside, deadline, RequestThreads()),
                           prefix + "/robot");
  const std::size_t obstacle_cells = obstacle.Count();
  return {std::move(out),       std::move(obstacle),   obstacle_cells,
          robot.offsets.size(), std::move(robot.form), robot.conservative};
}

GridCspace ComputeGridCspace(ObjectReader& reader, const std::string& prefix,
                             const RequestContext& ctx, const gm::Deadline& deadline) {
  return CspaceOfGrid(ReadObstacleGrid(reader, prefix, ctx, deadline), reader, prefix, ctx,
                      deadline);
}

GridAnswer HandleCspaceGrid(const Json& body, const RequestContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  const bool rows = ReadGridEncoding(reader);
  GridCspace c = ComputeGridCspace(reader, "", ctx, deadline);
  reader.Finish();
  CheckRowsEncoding(rows, c.cells.frame());
  return {std::move(c), rows, t0};
}

GridAnswer HandleMinkowskiImplicit(const Json& body, const RequestContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const gm::GridFrame f = ReadFrame(reader, "", ctx.limits);
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  const bool rows = ReadGridEncoding(reader);
  CheckRowsEncoding(rows, f);
  const gm::ImplicitSolid a = DecodeSolid(reader.Required("a"), "/a", kMaxSolidNodes);
  const gm::ImplicitSolid b = DecodeSolid(reader.Required("b"), "/b", kMaxSolidNodes);
  reader.Finish();
  // B is clipped to the frame's box (Fig. 7 translates within the domain), so
  // that a periodic B is a bounded robot; A (+) B = A (+) -(-B).
  const bool flat = f.Dimension() == 2;
  const gm::Point3 lo{f.origin.x, f.origin.y, flat ? -1.0 : f.origin.z};
  const gm::Point3 hi{f.X(f.nx), f.Y(f.ny), flat ? 1.0 : f.Z(f.nz)};
  const gm::ImplicitSolid robot = gm::ImplicitSolid::Reflected(
      gm::ImplicitSolid::Intersection(b, gm::ImplicitSolid::Box(lo, hi)));
  CheckRasterWork(static_cast<double>(f.Cells()), a, "/a");
  gm::BitGrid cells = Solved(gm::RasterizeConservative(a, f, deadline, RequestThreads()), "/a");
  const std::vector<gm::CellOffset> offsets = OffsetsOf(robot, "/b", f, ctx.limits, deadline);
  CheckDilationWork(gm::DilationWords(f, offsets), offsets.size(), "robot", "/b");
  gm::BitGrid sum =
      Solved(gm::Dilate(cells, offsets, gm::Outside::kFree, deadline, RequestThreads()), "/b");
  const std::size_t a_cells = cells.Count();
  return {{std::move(sum), std::move(cells), a_cells, offsets.size(), "solid", true}, rows, t0};
}

GridPlanQuery ReadGridPlanQuery(ObjectReader& reader, const RequestContext& ctx, int dimension) {
  const auto point = [&](const char* key) {
    const std::string p = std::string("/") + key;
    if (dimension == 3) return DecodePoint3(reader.Required(key), p);
    const gm::Point2 q = DecodePoint2(reader.Required(key), p);
    return gm::Point3{q.x, q.y, 0};
  };
  GridPlanQuery q;
  q.dimension = dimension;
  q.start = point("start");
  q.goal = point("goal");
  if (const Json* s = reader.Optional("search")) {
    const std::string name = s->is_string() ? s->get<std::string>() : "";
    if (name == "any_angle") {
      q.search = pl::Search::kAnyAngle;
    } else if (name == "exact" && dimension == 2) {
      q.search = pl::Search::kExact;
    } else if (name != "astar") {
      throw SchemaViolation("/search", dimension == 2 ? "on a 2D C-space grid search is \"astar\", "
                                                        "\"any_angle\" or \"exact\""
                                                      : "on a 3D C-space grid search is \"astar\" "
                                                        "or \"any_angle\"");
    }
  }
  q.deadline = ReadDeadline(reader, ctx);
  return q;
}

void CheckBlockedPolygons(std::size_t vertices, std::size_t cells, const RequestContext& ctx,
                          const std::string& pointer, const std::string& what) {
  if (vertices > ctx.limits.max_vertices_per_request) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the blocked cells' polygons have " + std::to_string(vertices) +
                      " vertices; the limit for " + what + " is " +
                      std::to_string(ctx.limits.max_vertices_per_request),
                  {{pointer, "too many corners for " + what}}, "too_many_vertices");
  }
  // 5 bytes a cell while the polygons are traced (labels and walked edges),
  // and about 200 bytes a vertex: the rings, their copies in the segment
  // index and the corners' turning points.
  ReserveGridMemory(ctx, (5.0 * double(cells) + 200.0 * double(vertices)) / kGridBytesPerCell,
                    pointer);
}

namespace {

// search "exact" on a 2D C-space grid: the polygon form's exact search among
// the closed set cells (planner::BlockedPolygons in the frame's units).
Json RunGridExact(const pl::ShortestPaths2d& paths, const gm::GridFrame& f, const GridPlanQuery& q,
                  std::chrono::steady_clock::time_point t0) {
  Plan2dQuery query;
  query.frame = pl::GridFrame{{f.origin.x, f.origin.y}, f.cell, f.nx, f.ny};  // the bounds
  query.start = {q.start.x, q.start.y};
  query.goal = {q.goal.x, q.goal.y};
  query.search = pl::Search::kExact;
  query.refine = false;
  query.deadline = q.deadline;
  Json out = RunPlan2d(paths, query, t0);
  out["guarantee"] =
      "the shortest path in the closed cells the exact C-obstacle does not meet (it may touch "
      "the others' boundaries): the path is free";
  return out;
}

}  // namespace

Json RunGridPlan(const GridCspace& c, const pl::VoxelGrid* voxels, const GridPlanQuery& q,
                 const RequestContext& ctx, const std::string& frame_pointer,
                 std::chrono::steady_clock::time_point t0, const pl::ShortestPaths2d* paths) {
  if (c.cells.frame().Dimension() != q.dimension) {
    throw SchemaViolation(frame_pointer, q.dimension == 2 ? "a 2D plan needs a 2D frame"
                                                          : "a 3D plan needs a 3D frame");
  }
  if (q.search == pl::Search::kExact) {
    if (paths != nullptr) return RunGridExact(*paths, c.cells.frame(), q, t0);
    CheckBlockedPolygons(pl::BlockedPolygonVertices(pl::OccupancyOfBits(c.cells)),
                         c.cells.frame().Cells(), ctx, frame_pointer, "search exact");
    return RunGridExact(pl::ShortestPaths2d(pl::BlockedPolygons(c.cells)), c.cells.frame(), q, t0);
  }
  ReserveGridMemory(ctx, static_cast<double>(c.cells.frame().Cells()), frame_pointer);
  std::optional<pl::VoxelGrid> made;
  if (voxels == nullptr) voxels = &made.emplace(pl::VoxelGridFromBits(c.cells));
  const pl::PathPlan3 plan =
      pl::Plan(pl::OccupancySpace3{*voxels}, {q.start, q.goal, q.search, q.deadline});
  Json path = Json::array();
  for (const gm::Point3& p : plan.path) {
    path.push_back(q.dimension == 3 ? Json::array({p.x, p.y, p.z}) : Json::array({p.x, p.y}));
  }
  return {{"status", pl::PlanStatusName(plan.status)},
          {"path", std::move(path)},
          {"length", plan.length},
          {"guarantee",
           std::string(c.conservative
                           ? "every segment stays in grid cells that the exact C-obstacle does "
                             "not meet: the path is free"
                           : "every segment stays in free cells of the grid; the robot was "
                             "placed by whole cells, so placements between cell centres are "
                             "not checked")},
          {"stats",
           {{"expanded", plan.expanded}, {"cells", plan.cells}, {"elapsed_ms", ElapsedMs(t0)}}}};
}

Json PlanOnCspaceGrid(ObjectReader& reader, const RequestContext& ctx, int dimension,
                      std::chrono::steady_clock::time_point t0) {
  const GridPlanQuery q = ReadGridPlanQuery(reader, ctx, dimension);
  ObjectReader grid_reader(reader.Required("cspace_grid"), "/cspace_grid");
  const GridCspace c = ComputeGridCspace(grid_reader, "/cspace_grid", ctx, q.deadline);
  grid_reader.Finish();
  reader.Finish();
  return RunGridPlan(c, nullptr, q, ctx, "/cspace_grid/frame/size", t0);
}

Json GridCspaceDocument(const GridCspace& c, bool rows, std::chrono::steady_clock::time_point t0) {
  CheckRowsEncoding(rows, c.cells.frame());
  return GridDocument(c, rows, t0);
}

// "encoding": "bits" (default) or "rows" (2D frames only: checked by the caller).
bool ReadGridEncoding(ObjectReader& reader) {
  const Json* e = reader.Optional("encoding");
  if (e == nullptr || (e->is_string() && e->get<std::string>() == "bits")) return false;
  if (e->is_string() && e->get<std::string>() == "rows") return true;
  throw SchemaViolation("/encoding", "expected \"bits\" or \"rows\"");
}

}  // namespace cspace::server::internal
