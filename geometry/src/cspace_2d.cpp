#include "cspace/geometry/cspace_2d.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/precision.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"

namespace cspace::geometry {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void AddTotals(const MinkowskiStats& s, MinkowskiStats& totals) {
  totals.convolution_segments += s.convolution_segments;
  totals.intersections += s.intersections;
  totals.faces += s.faces;
}

// out with its obstacles the sums', united (UnionPolygons) unless they are
// `disjoint` already (as one obstacle's sum is).
Result<Cspace2> UniteSums(Cspace2 out, PolygonSet sums, bool disjoint,
                          const MinkowskiOptions& options) {
  if (disjoint) {
    out.obstacles = std::move(sums);
    return out;
  }
  auto merged = UnionPolygons(sums, options);
  if (!merged.ok()) return merged.error();
  out.obstacles = std::move(merged).value();
  return out;
}

}  // namespace

Result<Cspace2> BuildCspace2(const std::vector<PolygonWithHoles>& obstacles,
                             const PolygonWithHoles& robot, Point2 reference,
                             const MinkowskiOptions& options) {
  const std::size_t n = obstacles.size();
  Cspace2 out;
  auto t0 = std::chrono::steady_clock::now();
  auto valid_robot = ValidatePolygon(robot, RobotInput(n));
  if (!valid_robot.ok()) return valid_robot.error();
  const ScaleReport scale = MeasureCspaceScale(obstacles, valid_robot.value(), reference);
  if (!scale.faithful()) return ScaleError(scale, n);
  const PolygonWithHoles reflected = ReflectAboutReference(valid_robot.value(), reference);
  // Rounding reference - p can still fold a robot with features below the
  // doubles' spacing there; a valid reflection is the sum's precondition.
  if (!ReflectionIsExact(valid_robot.value(), reference) && !ValidatePolygon(reflected).ok()) {
    return Error{Status::kPrecisionExceeded,
                 "the robot reflected about the reference is not a valid polygon once rounded "
                 "to doubles; move the reference nearer the robot",
                 {Location{ReferenceInput(n), Location::kOuterRing, -1}}};
  }
  out.validate_ms += MsSince(t0);
  out.obstacle_count = n;
  std::vector<PolygonWithHoles> sums;
  for (std::size_t i = 0; i < n; ++i) {
    t0 = std::chrono::steady_clock::now();
    auto valid = ValidatePolygon(obstacles[i], static_cast<int>(i));
    out.validate_ms += MsSince(t0);
    if (!valid.ok()) return valid.error();
    auto sum = MinkowskiSum(valid.value(), reflected, options);
    if (!sum.ok()) return sum.error();
    AddTotals(sum.value().stats, out.totals);
    for (PolygonWithHoles& p : sum.value().polygons) sums.push_back(std::move(p));
  }
  const bool disjoint = out.obstacle_count <= 1;
  return UniteSums(std::move(out), std::move(sums), disjoint, options);
}

double DefaultCurveTolerance(const std::vector<RoundedShape2>& obstacles,
                             const RoundedShape2& robot) {
  Box2 all = ShapeBox(robot);
  for (const RoundedShape2& o : obstacles) all = Union(all, ShapeBox(o));
  const double extent = std::max(all.x1 - all.x0, all.y1 - all.y0);
  return extent > 0 ? 1e-6 * extent : 1e-6;
}

