#include "cspace/planner/voxel_3d.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "cspace/geometry/index_math.h"
#include "cspace/planner/plan.h"
#include "graph_search.h"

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

// The voxel of index c (x fastest, then y, then z).
Cell3 CellAt(const VoxelFrame& f, std::uint32_t c) {
  const std::size_t layer = std::size_t(f.nx) * f.ny;
  return {static_cast<int>(c % f.nx), static_cast<int>((c / f.nx) % f.ny),
          static_cast<int>(c / layer)};
}

// Calls visit(index, cost) for every legal move from voxel c.
template <class Visit>
void ForEachVoxelMove(const VoxelGrid& grid, Cell3 c, Visit&& visit) {
  for (const Move& m : kMoves) {
    if (!LegalMove3(grid, c.i, c.j, c.k, m)) continue;
    visit(static_cast<std::uint32_t>(grid.Index(c.i + m.dx, c.j + m.dy, c.k + m.dz)), m.cost);
  }
}

// The voxel of p; an index of -1 or n when p is outside the frame.
Cell3 CellOf(const VoxelFrame& f, const Point3& p) {
  return {geometry::FloorIndex((p.x - f.origin.x) / f.voxel, -1, f.nx),
          geometry::FloorIndex((p.y - f.origin.y) / f.voxel, -1, f.ny),
          geometry::FloorIndex((p.z - f.origin.z) / f.voxel, -1, f.nz)};
}

// Start and goal checks shared by both searches; point_free(p) is the exact
// check of an endpoint beyond its voxel's.
template <class PointFree>
bool Begin(const VoxelGrid& grid, Cell3 s, Cell3 g, const Point3& start, const Point3& goal,
           PointFree&& point_free, PathPlan3& out) {
  out.cells = grid.frame.Cells();
  if (!grid.Inside(s.i, s.j, s.k) || !grid.Inside(g.i, g.j, g.k)) {
    out.status = PlanStatus::kOutOfBounds;
  } else if (grid.Blocked(s.i, s.j, s.k) || !point_free(start)) {
    out.status = PlanStatus::kStartInCollision;
  } else if (grid.Blocked(g.i, g.j, g.k) || !point_free(goal)) {
    out.status = PlanStatus::kGoalInCollision;
  } else {
    return true;
  }
  return false;
}

// Verifies every segment (sees(p, q)) and measures the path; a failed check
// (a bug, never expected) drops the plan rather than return a colliding path.
template <class Sees>
void Finish(Sees&& sees, PathPlan3& out) {
  out.path.erase(std::unique(out.path.begin(), out.path.end()), out.path.end());
  out.length = 0;
  for (std::size_t k = 1; k < out.path.size(); ++k) {
    if (!sees(out.path[k - 1], out.path[k])) {
      out.status = PlanStatus::kNoPath;
      out.path.clear();
      out.length = 0;
      return;
    }
    out.length += Dist(out.path[k - 1], out.path[k]);
  }
}

// The voxel search both spaces share: sees(p, q) decides a segment (the
// any-angle sight and the final check), point_free(p) an endpoint.
template <class Sees, class PointFree>
PathPlan3 PlanOnVoxels(const VoxelGrid& grid, const PlanQuery<Point3>& q, Sees&& sees,
                       PointFree&& point_free) {
  PathPlan3 out;
  const VoxelFrame& f = grid.frame;
  const Cell3 s = CellOf(f, q.start), g = CellOf(f, q.goal);
  if (!Begin(grid, s, g, q.start, q.goal, point_free, out)) return out;
  const auto si = static_cast<std::uint32_t>(grid.Index(s.i, s.j, s.k));
  const auto gi = static_cast<std::uint32_t>(grid.Index(g.i, g.j, g.k));
  auto pos = [&](std::uint32_t c) {
    if (c == si) return q.start;
    if (c == gi) return q.goal;
    const Cell3 k = CellAt(f, c);
    return f.Center(k.i, k.j, k.k);
  };
  // Line of sight costs more than a move: the any-angle search checks the
  // deadline more often.
  const detail::SearchOutcome search = detail::RunSearch(
      q.search, f.Cells(), si, gi,
      [&](std::uint32_t c, auto&& visit) { ForEachVoxelMove(grid, CellAt(f, c), visit); },
      [&](std::uint32_t c) {
        const Cell3 k = CellAt(f, c);
        return Octile3(g.i - k.i, g.j - k.j, g.k - k.k);
      },
      [&](std::uint32_t a, std::uint32_t b) { return Dist(pos(a), pos(b)); },
      [&](std::uint32_t a, std::uint32_t b) { return sees(pos(a), pos(b)); }, q.deadline, 1023);
  out.status = search.status;
  out.expanded = search.expanded;
  if (search.status != PlanStatus::kFound) return out;
  if (q.search == Search::kAnyAngle) {
    for (std::uint32_t c : search.path) out.path.push_back(pos(c));
  } else {
    out.path.push_back(q.start);
    for (std::uint32_t c : search.path) {
      const Cell3 k = CellAt(f, c);
      out.path.push_back(f.Center(k.i, k.j, k.k));
    }
    out.path.push_back(q.goal);
  }
  Finish(sees, out);
  return out;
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

geometry::Result<VoxelGrid> VoxelizeConservative(const std::vector<ConvexObstacle3>& obstacles,
                                                 const VoxelFrame& f,
                                                 const geometry::Deadline& deadline) {
  VoxelGrid grid;
  grid.frame = f;
  grid.blocked.assign(f.Cells(), 0);
  for (const ConvexObstacle3& o : obstacles) {
    const geometry::Box3& b = o.bounds();
    // One voxel of slack on each side covers the rounding of the division;
    // MeetsBox then decides exactly.
    // Indices are clamped before conversion: a C-obstacle reaching 1e15 voxels
    // away costs nothing and never overflows.
    auto range = [](double lo, double hi, double origin, double v, int n, int& a, int& z) {
      a = std::max(0, geometry::FloorIndex((lo - origin) / v, -1, n) - 1);
      z = std::min(n - 1, geometry::FloorIndex((hi - origin) / v, -1, n) + 1);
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
      if (deadline.Expired()) {
        return geometry::Error{
            geometry::Status::kCancelled, "the deadline passed during voxelization", {}};
      }
      for (int j = j0; j <= j1; ++j) VoxelizeRow(o, f, i0, i1, j, k, grid);
    }
  }
  return grid;
}

PathPlan3 Plan(const VoxelSpace3& space, const PlanQuery<Point3>& q) {
  const std::vector<ConvexObstacle3>& obstacles = space.c_obstacles;
  return PlanOnVoxels(
      space.grid, q,
      [&](const Point3& a, const Point3& b) { return !SegmentHitsObstacles(a, b, obstacles); },
      [&](const Point3& p) { return !SegmentHitsObstacles(p, p, obstacles); });
}

PathPlan3 Plan(const OccupancySpace3& space, const PlanQuery<Point3>& q) {
  return PlanOnVoxels(
      space.grid, q,
      [&](const Point3& a, const Point3& b) { return SegmentFreeOnGrid(space.grid, a, b); },
      [](const Point3&) { return true; });
}

}  // namespace cspace::planner
