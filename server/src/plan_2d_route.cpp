// POST /v1/plan/2d: grid planning over polygonal C-obstacles or an occupancy grid.
#include <cmath>

#include "cspace/geometry/index_math.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/grid_polygons.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/shortest_path_2d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {
namespace {

namespace gm = cspace::geometry;
namespace pl = cspace::planner;

// "astar" (default), "any_angle" or "exact".
pl::Search ReadSearch(ObjectReader& reader) {
  const Json* s = reader.Optional("search");
  if (s == nullptr) return pl::Search::kAStar;
  const std::string name = s->is_string() ? s->get<std::string>() : "";
  if (name == "astar") return pl::Search::kAStar;
  if (name == "any_angle") return pl::Search::kAnyAngle;
  if (name == "exact") return pl::Search::kExact;
  throw SchemaViolation("/search", "search must be \"astar\", \"any_angle\" or \"exact\"");
}

// The optional "refine": true or false.
bool ReadRefine(ObjectReader& reader, bool by_default) {
  const Json* r = reader.Optional("refine");
  if (r == nullptr) return by_default;
  if (!r->is_boolean()) throw SchemaViolation("/refine", "refine must be true or false");
  return r->get<bool>();
}

Json PlanJson(pl::PlanStatus status, Json path, double length, std::size_t expanded,
              std::size_t cells, std::chrono::steady_clock::time_point start) {
  return {{"status", pl::PlanStatusName(status)},
          {"path", std::move(path)},
          {"length", length},
          {"stats", {{"expanded", expanded}, {"cells", cells}, {"elapsed_ms", ElapsedMs(start)}}}};
}

// The footprint's cells (planner::FootprintOffsets); 422 too_many_cells
// naming /robot when its window would exceed the grid limit.
std::vector<std::pair<int, int>> FootprintOffsets(const gm::PolygonWithHoles& robot, int width,
                                                  int height, const ApiLimits& limits) {
  auto offsets = pl::FootprintOffsets(robot, width, height, limits.max_grid_cells);
  if (!offsets) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the footprint's window of cells exceeds the limit of " +
                      std::to_string(limits.max_grid_cells),
                  {{"/robot", "too many cells for this footprint"}}, "too_many_cells");
  }
  return std::move(offsets).value();
}

// A PathPlan's answer. A hole proof names its C-obstacle and hole, or, with
// hole_as_region (the polygons the plan ran on, which the client never saw),
// gives the hole's ring as the region.
Json PathPlanJson(const pl::PathPlan& plan, const gm::PolygonSet* hole_as_region,
                  std::chrono::steady_clock::time_point t0) {
  auto points_json = [](const std::vector<gm::Point2>& points) {
    Json array = Json::array();
    for (const gm::Point2& p : points) array.push_back({p.x, p.y});
    return array;
  };
  Json out =
      PlanJson(plan.status, points_json(plan.path), plan.length, plan.expanded, plan.cells, t0);
  out["answered_by"] = pl::SearchName(plan.answered_by);
  if (plan.proof) {
    // Proven: no path at all, through any gap.
    out["complete_to"] = 0.0;
    const pl::Separation& proof = *plan.proof;
    const char* enclosed = proof.start_inside ? "start" : "goal";
    if (proof.kind == pl::Separation::Kind::kBounds) {
      out["proof"] = {{"region", points_json(proof.region)}, {"enclosed", enclosed}};
    } else if (hole_as_region != nullptr) {
      const gm::Ring& hole = (*hole_as_region)[proof.c_obstacle].holes[proof.hole];
      out["proof"] = {{"region", points_json(hole)}, {"enclosed", enclosed}};
    } else {
      out["proof"] = {
          {"c_obstacle", proof.c_obstacle}, {"hole", proof.hole}, {"enclosed", enclosed}};
    }
  } else if (plan.complete_to > 0) {
    out["complete_to"] = plan.complete_to;
  }
  return out;
}