namespace {

// The offsets kept when every one is known (radius above 0).
void KeepOffsets(std::vector<RoundedShape2> offsets, double magnitude, Cspace2& out) {
  const bool all = std::all_of(offsets.begin(), offsets.end(),
                               [](const RoundedShape2& s) { return s.radius > 0; });
  if (all) out.offsets = std::move(offsets);
  out.magnitude = magnitude;
}

// A disk robot (a point core at c): C_i = O_i (+) (reference - c) (+) D_r is
// obstacle i moved by reference - c with its radius grown by r, one shape
// whose conservative polygon is the C-obstacle itself: the offset curve of
// a polygon core, so the whole tolerance goes to its arcs.
Result<Cspace2> DiskRobotCspace(const std::vector<RoundedShape2>& obstacles,
                                const RoundedShape2& robot, Point2 reference, double tolerance,
                                double magnitude, const MinkowskiOptions& options) {
  const std::size_t n = obstacles.size();
  // The robot's own errors (its radius, its centre) name the robot.
  auto r = ConservativePolygon(robot, tolerance, magnitude, options, RobotInput(n));
  if (!r.ok()) return r.error();
  const Vector2 t = reference - robot.a;
  Cspace2 out;
  // Validation happens inside ConservativePolygon: its share is counted.
  out.validate_ms += r.value().validate_ms;
  out.obstacle_count = n;
  out.curved = true;
  out.curve_tolerance = tolerance;
  PolygonSet sums;
  std::vector<RoundedShape2> offsets;
  for (std::size_t i = 0; i < n; ++i) {
    // The translation's rounding is one of those RoundingMargin covers.
    RoundedShape2 c = Translated(obstacles[i], t);
    c.radius += robot.radius;
    auto p = ConservativePolygon(c, tolerance, magnitude, options, static_cast<int>(i));
    if (!p.ok()) return p.error();
    out.validate_ms += p.value().validate_ms;
    out.curve_bound = std::max(out.curve_bound, p.value().bound);
    sums.push_back(std::move(p.value().polygon));
    offsets.push_back(std::move(p.value().offset));
  }
  KeepOffsets(std::move(offsets), magnitude, out);
  const bool disjoint = out.obstacle_count <= 1;
  return UniteSums(std::move(out), std::move(sums), disjoint, options);
}

// Location inputs of an error of BuildCspace2 over the obstacles `group`
// (its obstacle j, robot and reference) renumbered for all n obstacles.
Error Renumbered(Error e, const std::vector<std::size_t>& group, std::size_t n) {
  for (Location& at : e.locations) {
    const auto j = static_cast<std::size_t>(at.input);
    if (at.input < 0) continue;
    at.input = j < group.size()    ? static_cast<int>(group[j])
               : j == group.size() ? RobotInput(n)
                                   : ReferenceInput(n);
  }
  return e;
}

// The C-obstacles of a segment robot from a to b at `reference` among
// polygons: each P (+) S for the segment S from u = reference - a to
// v = reference - b, as the winding >= 1 region (WindingRegion) of the
// convolution of P's rings with S, a two-sided convex polygon: each edge of
// a ring (interior on its left) moved by the end of S farthest along the
// edge's outer normal, and S itself (from the old end to the new) inserted
// at a vertex where that end changes. For a convex summand the winding
// number about a point x counts the pieces of P cut from the line x - S
// (Guibas, Ramshaw and Stolfi, FOCS 1983), so it is at least 1 exactly on
// P (+) S, holes included. Vertices p + u are rounded once, as a sum's are.
// O((n + k) log n) for n edges and k crossings, as MinkowskiSum.
Result<Cspace2> SegmentRobotCspace(const std::vector<PolygonWithHoles>& obstacles, Point2 a,
                                   Point2 b, Point2 reference, const MinkowskiOptions& options) {
  const Point2 ends[2] = {{reference.x - a.x, reference.y - a.y},
                          {reference.x - b.x, reference.y - b.y}};
  const Point2 origin{0, 0}, d{ends[1].x - ends[0].x, ends[1].y - ends[0].y};
  Cspace2 out;
  out.obstacle_count = obstacles.size();
  PolygonSet sums;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    auto t0 = std::chrono::steady_clock::now();
    auto valid = ValidatePolygon(obstacles[i], static_cast<int>(i));
    out.validate_ms += MsSince(t0);
    if (!valid.ok()) return valid.error();
    std::vector<Ring> cycles;
    auto convolve = [&](const Ring& ring) {
      const std::size_t n = ring.size();
      // The end of S for edge k, p -> q: the one farther along its outer
      // normal, (q - p) turned clockwise, which is ends[1] when d x (q - p)
      // > 0; -1 for an edge parallel to S, which keeps the end before it.
      auto end_of = [&](std::size_t k) {
        const int side = CrossSign(origin, d, ring[k], ring[(k + 1) % n]);
        return side > 0 ? 1 : side < 0 ? 0 : -1;
      };
      int active = 0;  // the end of the last edge not parallel to S
      for (std::size_t k = n; k-- > 0;) {
        if (const int end = end_of(k); end >= 0) {
          active = end;
          break;
        }
      }
      Ring cycle;
      cycle.reserve(n + n / 2 + 2);
      for (std::size_t k = 0; k < n; ++k) {
        const Point2& p = ring[k];
        const int end = end_of(k);
        const int next = end < 0 ? active : end;
        if (next != active) cycle.push_back({p.x + ends[active].x, p.y + ends[active].y});
        active = next;
        cycle.push_back({p.x + ends[active].x, p.y + ends[active].y});
      }
      cycles.push_back(std::move(cycle));
    };
    convolve(valid.value().outer);
    for (const Ring& h : valid.value().holes) convolve(h);
    for (const Ring& c : cycles) out.totals.convolution_segments += c.size();
    auto region = WindingRegion(cycles, options);
    if (!region.ok()) return region.error();
    for (PolygonWithHoles& q : region.value()) sums.push_back(std::move(q));
  }
  return UniteSums(std::move(out), std::move(sums), obstacles.size() <= 1, options);
}

