// POST /v1/cspace/se2 and /v1/plan/se2: a robot that turns, by orientation
// layers (geometry/cspace_se2.h, planner/plan_se2.h).
#include <cmath>
#include <numbers>
#include <optional>

#include "cspace/geometry/cspace_se2.h"
#include "cspace/geometry/index_math.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/planner/plan_se2.h"
#include "cspace/planner/ros_map.h"
#include "cspace/server/base64.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {
namespace {

namespace gm = cspace::geometry;
namespace pl = cspace::planner;

// A pose of a path, [x, y, theta].
Json PoseJson(const pl::Pose2& p) { return Json{p.p.x, p.p.y, p.theta}; }

// The grid and map forms' layers: every layer a grid of the map's size, its
// cells counted against the limit (naming /headings) and reserved (naming
// `pointer`).
void ReserveFootprintLayers(const pl::OccupancyGrid& map, std::size_t headings,
                            const RequestContext& ctx, const std::string& pointer) {
  GridDimensions({double(map.width()), double(map.height())}, 1.0, ctx.limits, "/headings",
                 double(headings));
  ReserveGridMemory(ctx, double(map.width()) * map.height() * double(headings), pointer);
}

// What the grid and map forms' layers guarantee, lengths in cells times
// `unit` (1 on a grid, the resolution on a map).
Json FootprintLayersJson(const pl::FootprintLayers& layers, std::size_t headings, double tolerance,
                         double unit) {
  return {{"headings", headings},
          {"step", 2 * std::numbers::pi / static_cast<double>(headings)},
          {"reach", layers.reach * unit},
          {"sweep_radius", layers.sweep_radius * unit},
          {"growth", layers.growth * unit},
          {"tolerance", tolerance * unit},
          {"conservative", true}};
}

// "headings", or Se2Input's default.
std::size_t ReadHeadings(ObjectReader& reader) {
  const Json* h = reader.Optional("headings");
  if (h == nullptr) return Se2Input().headings;
  if (!h->is_number_integer() || h->get<long long>() < long(gm::kMinHeadings) ||
      h->get<long long>() > long(gm::kMaxHeadings)) {
    throw SchemaViolation("/headings", "headings must be an integer from " +
                                           std::to_string(gm::kMinHeadings) + " to " +
                                           std::to_string(gm::kMaxHeadings));
  }
  return static_cast<std::size_t>(h->get<long long>());
}

// The request's obstacles and the rest of its Se2Input.
Se2Input ReadSe2Input(ObjectReader& reader, const ApiLimits& limits) {
  Se2Input in;
  in.obstacles = DecodeObstacles(reader.Required("obstacles"), limits, in.pointers, in.vertices);
  ReadSe2Robot(reader, limits, in);
  return in;
}

double ToleranceOf(const Se2Input& in) {
  return in.tolerance > 0 ? in.tolerance : gm::DefaultCurveTolerance(in.obstacles, in.robot);
}

// The exact C-obstacles at an endpoint's heading, of the obstacles near it
// (planner::EndpointObstacles: all PlanSe2 looks at).
gm::PolygonSet AtHeading(const Se2Input& in, const pl::Pose2& end, const pl::GridFrame& frame,
                         const gm::MinkowskiOptions& options) {
  const double tolerance = ToleranceOf(in);
  std::vector<gm::RoundedShape2> near;
  std::vector<std::string> pointers;  // the near obstacles', then the robot's and the reference's
  for (const std::size_t i :
       pl::EndpointObstacles(in.obstacles, in.robot, in.reference, tolerance, end.p, frame)) {
    near.push_back(in.obstacles[i]);
    pointers.push_back(i < in.pointers.size() ? in.pointers[i] : std::string());
  }
  if (in.pointers.size() > in.obstacles.size()) {
    pointers.insert(pointers.end(), in.pointers.begin() + long(in.obstacles.size()),
                    in.pointers.end());
  }
  auto cspace = gm::CspaceAtHeading(near, in.robot, in.reference, end.theta, tolerance, options);
  if (!cspace.ok()) ThrowComputationError(cspace.error(), pointers);
  return std::move(cspace.value().obstacles);
}

// The "search" of an SE(2) plan: "astar" (default) or "any_angle".
pl::Search ReadSe2Search(ObjectReader& reader) {
  const Json* s = reader.Optional("search");
  if (s == nullptr) return pl::Search::kAStar;
  const std::string name = s->is_string() ? s->get<std::string>() : "";
  if (name != "astar" && name != "any_angle")
    throw SchemaViolation("/search", "search must be \"astar\" or \"any_angle\"");
  return name == "astar" ? pl::Search::kAStar : pl::Search::kAnyAngle;
}

// The "turn_cost": finite and >= 0, or nullopt when absent.
std::optional<double> ReadTurnCost(ObjectReader& reader) {
  const Json* turn_cost = reader.Optional("turn_cost");
  if (turn_cost == nullptr) return std::nullopt;
  const double c = DecodeNumber(*turn_cost, "/turn_cost");
  if (!(c >= 0) || !std::isfinite(c))
    throw SchemaViolation("/turn_cost", "turn_cost must be a finite number >= 0");
  return c;
}

// The answer of /v1/plan/se2, either form: the plan, what the layers
// guarantee, and the stats.
template <class Plan, class Pose>
Json Se2PlanJson(const Plan& plan, Pose&& pose_json, const pl::Search search, double turn_cost,
                 Json layers, double layers_ms, std::chrono::steady_clock::time_point t0) {
  Json path = Json::array();
  for (const auto& p : plan.path) path.push_back(pose_json(p));
  return {{"status", pl::PlanStatusName(plan.status)},
          {"path", std::move(path)},
          {"length", plan.length},
          {"turning", plan.turning},
          {"cost", plan.cost},
          {"turn_cost", turn_cost},
          {"search", pl::SearchName(search)},
          {"layers", std::move(layers)},
          {"stats",
           {{"expanded", plan.expanded},
            {"cells", plan.cells},
            {"layers_ms", layers_ms},
            {"elapsed_ms", ElapsedMs(t0)}}}};
}

}  // namespace