// The cache key of a grid's blocked-cell polygons: its size and every cell,
// 8 to a byte (the whole grid, not a hash of it, so equal keys are equal
// grids). Its own first byte keeps it apart from the scenes' keys.
std::string GridPolygonsKey(const pl::OccupancyGrid& grid) {
  std::string key =
      "\x01grid\n" + std::to_string(grid.width()) + "x" + std::to_string(grid.height()) + "\n";
  const std::size_t cells = std::size_t(grid.width()) * grid.height();
  const std::size_t head = key.size();
  key.resize(head + (cells + 7) / 8, '\0');
  std::size_t k = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x, ++k) {
      if (grid.Blocked(x, y)) key[head + k / 8] = char(key[head + k / 8] | (1 << (k % 8)));
    }
  }
  return key;
}

// The grid form's exact search and refine: on the polygons of the blocked
// cells (planner::BlockedPolygons), answered as points in map units. 422
// too_many_vertices naming /grid when those polygons would pass the
// request's vertex limit; their memory is reserved as a grid's. The
// polygons and their shortest-path structure are kept in the C-space cache
// under the grid's cells, so a client that sends the same map again skips
// both (stats.cache says which).
Json PlanOnGridPolygons(const pl::OccupancyGrid& cspace, const pl::PlanQuery<pl::GridCell>& query,
                        const RequestContext& ctx, std::chrono::steady_clock::time_point t0) {
  CspaceCache* cache = ctx.service.cache;
  const std::string key = cache != nullptr ? GridPolygonsKey(cspace) : std::string();
  std::shared_ptr<const CachedCspace> entry = cache != nullptr ? cache->Get(key) : nullptr;
  const bool hit = entry != nullptr;
  if (!hit) {
    CheckBlockedPolygons(pl::BlockedPolygonVertices(cspace),
                         std::size_t(cspace.width()) * cspace.height(), ctx, "/grid",
                         "search exact or refine");
    gm::Cspace2 polygons;
    polygons.obstacles = pl::BlockedPolygons(cspace);
    entry = std::make_shared<CachedCspace>(std::move(polygons));
  }
  const pl::ShortestPaths2d& paths = entry->Paths2();
  if (cache != nullptr && !hit) cache->Put(key, entry);
  const pl::PathPlan plan = pl::Plan(pl::GridPolygons2{cspace, paths}, query);
  Json out = PathPlanJson(plan, &paths.free_space().c_obstacles(), t0);
  if (cache != nullptr) out["stats"]["cache"] = hit ? "hit" : "miss";
  return out;
}

Json PlanOnOccupancyGrid(ObjectReader& reader, const RequestContext& ctx,
                         std::chrono::steady_clock::time_point t0) {
  const ApiLimits& limits = ctx.limits;
  pl::OccupancyGrid cspace = ReadOccupancyGrid(reader, ctx);
  ReserveGridMemory(ctx, double(cspace.width()) * cspace.height(), "/grid");
  if (const Json* robot = reader.Optional("robot")) {
    if (robot->is_object() && robot->contains("radius")) {
      ObjectReader rr(*robot, "/robot");
      const double radius = DecodeNumber(rr.Required("radius"), "/robot/radius");
      rr.Finish();
      if (radius < 0) throw SchemaViolation("/robot/radius", "radius must be >= 0");
      cspace = pl::DilateByDisk(cspace, radius);
    } else {
      const gm::PolygonWithHoles footprint =
          ValidOrThrow(DecodePolygon(*robot, "/robot", limits.max_vertices_per_polygon), 0,
                       {"/robot"}, ctx.times);
      const auto offsets = FootprintOffsets(footprint, cspace.width(), cspace.height(), limits);
      // The dilation costs one pass over the grid's 64-bit words per offset.
      const double work =
          static_cast<double>(offsets.size()) * cspace.height() * ((cspace.width() + 63) / 64);
      CheckDilationWork(work, offsets.size(), "footprint", "/robot");
      cspace = pl::DilateByOffsets(cspace, offsets);
    }
  }
  const gm::Point2 s = DecodePoint2(reader.Required("start"), "/start");
  const gm::Point2 g = DecodePoint2(reader.Required("goal"), "/goal");
  const pl::Search search = ReadSearch(reader);
  const bool refine = ReadRefine(reader, false);
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  // Cells off the map (clamped, so 1e300 cannot overflow) answer out_of_bounds.
  auto cell = [&cspace](gm::Point2 p) {
    return pl::GridCell{gm::FloorIndex(p.x, -1, cspace.width()),
                        gm::FloorIndex(p.y, -1, cspace.height())};
  };
  const pl::GridCell sc = cell(s), gc = cell(g);
  if (search == pl::Search::kExact || refine) {
    pl::PlanQuery<pl::GridCell> query{sc, gc, search, deadline};
    query.refine = refine;
    return PlanOnGridPolygons(cspace, query, ctx, t0);
  }
  const pl::GridPlan plan = pl::Plan(cspace, {sc, gc, search, deadline});
  Json path = Json::array();
  for (const pl::GridCell& c : plan.path) path.push_back({c.x, c.y});
  return PlanJson(plan.status, std::move(path), plan.length, plan.expanded,
                  std::size_t(cspace.width()) * cspace.height(), t0);
}

