// POST /v1/plan/3d: voxel planning over convex 3D C-obstacles.
#include <cmath>

#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/voxel_3d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {
namespace {

namespace gm = cspace::geometry;
namespace pl = cspace::planner;

bool ReadSearch3d(ObjectReader& reader) {
  const Json* s = reader.Optional("search");
  if (s == nullptr) return false;
  if (s->is_string() && s->get<std::string>() == "astar") return false;
  if (s->is_string() && s->get<std::string>() == "any_angle") return true;
  throw SchemaViolation("/search", "search must be \"astar\" or \"any_angle\"");
}

pl::VoxelFrame ReadFrame(ObjectReader& reader, const ApiLimits& limits) {
  ObjectReader bounds(reader.Required("bounds"), "/bounds");
  const gm::Point3 lo = DecodePoint3(bounds.Required("min"), "/bounds/min");
  const gm::Point3 hi = DecodePoint3(bounds.Required("max"), "/bounds/max");
  bounds.Finish();
  const double voxel = DecodeNumber(reader.Required("voxel"), "/voxel");
  if (!(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z)) {
    throw SchemaViolation("/bounds", "bounds.max must exceed bounds.min in x, y and z");
  }
  if (!(voxel > 0)) throw SchemaViolation("/voxel", "voxel must be positive");
  const std::vector<int> n =
      GridDimensions({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}, voxel, limits, "/voxel");
  return {lo, voxel, n[0], n[1], n[2]};
}

}  // namespace

Plan3dQuery ReadPlan3dQuery(ObjectReader& reader, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  Plan3dQuery q;
  q.start = DecodePoint3(reader.Required("start"), "/start");
  q.goal = DecodePoint3(reader.Required("goal"), "/goal");
  q.frame = ReadFrame(reader, limits);
  ReserveGridMemory(ctx, static_cast<double>(q.frame.Cells()), "/voxel");
  q.any_angle = ReadSearch3d(reader);
  q.deadline = ReadDeadline(reader, ctx);
  return q;
}

Json RunPlan3d(const std::vector<geometry::ConvexObstacle3>& obstacles, const Plan3dQuery& q,
               std::chrono::steady_clock::time_point t0) {
  pl::PathPlan3 plan;
  plan.cells = q.frame.Cells();
  const auto grid = pl::VoxelizeConservative(obstacles, q.frame, q.deadline);
  if (!grid.ok()) {
    plan.status = pl::PlanStatus::kTimeout;
  } else {
    plan = pl::Plan(
        pl::VoxelSpace3{obstacles, grid.value()},
        {q.start, q.goal, q.any_angle ? pl::Search::kAnyAngle : pl::Search::kAStar, q.deadline});
  }
  Json path = Json::array();
  for (const gm::Point3& p : plan.path) path.push_back({p.x, p.y, p.z});
  return {{"status", pl::PlanStatusName(plan.status)},
          {"path", std::move(path)},
          {"length", plan.length},
          {"stats",
           {{"expanded", plan.expanded},
            {"cells", plan.cells},
            {"c_obstacles", obstacles.size()},
            {"elapsed_ms", ElapsedMs(t0)}}}};
}

Json HandlePlan3d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  if (body.is_object() && body.contains("cspace_grid")) return PlanOnCspaceGrid(reader, ctx, 3, t0);
  const Cspace3dInput in = DecodeCspace3dInput(reader, limits);
  const Plan3dQuery q = ReadPlan3dQuery(reader, ctx);
  reader.Finish();
  const geometry::Cspace3 cspace = ComputeCspace3d(in, q.deadline, ctx);
  return RunPlan3d(gm::ContactTests(cspace.obstacles), q, t0);
}

}  // namespace cspace::server::internal
