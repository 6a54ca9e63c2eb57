#pragma once
// Planning for a robot that translates and turns, over orientation layers
// (geometry/cspace_se2.h): a grid per layer on one frame, A* or Lazy Theta*
// over (cell, layer), and every returned motion checked exactly.
//
// The model: layer i's C-obstacles hold every placement at which the robot,
// at some heading of interval i, meets an obstacle. A move inside layer i
// translates at heading theta_i; a turn at a point goes to a neighbouring
// layer and needs the point free in both (the turn sweeps half of each
// interval). So a path found is free at every heading it passes through, and
// no_path means no path exists in this conservative layered model at this
// resolution; a real path that needs finer headings or cells, or more
// clearance than the layers leave, may still exist.

#include <cstddef>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/planner/free_space_2d.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/ros_map.h"

namespace cspace::planner {

// A placement of the robot's reference point and its heading (radians).
struct Pose2 {
  geometry::Point2 p;
  double theta = 0.0;
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

// The layers' C-obstacles (layer i of K the headings LayerHeading(i, K)
// covers, as CspaceSe2::layers[i].obstacles), each indexed for exact checks
// (FreeSpace2d) and rasterized conservatively on `frame`.
class LayeredGrid2 {
 public:
  // O(K (n + cells)) on up to `threads` threads. Preconditions: K >= 4
  // (geometry::kMinHeadings), a frame of at least one cell.
  LayeredGrid2(std::vector<geometry::PolygonSet> layers, const GridFrame& frame, int threads = 1);

  std::size_t headings() const { return spaces_.size(); }
  const GridFrame& frame() const { return frame_; }
  const OccupancyGrid& grid(std::size_t layer) const { return grids_[layer]; }
  // The cells blocked in every layer: no path of any heading enters them
  // (A*'s distance bound searches the rest).
  const OccupancyGrid& blocked_everywhere() const { return blocked_everywhere_; }
  // Exact (FreeSpace2d), thread-safe.
  const FreeSpace2d& space(std::size_t layer) const { return spaces_[layer]; }