pl::Pose2 DecodePose(const Json& j, const std::string& pointer) {
  if (!j.is_array() || j.size() != 3)
    throw SchemaViolation(pointer, "expected [x, y, theta] (theta in radians)");
  pl::Pose2 pose{{DecodeNumber(j[0], pointer + "/0"), DecodeNumber(j[1], pointer + "/1")},
                 DecodeNumber(j[2], pointer + "/2")};
  for (int k = 0; k < 3; ++k) {
    const double v = k == 0 ? pose.p.x : k == 1 ? pose.p.y : pose.theta;
    if (!std::isfinite(v)) throw SchemaViolation(pointer + "/" + std::to_string(k), "not finite");
  }
  return pose;
}

void ReadSe2Robot(ObjectReader& reader, const ApiLimits& limits, Se2Input& in) {
  std::string robot_pointer;
  in.robot = DecodeShape2(reader.Required("robot"), "/robot", limits.max_vertices_per_polygon,
                          &robot_pointer);
  CheckRequestVertices(in.vertices + CountVertices(in.robot), limits);
  in.pointers.push_back(robot_pointer);
  in.pointers.push_back("/reference");
  if (const Json* r = reader.Optional("reference")) in.reference = DecodePoint2(*r, "/reference");
  in.headings = ReadHeadings(reader);
  in.tolerance = ReadTolerance(reader);
}

gm::CspaceSe2 BuildLayers(const Se2Input& in, gm::Deadline deadline, const RequestContext& ctx) {
  auto layers =
      gm::BuildCspaceSe2(in.obstacles, in.robot, in.reference, in.headings, ToleranceOf(in),
                         SumOptions(ctx, deadline), RequestThreads());
  if (!layers.ok()) ThrowComputationError(layers.error(), in.pointers);
  if (ctx.times) ctx.times->validate_ms += layers.value().validate_ms;
  return std::move(layers).value();
}

// What the layers guarantee, stated with every SE(2) answer.
Json LayersJson(const gm::CspaceSe2& layers) {
  return {{"headings", layers.layers.size()},
          {"step", layers.step},
          {"reach", layers.reach},
          {"sweep_radius", layers.sweep_radius},
          {"tolerance", layers.tolerance},
          {"bound", layers.bound},
          {"conservative", true}};
}

