#include "cspace/planner/voxel_3d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace cspace::planner {
namespace {

using geometry::ConvexObstacle3;
using geometry::Point3;

struct Move {
  int dx, dy, dz;
  double cost;
  int block_size;                           // voxels of the move's block other than the origin
  std::array<std::array<int, 3>, 7> block;  // their offsets
};

std::array<Move, 26> MakeMoves() {
  std::array<Move, 26> moves{};
  int m = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        Move& mv = moves[m++];
        mv.dx = dx, mv.dy = dy, mv.dz = dz;
        mv.cost = std::sqrt(double(dx * dx + dy * dy + dz * dz));
        mv.block_size = 0;
        for (int ez : {0, dz}) {
          for (int ey : {0, dy}) {
            for (int ex : {0, dx}) {
              if (ex == 0 && ey == 0 && ez == 0) continue;
              const std::array<int, 3> off{ex, ey, ez};
              bool seen = false;
              for (int b = 0; b < mv.block_size; ++b) seen = seen || mv.block[b] == off;
              if (!seen) mv.block[mv.block_size++] = off;
            }
          }
        }
      }
    }
  }
  return moves;
}

const std::array<Move, 26> kMoves = MakeMoves();

bool LegalMove3(const VoxelGrid& grid, int i, int j, int k, const Move& m) {
  for (int b = 0; b < m.block_size; ++b) {
    const int x = i + m.block[b][0], y = j + m.block[b][1], z = k + m.block[b][2];
    if (!grid.Inside(x, y, z) || grid.Blocked(x, y, z)) return false;
  }
  return true;
}

// Exact lower bound of the 26-connected path length (sorted deltas a >= b >= c).
double Octile3(int dx, int dy, int dz) {
  std::array<int, 3> d{std::abs(dx), std::abs(dy), std::abs(dz)};
  std::sort(d.begin(), d.end());
  const double c = d[0], b = d[1], a = d[2];
  return std::sqrt(3.0) * c + std::sqrt(2.0) * (b - c) + (a - b);
}

double Dist(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

struct Cell3 {
  int i, j, k;
};

Cell3 CellOf(const VoxelFrame& f, const Point3& p) {
  return {static_cast<int>(std::floor((p.x - f.origin.x) / f.voxel)),
          static_cast<int>(std::floor((p.y - f.origin.y) / f.voxel)),
          static_cast<int>(std::floor((p.z - f.origin.z) / f.voxel))};
}

// Start and goal checks shared by both searches.
bool Begin(const std::vector<ConvexObstacle3>& obstacles, const VoxelGrid& grid, Cell3 s, Cell3 g,
           const Point3& start, const Point3& goal, PathPlan3& out) {
  out.cells = grid.frame.Cells();
  if (!grid.Inside(s.i, s.j, s.k) || !grid.Inside(g.i, g.j, g.k)) {
    out.status = PlanStatus::kOutOfBounds;
  } else if (grid.Blocked(s.i, s.j, s.k) || SegmentHitsObstacles(start, start, obstacles)) {
    out.status = PlanStatus::kStartInCollision;
  } else if (grid.Blocked(g.i, g.j, g.k) || SegmentHitsObstacles(goal, goal, obstacles)) {
    out.status = PlanStatus::kGoalInCollision;
  } else {
    return true;
  }
  return false;
}

// Verifies every segment exactly and measures the path; a failed check (a
// bug, never expected) drops the plan rather than return a colliding path.
void Finish(const std::vector<ConvexObstacle3>& obstacles, PathPlan3& out) {
  out.path.erase(std::unique(out.path.begin(), out.path.end()), out.path.end());
  out.length = 0;
  for (std::size_t k = 1; k < out.path.size(); ++k) {
    if (SegmentHitsObstacles(out.path[k - 1], out.path[k], obstacles)) {
      out.status = PlanStatus::kNoPath;
      out.path.clear();
      out.length = 0;
      return;
    }
    out.length += Dist(out.path[k - 1], out.path[k]);
  }
}

// Marks the contiguous run of blocked voxels of one row for one obstacle.
void VoxelizeRow(const ConvexObstacle3& o, const VoxelFrame& f, int i0, int i1, int j, int k,
                 VoxelGrid& grid) {
  int first = i0;
  while (first <= i1 && !o.MeetsBox(f.Box(first, j, k))) ++first;
  if (first > i1) return;
  int last = i1;
  while (last > first && !o.MeetsBox(f.Box(last, j, k))) --last;
  for (int i = first; i <= last; ++i) grid.blocked[grid.Index(i, j, k)] = 1;
}

}  // namespace

