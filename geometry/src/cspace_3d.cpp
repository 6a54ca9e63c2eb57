#include "cspace/geometry/cspace_3d.h"

#include <string>

#include "cspace/geometry/polytope_3d.h"
#include "cspace/geometry/precision.h"

namespace cspace::geometry {
namespace {

void AddTotals(const Minkowski3Stats& s, Minkowski3Stats& totals) {
  totals.crossings += s.crossings;
  totals.coincident_nodes += s.coincident_nodes;
  totals.nodes_on_arcs += s.nodes_on_arcs;
  totals.overlapping_arcs += s.overlapping_arcs;
  totals.walk_steps += s.walk_steps;
  totals.exact_fallbacks += s.exact_fallbacks;
  totals.overlay_vertices += s.overlay_vertices;
  totals.overlay_edges += s.overlay_edges;
  totals.overlay_faces += s.overlay_faces;
}

}  // namespace

Result<PartSums3> SumConvexParts3(const std::vector<Polytope3>& a, const std::vector<Polytope3>& b,
                                  const Minkowski3Options& options) {
  PartSums3 out;
  Minkowski3Options left = options;  // the budget still unspent
  for (const Polytope3& x : a) {
    for (const Polytope3& y : b) {
      auto sum = ConvexMinkowskiSum3(x, y, left);
      if (!sum.ok() && sum.error().limit == Limit::kOverlayEdges3d) {
        // The budget is the pairs' together: say so, not what this pair had left.
        Error e = sum.error();
        e.message = "Minkowski sum 3D: the sums have more than " +
                    std::to_string(options.max_overlay_edges) + " edges in all";
        return e;
      }
      if (!sum.ok()) return sum.error();
      left.max_overlay_edges -= sum.value().stats.overlay_edges;
      AddTotals(sum.value().stats, out.totals);
      out.volumes.push_back(sum.value().volume);
      out.sums.push_back(std::move(sum.value().polytope));
    }
  }
  return out;
}

Result<Cspace3> BuildCspace3(const std::vector<std::vector<Polytope3>>& obstacles,
                             const std::vector<Polytope3>& robot, Point3 reference,
                             const Minkowski3Options& options) {
  const ScaleReport scale = MeasureCspaceScale(obstacles, robot, reference);
  if (!scale.faithful()) return ScaleError(scale, obstacles.size());
  std::vector<Polytope3> reflected;
  for (const Polytope3& p : robot) reflected.push_back(ReflectAboutReference3(p, {0, 0, 0}));
  std::vector<Polytope3> parts;
  std::vector<int> part_source;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    for (const Polytope3& p : obstacles[i]) {
      parts.push_back(p);
      part_source.push_back(static_cast<int>(i));
    }
  }
  auto sums = SumConvexParts3(parts, reflected, options);
  if (!sums.ok()) return sums.error();
  Cspace3 out;
  out.obstacle_count = obstacles.size();
  out.totals = sums.value().totals;
  out.volumes = std::move(sums.value().volumes);
  out.obstacles = std::move(sums.value().sums);
  const bool shift = !(reference == Point3{0, 0, 0});
  for (std::size_t k = 0; k < out.obstacles.size(); ++k) {
    out.source.push_back(part_source[k / reflected.size()]);
    if (!shift) continue;
    for (Point3& v : out.obstacles[k].vertices) {
      v = {v.x + reference.x, v.y + reference.y, v.z + reference.z};
    }
  }
  return out;
}

}  // namespace cspace::geometry