Json PlanOnPolygons(ObjectReader& reader, const RequestContext& ctx,
                    std::chrono::steady_clock::time_point t0) {
  const ApiLimits& limits = ctx.limits;
  std::vector<std::string> pointers;
  std::size_t vertices = 0;
  const auto obstacles = DecodeObstacles(reader.Required("obstacles"), limits, pointers, vertices);
  std::string robot_pointer;
  const gm::RoundedShape2 robot = DecodeShape2(reader.Required("robot"), "/robot",
                                               limits.max_vertices_per_polygon, &robot_pointer);
  gm::Point2 reference{0.0, 0.0};
  if (const Json* r = reader.Optional("reference")) reference = DecodePoint2(*r, "/reference");
  const double tolerance = ReadTolerance(reader);
  const Plan2dQuery query = ReadPlan2dQuery(reader, ctx);
  reader.Finish();
  CheckRequestVertices(vertices + CountVertices(robot), limits);
  pointers.push_back(robot_pointer);
  const gm::MinkowskiOptions options = SumOptions(ctx, query.deadline);
  gm::Cspace2 cspace =
      ComputeCspace2d(obstacles, robot, reference, tolerance, options, pointers, ctx.times);
  const Json curved = cspace.curved ? CurvedJson(cspace) : Json();
  Json out = RunPlan2d(pl::ShortestPaths2d(std::move(cspace.obstacles)), query, t0);
  if (!curved.is_null()) out["curved"] = curved;
  return out;
}

}  // namespace

pl::OccupancyGrid ReadOccupancyGrid(ObjectReader& reader, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const Json& grid = reader.Required("grid");
  ObjectReader grid_reader(grid, "/grid");
  if (grid.is_object() && grid.contains("movingai")) {
    // A Moving AI .map file's text, header and all.
    const Json& text = grid_reader.Required("movingai");
    grid_reader.Finish();
    if (!text.is_string())
      throw SchemaViolation("/grid/movingai", "expected the text of a Moving AI map");
    auto parsed = pl::ParseMovingAiMap(text.get_ref<const std::string&>(), limits.max_grid_cells);
    if (!parsed.ok()) {
      ThrowGridError(parsed.error(), "/grid/movingai", "/grid/movingai", WithLine(parsed.error()));
    }
    return std::move(parsed).value();
  }
  const Json& w = grid_reader.Required("width");
  const Json& h = grid_reader.Required("height");
  const Json& rows_json = grid_reader.Required("rows");
  grid_reader.Finish();
  if (!w.is_number_integer() || !h.is_number_integer())
    throw SchemaViolation("/grid/width", "width and height must be integers");
  if (!rows_json.is_array()) throw SchemaViolation("/grid/rows", "expected an array of strings");
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < rows_json.size(); ++i) {
    if (!rows_json[i].is_string())
      throw SchemaViolation("/grid/rows/" + std::to_string(i), "expected a string");
    rows.push_back(rows_json[i].get<std::string>());
  }
  auto parsed = pl::GridFromRows(w.get<int>(), h.get<int>(), rows, limits.max_grid_cells);
  if (!parsed.ok()) {
    const gm::Error& e = parsed.error();  // its line is the 0-based row
    ThrowGridError(e, "/grid", "/grid/rows/" + std::to_string(e.line), e.message);
  }
  return std::move(parsed).value();
}