bool SegmentHitsObstacles(const Point3& p, const Point3& q,
                          const std::vector<ConvexObstacle3>& obstacles) {
  for (const ConvexObstacle3& o : obstacles) {
    if (o.MeetsSegment(p, q)) return true;
  }
  return false;
}

bool VoxelizeConservative(const std::vector<ConvexObstacle3>& obstacles, const VoxelFrame& f,
                          const geometry::Deadline& deadline, VoxelGrid& grid) {
  grid.frame = f;
  grid.blocked.assign(f.Cells(), 0);
  for (const ConvexObstacle3& o : obstacles) {
    const geometry::Box3& b = o.bounds();
    // One voxel of slack on each side covers the rounding of the division;
    // MeetsBox then decides exactly.
    auto range = [](double lo, double hi, double origin, double v, int n, int& a, int& z) {
      a = std::max(0, static_cast<int>(std::floor((lo - origin) / v)) - 1);
      z = std::min(n - 1, static_cast<int>(std::floor((hi - origin) / v)) + 1);
    };
    int i0, i1, j0, j1, k0, k1;
    if (b.hi.x < f.X(0) || b.hi.y < f.Y(0) || b.hi.z < f.Z(0) || b.lo.x > f.X(f.nx) ||
        b.lo.y > f.Y(f.ny) || b.lo.z > f.Z(f.nz)) {
      continue;
    }
    range(b.lo.x, b.hi.x, f.origin.x, f.voxel, f.nx, i0, i1);
    range(b.lo.y, b.hi.y, f.origin.y, f.voxel, f.ny, j0, j1);
    range(b.lo.z, b.hi.z, f.origin.z, f.voxel, f.nz, k0, k1);
    for (int k = k0; k <= k1; ++k) {
      if (deadline.Expired()) return false;
      for (int j = j0; j <= j1; ++j) VoxelizeRow(o, f, i0, i1, j, k, grid);
    }
  }
  return true;
}

PathPlan3 PlanVoxelAStar(const std::vector<ConvexObstacle3>& obstacles, const VoxelGrid& grid,
                         Point3 start, Point3 goal, const geometry::Deadline& deadline) {
  PathPlan3 out;
  const VoxelFrame& f = grid.frame;
  const Cell3 s = CellOf(f, start), g = CellOf(f, goal);
  if (!Begin(obstacles, grid, s, g, start, goal, out)) return out;
  const std::size_t n = f.Cells();
  std::vector<double> gc(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(n, UINT32_MAX);
  std::vector<char> closed(n, 0);
  struct Open {
    double f, g;
    std::uint32_t cell;
    bool operator<(const Open& o) const { return f > o.f || (f == o.f && g < o.g); }
  };
  std::priority_queue<Open> open;
  const auto si = static_cast<std::uint32_t>(grid.Index(s.i, s.j, s.k));
  const auto gi = static_cast<std::uint32_t>(grid.Index(g.i, g.j, g.k));
  gc[si] = 0;
  open.push({Octile3(g.i - s.i, g.j - s.j, g.k - s.k), 0, si});
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.cell]) continue;
    closed[top.cell] = 1;
    if ((++out.expanded & 4095) == 0 && deadline.Expired()) {
      out.status = PlanStatus::kTimeout;
      return out;
    }
    if (top.cell == gi) break;
    const int i = static_cast<int>(top.cell % f.nx), j = static_cast<int>((top.cell / f.nx) % f.ny),
              k = static_cast<int>(top.cell / (std::size_t(f.nx) * f.ny));
    for (const Move& m : kMoves) {
      if (!LegalMove3(grid, i, j, k, m)) continue;
      const auto c = static_cast<std::uint32_t>(grid.Index(i + m.dx, j + m.dy, k + m.dz));
      const double ng = top.g + m.cost;
      if (closed[c] || ng >= gc[c]) continue;
      gc[c] = ng;
      parent[c] = top.cell;
      open.push({ng + Octile3(g.i - i - m.dx, g.j - j - m.dy, g.k - k - m.dz), ng, c});
    }
  }
  if (!closed[gi]) {
    out.status = PlanStatus::kNoPath;
    return out;
  }
  out.status = PlanStatus::kFound;
  std::vector<Point3> centres;
  for (std::uint32_t c = gi; c != UINT32_MAX; c = parent[c]) {
    centres.push_back(f.Center(static_cast<int>(c % f.nx), static_cast<int>((c / f.nx) % f.ny),
                               static_cast<int>(c / (std::size_t(f.nx) * f.ny))));
  }
  out.path.push_back(start);
  out.path.insert(out.path.end(), centres.rbegin(), centres.rend());
  out.path.push_back(goal);
  Finish(obstacles, out);
  return out;
}