Json HandleCspaceSe2(const Json& body, const RequestContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const Se2Input in = ReadSe2Input(reader, ctx.limits);
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  const gm::CspaceSe2 layers = BuildLayers(in, deadline, ctx);
  Json list = Json::array();
  std::size_t components = 0;
  for (std::size_t i = 0; i < layers.layers.size(); ++i) {
    const gm::PolygonSet& set = layers.layers[i].obstacles;
    const double heading = gm::LayerHeading(i, layers.layers.size());
    components += set.size();
    list.push_back({{"heading", heading},
                    {"interval", {heading - layers.step / 2, heading + layers.step / 2}},
                    {"obstacles", EncodePolygonSetPacked(set)},
                    {"area", gm::Area(set)}});
  }
  Json out = LayersJson(layers);
  out["layers"] = std::move(list);
  out["stats"] = {{"obstacles", in.obstacles.size()},
                  {"components", components},
                  {"elapsed_ms", ElapsedMs(start)}};
  return out;
}

Se2PlanQuery ReadSe2PlanQuery(ObjectReader& reader, const RequestContext& ctx,
                              std::size_t headings) {
  Se2PlanQuery out;
  pl::Se2Query& q = out.query;
  q.start = DecodePose(reader.Required("start"), "/start");
  q.goal = DecodePose(reader.Required("goal"), "/goal");
  const gm::Box2 box = ReadBounds2(reader);
  const double res = DecodeNumber(reader.Required("resolution"), "/resolution");
  q.search = ReadSe2Search(reader);
  if (const std::optional<double> turn_cost = ReadTurnCost(reader)) {
    q.turn_cost = *turn_cost;
    out.turn_cost_given = true;
  }
  q.deadline = ReadDeadline(reader, ctx);
  if (!(res > 0)) throw SchemaViolation("/resolution", "resolution must be positive");
  const double layers = static_cast<double>(headings);
  const std::vector<int> n =
      GridDimensions({box.x1 - box.x0, box.y1 - box.y0}, res, ctx.limits, "/resolution", layers);
  out.frame = pl::GridFrame{{box.x0, box.y0}, res, n[0], n[1]};
  ReserveGridMemory(ctx, double(n[0]) * n[1] * layers, "/resolution");
  return out;
}

Json RunPlanSe2(const gm::CspaceSe2& layers, const Se2Input& in, Se2PlanQuery plan_query,
                const RequestContext& ctx, std::chrono::steady_clock::time_point t0) {
  pl::Se2Query& q = plan_query.query;
  const gm::MinkowskiOptions options = SumOptions(ctx, q.deadline);
  const pl::FreeSpace2d start_space(AtHeading(in, q.start, plan_query.frame, options));
  const pl::FreeSpace2d goal_space(AtHeading(in, q.goal, plan_query.frame, options));
  const double layers_ms = ElapsedMs(t0);
  if (!plan_query.turn_cost_given) q.turn_cost = layers.reach + in.robot.radius;
  std::vector<gm::PolygonSet> sets;
  for (const gm::Cspace2& layer : layers.layers) sets.push_back(layer.obstacles);
  const pl::LayeredGrid2 space(std::move(sets), plan_query.frame, RequestThreads());
  const pl::Se2Plan plan = pl::PlanSe2(space, start_space, goal_space, q);
  return Se2PlanJson(plan, PoseJson, q.search, q.turn_cost, LayersJson(layers), layers_ms, t0);
}

