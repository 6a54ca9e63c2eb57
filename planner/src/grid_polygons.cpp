#include "cspace/planner/grid_polygons.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cspace/geometry/assert.h"

namespace cspace::planner {
namespace {

// The four edge directions of the lattice, counter-clockwise from east: a
// left turn is d + 1, a right turn d + 3 (mod 4).
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// The grid with a ring of blocked cells around it (the map's surroundings),
// cells beyond that ring free, in padded coordinates: padded cell (i, j) is
// map cell (i - 1, j - 1).
class Padded {
 public:
  explicit Padded(const OccupancyGrid& grid)
      : grid_(grid), width_(grid.width() + 2), height_(grid.height() + 2) {}
  int width() const { return width_; }
  int height() const { return height_; }
  bool Blocked(int i, int j) const {
    if (i < 0 || j < 0 || i >= width_ || j >= height_) return false;
    if (i == 0 || j == 0 || i == width_ - 1 || j == height_ - 1) return true;
    return grid_.Blocked(i - 1, j - 1);
  }
  std::size_t Cell(int i, int j) const { return std::size_t(j) * width_ + i; }
  // Lattice point (x, y), 0 <= x <= width, 0 <= y <= height.
  std::size_t Vertex(int x, int y) const { return std::size_t(y) * (width_ + 1) + x; }

  // The cell on the left of the edge leaving (x, y) in direction d, and the
  // one on its right: the edge is on the boundary, blocked side left, when
  // the first is blocked and the second free.
  std::pair<int, int> Left(int x, int y, int d) const {
    static constexpr int kLx[4] = {0, -1, -1, 0}, kLy[4] = {0, 0, -1, -1};
    return {x + kLx[d], y + kLy[d]};
  }
  std::pair<int, int> Right(int x, int y, int d) const {
    static constexpr int kRx[4] = {0, 0, -1, -1}, kRy[4] = {-1, 0, 0, -1};
    return {x + kRx[d], y + kRy[d]};
  }
  bool Boundary(int x, int y, int d) const {
    const auto [lx, ly] = Left(x, y, d);
    const auto [rx, ry] = Right(x, y, d);
    return Blocked(lx, ly) && !Blocked(rx, ry);
  }

 private:
  const OccupancyGrid& grid_;
  int width_, height_;
};

// 8-connected components of the padded grid's blocked cells (closed
// squares that touch at a corner leave no gap between them), numbered in
// row-major order of their first cell (the surroundings' ring is 0); -1 for
// free cells. An explicit stack: no recursion depth to run out of.
std::vector<std::int32_t> Components(const Padded& p, std::int32_t& count) {
  std::vector<std::int32_t> label(std::size_t(p.width()) * p.height(), -1);
  std::vector<std::pair<int, int>> stack;
  count = 0;
  for (int j = 0; j < p.height(); ++j) {
    for (int i = 0; i < p.width(); ++i) {
      if (!p.Blocked(i, j) || label[p.Cell(i, j)] >= 0) continue;
      label[p.Cell(i, j)] = count;
      stack.push_back({i, j});
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (!p.Blocked(nx, ny) || label[p.Cell(nx, ny)] >= 0) continue;
            label[p.Cell(nx, ny)] = count;
            stack.push_back({nx, ny});
          }
        }
      }
      ++count;
    }
  }
  return label;
}

// Twice the signed area of a lattice ring, exactly (coordinates below 2^31,
// so every product and the sum fit in 64 bits for grids under 2^30 cells).
std::int64_t TwiceArea(const std::vector<std::pair<int, int>>& ring) {
  std::int64_t sum = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto [x0, y0] = ring[k];
    const auto [x1, y1] = ring[(k + 1) % ring.size()];
    sum += std::int64_t(x0) * y1 - std::int64_t(x1) * y0;
  }
  return sum;
}

