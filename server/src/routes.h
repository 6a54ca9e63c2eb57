#pragma once
// Internal: the use cases behind the route table (route_table.cpp). The
// stateless ones take the parsed body and return the 200 document; the
// stateful ones answer a whole response. Both throw Problem.

#include <string>
#include <vector>

#include <chrono>
#include <optional>
#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/cspace_3d.h"
#include "cspace/geometry/cspace_se2.h"
#include "cspace/geometry/minkowski_sum_2d.h"

#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/plan_se2.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/voxel_3d.h"
#include "cspace/server/api.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/json_codec.h"
#include "cspace/server/json_codec_3d.h"
#include "json_document.h"
#include "request_context.h"

namespace cspace::server::internal {

// Bodies in, 200 documents out (route_table.cpp sends them as the client
// asked: JSON, CBOR or MessagePack).
Json HandleVersion(const Json& body, const RequestContext& ctx);
Json HandleMinkowski2d(const Json& body, const RequestContext& ctx);
Json HandleCspace2d(const Json& body, const RequestContext& ctx);
Json HandlePlan2d(const Json& body, const RequestContext& ctx);
Json HandlePlan3d(const Json& body, const RequestContext& ctx);
// A turning robot's orientation layers, and a path over (x, y, theta) (se2_routes.cpp).
Json HandleCspaceSe2(const Json& body, const RequestContext& ctx);
Json HandlePlanSe2(const Json& body, const RequestContext& ctx);
// C-space grids by volume translation, and sums of implicit solids on a grid (grid_routes.cpp).
// They answer the grid; its JSON document is made only when asked for
// (GridCspaceDocument), so an OBJ or SVG answer needs no base64 of the cells.
struct GridAnswer {
  GridCspace cspace;  // its obstacle: the cells the SVG slice draws beneath
  bool rows = false;  // the document's encoding
  std::chrono::steady_clock::time_point t0;
};
GridAnswer HandleCspaceGrid(const Json& body, const RequestContext& ctx);
GridAnswer HandleMinkowskiImplicit(const Json& body, const RequestContext& ctx);

// The 3D sums answer their document and the polytopes it describes, so that
// OBJ is written from the geometry, not read back from the JSON.
struct Solids3 {
  Json document;
  std::vector<geometry::Polytope3> polytopes;
};
Solids3 HandleMinkowski3d(const Json& body, const RequestContext& ctx);
Solids3 HandleCspace3d(const Json& body, const RequestContext& ctx);

// The page, /metrics and the stored scenes (scene_routes.cpp); ctx.params[0]
// is the scene id.
ApiResponse HandleIndex(const RequestContext& ctx);
// The process and its scene store: 503 when the store does not answer (load
// balancers route around the server). /v1/health/live: the process only.
ApiResponse HandleHealth(const RequestContext& ctx);
ApiResponse HandleLive(const RequestContext& ctx);
ApiResponse HandleMetrics(const RequestContext& ctx);
ApiResponse HandleListScenes(const RequestContext& ctx);
ApiResponse HandleCreateScene(const RequestContext& ctx);
ApiResponse HandleGetScene(const RequestContext& ctx);
ApiResponse HandleReplaceScene(const RequestContext& ctx);
ApiResponse HandleDeleteScene(const RequestContext& ctx);
ApiResponse HandleRenderScene(const RequestContext& ctx);
ApiResponse HandleSceneCspace(const RequestContext& ctx);
ApiResponse HandleScenePlan(const RequestContext& ctx);
ApiResponse HandleScenePlanSe2(const RequestContext& ctx);
ApiResponse HandleSceneQuery(const RequestContext& ctx);

// The body as JSON: 413 over the size limit, 400 when malformed or nested too deep.
Json ParseBody(const std::string& body, const ApiLimits& limits,
               BodyFormat format = BodyFormat::kJson);
// The request's body parsed (ParseBody, in the format its Content-Type
// names), and an answer: the document in the format its Accept asks for
// (JSON, CBOR or MessagePack), their time counted in ctx.times.
Json ParseBodyOf(const RequestContext& ctx);
ApiResponse DocumentResponse(const RequestContext& ctx, int status, const Json& document);

// The obstacle's cells on its frame from reader's "frame" and "obstacle"
// (a ROS map obstacle brings its frame), errors naming prefix/...
geometry::BitGrid ReadObstacleGrid(ObjectReader& reader, const std::string& prefix,
                                   const RequestContext& ctx, const geometry::Deadline& deadline);
// The C-space grid of those cells for reader's "robot" and "outside".
GridCspace CspaceOfGrid(geometry::BitGrid obstacle, ObjectReader& reader, const std::string& prefix,
                        const RequestContext& ctx, const geometry::Deadline& deadline);
// Both: frame, obstacle, robot and outside (cspacegrid.request.schema.json);
// 422 problems, 503 on timeout.
GridCspace ComputeGridCspace(ObjectReader& reader, const std::string& prefix,
                             const RequestContext& ctx, const geometry::Deadline& deadline);
// The answer of /v1/cspace/grid for a computed grid; "encoding" as read by
// ReadGridEncoding (true: rows, 2D only).
Json GridCspaceDocument(const GridCspace& c, bool rows, std::chrono::steady_clock::time_point t0);
bool ReadGridEncoding(ObjectReader& reader);

// start and goal (of `dimension`), search and the deadline of a plan on a grid.
struct GridPlanQuery {
  int dimension = 2;
  geometry::Point3 start, goal;  // z = 0 in 2D
  planner::Search search = planner::Search::kAStar;
  geometry::Deadline deadline;
};
GridPlanQuery ReadGridPlanQuery(ObjectReader& reader, const RequestContext& ctx, int dimension);
// The plan on a computed grid (planner::OccupancySpace3), as /v1/plan/2d or
// /3d answers it; 422 naming frame_pointer when the dimensions differ.
// `voxels`: c.cells as the planner's grid when already made (a cached
// scene's); nullptr makes it here. Search "exact" (2D) runs the polygon
// form's exact search among the set cells' polygons: `paths` when made (a
// cached scene's), else made here after CheckBlockedPolygons.
Json RunGridPlan(const GridCspace& c, const planner::VoxelGrid* voxels, const GridPlanQuery& q,
                 const RequestContext& ctx, const std::string& frame_pointer,
                 std::chrono::steady_clock::time_point t0,
                 const planner::ShortestPaths2d* paths = nullptr);
// 422 too_many_vertices naming `pointer` when the polygons of a grid's
// blocked cells (planner::BlockedPolygons: `vertices` of them over `cells`)
// would pass the request's vertex limit for `what` (the search that needs
// them); reserves their memory.
void CheckBlockedPolygons(std::size_t vertices, std::size_t cells, const RequestContext& ctx,
                          const std::string& pointer, const std::string& what);
// /v1/plan/2d and /v1/plan/3d with a "cspace_grid" member: the grid computed,
// then planned on; start and goal of `dimension`.
Json PlanOnCspaceGrid(ObjectReader& reader, const RequestContext& ctx, int dimension,
                      std::chrono::steady_clock::time_point t0);

// Shared by the C-space and planning routes.
// Decodes "/obstacles" (shapes: DecodeShape2), appending each one's core
// pointer; counts vertices against the limit.
std::vector<geometry::RoundedShape2> DecodeObstacles(const Json& list, const ApiLimits& limits,
                                                     std::vector<std::string>& pointers,
                                                     std::size_t& vertices);
// The optional "tolerance" of curved shapes: > 0, or 0 when absent (the
// default, DefaultCurveTolerance).
double ReadTolerance(ObjectReader& reader);
// geometry::BuildCurvedCspace2 (tolerance 0: the default), its errors as
// problems; pointers: the obstacles', then the robot's. Its validation time
// is counted in times (when not null).
geometry::Cspace2 ComputeCspace2d(const std::vector<geometry::RoundedShape2>& obstacles,
                                  const geometry::RoundedShape2& robot, geometry::Point2 reference,
                                  double tolerance, const geometry::MinkowskiOptions& options,
                                  std::vector<std::string> pointers, RequestTimes* times);
// The answer's "curved" member for a C-space with curved inputs:
// {"conservative": true, "tolerance": asked (or default), "bound": achieved}.
Json CurvedJson(const geometry::Cspace2& cspace);
// The optional "curves" flag (default false): answer the C-obstacles as
// rings of lines and exact arcs as well.
bool ReadCurves(ObjectReader& reader);
// The answer's "curves" member: {"polygons": rings of lines and arcs
// (geometry::CurvedObstacles, or OffsetBoundaryPieces), "bound", "arcs",
// "lines", "line_rings", "wide_rings"}.
Json CurvesJson(const geometry::OffsetPieces& pieces);

// Shared by the 3D C-space and planning routes.
struct Cspace3dInput {
  std::vector<Body3Input> obstacles;
  Body3Input robot;
  geometry::Point3 reference{0, 0, 0};
};
std::size_t CountVertices3(const Body3Input& body);
// Reads "obstacles", "robot" and "reference", counting vertices against the limits.
Cspace3dInput DecodeCspace3dInput(ObjectReader& reader, const ApiLimits& limits);
// Validates the bodies (422 naming the part) and sums every pair (503 past the deadline).
// geometry::BuildCspace3 on the validated bodies, its errors as problems.
geometry::Cspace3 ComputeCspace3d(const Cspace3dInput& input, geometry::Deadline deadline,
                                  const RequestContext& ctx);
// The "obstacles" of /v1/cspace/3d: each C-obstacle with its volume and input obstacle.
Json EncodeCspace3Obstacles(const geometry::Cspace3& cspace);

// The "grid" of an occupancy-grid plan ({"width", "height", "rows"}, Moving
// AI characters; 422 naming the row), or {"movingai": a .map file's text}
// (422 naming /grid/movingai and the line). The caller takes the planning memory
// (ReserveGridMemory) for as many grids of its size as it searches.
planner::OccupancyGrid ReadOccupancyGrid(ObjectReader& reader, const RequestContext& ctx);

// The planning part of /v1/plan/2d and /v1/plan/3d, shared with the scene routes.
struct Plan2dQuery {
  geometry::Point2 start, goal;
  planner::GridFrame frame;
  planner::Search search = planner::Search::kAStar;
  bool refine = true;
  double complete_to = 0.0;  // the widest gap a no_path may leave unsearched
  geometry::Deadline deadline;
};
// Reads start, goal, bounds, resolution (optional for search "exact"),
// search, refine, complete_to and timeout_ms (422 on bad values or too many
// cells).
Plan2dQuery ReadPlan2dQuery(ObjectReader& reader, const RequestContext& ctx);
// Plans over the C-obstacles of paths; answers status, path, length,
// answered_by, complete_to (on a stated no_path) and stats.
Json RunPlan2d(const planner::ShortestPaths2d& paths, const Plan2dQuery& query,
               std::chrono::steady_clock::time_point t0);

// Shared by the SE(2) routes and the scene's: a turning robot among the
// obstacles, and the layers asked for (se2_routes.cpp).
struct Se2Input {
  std::vector<geometry::RoundedShape2> obstacles;
  std::size_t vertices = 0;  // the obstacles'
  geometry::RoundedShape2 robot;
  geometry::Point2 reference{0.0, 0.0};
  std::size_t headings = 72;          // "headings", 4 to 4096
  double tolerance = 0.0;             // "tolerance"; 0: the default
  std::vector<std::string> pointers;  // the obstacles', the robot's, the reference's
};
// A pose [x, y, theta] (theta in radians), finite; 422 naming pointer or
// the coordinate otherwise.
planner::Pose2 DecodePose(const Json& j, const std::string& pointer);
// Reads "robot", "reference", "headings" and "tolerance" into in (after its
// obstacles), counting the robot's vertices against the limit.
void ReadSe2Robot(ObjectReader& reader, const ApiLimits& limits, Se2Input& in);
// geometry::BuildCspaceSe2 (on up to 4 threads), its errors as problems and
// its validation time counted.
geometry::CspaceSe2 BuildLayers(const Se2Input& in, geometry::Deadline deadline,
                                const RequestContext& ctx);
// What the layers guarantee: headings, step, reach, sweep_radius, tolerance,
// bound, conservative.
Json LayersJson(const geometry::CspaceSe2& layers);
struct Se2PlanQuery {
  planner::Se2Query query;
  planner::GridFrame frame;
  bool turn_cost_given = false;  // else the robot's reach plus its radius
};
// Reads start, goal, bounds, resolution, search, turn_cost and timeout_ms
// (422 naming the field; too_many_cells counts cells times headings) and
// takes the grids' memory.
Se2PlanQuery ReadSe2PlanQuery(ObjectReader& reader, const RequestContext& ctx,
                              std::size_t headings);
// The endpoints' C-spaces, the layers' grids and PlanSe2, as the answer of
// /v1/plan/se2 (its stats.layers_ms counts from t0 to the grids).
Json RunPlanSe2(const geometry::CspaceSe2& layers, const Se2Input& in, Se2PlanQuery query,
                const RequestContext& ctx, std::chrono::steady_clock::time_point t0);

struct Plan3dQuery {
  geometry::Point3 start, goal;
  planner::VoxelFrame frame;
  bool any_angle = false;
  geometry::Deadline deadline;
};
Plan3dQuery ReadPlan3dQuery(ObjectReader& reader, const RequestContext& ctx);
Json RunPlan3d(const std::vector<geometry::ConvexObstacle3>& c_obstacles, const Plan3dQuery& query,
               std::chrono::steady_clock::time_point t0);

}  // namespace cspace::server::internal