namespace {

// The occupancy-grid form: a footprint in cell units (its reference at the
// robot's cell centre) dilated into the map per layer; start and goal are
// [column, row, theta].
Json PlanSe2OnGrid(ObjectReader& reader, const RequestContext& ctx,
                   std::chrono::steady_clock::time_point t0) {
  const ApiLimits& limits = ctx.limits;
  Se2Input in;
  ReadSe2Robot(reader, limits, in);
  if (in.reference.x != 0 || in.reference.y != 0)
    throw SchemaViolation("/reference", "on a grid the reference is the robot's cell centre");
  const pl::OccupancyGrid map = ReadOccupancyGrid(reader, ctx);
  pl::GridSe2Query q;
  const pl::Pose2 s = DecodePose(reader.Required("start"), "/start");
  const pl::Pose2 g = DecodePose(reader.Required("goal"), "/goal");
  // Cells off the map (clamped, so 1e300 cannot overflow) answer out_of_bounds.
  auto cell = [&map](gm::Point2 p) {
    return pl::GridCell{gm::FloorIndex(p.x, -1, map.width()),
                        gm::FloorIndex(p.y, -1, map.height())};
  };
  q.start = {cell(s.p), s.theta};
  q.goal = {cell(g.p), g.theta};
  q.search = ReadSe2Search(reader);
  const std::optional<double> turn_cost = ReadTurnCost(reader);
  q.deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  ReserveFootprintLayers(map, in.headings, ctx, "/grid");
  // A thousandth of a cell: the footprint's polygons need no finer.
  const double tolerance = in.tolerance > 0 ? in.tolerance : 1e-3;
  auto layers = pl::BuildFootprintLayers(map, in.robot, in.headings, tolerance,
                                         limits.max_grid_cells, RequestThreads());
  if (!layers.ok()) ThrowComputationError(layers.error(), {"/robot"});
  const double layers_ms = ElapsedMs(t0);
  q.turn_cost = turn_cost ? *turn_cost : layers.value().reach + in.robot.radius;
  auto plan = pl::PlanSe2(map, in.robot, layers.value(), tolerance, q);
  if (!plan.ok()) ThrowComputationError(plan.error(), {"/robot"});
  return Se2PlanJson(
      plan.value(),
      [](const pl::GridPose& p) {
        return Json{p.cell.x, p.cell.y, p.theta};
      },
      q.search, q.turn_cost, FootprintLayersJson(layers.value(), in.headings, tolerance, 1.0),
      layers_ms, t0);
}

// The ROS map form: the robot (about its reference), start and goal
// [x, y, theta] in the map's world units; the path likewise.
Json PlanSe2OnRosMap(ObjectReader& reader, const RequestContext& ctx,
                     std::chrono::steady_clock::time_point t0) {
  const ApiLimits& limits = ctx.limits;
  Se2Input in;
  ReadSe2Robot(reader, limits, in);
  const pl::RosMap map = ReadRosMap(reader, ctx, "");
  pl::MapSe2Query q;
  q.start = DecodePose(reader.Required("start"), "/start");
  q.goal = DecodePose(reader.Required("goal"), "/goal");
  q.search = ReadSe2Search(reader);
  const std::optional<double> turn_cost = ReadTurnCost(reader);
  q.deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  const pl::OccupancyGrid& grid = map.grid;
  ReserveFootprintLayers(grid, in.headings, ctx, "/map");
  const double res = map.frame.resolution;
  // A thousandth of a cell by default, as on a grid.
  const double tolerance = in.tolerance > 0 ? in.tolerance / res : 1e-3;
  const pl::MapFootprint footprint = pl::FootprintInCells(
      gm::Translated(in.robot, {-in.reference.x, -in.reference.y}), map.frame, grid);
  auto layers = pl::BuildFootprintLayers(grid, footprint.shape, in.headings, tolerance,
                                         limits.max_grid_cells, RequestThreads(), footprint.margin);
  if (!layers.ok()) ThrowComputationError(layers.error(), {"/robot"});
  const double layers_ms = ElapsedMs(t0);
  q.turn_cost = turn_cost ? *turn_cost : (layers.value().reach + footprint.shape.radius) * res;
  auto plan = pl::PlanSe2OnMap(grid, map.frame, footprint.shape, layers.value(), tolerance, q);
  if (!plan.ok()) ThrowComputationError(plan.error(), {"/robot"});
  Json out =
      Se2PlanJson(plan.value(), PoseJson, q.search, q.turn_cost,
                  FootprintLayersJson(layers.value(), in.headings, tolerance, res), layers_ms, t0);
  out["map"] = {
      {"width", grid.width()},
      {"height", grid.height()},
      {"resolution", res},
      {"origin", {map.frame.origin.x, map.frame.origin.y, map.frame.yaw}},
      {"occupied", map.occupied},
      {"unknown", map.unknown},
      {"unknown_cells", map.unknown_cells == pl::UnknownCells::kFree ? "free" : "blocked"}};
  return out;
}

}  // namespace

Json HandlePlanSe2(const Json& body, const RequestContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  if (body.is_object() && body.contains("grid")) return PlanSe2OnGrid(reader, ctx, t0);
  if (body.is_object() && body.contains("map")) return PlanSe2OnRosMap(reader, ctx, t0);
  const Se2Input in = ReadSe2Input(reader, ctx.limits);
  const Se2PlanQuery q = ReadSe2PlanQuery(reader, ctx, in.headings);
  reader.Finish();
  return RunPlanSe2(BuildLayers(in, q.query.deadline, ctx), in, q, ctx, t0);
}

}  // namespace cspace::server::internal
