#pragma once
// The planner front end: one Plan(space, query) per kind of space, the search
// a parameter of the query, one result type. The spaces: an occupancy grid
// (cells), a conservative grid over exact 2D C-obstacles, a conservative
// voxel grid over exact convex 3D C-obstacles. Both searches run on the same
// graph code (src/graph_search.h).

#include <cstddef>
#include <optional>
#include <vector>

#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/geometry/types_3d.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/shortest_path_2d.h"
#include "cspace/planner/voxel_3d.h"

namespace cspace::planner {

enum class Search {
  kAStar,     // 8- (2D) or 26-connected (3D) A*, the octile heuristic: shortest on the grid
  kAnyAngle,  // Lazy Theta* (Nash, Koenig & Tovey, AAAI 2010): turning points, exact sight
  kExact,     // 2D C-obstacles only: the visibility graph (ShortestPaths2d), no grid
};

// "astar", "any_angle" or "exact".
const char* SearchName(Search search);

template <class Point>
struct PlanQuery {
  Point start, goal;
  Search search = Search::kAStar;
  geometry::Deadline deadline = {};
  // 2D C-obstacles with PolygonGrid2::paths: a grid path is tightened to a
  // locally shortest one, and a grid no_path retried by the exact search.
  bool refine = true;
  // The widest gap a no_path may leave unsearched (the answer's
  // complete_to at most this; 0: as complete as the searches can be). A grid
  // no_path that is already complete to it (2 sqrt 2 resolution) is not
  // retried exactly.
  double complete_to = 0.0;
};

// A proof that no path exists. kHole: hole `hole` of C-obstacle
// `c_obstacle` holds one endpoint (the start when start_inside) and not the
// other. kBounds: the C-obstacles that reach the frame's edge wall the frame
// into regions, and `region` (the boundary of the start's, the frame's edge
// and C-obstacle edges) holds the start and not the goal.
struct Separation {
  enum class Kind { kHole, kBounds };
  Kind kind = Kind::kHole;
  std::size_t c_obstacle = 0, hole = 0;
  bool start_inside = false;
  geometry::Ring region;  // kBounds
};

template <class Point>
struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Point> path;   // start to goal when found
  double length = 0.0;       // of the path (cell units on an occupancy grid)
  std::size_t expanded = 0;  // nodes taken off the open list
  std::size_t cells = 0;     // of the grid searched
  // On no_path among 2D C-obstacles: no path keeps a clearance above
  // complete_to / 2 from every C-obstacle (its endpoints included), so every
  // path would need a gap at most complete_to wide. 0 when not stated.
  double complete_to = 0.0;
  std::optional<Separation> proof;      // on no_path when proven: no path at all
  Search answered_by = Search::kAStar;  // the search whose path (or no_path) this is
};

using GridPlan = PlanResult<GridCell>;
using PathPlan = PlanResult<geometry::Point2>;
using PathPlan3 = PlanResult<geometry::Point3>;

// Exact 2D C-obstacles and a conservative grid of them (RasterizeConservative
// on frame; any grid, an empty one too, for Search::kExact, which plans
// inside the frame's box without it), and optionally the shortest-path
// structure of the same C-obstacles; all must outlive the call.
struct PolygonGrid2 {
  const geometry::PolygonSet& c_obstacles;
  const OccupancyGrid& grid;
  GridFrame frame;
  const ShortestPaths2d* paths = nullptr;  // needed by kExact and by refine
};

// An occupancy grid with the shortest-path structure of its blocked cells
// (ShortestPaths2d of BlockedPolygons of the same grid); both must outlive
// the call.
struct GridPolygons2 {
  const OccupancyGrid& grid;
  const ShortestPaths2d& paths;
};

// Exact convex 3D C-obstacles and a conservative voxel grid of them
// (VoxelizeConservative); both must outlive the call.
struct VoxelSpace3 {
  const std::vector<geometry::ConvexObstacle3>& c_obstacles;
  const VoxelGrid& grid;
};

// A C-space grid alone (VoxelGridFromBits of a conservative grid by volume
// translation): no exact C-obstacles behind it; it must outlive the call.
struct OccupancySpace3 {
  const VoxelGrid& grid;
};