 private:
  std::vector<FreeSpace2d> spaces_;
  GridFrame frame_;
  std::vector<OccupancyGrid> grids_;
  OccupancyGrid blocked_everywhere_;
};

struct Se2Query {
  Pose2 start, goal;
  Search search = Search::kAStar;  // kAStar or kAnyAngle (inside a layer)
  // What turning one radian costs, in length units (the reach of the robot:
  // how far its farthest point moves). 0 makes turns free.
  double turn_cost = 0.0;
  geometry::Deadline deadline = {};
};

struct Se2Plan {
  PlanStatus status = PlanStatus::kNoPath;
  // Start to goal when found: consecutive poses differ either in p (a
  // translation at that heading) or in theta (a turn in place, the shorter
  // way round, never more than a layer's step). Headings are in [0, 2 pi)
  // but for the start's and goal's, which are as given.
  std::vector<Pose2> path;
  double length = 0.0;   // of the translations
  double turning = 0.0;  // radians turned in all
  double cost = 0.0;     // length + turn_cost * turning
  std::size_t expanded = 0;
  std::size_t cells = 0;  // cells times layers
};

// A path from query.start to query.goal. start_space and goal_space hold the
// exact C-obstacles at the start's and goal's headings (CspaceAtHeading),
// which decide start_in_collision and goal_in_collision exactly and see the
// endpoint's first (last) translation at its own heading: to a free cell of
// its layer (its own when the layer's grid leaves it free; else those it
// sees within 1, 2, 4, 8 or 16 cells, as Plan for PolygonGrid2 joins an
// endpoint), where it turns to the layer's heading. Moves: the 8 grid moves
// inside a layer (no corner cutting) or, with kAnyAngle, straight segments
// seen exactly against the layer's edges; turns to a neighbouring layer at a
// cell free in both. Costs: length plus turn_cost per radian; A* with the
// octile distance plus the turn to the goal's layer (consistent).
// Every motion is checked exactly before the path is returned: a
// translation against the layer of its heading (or the endpoint's exact
// C-obstacles), a turn against every layer its headings cross.
// Statuses: out_of_bounds, start_in_collision, goal_in_collision, found,
// no_path (in the layered model), timeout (deadline checked every 4096
// expansions), limit_exceeded when N + 2 does not fit 32-bit node ids.
// An endpoint's exact C-obstacles are consulted only within
// EndpointRadius(frame) of it (an any-angle link from the start that
// reaches farther is seen against its layer's edges instead).
// O(N log N) for N = K x cells.
Se2Plan PlanSe2(const LayeredGrid2& space, const FreeSpace2d& start_space,
                const FreeSpace2d& goal_space, const Se2Query& query);

// How far from an endpoint PlanSe2 looks at its exact C-obstacles: the
// joins to cells within 16 cells (17 sqrt 2 cells, with the endpoint's
// place in its cell).
double EndpointRadius(const GridFrame& frame);

// The obstacles an endpoint's exact C-space needs (CspaceAtHeading), as
// indices into `obstacles`: those whose boxes come within
// EndpointRadius(frame) plus the robot's reach of p (its farthest point
// from the reference, its radius and `tolerance` included). Inside
// EndpointRadius of p their C-obstacles are all the C-obstacles there are,
// so PlanSe2 answers with them as with every obstacle, and a scene of
// thousands costs what the few near p cost. O(n).
std::vector<std::size_t> EndpointObstacles(const std::vector<geometry::RoundedShape2>& obstacles,
                                           const geometry::RoundedShape2& robot,
                                           geometry::Point2 reference, double tolerance,
                                           geometry::Point2 p, const GridFrame& frame);

// --- The occupancy-grid form ----------------------------------------------
//
// A map's blocked cells are closed unit squares, and so is everything off
// the map; the robot's reference sits at cell centres. Layer i blocks cell c
// when the footprint turned to theta_i and grown by the sweep radius (as
// BuildCspaceSe2 grows it) and by sqrt 2 / 2, placed at c's centre, meets a
// blocked square. The extra half diagonal makes motions between cells sound,
// not only the cells: any point of a move to a neighbouring cell, or of a
// line of sight, lies within sqrt 2 / 2 of the centre of a free cell it
// passes, so the robot there stays inside that cell's grown footprint.

struct FootprintLayers {
  std::vector<OccupancyGrid> grids;  // layer i's cells (LayerHeading(i, K))
  double reach = 0.0;                // the footprint core's, in cells
  double sweep_radius = 0.0;         // 2 reach sin(step / 4), rounded up
  double growth = 0.0;  // every layer's footprint grown by: sweep + sqrt 2 / 2 + margin
  double margin = 0.0;  // the caller's, for rounding before the footprint was given
};

// The K = headings layers of `map` for `footprint` (cell units, reference at
// the origin): each layer's footprint a ConservativePolygon within
// tolerance, rasterized to offsets (FootprintOffsets) and dilated into the
// map (DilateByOffsets), on up to `threads` threads. `margin` grows every
// footprint, the layers' and the endpoints' in PlanSe2, by that much more
// (a bound on how far the given footprint may fall short of the robot's).
// Preconditions: kMinHeadings <= headings <= kMaxHeadings, tolerance > 0,
// margin >= 0. Cost:
// K x (map cells x offsets / 64). Errors: ConservativePolygon's (naming
// input 0), kLimitExceeded (Limit::kGridCells) when a footprint's window of
// cells exceeds max_cells.
geometry::Result<FootprintLayers> BuildFootprintLayers(const OccupancyGrid& map,
                                                       const geometry::RoundedShape2& footprint,
                                                       std::size_t headings, double tolerance,
                                                       std::size_t max_cells, int threads = 1,
                                                       double margin = 0.0);

struct GridPose {
  GridCell cell;
  double theta = 0.0;
  friend bool operator==(const GridPose&, const GridPose&) = default;
};

struct GridSe2Query {
  GridPose start, goal;
  Search search = Search::kAStar;  // kAStar or kAnyAngle (GridLineOfSight in a layer)
  double turn_cost = 0.0;          // in cells per radian
  geometry::Deadline deadline = {};
  // Where each endpoint sits from its cell's centre, in cells (each
  // coordinate within [-1/2, 1/2]): its footprint is checked there, and the
  // path's first (last) motion is the join to the centre at its heading.
  geometry::Vector2 start_offset = {}, goal_offset = {};
};

struct GridSe2Plan {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<GridPose> path;  // as Se2Plan's: moves at one heading or turns in place
  double length = 0.0;         // in cells
  double turning = 0.0;
  double cost = 0.0;
  std::size_t expanded = 0;
  std::size_t cells = 0;  // cells times layers
};

// A path on the layers from query.start to query.goal. An endpoint is in
// collision when the footprint at its own heading and offset (grown by the
// turn's rounding and the layers' margin only, rasterized conservatively) meets a blocked square;
// otherwise it turns in its cell to its layer's heading, which needs the
// cell free in that layer (else no_path: none in the layered model). Moves
// as PlanSe2's among polygons: the 8 grid moves in a layer (no corner
// cutting) or lines of sight, turns between neighbouring layers at a cell
// free in both; A* with the octile distance plus the turn to the goal's
// layer. Every move and turn is checked again before the path is returned.
// Statuses: out_of_bounds, start_in_collision, goal_in_collision, found,
// no_path, timeout, limit_exceeded (32-bit node ids). O(N log N) for N =
// K x cells, plus the endpoints' rasterization.
geometry::Result<GridSe2Plan> PlanSe2(const OccupancyGrid& map,
                                      const geometry::RoundedShape2& footprint,
                                      const FootprintLayers& layers, double tolerance,
                                      const GridSe2Query& query);

// --- A map in world units (a ROS map, ros_map.h) ---------------------------
//
// The grid form with the footprint and the poses in the world and the map
// placed by a MapFrame. An endpoint need not sit at a cell centre: it is
// checked where it is and joined to its cell's centre at its own heading
// (GridSe2Query's offsets). The guarantee is the grid form's, in cell units;
// the margin below covers the rounding of the scaling and of the frame's
// transforms, so the world path's own motions are free too.

struct MapFootprint {
  geometry::RoundedShape2 shape;  // in cell units
  double margin = 0.0;            // in cells: for BuildFootprintLayers
};

// The world footprint scaled by 1 / frame.resolution, and a margin covering
// that rounding and the frame's for poses on `map` (O(n)).
MapFootprint FootprintInCells(const geometry::RoundedShape2& world, const MapFrame& frame,
                              const OccupancyGrid& map);

struct MapSe2Query {
  Pose2 start, goal;  // in the world
  Search search = Search::kAStar;
  double turn_cost = 0.0;  // world length per radian
  geometry::Deadline deadline = {};
};

// PlanSe2 on the grid in world units: the path from query.start to
// query.goal as poses in the world (the cells' centres and the layers'
// headings through the frame; the endpoints as given), its length in world
// units. `footprint` and `layers` are FootprintInCells's and
// BuildFootprintLayers's (with its margin). Statuses as the grid form's;
// out_of_bounds for an endpoint off the map.
geometry::Result<Se2Plan> PlanSe2OnMap(const OccupancyGrid& map, const MapFrame& frame,
                                       const geometry::RoundedShape2& footprint,
                                       const FootprintLayers& layers, double tolerance,
                                       const MapSe2Query& query);

}  // namespace cspace::planner
