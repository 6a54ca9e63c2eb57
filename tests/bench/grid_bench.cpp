// cspace-bench grid: C-space grids by word-parallel dilation against Wang's
// direct volume-translation loop (Fig. 7) in the same run. The direct loop
// runs on a window of output cells where the whole grid would take too long;
// the window's cells must be identical, and its time per cell is scaled to
// the grid for the ratio.
#include <chrono>
#include <cstdio>
#include <random>

#include <nlohmann/json.hpp>

#include "bench.h"
#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/volume_translation.h"
#include "cspace/server/base64.h"
#include "server_process.h"
#include "server_timing.h"

namespace cspace::bench {
namespace {

namespace gm = cspace::geometry;

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Rectangular walls and blocks on a grid (a synthetic building map).
gm::BitGrid Blocks(const gm::GridFrame& f, int count, int max_side, unsigned seed) {
  gm::BitGrid g(f);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, f.nx - 1), y(0, f.ny - 1), z(0, f.nz - 1),
      side(1, max_side), thin(1, 3);
  for (int n = 0; n < count; ++n) {
    const bool wall = n % 2 == 0;
    const int x0 = x(rng), y0 = y(rng), z0 = z(rng);
    const int sx = wall ? side(rng) : thin(rng), sy = wall ? thin(rng) : side(rng);
    const int sz = f.nz == 1 ? 1 : side(rng);
    for (int k = z0; k < std::min(f.nz, z0 + sz); ++k) {
      for (int j = y0; j < std::min(f.ny, y0 + sy); ++j) {
        for (int i = x0; i < std::min(f.nx, x0 + sx); ++i) g.Set(i, j, k);
      }
    }
  }
  return g;
}

struct Case {
  const char* name;
  gm::BitGrid obstacle;
  std::vector<gm::CellOffset> offsets;
  gm::CellWindow window;        // where the direct loop runs
  double prepare_s = 0;         // rasterising the solids, not part of either side
  nlohmann::json request = {};  // the same case for POST /v1/cspace/grid (or implicit)
  const char* route = "/v1/cspace/grid";
  nlohmann::json cells = {};  // the library's answer (base64 bits), which the server's must equal
};

nlohmann::json Bits(const gm::BitGrid& g) {
  const std::vector<std::uint8_t> bytes = g.PackedBytes();
  return server::Base64Encode(
      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

bool RunCase(Case& c) {
  const gm::GridFrame& f = c.obstacle.frame();
  auto t0 = std::chrono::steady_clock::now();
  const auto fast = gm::Dilate(c.obstacle, c.offsets, gm::Outside::kFree, {}, 2);
  const double fast_s = Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const auto direct = gm::DilateDirect(c.obstacle, c.offsets, gm::Outside::kFree, {}, c.window);
  const double direct_s = Seconds(t0);
  const gm::CellWindow& w = c.window;
  const double window_cells = double(w.hi[0] - w.lo[0]) * (w.hi[1] - w.lo[1]) * (w.hi[2] - w.lo[2]);
  bool same = true;
  for (int k = w.lo[2]; k < w.hi[2]; ++k) {
    for (int j = w.lo[1]; j < w.hi[1]; ++j) {
      for (int i = w.lo[0]; i < w.hi[0]; ++i) {
        same = same && fast.value().Get(i, j, k) == direct.value().Get(i, j, k);
      }
    }
  }
  const double direct_full_s = direct_s * double(f.Cells()) / window_cells;
  c.cells = Bits(fast.value());
  std::printf("%-34s %9zu %8zu %10.2f %12.1f %10.2f %8.0fx %s\n", c.name, f.Cells(),
              c.offsets.size(), fast_s * 1e3, direct_full_s * 1e3, c.prepare_s * 1e3,
              direct_full_s / fast_s, same ? "identical" : "DIFFERENT");
  return same;
}

gm::CellWindow Window(int x0, int x1, int y0, int y1, int z0, int z1) {
  return {{x0, y0, z0}, {x1, y1, z1}};
}

nlohmann::json FrameJson(const gm::GridFrame& f) {
  if (f.Dimension() == 2) {
    return {{"origin", {f.origin.x, f.origin.y}}, {"cell", f.cell}, {"size", {f.nx, f.ny}}};
  }
  return {{"origin", {f.origin.x, f.origin.y, f.origin.z}},
          {"cell", f.cell},
          {"size", {f.nx, f.ny, f.nz}}};
}

// Each case through the real server on loopback: the median wall time of 5
// requests (after one) and of their Server-Timing total and compute; the
// answer's cells must be the library's, bit for bit.
bool RunThroughServer(const std::vector<Case>& cases) {
  testing::ServerProcess server(CSPACE_SERVER_BIN,
                                {"--data-dir", "/tmp/cspace-bench-grid", "--no-access-log"});
  if (!server.ok()) {
    std::printf("the server did not start\n");
    return false;
  }
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(120, 0);
  std::printf("\nthrough cspace-server on loopback (JSON, one keep-alive client, median of 5)\n");
  std::printf("%-34s %10s %10s %10s %12s %s\n", "case", "body KiB", "wall ms", "total ms",
              "compute ms", "cells");
  bool ok = true;
  for (const Case& c : cases) {
    const std::string body = c.request.dump();
    const Timing t = Measure(client, c.route, body, "application/json", 1, 5);
    const bool same = t.status == 200 && nlohmann::json::parse(t.body)["cells"] == c.cells;
    ok &= same;
    std::printf("%-34s %10.0f %10.2f %10.2f %12.2f %s\n", c.name, body.size() / 1024.0, t.wall_ms,
                t.total_ms, t.compute_ms, same ? "identical" : "DIFFERENT");
  }
  return ok;
}

}  // namespace

int RunGrid() {
  std::printf("grid C-spaces: word-parallel dilation (2 threads) vs the direct Fig. 7 loop\n");
  std::printf("%-34s %9s %8s %10s %12s %10s %9s %s\n", "case", "cells", "offsets", "fast ms",
              "direct ms*", "raster ms", "ratio", "window");
  bool ok = true;
  std::vector<Case> cases;
  {  // 2D 1024^2 map and a 40 x 20-cell footprint: a box solid here, the polygon to the server.
    const gm::GridFrame f{{0, 0, 0}, 1.0, 1024, 1024, 1};
    const auto t0 = std::chrono::steady_clock::now();
    const auto robot = gm::ImplicitSolid::Box({-20, -10, -1}, {20, 10, 1});
    const auto offsets = gm::ConservativeOffsets(robot, 1.0, 2, 1 << 20, {});
    Case c{"2D 1024^2 map (+) 40x20 footprint", Blocks(f, 600, 120, 1), offsets.value(),
           Window(300, 556, 300, 556, 0, 1), Seconds(t0)};
    ok &= RunCase(c);
    c.request = {{"frame", FrameJson(f)},
                 {"obstacle", {{"bits", Bits(c.obstacle)}}},
                 {"robot", {{"polygon", {{-20, -10}, {20, -10}, {20, 10}, {-20, 10}}}}}};
    cases.push_back(std::move(c));
  }
  {  // 3D 256^3 occupancy and a 32^3 voxel robot (a ball of cells of radius 16).
    const gm::GridFrame f{{0, 0, 0}, 1.0, 256, 256, 256};
    std::vector<gm::CellOffset> ball;
    for (int z = -16; z < 16; ++z) {
      for (int y = -16; y < 16; ++y) {
        for (int x = -16; x < 16; ++x) {
          const double dx = x + 0.5, dy = y + 0.5, dz = z + 0.5;
          if (dx * dx + dy * dy + dz * dz <= 16 * 16) ball.push_back({x, y, z});
        }
      }
    }
    Case c{"3D 256^3 occupancy (+) 32^3 voxels", Blocks(f, 300, 40, 2), ball,
           Window(120, 136, 120, 136, 120, 136)};
    ok &= RunCase(c);
    nlohmann::json cells = nlohmann::json::array();
    for (const gm::CellOffset& o : ball) cells.push_back({o.dx, o.dy, o.dz});
    c.request = {{"frame", FrameJson(f)},
                 {"obstacle", {{"bits", Bits(c.obstacle)}}},
                 {"robot", {{"cells", cells}}}};
    cases.push_back(std::move(c));
  }
  for (const int n : {50, 256}) {  // G surface (+) sphere of radius 0.05 on [-1, 0]^3.
    const gm::GridFrame f{{-1, -1, -1}, 1.0 / n, n, n, n};
    const auto t0 = std::chrono::steady_clock::now();
    const auto G =
        gm::ImplicitSolid::Periodic(gm::PeriodicFamilyTerms(gm::PeriodicFamily::kG, 1, 4, 3));
    const auto cells = gm::RasterizeConservative(G, f, {}, 2);
    const auto offsets =
        gm::ConservativeOffsets(gm::ImplicitSolid::Sphere({0, 0, 0}, 0.05), f.cell, 3, 1 << 22, {});
    const double prepare = Seconds(t0);
    Case c{n == 50 ? "G surface (+) sphere, 50^3" : "G surface (+) sphere, 256^3", cells.value(),
           offsets.value(),
           n == 50 ? Window(0, 50, 0, 50, 0, 50) : Window(100, 132, 100, 132, 100, 132), prepare};
    ok &= RunCase(c);
    c.request = {{"frame", FrameJson(f)},
                 {"obstacle", {{"solid", {{"periodic", {{"family", "G"}}}}}}},
                 {"robot", {{"solid", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.05}}}}}}}};
    cases.push_back(std::move(c));
  }
  std::printf("* direct ms: the direct loop's time on the window, scaled to the whole grid\n");
  ok &= RunThroughServer(cases);
  return ok ? 0 : 1;
}

}  // namespace cspace::bench
