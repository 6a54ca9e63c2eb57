#pragma once
// The C-space of a robot that translates and turns (SE(2)) as orientation
// layers: K headings theta_i = 2 pi i / K, layer i covering the closed
// interval [theta_i - step / 2, theta_i + step / 2] (step = 2 pi / K). Each
// layer's C-obstacles contain every reference placement at which the robot,
// at some heading of the interval, meets an obstacle: conservative for the
// whole interval, not only at its centre.
//
// The construction is the one the sweep bound gives: a point p of the robot
// turning by phi about the reference moves 2 |p| sin(|phi| / 2), so over the
// interval the robot stays inside R(theta_i) (+) D_rho, rho = 2 r_max
// sin(step / 4), with r_max the core's farthest point from the reference.
// Layer i is then the C-space of the rounded robot R(theta_i) (+) D_rho,
// which BuildCurvedCspace2 makes a conservative polygon (rounded_shape_2d.h:
// an offset curve; Lee, Kim & Elber, "Polynomial/Rational Approximation of
// Minkowski Sum Boundary Curves", §3.3, the convolution with a circle).

#include <cstddef>
#include <vector>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// Headings a layered C-space may have: 4 (a quarter turn per layer) to 4096.
inline constexpr std::size_t kMinHeadings = 4;
inline constexpr std::size_t kMaxHeadings = 4096;

// The heading of layer i of k: 2 pi i / k, in [0, 2 pi).
double LayerHeading(std::size_t i, std::size_t k);
// The layer of k whose interval holds theta (any finite angle, not only in
// [0, 2 pi)): the nearest layer heading modulo 2 pi. O(1).
std::size_t LayerOf(double theta, std::size_t k);

// A shape turned by theta about `reference`, its coordinates rounded to
// doubles, and `error`, a bound on how far the rounding moved any core point
// from its exact place (0 when theta turns nothing exactly or the core is
// the reference itself). The exact turned shape lies within 2 error of the
// rounded one (the argument of RoundingMargin: the straight-line motion of
// the boundary from one to the other moves no point farther than error).
struct TurnedShape {
  RoundedShape2 shape;
  double error = 0.0;
};
// O(n). Preconditions: theta finite, the shape's coordinates finite.
TurnedShape TurnAbout(const RoundedShape2& shape, Point2 reference, double theta);

// An upper bound on the distance from `reference` to the farthest point of
// the shape's core (its radius not included). O(n).
double CoreReach(const RoundedShape2& shape, Point2 reference);

// rho for K headings: 2 reach sin(step' / 4), step' = 2 pi / K widened by
// 2^-40 of itself so the intervals of neighbouring layers overlap whatever
// the rounding of their headings; rounded up, 0 for reach 0. O(1).
double SweepRadius(double reach, std::size_t headings);

// The shape turned by theta about `reference` (TurnAbout) with its radius
// grown by `grow` plus twice the turn's rounding error, rounded up: it
// contains the exact turned shape grown by `grow`. O(n).
RoundedShape2 TurnedAndGrown(const RoundedShape2& shape, Point2 reference, double theta,
                             double grow);

// The C-space of the robot at one heading theta: the robot turned by theta
// (TurnAbout) and grown by twice the turn's rounding error, so the
// C-obstacles contain the exact ones at theta; then BuildCurvedCspace2 with
// `tolerance`. With theta = 0, or a robot whose core is the reference, the
// robot is the one given and this is BuildCurvedCspace2 itself. Errors:
// BuildCurvedCspace2's.
Result<Cspace2> CspaceAtHeading(const std::vector<RoundedShape2>& obstacles,
                                const RoundedShape2& robot, Point2 reference, double theta,
                                double tolerance, const MinkowskiOptions& options = {});

struct CspaceSe2 {
  // layers[i] holds the C-obstacles of headings [theta_i - step / 2,
  // theta_i + step / 2] (LayerHeading(i, layers.size())).
  std::vector<Cspace2> layers;
  double step = 0.0;
  // The robot's core reach about the reference (CoreReach) and the radius
  // every layer's robot was grown by: rho for the sweep plus the turn's
  // rounding, rounded up.
  double reach = 0.0;
  double sweep_radius = 0.0;
  // Every layer lies within `bound` of the exact C-obstacle at its centre
  // heading: sweep_radius plus the conservative polygons' curve_bound.
  double bound = 0.0;
  double tolerance = 0.0;  // the polygonization tolerance asked for
  double validate_ms = 0.0;
};

// The K = headings layers. Layer i is CspaceAtHeading(theta_i) for the robot
// grown by rho = SweepRadius(reach, K). A robot whose core is the
// reference (a disk about it) has rho = 0 and every layer equal to the
// translational C-space. The layers are built on up to `threads` threads.
// Preconditions: kMinHeadings <= headings <= kMaxHeadings, tolerance > 0.
// Cost: K BuildCurvedCspace2 builds of the rounded robot.
// Errors: the first failing layer's (BuildCurvedCspace2's; kCancelled at
// options.deadline).
Result<CspaceSe2> BuildCspaceSe2(const std::vector<RoundedShape2>& obstacles,
                                 const RoundedShape2& robot, Point2 reference, std::size_t headings,
                                 double tolerance, const MinkowskiOptions& options = {},
                                 int threads = 1);

}  // namespace cspace::geometry
