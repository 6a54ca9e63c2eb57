#include "cspace/geometry/cspace_se2.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <thread>

namespace cspace::geometry {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

double Up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

// A core point turned by (c, s) about reference, and the bound on its
// rounding: fl(p - ref) is off by u |p - ref| per coordinate, cos and sin by
// about an ulp (of 1), the products, difference and final sum by an ulp of
// their sizes each; 64 u times |p|_inf + |ref|_inf + |q|_1 covers all of
// them with room (u = 2^-53).
struct TurnedPoint {
  Point2 p;
  double error = 0.0;
};
TurnedPoint Turn(Point2 p, Point2 reference, double c, double s) {
  const Vector2 q = p - reference;
  if (q.x == 0 && q.y == 0) return {p, 0.0};
  const Point2 out{reference.x + (c * q.x - s * q.y), reference.y + (s * q.x + c * q.y)};
  const double size = std::max(std::fabs(p.x), std::fabs(p.y)) +
                      std::max(std::fabs(reference.x), std::fabs(reference.y)) + std::fabs(q.x) +
                      std::fabs(q.y);
  return {out, std::ldexp(size, -47)};
}

Ring TurnRing(const Ring& ring, Point2 reference, double c, double s, double& error) {
  Ring out;
  out.reserve(ring.size());
  for (const Point2& p : ring) {
    const TurnedPoint t = Turn(p, reference, c, s);
    error = std::max(error, t.error);
    out.push_back(t.p);
  }
  return out;
}

}  // namespace

double LayerHeading(std::size_t i, std::size_t k) {
  return kTwoPi * static_cast<double>(i) / static_cast<double>(k);
}

std::size_t LayerOf(double theta, std::size_t k) {
  const double turns = theta / kTwoPi;
  const double frac = turns - std::floor(turns);  // [0, 1]
  const auto i = static_cast<std::size_t>(std::llround(frac * static_cast<double>(k)));
  return i % k;
}

TurnedShape TurnAbout(const RoundedShape2& shape, Point2 reference, double theta) {
  TurnedShape out{shape, 0.0};
  const double c = std::cos(theta), s = std::sin(theta);
  if (c == 1 && s == 0) return out;  // no turn, exactly
  double error = 0;
  if (shape.core == RoundedShape2::Core::kPolygon) {
    out.shape.polygon.outer = TurnRing(shape.polygon.outer, reference, c, s, error);
    for (std::size_t h = 0; h < shape.polygon.holes.size(); ++h)
      out.shape.polygon.holes[h] = TurnRing(shape.polygon.holes[h], reference, c, s, error);
  } else if (shape.core == RoundedShape2::Core::kCurved) {
    // Every control point, centre and arc extent turned as a vertex is: the
    // curves (convex combinations of them) move by at most the largest error.
    out.shape.curved_core = TurnedCurved(shape.curved_core, reference, c, s);
    for (const Point2& p : CurvedHullPoints(shape.curved_core)) {
      error = std::max(error, Turn(p, reference, c, s).error);
    }
  } else {
    const TurnedPoint a = Turn(shape.a, reference, c, s), b = Turn(shape.b, reference, c, s);
    out.shape.a = a.p;
    out.shape.b = b.p;
    error = std::max(a.error, b.error);
  }
  out.error = error;
  return out;
}

double CoreReach(const RoundedShape2& shape, Point2 reference) {
  double reach = 0;
  auto add = [&](Point2 p) {
    reach = std::max(reach, std::hypot(p.x - reference.x, p.y - reference.y));
  };
  if (shape.core == RoundedShape2::Core::kPolygon) {
    // The farthest point of a polygon from any point is a vertex (of the outer ring).
    for (const Point2& p : shape.polygon.outer) add(p);
  } else if (shape.core == RoundedShape2::Core::kCurved) {
    // The region lies in the hull of these points (the hull property).
    for (const Point2& p : CurvedHullPoints(shape.curved_core)) add(p);
  } else {
    add(shape.a);
    add(shape.b);
  }
  // The subtraction and hypot round by an ulp or two each.
  return reach * (1 + std::ldexp(1.0, -48));
}

double SweepRadius(double reach, std::size_t headings) {
  if (reach == 0) return 0.0;
  // Half the widened step is the largest turn from a layer's heading; sin
  // is within an ulp, so one more factor rounds rho up.
  const double half = kTwoPi / static_cast<double>(headings) * (1 + std::ldexp(1.0, -40)) / 2;
  return Up(2 * reach * std::sin(half / 2) * (1 + std::ldexp(1.0, -48)));
}

namespace {

// The turned shape grown by `grow` plus twice its rounding, rounded up.
RoundedShape2 Grown(TurnedShape turned, double grow) {
  const double extra = grow + 2 * turned.error;
  if (extra > 0) turned.shape.radius = Up(Up(turned.shape.radius + extra));
  return std::move(turned.shape);
}

}  // namespace

RoundedShape2 TurnedAndGrown(const RoundedShape2& shape, Point2 reference, double theta,
                             double grow) {
  return Grown(TurnAbout(shape, reference, theta), grow);
}

Result<Cspace2> CspaceAtHeading(const std::vector<RoundedShape2>& obstacles,
                                const RoundedShape2& robot, Point2 reference, double theta,
                                double tolerance, const MinkowskiOptions& options) {
  return BuildCurvedCspace2(obstacles, TurnedAndGrown(robot, reference, theta, 0.0), reference,
                            tolerance, options);
}

Result<CspaceSe2> BuildCspaceSe2(const std::vector<RoundedShape2>& obstacles,
                                 const RoundedShape2& robot, Point2 reference, std::size_t headings,
                                 double tolerance, const MinkowskiOptions& options, int threads) {
  CspaceSe2 out;
  out.step = kTwoPi / static_cast<double>(headings);
  out.tolerance = tolerance;
  out.reach = CoreReach(robot, reference);
  const double rho = SweepRadius(out.reach, headings);
  out.sweep_radius = rho;
  std::vector<std::optional<Result<Cspace2>>> built(headings);
  std::vector<double> turn_error(headings);  // each layer's robot's rounding
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  // The layers are the parallel work; each layer's sums run on one thread.
  MinkowskiOptions layer_options = options;
  if (threads > 1) layer_options.threads = 1;
  auto work = [&] {
    for (std::size_t i; !failed && (i = next++) < headings;) {
      const TurnedShape turned = TurnAbout(robot, reference, LayerHeading(i, headings));
      turn_error[i] = turned.error;
      built[i] =
          BuildCurvedCspace2(obstacles, Grown(turned, rho), reference, tolerance, layer_options);
      if (!built[i]->ok()) failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(headings)); ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < headings; ++i) {
    if (built[i] && !built[i]->ok()) return built[i]->error();
  }
  double extra = 0;  // the largest turn rounding plus curve bound over the layers
  for (std::size_t i = 0; i < headings; ++i) {
    Cspace2& layer = built[i]->value();
    extra = std::max(extra, 2 * turn_error[i] + layer.curve_bound);
    out.validate_ms += layer.validate_ms;
    out.layers.push_back(std::move(layer));
  }
  out.bound = Up(rho + extra);
  return out;
}

}  // namespace cspace::geometry
