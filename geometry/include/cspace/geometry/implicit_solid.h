#pragma once
// Implicit solids {r : psi(r) <= 0} in 3D (a 2D solid is its z = 0 slice):
// distance-like primitives, the periodic surface models of Wang, "Computing
// Minkowski Sum of Periodic Surface Models" (2009), §3, eq. 3.1, their CSG
// (union = min, intersection = max, difference) and affine transforms; and
// their conservative rasterisation onto a grid, decided by a Lipschitz bound
// of psi.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// One term mu * cos(2 pi kappa (a x + b y + c z + d)) of eq. 3.1: p = [a, b,
// c, d] is the basis vector in homogeneous form (w = 1), kappa the scale.
struct PeriodicTerm {
  double mu = 1.0;
  double kappa = 1.0;
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
};

// The named families of Wang's Fig. 1, as the usual nodal approximations
// written in eq. 3.1's terms (a sine is a cosine with d = -1/4), on a cubic
// cell of side 1 (scale them with PeriodicFamilyTerms' period):
//   P        cos X + cos Y + cos Z
//   D        cos X cos Y cos Z - sin X sin Y sin Z
//   G        sin X cos Y + sin Y cos Z + sin Z cos X            (gyroid)
//   I-WP     2 (cos X cos Y + cos Y cos Z + cos Z cos X) - (cos 2X + cos 2Y + cos 2Z)
//   micelle  level - scale (cos X + cos Y + cos Z)            (spherical micelles)
//   lamellae cos Z                                             (layers normal to z)
//   rods     level - scale (cos X + cos(-X/2 + sqrt3 Y/2) + cos(-X/2 - sqrt3 Y/2))
// with X = 2 pi x, Y = 2 pi y, Z = 2 pi z. Seed Example 2's micelle is
// level 4, scale 3.
enum class PeriodicFamily { kP, kD, kG, kIwp, kMicelle, kLamellae, kRods };

// Parses "P", "D", "G", "I-WP", "micelle", "lamellae", "rods"; nullopt otherwise.
std::optional<PeriodicFamily> PeriodicFamilyByName(const std::string& name);

// The terms of a family on a cell of side `period` (> 0): kappa is divided by
// it. `level` and `scale` are used by micelle and rods only. O(1).
std::vector<PeriodicTerm> PeriodicFamilyTerms(PeriodicFamily family, double period, double level,
                                              double scale);

// world = m * local + t.
struct Affine3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double t[3] = {0, 0, 0};
};

// An immutable expression tree; copies share their nodes. psi is finite
// wherever it is evaluated on finite points (constructors check their
// parameters: the server validates before it builds).
class ImplicitSolid {
 public:
  // |r - center| - radius. radius > 0.
  static ImplicitSolid Sphere(const Point3& center, double radius);
  // The exact signed distance of the box [lo, hi] (lo < hi componentwise).
  static ImplicitSolid Box(const Point3& lo, const Point3& hi);
  // The exact signed distance of the cylinder of `radius` about the vertical
  // line through (cx, cy), between heights z0 < z1.
  static ImplicitSolid Cylinder(double cx, double cy, double radius, double z0, double z1);
  // (n . r - offset) / |n|: the half-space n . r <= offset. n != 0.
  static ImplicitSolid HalfSpace(const Point3& normal, double offset);
  // The exact signed distance of the torus about the vertical axis through
  // center: major radius > minor radius > 0.
  static ImplicitSolid Torus(const Point3& center, double major, double minor);
  // Eq. 3.1: sum of the terms (at least one).
  static ImplicitSolid Periodic(std::vector<PeriodicTerm> terms);
  static ImplicitSolid Union(const ImplicitSolid& a, const ImplicitSolid& b);         // min
  static ImplicitSolid Intersection(const ImplicitSolid& a, const ImplicitSolid& b);  // max
  static ImplicitSolid Difference(const ImplicitSolid& a, const ImplicitSolid& b);    // max(a, -b)
  // The solid moved by world_from_local: psi'(r) = psi(m^-1 (r - t)).
  // kZeroVolume when m is singular (|det| below 1e-12 of its scale). O(1).
  static Result<ImplicitSolid> Transformed(const ImplicitSolid& solid,
                                           const Affine3& world_from_local);
  // -S = {-r : r in S} (the reflected robot of a C-obstacle).
  static ImplicitSolid Reflected(const ImplicitSolid& solid);

  // psi(p). O(nodes + terms).
  double Value(const Point3& p) const;
  // psi at start + i * step for 0 <= i < n, into out[0..n). A periodic term
  // costs two std::cos per 64 points (an angle recurrence between them, within
  // 64^2 * 4 eps |mu| of the direct value). O(n * (nodes + terms)).
  void ValueRow(const Point3& start, const Point3& step, int n, double* out) const;
  // lo[i] <= psi <= hi[i] on the points within e of start + i * step on
  // every axis and within rho of it (a cell: e its half sides, rho its half
  // diagonal), for 0 <= i < n, before the rounding of the evaluation (which
  // RasterizeConservative's slack covers): psi -+ rho for the distance
  // primitives, tightened to the box's support for a half-space and to the
  // distance of the box grown by e for a box; for a periodic model psi -+
  // min(L rho, sum |grad_i| e_i + H rho^2 / 2), H = sum |mu| (2 pi kappa |p|)^2
  // bounding its Hessian (Taylor's remainder); min, max and max(a, -b) of the
  // children's bounds under CSG; under a transform the child's over |m^-1| e
  // and rho times the Frobenius norm of m^-1. O(n * (nodes + terms)).
  void RangeRow(const Point3& start, const Point3& step, int n, const Point3& e, double rho,
                double* lo, double* hi) const;
  // Sum |mu| of the periodic terms (max over CSG children): the scale of
  // psi's rounding error.
  double Magnitude() const;
  // Nodes and periodic terms in all: the cost of one evaluation.
  std::size_t Size() const;
  // L with |psi(p) - psi(q)| <= L |p - q| for all p, q: 1 for the distance
  // primitives, sum |mu| 2 pi |kappa| |(a, b, c)| for a periodic model (the
  // bound on |grad psi| of eq. 4.3), max over CSG children, times the
  // Frobenius norm of m^-1 under a transform.
  double Lipschitz() const;
  // A box holding the solid, or nullopt when it is unbounded (a half-space,
  // a periodic model, their unions). O(nodes).
  std::optional<Box3> Bounds() const;

  struct Node;

 private:
  explicit ImplicitSolid(std::shared_ptr<const Node> root) : root_(std::move(root)) {}
  std::shared_ptr<const Node> root_;
};

// Conservative rasterisation: sets every cell of `frame` that may meet the
// solid, deciding each (half-open) cell by the lower bound of RangeRow over
// the cell (half sides e, half diagonal rho, about its centre): lo <= slack, slack
// 1e-9 (1 + |psi| + L rho + Magnitude() + |centre|) for the rounding of
// psi's evaluation. So every cell that meets the solid is set; a set cell's
// centre has psi <= L rho (for the distance primitives: it lies within rho
// of the solid). Blocks of 8 x 8 x 8 cells are first decided as a whole by
// the same bounds on their own half diagonal (empty: lo > slack; full: hi <
// -slack).
// Only the cells of the solid's Bounds() (one cell wider) are visited. On up
// to `threads` threads. Errors: kCancelled (the deadline passed).
// O(cells * (nodes + terms)) at worst.
Result<BitGrid> RasterizeConservative(const ImplicitSolid& solid, const GridFrame& frame,
                                      const Deadline& deadline, int threads = 1);

}  // namespace cspace::geometry