// A path between two cells of an occupancy grid. A*: shortest 8-connected
// path, straight moves cost 1, diagonal ones sqrt 2 and need both side cells
// free (no corner cutting, as in the Moving AI benchmarks); ties towards
// larger g. Any-angle: the turning cells, visible pairs by GridLineOfSight,
// never longer than the A* optimum. Statuses out_of_bounds,
// start_in_collision, goal_in_collision before searching; timeout when the
// deadline passes (checked every 4096 expansions). O(N log N) for N cells.
GridPlan Plan(const OccupancyGrid& grid, const PlanQuery<GridCell>& query);

// A path among 2D C-obstacles: the search on the grid between the cells of
// start and goal; A* answers start -> cell centres -> goal, any-angle the
// turning points, seen exactly against the C-obstacle polygons (exact segment
// predicates, edges bucketed by cell). Every segment is checked against the
// exact C-obstacles (touching counts as collision) before it is returned;
// start_in_collision / goal_in_collision exactly when the point lies in or on
// a C-obstacle; out_of_bounds outside the frame. A free endpoint whose cell
// the conservative grid blocks becomes a node of its own, joined by exactly
// seen segments to the free cells within 1, 2, 4, 8 or 16 cells of it (the
// first radius that has any; no_path when none has); two such endpoints
// that see each other get the straight segment. A* keeps a consistent
// heuristic by lowering the octile distance by sqrt 2 times the goal's radius.
// A grid no_path has complete_to = 2 sqrt 2 resolution (1 + 1e-6): a path
// with more clearance than a cell's diagonal only visits free cells.
// With paths and query.refine: a found path is tightened
// (ShortestPaths2d::Tighten), a no_path retried by ShortestPaths2d::Shortest
// (answered_by kExact; its complete_to when it finds none) unless the grid's
// complete_to is at most query.complete_to. Search::kExact
// runs Shortest alone (paths required; no_path without it). With paths (and
// refine or kExact), no search runs when a hole of one C-obstacle holds
// exactly one endpoint: no_path with that proof. When the exact search then
// finds no path either, the C-obstacles are united with the ring around the
// frame (UnionPolygons): endpoints in different holes of that polygon are
// walled apart by C-obstacles that reach the frame's edge, a kBounds proof
// (decided on the union's rings, rounded once as the C-space's own are).
PathPlan Plan(const PolygonGrid2& space, const PlanQuery<geometry::Point2>& query);

// A path on an occupancy grid as points in map units (cell (x, y) is the
// closed square [x, x+1] x [y, y+1], its centre (x + 0.5, y + 0.5)), from the
// start cell's centre to the goal cell's, touching no blocked cell and not
// leaving the map. kExact: the shortest such path (Plan over the polygons,
// Search::kExact), turning eta off the cell corners it wraps, so at most
// about 2 eta per turn above the infimum. A* and any-angle: the grid search's
// path (Plan(grid, query)) through the centres of its cells, with
// query.refine tightened within its homotopy class to a locally shortest one
// (ShortestPaths2d::Tighten). Statuses as Plan(grid, query). A no_path
// (found by any search, with refine for A* and any-angle) carries its proof:
// start and goal lie in different regions of free cells, one of them inside
// a hole of BlockedPolygons that holds the other not. The grid decides
// connectivity exactly (a diagonal move needs both side cells free; closed
// cells that touch at a corner leave no gap), so every no_path has one.
PathPlan Plan(const GridPolygons2& space, const PlanQuery<GridCell>& query);

// A path among convex 3D C-obstacles: the 26-neighbour graph (a move costs its
// Euclidean length and needs every voxel of its 2x2x2 or 2x2 block free, so
// the segment between centres stays in free voxels; heuristic: the exact 3D
// octile distance). Any-angle sees exactly (ConvexObstacle3::MeetsSegment;
// deadline checked every 1024 expansions). Checks and statuses as in 2D.
PathPlan3 Plan(const VoxelSpace3& space, const PlanQuery<geometry::Point3>& query);

// A path on a C-space grid: the same 26-neighbour search (8 in a 2D grid's
// one layer), endpoints in clear voxels, any-angle sight and the final check
// of every segment by SegmentFreeOnGrid. Every returned segment stays in clear
// voxels, which a conservative grid's free space contains.
PathPlan3 Plan(const OccupancySpace3& space, const PlanQuery<geometry::Point3>& query);

}  // namespace cspace::planner