// A robot with a polygon core Q (or a capsule's segment) grown by r among
// obstacles with polygon cores P_i grown by r_i: C_i = (P_i (+) (reference
// - Q)) (+) D_(r_i + r), the offset of the core sums (core_sums over the
// obstacles of one radius: BuildCspace2, or SegmentRobotCspace), each
// polygon's ConservativePolygon with the whole tolerance. The core sums'
// vertices are rounded once (sums, crossings, the reflection), which
// RoundingMargin covers.
template <typename CoreSums>
Result<Cspace2> RoundedRobotCspace(const std::vector<RoundedShape2>& obstacles,
                                   const RoundedShape2& robot, double tolerance, double magnitude,
                                   const MinkowskiOptions& options, CoreSums core_sums) {
  const std::size_t n = obstacles.size();
  std::map<double, std::vector<std::size_t>> by_radius;
  for (std::size_t i = 0; i < n; ++i) by_radius[obstacles[i].radius].push_back(i);
  Cspace2 out;
  out.obstacle_count = n;
  out.curved = true;
  out.curve_tolerance = tolerance;
  PolygonSet pieces;
  std::vector<RoundedShape2> offsets;
  for (const auto& [radius, group] : by_radius) {
    std::vector<PolygonWithHoles> cores;
    for (std::size_t i : group) cores.push_back(obstacles[i].polygon);
    auto sums = core_sums(cores);
    if (!sums.ok()) return Renumbered(sums.error(), group, n);
    out.validate_ms += sums.value().validate_ms;
    AddTotals(sums.value().totals, out.totals);
    for (const PolygonWithHoles& core : sums.value().obstacles) {
      auto p = ConservativePolygon(MakeRoundedPolygon(core, radius + robot.radius), tolerance,
                                   magnitude, options, RobotInput(n));
      if (!p.ok()) return p.error();
      out.curve_bound = std::max(out.curve_bound, p.value().bound);
      pieces.push_back(std::move(p.value().polygon));
      offsets.push_back(std::move(p.value().offset));
    }
  }
  KeepOffsets(std::move(offsets), magnitude, out);
  // Offsets of one obstacle's disjoint core sums may overlap.
  const bool disjoint = pieces.size() <= 1;
  return UniteSums(std::move(out), std::move(pieces), disjoint, options);
}

}  // namespace