PathPlan3 PlanVoxelAnyAngle(const std::vector<ConvexObstacle3>& obstacles, const VoxelGrid& grid,
                            Point3 start, Point3 goal, const geometry::Deadline& deadline) {
  PathPlan3 out;
  const VoxelFrame& f = grid.frame;
  const Cell3 s = CellOf(f, start), g = CellOf(f, goal);
  if (!Begin(obstacles, grid, s, g, start, goal, out)) return out;
  const std::size_t n = f.Cells(), layer = std::size_t(f.nx) * f.ny;
  const auto si = static_cast<std::uint32_t>(grid.Index(s.i, s.j, s.k));
  const auto gi = static_cast<std::uint32_t>(grid.Index(g.i, g.j, g.k));
  auto pos = [&](std::uint32_t c) {
    if (c == si) return start;
    if (c == gi) return goal;
    return f.Center(static_cast<int>(c % f.nx), static_cast<int>((c / f.nx) % f.ny),
                    static_cast<int>(c / layer));
  };
  std::vector<double> gc(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(n, UINT32_MAX);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  gc[si] = 0;
  parent[si] = si;
  open.push({Dist(start, goal), si});
  while (!open.empty()) {
    const auto [fv, c] = open.top();
    open.pop();
    if (closed[c]) continue;
    const int i = static_cast<int>(c % f.nx), j = static_cast<int>((c / f.nx) % f.ny),
              k = static_cast<int>(c / layer);
    // Lazy Theta*: the parent link was assumed visible; check it now and
    // fall back to the best closed grid neighbour when it is not.
    if (parent[c] != c && SegmentHitsObstacles(pos(parent[c]), pos(c), obstacles)) {
      gc[c] = std::numeric_limits<double>::infinity();
      for (const Move& m : kMoves) {
        if (!LegalMove3(grid, i, j, k, m)) continue;
        const auto nb = static_cast<std::uint32_t>(grid.Index(i + m.dx, j + m.dy, k + m.dz));
        if (!closed[nb]) continue;
        const double cand = gc[nb] + Dist(pos(nb), pos(c));
        if (cand < gc[c]) {
          gc[c] = cand;
          parent[c] = nb;
        }
      }
    }
    closed[c] = 1;
    if ((++out.expanded & 1023) == 0 && deadline.Expired()) {
      out.status = PlanStatus::kTimeout;
      return out;
    }
    if (c == gi) break;
    for (const Move& m : kMoves) {
      if (!LegalMove3(grid, i, j, k, m)) continue;
      const auto nb = static_cast<std::uint32_t>(grid.Index(i + m.dx, j + m.dy, k + m.dz));
      if (closed[nb]) continue;
      const std::uint32_t p = parent[c];
      const double cand = gc[p] + Dist(pos(p), pos(nb));
      if (cand < gc[nb]) {
        gc[nb] = cand;
        parent[nb] = p;
        open.push({cand + Dist(pos(nb), goal), nb});
      }
    }
  }
  if (!closed[gi]) {
    out.status = PlanStatus::kNoPath;
    return out;
  }
  out.status = PlanStatus::kFound;
  for (std::uint32_t c = gi;; c = parent[c]) {
    out.path.push_back(pos(c));
    if (c == si) break;
  }
  std::reverse(out.path.begin(), out.path.end());
  Finish(obstacles, out);
  return out;
}

}  // namespace cspace::planner