// The ring that starts with the boundary edge leaving (x, y) in direction
// d: at each lattice point the walk takes the boundary edge that turns
// right, else the one straight on, else the one that turns left. Only where
// two blocked cells touch diagonally are there two (a left and a right
// turn); turning right keeps to the free cell the walk came along, so a
// ring is the whole boundary between one 8-connected component of blocked
// cells and one 4-connected region of free cells (the two connectivities
// are dual: each such pair shares one closed boundary curve). Marks the
// edges walked in `done` (one bit per direction per lattice point); records
// the turning points.
std::vector<std::pair<int, int>> Walk(const Padded& p, int x, int y, int d,
                                      std::vector<std::uint8_t>& done) {
  std::vector<std::pair<int, int>> ring;
  const int x0 = x, y0 = y, d0 = d;
  do {
    done[p.Vertex(x, y)] |= std::uint8_t(1u << d);
    x += kDx[d];
    y += kDy[d];
    int next = -1;
    for (const int turn : {3, 0, 1}) {
      if (p.Boundary(x, y, (d + turn) % 4)) {
        next = (d + turn) % 4;
        break;
      }
    }
    CSPACE_ASSERT(next >= 0);  // a boundary edge that enters a point leaves it
    if (next != d) ring.push_back({x, y});
    d = next;
  } while (x != x0 || y != y0 || d != d0);
  // The first point the walk left from, first (when it is a turn).
  if (!ring.empty() && ring.back() == std::pair{x0, y0}) {
    std::rotate(ring.begin(), ring.end() - 1, ring.end());
  }
  return ring;
}

}  // namespace

std::size_t BlockedPolygonVertices(const OccupancyGrid& grid) {
  const Padded p(grid);
  std::size_t count = 0;
  for (int y = 0; y <= p.height(); ++y) {
    for (int x = 0; x <= p.width(); ++x) {
      const bool sw = p.Blocked(x - 1, y - 1), se = p.Blocked(x, y - 1);
      const bool nw = p.Blocked(x - 1, y), ne = p.Blocked(x, y);
      const int blocked = sw + se + nw + ne;
      if (blocked == 1 || blocked == 3) count += 1;
      if (blocked == 2 && sw == ne) count += 2;
    }
  }
  return count;
}

geometry::PolygonSet BlockedPolygons(const OccupancyGrid& grid) {
  const Padded p(grid);
  std::int32_t count = 0;
  const std::vector<std::int32_t> label = Components(p, count);
  geometry::PolygonSet out(static_cast<std::size_t>(count));
  std::vector<std::uint8_t> done(std::size_t(p.width() + 1) * (p.height() + 1), 0);
  for (int y = 0; y <= p.height(); ++y) {
    for (int x = 0; x <= p.width(); ++x) {
      for (int d = 0; d < 4; ++d) {
        if ((done[p.Vertex(x, y)] >> d & 1) != 0 || !p.Boundary(x, y, d)) continue;
        const std::vector<std::pair<int, int>> lattice = Walk(p, x, y, d, done);
        const auto [cx, cy] = p.Left(x, y, d);
        geometry::PolygonWithHoles& polygon = out[label[p.Cell(cx, cy)]];
        geometry::Ring ring;
        ring.reserve(lattice.size());
        for (const auto& [i, j] : lattice) ring.push_back({double(i - 1), double(j - 1)});
        if (TwiceArea(lattice) > 0) {
          // One outer ring per component: the boundary with the region
          // around it.
          CSPACE_ASSERT(polygon.outer.empty());
          polygon.outer = std::move(ring);
        } else {
          polygon.holes.push_back(std::move(ring));
        }
      }
    }
  }
  return out;
}

OccupancyGrid OccupancyOfBits(const geometry::BitGrid& cells) {
  const geometry::GridFrame& f = cells.frame();
  OccupancyGrid grid(f.nx, f.ny);
  for (int j = 0; j < f.ny; ++j) {
    for (int i = 0; i < f.nx; ++i) {
      if (cells.Get(i, j, 0)) grid.SetBlocked(i, j, true);
    }
  }
  return grid;
}

geometry::PolygonSet BlockedPolygons(const geometry::BitGrid& cells) {
  const geometry::GridFrame& f = cells.frame();
  geometry::PolygonSet set = BlockedPolygons(OccupancyOfBits(cells));
  auto place = [&f](geometry::Ring& ring) {
    for (geometry::Point2& p : ring) {
      p = {f.X(static_cast<int>(p.x)), f.Y(static_cast<int>(p.y))};
    }
  };
  for (geometry::PolygonWithHoles& p : set) {
    place(p.outer);
    for (geometry::Ring& h : p.holes) place(h);
  }
  return set;
}

}  // namespace cspace::planner