Plan2dQuery ReadPlan2dQuery(ObjectReader& reader, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  Plan2dQuery q;
  q.start = DecodePoint2(reader.Required("start"), "/start");
  q.goal = DecodePoint2(reader.Required("goal"), "/goal");
  const gm::Box2 box = ReadBounds2(reader);
  const gm::Point2 lo{box.x0, box.y0}, hi{box.x1, box.y1};
  q.search = ReadSearch(reader);
  const bool exact = q.search == pl::Search::kExact;
  const Json* res_json = exact ? reader.Optional("resolution") : &reader.Required("resolution");
  q.refine = ReadRefine(reader, true);
  if (const Json* c = reader.Optional("complete_to")) {
    q.complete_to = DecodeNumber(*c, "/complete_to");
    if (!(q.complete_to >= 0)) throw SchemaViolation("/complete_to", "complete_to must be >= 0");
  }
  q.deadline = ReadDeadline(reader, ctx);
  if (exact && res_json == nullptr) {
    // No grid: the frame only rounds the bounds up, to 1/4096 of the longer side.
    const double side = std::max(hi.x - lo.x, hi.y - lo.y);
    const double res = side / 4096;
    q.frame = pl::GridFrame{lo, res, gm::CeilIndex((hi.x - lo.x) / res, 1, 4096),
                            gm::CeilIndex((hi.y - lo.y) / res, 1, 4096)};
    return q;
  }
  const double res = DecodeNumber(*res_json, "/resolution");
  if (!(res > 0)) throw SchemaViolation("/resolution", "resolution must be positive");
  const std::vector<int> n = GridDimensions({hi.x - lo.x, hi.y - lo.y}, res, limits, "/resolution");
  q.frame = pl::GridFrame{lo, res, n[0], n[1]};
  if (!exact) ReserveGridMemory(ctx, double(n[0]) * n[1], "/resolution");
  return q;
}

Json RunPlan2d(const planner::ShortestPaths2d& paths, const Plan2dQuery& q,
               std::chrono::steady_clock::time_point t0) {
  const gm::PolygonSet& c_obstacles = paths.free_space().c_obstacles();
  // The exact search needs no grid.
  const pl::OccupancyGrid grid = q.search == pl::Search::kExact
                                     ? pl::OccupancyGrid()
                                     : pl::RasterizeConservative(c_obstacles, q.frame);
  pl::PlanQuery<gm::Point2> query{q.start, q.goal, q.search, q.deadline};
  query.refine = q.refine;
  query.complete_to = q.complete_to;
  const pl::PathPlan plan = pl::Plan(pl::PolygonGrid2{c_obstacles, grid, q.frame, &paths}, query);
  return PathPlanJson(plan, /*hole_as_region=*/nullptr, t0);
}

Json HandlePlan2d(const Json& body, const RequestContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  if (body.is_object() && body.contains("grid")) return PlanOnOccupancyGrid(reader, ctx, start);
  if (body.is_object() && body.contains("cspace_grid"))
    return PlanOnCspaceGrid(reader, ctx, 2, start);
  return PlanOnPolygons(reader, ctx, start);
}

}  // namespace cspace::server::internal