Result<Cspace2> BuildCurvedCspace2(const std::vector<RoundedShape2>& obstacles,
                                   const RoundedShape2& robot, Point2 reference, double tolerance,
                                   const MinkowskiOptions& options) {
  const std::size_t n = obstacles.size();
  bool obstacles_curved = false;
  double obstacle_magnitude = 0;
  for (const RoundedShape2& o : obstacles) {
    obstacles_curved = obstacles_curved || o.curved();
    obstacle_magnitude = std::max(obstacle_magnitude, ShapeMagnitude(o));
  }
  const double magnitude = obstacle_magnitude + ShapeMagnitude(robot) +
                           std::max(std::fabs(reference.x), std::fabs(reference.y));
  if (robot.core == RoundedShape2::Core::kPoint) {
    return DiskRobotCspace(obstacles, robot, reference, tolerance, magnitude, options);
  }
  const bool polygon_cores =
      std::all_of(obstacles.begin(), obstacles.end(),
                  [](const RoundedShape2& o) { return o.core == RoundedShape2::Core::kPolygon; });
  if (polygon_cores && robot.core == RoundedShape2::Core::kPolygon && robot.radius > 0) {
    auto valid = ValidateShape(robot, RobotInput(n));
    if (!valid.ok()) return valid.error();
    return RoundedRobotCspace(obstacles, robot, tolerance, magnitude, options,
                              [&](const std::vector<PolygonWithHoles>& cores) {
                                return BuildCspace2(cores, robot.polygon, reference, options);
                              });
  }
  if (polygon_cores && robot.core == RoundedShape2::Core::kSegment) {
    auto valid = ValidateShape(robot, RobotInput(n));
    if (!valid.ok()) return valid.error();
    const PolygonWithHoles segment{{robot.a, robot.b}, {}};
    std::vector<PolygonWithHoles> cores;
    for (const RoundedShape2& o : obstacles) cores.push_back(o.polygon);
    // The capsule's smallest bounding-box side is at least its diameter.
    const ScaleReport scale = MeasureCspaceScale(cores, segment, reference);
    if (!(scale.magnitude <= kMaxScaleRatio * 2 * robot.radius)) return ScaleError(scale, n);
    return RoundedRobotCspace(obstacles, robot, tolerance, magnitude, options,
                              [&](const std::vector<PolygonWithHoles>& group) {
                                return SegmentRobotCspace(group, robot.a, robot.b, reference,
                                                          options);
                              });
  }
  if (polygon_cores && robot.core == RoundedShape2::Core::kCurved) {
    // Its region within its polygon's margin (half the tolerance to the
    // polygon), then a rounded polygon robot with the rest.
    auto valid = ValidateShape(robot, RobotInput(n));
    if (!valid.ok()) return valid.error();
    auto q = ConservativeCurvedPolygon(robot.curved_core, tolerance / 2, magnitude,
                                       options.max_convolution_segments, RobotInput(n));
    if (!q.ok()) return q.error();
    const ConservativeCurved& c = q.value();
    const RoundedShape2 rounded = MakeRoundedPolygon(c.polygon, robot.radius + c.margin);
    auto out = RoundedRobotCspace(obstacles, rounded, tolerance - c.bound - c.margin, magnitude,
                                  options, [&](const std::vector<PolygonWithHoles>& cores) {
                                    return BuildCspace2(cores, rounded.polygon, reference, options);
                                  });
    if (!out.ok()) return out.error();
    out.value().curve_bound += c.bound + c.margin;
    out.value().curve_tolerance = tolerance;
    // Offsets of the robot's polygon, up to c.bound beyond the exact
    // C-obstacles: their arcs would understate the bound.
    out.value().offsets.clear();
    return out;
  }
  const double share = obstacles_curved && robot.curved() ? tolerance / 2 : tolerance;

  std::vector<PolygonWithHoles> polygons;
  double obstacle_bound = 0, validate_ms = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto p = ConservativePolygon(obstacles[i], share, magnitude, options, static_cast<int>(i));
    if (!p.ok()) return p.error();
    validate_ms += p.value().validate_ms;
    obstacle_bound = std::max(obstacle_bound, p.value().bound);
    polygons.push_back(std::move(p.value().polygon));
  }
  auto r = ConservativePolygon(robot, share, magnitude, options, RobotInput(n));
  if (!r.ok()) return r.error();
  auto cspace = BuildCspace2(polygons, r.value().polygon, reference, options);
  if (!cspace.ok()) return cspace.error();
  Cspace2 out = std::move(cspace).value();
  out.validate_ms += validate_ms + r.value().validate_ms;
  out.curved = obstacles_curved || robot.curved();
  out.curve_bound = out.curved ? obstacle_bound + r.value().bound : 0.0;
  out.curve_tolerance = out.curved ? tolerance : 0.0;
  return out;
}

OffsetPieces CurvedObstaclesAsBuilt(const Cspace2& cspace) {
  // Without the offsets nothing is certified: every ring as its edges.
  return OffsetBoundaryPieces(cspace.offsets, cspace.obstacles, cspace.curve_bound,
                              cspace.magnitude, cspace.curve_tolerance);
}

OffsetPieces CurvedObstacles(const Cspace2& cspace, const MinkowskiOptions& options) {
  OffsetPieces pieces = CurvedObstaclesAsBuilt(cspace);
  if (pieces.line_rings == 0 || cspace.offsets.empty()) return pieces;
  // A ring the C-obstacles' polygon was too coarse for: again from finer ones.
  auto finer = OffsetUnionPieces(cspace.offsets, cspace.curve_tolerance,
                                 cspace.curve_tolerance / 16, cspace.magnitude, options);
  if (finer.ok() && finer.value().line_rings < pieces.line_rings) return std::move(finer).value();
  return pieces;
}

}  // namespace cspace::geometry
