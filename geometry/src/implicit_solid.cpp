#include "cspace/geometry/implicit_solid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cspace::geometry {

struct ImplicitSolid::Node {
  enum class Kind {
    kSphere,
    kBox,
    kCylinder,
    kHalfSpace,
    kTorus,
    kPeriodic,
    kUnion,
    kIntersection,
    kDifference,
    kTransform
  };
  Kind kind = Kind::kSphere;
  double p[7] = {0, 0, 0, 0, 0, 0, 0};  // the primitive's parameters, as its constructor names them
  std::vector<PeriodicTerm> terms;
  std::shared_ptr<const Node> a, b;
  Affine3 forward, inverse;  // kTransform: world_from_local and local_from_world
  double lipschitz = 1.0;
  double magnitude = 0.0;  // sum |mu| of the periodic terms below: scales the rounding slack
  std::size_t size = 1;    // nodes and periodic terms of the tree below, this node included
  double curvature = 0.0;  // kPeriodic: sum |mu| (2 pi kappa |p|)^2 >= |Hessian|
  double stretch = 1.0;    // kTransform: Frobenius norm of m^-1 (a ball of radius rho in the
                           // world lies in one of radius stretch * rho in local coordinates)

  double Value(const Point3& r) const;
  // psi at start + i * step for i < n, into out.
  void ValueRow(const Point3& start, const Point3& step, int n, double* out) const;
  // Bounds of psi over the points within e (per axis) and rho of start + i * step.
  void RangeRow(const Point3& start, const Point3& step, int n, const Point3& e, double rho,
                double* lo, double* hi) const;
  std::optional<Box3> Bounds() const;
};

namespace {

using Node = ImplicitSolid::Node;
using Kind = Node::Kind;
constexpr double kTwoPi = 2 * std::numbers::pi;

double Length(double x, double y) { return std::hypot(x, y); }
double Length(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

Point3 Apply(const Affine3& f, const Point3& r) {
  return {f.m[0][0] * r.x + f.m[0][1] * r.y + f.m[0][2] * r.z + f.t[0],
          f.m[1][0] * r.x + f.m[1][1] * r.y + f.m[1][2] * r.z + f.t[1],
          f.m[2][0] * r.x + f.m[2][1] * r.y + f.m[2][2] * r.z + f.t[2]};
}
Point3 ApplyLinear(const Affine3& f, const Point3& v) {
  return {f.m[0][0] * v.x + f.m[0][1] * v.y + f.m[0][2] * v.z,
          f.m[1][0] * v.x + f.m[1][1] * v.y + f.m[1][2] * v.z,
          f.m[2][0] * v.x + f.m[2][1] * v.y + f.m[2][2] * v.z};
}

double PeriodicSum(const std::vector<PeriodicTerm>& terms, const Point3& r) {
  double s = 0;
  for (const PeriodicTerm& t : terms) {
    s += t.mu * std::cos(kTwoPi * t.kappa * (t.a * r.x + t.b * r.y + t.c * r.z + t.d));
  }
  return s;
}

// Adds mu cos(theta0 + i delta) for i < n to out. The angle recurrence
// cos((i+1)d) = 2 cos d cos(i d) - cos((i-1)d) restarts from std::cos every 64
// values: an error of one rounding grows at most linearly per step there, so
// the added values are within 64^2 * 4 eps |mu| of the direct ones (far below
// RasterizeConservative's slack of 1e-9 |mu|).
void AddCosineRow(double mu, double theta0, double delta, int n, double* out) {
  const double two_cos = 2 * std::cos(delta);
  for (int i0 = 0; i0 < n; i0 += 64) {
    const int i1 = std::min(n, i0 + 64);
    double prev = std::cos(theta0 + (i0 - 1) * delta), cur = std::cos(theta0 + i0 * delta);
    for (int i = i0; i < i1; ++i) {
      out[i] += mu * cur;
      const double next = two_cos * cur - prev;
      prev = cur;
      cur = next;
    }
  }
}

// Adds scale sin(theta0 + i delta) (a, b, c) to g[3 i .. 3 i + 2] for i < n,
// by the recurrence of AddCosineRow (sines satisfy the same one).
void AddSineRow(double scale, double theta0, double delta, int n, double a, double b, double c,
                double* g) {
  const double two_cos = 2 * std::cos(delta);
  for (int i0 = 0; i0 < n; i0 += 64) {
    const int i1 = std::min(n, i0 + 64);
    double prev = std::sin(theta0 + (i0 - 1) * delta), cur = std::sin(theta0 + i0 * delta);
    for (int i = i0; i < i1; ++i) {
      const double v = scale * cur;
      g[3 * i] += v * a, g[3 * i + 1] += v * b, g[3 * i + 2] += v * c;
      const double next = two_cos * cur - prev;
      prev = cur;
      cur = next;
    }
  }
}

double BoxDistance(const double* p, const Point3& r) {
  // p: centre (0..2), half sizes (3..5).
  const double qx = std::abs(r.x - p[0]) - p[3], qy = std::abs(r.y - p[1]) - p[4],
               qz = std::abs(r.z - p[2]) - p[5];
  const double outside = Length(std::max(qx, 0.0), std::max(qy, 0.0), std::max(qz, 0.0));
  return outside + std::min(std::max({qx, qy, qz}), 0.0);
}

double CylinderDistance(const double* p, const Point3& r) {
  // p: cx, cy, radius, z centre, half height.
  const double dr = Length(r.x - p[0], r.y - p[1]) - p[2], dz = std::abs(r.z - p[3]) - p[4];
  return std::min(std::max(dr, dz), 0.0) + Length(std::max(dr, 0.0), std::max(dz, 0.0));
}

std::shared_ptr<Node> MakeNode(Kind kind) {
  auto n = std::make_shared<Node>();
  n->kind = kind;
  return n;
}

std::shared_ptr<const Node> Combine(Kind kind, const std::shared_ptr<const Node>& a,
                                    const std::shared_ptr<const Node>& b) {
  auto n = MakeNode(kind);
  n->a = a;
  n->b = b;
  n->lipschitz = std::max(a->lipschitz, b->lipschitz);
  n->magnitude = std::max(a->magnitude, b->magnitude);
  n->size = 1 + a->size + b->size;
  return n;
}

Box3 TransformedBox(const Affine3& f, const Box3& box) {
  Box3 out{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for (int c = 0; c < 8; ++c) {
    const Point3 q = Apply(
        f, {c & 1 ? box.hi.x : box.lo.x, c & 2 ? box.hi.y : box.lo.y, c & 4 ? box.hi.z : box.lo.z});
    out.lo = {std::min(out.lo.x, q.x), std::min(out.lo.y, q.y), std::min(out.lo.z, q.z)};
    out.hi = {std::max(out.hi.x, q.x), std::max(out.hi.y, q.y), std::max(out.hi.z, q.z)};
  }
  return out;
}

}  // namespace

double Node::Value(const Point3& r) const {
  switch (kind) {
    case Kind::kSphere:
      return Length(r.x - p[0], r.y - p[1], r.z - p[2]) - p[3];
    case Kind::kBox:
      return BoxDistance(p, r);
    case Kind::kCylinder:
      return CylinderDistance(p, r);
    case Kind::kHalfSpace:
      return (p[0] * r.x + p[1] * r.y + p[2] * r.z - p[3]) / p[4];
    case Kind::kTorus:
      return Length(Length(r.x - p[0], r.y - p[1]) - p[3], r.z - p[2]) - p[4];
    case Kind::kPeriodic:
      return PeriodicSum(terms, r);
    case Kind::kUnion:
      return std::min(a->Value(r), b->Value(r));
    case Kind::kIntersection:
      return std::max(a->Value(r), b->Value(r));
    case Kind::kDifference:
      return std::max(a->Value(r), -b->Value(r));
    case Kind::kTransform:
      return a->Value(Apply(inverse, r));
  }
  return HUGE_VAL;
}

void Node::ValueRow(const Point3& start, const Point3& step, int n, double* out) const {
  switch (kind) {
    case Kind::kPeriodic:
      std::fill(out, out + n, 0.0);
      for (const PeriodicTerm& t : terms) {
        const double w = kTwoPi * t.kappa;
        AddCosineRow(t.mu, w * (t.a * start.x + t.b * start.y + t.c * start.z + t.d),
                     w * (t.a * step.x + t.b * step.y + t.c * step.z), n, out);
      }
      return;
    case Kind::kUnion:
    case Kind::kIntersection:
    case Kind::kDifference: {
      a->ValueRow(start, step, n, out);
      std::vector<double> other(static_cast<std::size_t>(n));
      b->ValueRow(start, step, n, other.data());
      for (int i = 0; i < n; ++i) {
        out[i] = kind == Kind::kUnion          ? std::min(out[i], other[i])
                 : kind == Kind::kIntersection ? std::max(out[i], other[i])
                                               : std::max(out[i], -other[i]);
      }
      return;
    }
    case Kind::kTransform:
      // An affine map takes the row's points to a row of points.
      a->ValueRow(Apply(inverse, start), ApplyLinear(inverse, step), n, out);
      return;
    default:
      for (int i = 0; i < n; ++i) {
        out[i] = Value({start.x + i * step.x, start.y + i * step.y, start.z + i * step.z});
      }
  }
}

void Node::RangeRow(const Point3& start, const Point3& step, int n, const Point3& e, double rho,
                    double* lo, double* hi) const {
  switch (kind) {
    case Kind::kPeriodic: {
      // Taylor with remainder: |psi(c + d) - psi(c) - grad . d| <= curvature |d|^2 / 2 with
      // |grad . d| <= sum |grad_i| e_i; never looser than the Lipschitz bound.
      std::vector<double> g(3 * static_cast<std::size_t>(n), 0.0);
      ValueRow(start, step, n, lo);
      for (const PeriodicTerm& t : terms) {
        const double w = kTwoPi * t.kappa;
        AddSineRow(-t.mu * w, w * (t.a * start.x + t.b * start.y + t.c * start.z + t.d),
                   w * (t.a * step.x + t.b * step.y + t.c * step.z), n, t.a, t.b, t.c, g.data());
      }
      for (int i = 0; i < n; ++i) {
        const double* gi = g.data() + 3 * i;
        const double linear =
            std::min(Length(gi[0], gi[1], gi[2]) * rho,
                     std::abs(gi[0]) * e.x + std::abs(gi[1]) * e.y + std::abs(gi[2]) * e.z);
        const double spread = std::min(lipschitz * rho, linear + 0.5 * curvature * rho * rho);
        hi[i] = lo[i] + spread;
        lo[i] -= spread;
      }
      return;
    }
    case Kind::kUnion:
    case Kind::kIntersection:
    case Kind::kDifference: {
      a->RangeRow(start, step, n, e, rho, lo, hi);
      std::vector<double> lo_b(static_cast<std::size_t>(n)), hi_b(static_cast<std::size_t>(n));
      b->RangeRow(start, step, n, e, rho, lo_b.data(), hi_b.data());
      for (int i = 0; i < n; ++i) {
        if (kind == Kind::kUnion) {
          lo[i] = std::min(lo[i], lo_b[i]), hi[i] = std::min(hi[i], hi_b[i]);
        } else if (kind == Kind::kIntersection) {
          lo[i] = std::max(lo[i], lo_b[i]), hi[i] = std::max(hi[i], hi_b[i]);
        } else {
          lo[i] = std::max(lo[i], -hi_b[i]), hi[i] = std::max(hi[i], -lo_b[i]);
        }
      }
      return;
    }
    case Kind::kTransform: {
      // The region's image lies in the box |m^-1| e and the ball stretch * rho.
      const auto& m = inverse.m;
      const Point3 local{
          std::abs(m[0][0]) * e.x + std::abs(m[0][1]) * e.y + std::abs(m[0][2]) * e.z,
          std::abs(m[1][0]) * e.x + std::abs(m[1][1]) * e.y + std::abs(m[1][2]) * e.z,
          std::abs(m[2][0]) * e.x + std::abs(m[2][1]) * e.y + std::abs(m[2][2]) * e.z};
      a->RangeRow(Apply(inverse, start), ApplyLinear(inverse, step), n, local, rho * stretch, lo,
                  hi);
      return;
    }
    case Kind::kHalfSpace: {
      // The support of the box in the normal's direction.
      const double spread = std::min(
          rho, (std::abs(p[0]) * e.x + std::abs(p[1]) * e.y + std::abs(p[2]) * e.z) / p[4]);
      ValueRow(start, step, n, lo);
      for (int i = 0; i < n; ++i) hi[i] = lo[i] + spread, lo[i] -= spread;
      return;
    }
    case Kind::kBox:
      // Below: the box grown by e (its distance is 0 where the two boxes meet), at the centre.
      ValueRow(start, step, n, hi);
      for (int i = 0; i < n; ++i) {
        const Point3 c{start.x + i * step.x, start.y + i * step.y, start.z + i * step.z};
        const double grown[6] = {p[0], p[1], p[2], p[3] + e.x, p[4] + e.y, p[5] + e.z};
        lo[i] = std::max(hi[i] - rho, BoxDistance(grown, c));
        hi[i] += rho;
      }
      return;
    default:
      // The distance primitives are 1-Lipschitz.
      ValueRow(start, step, n, lo);
      for (int i = 0; i < n; ++i) hi[i] = lo[i] + rho, lo[i] -= rho;
  }
}

std::optional<Box3> Node::Bounds() const {
  switch (kind) {
    case Kind::kSphere:
      return Box3{{p[0] - p[3], p[1] - p[3], p[2] - p[3]}, {p[0] + p[3], p[1] + p[3], p[2] + p[3]}};
    case Kind::kBox:
      return Box3{{p[0] - p[3], p[1] - p[4], p[2] - p[5]}, {p[0] + p[3], p[1] + p[4], p[2] + p[5]}};
    case Kind::kCylinder:
      return Box3{{p[0] - p[2], p[1] - p[2], p[3] - p[4]}, {p[0] + p[2], p[1] + p[2], p[3] + p[4]}};
    case Kind::kTorus: {
      const double R = p[3] + p[4];
      return Box3{{p[0] - R, p[1] - R, p[2] - p[4]}, {p[0] + R, p[1] + R, p[2] + p[4]}};
    }
    case Kind::kHalfSpace:
    case Kind::kPeriodic:
      return std::nullopt;
    case Kind::kUnion: {
      const auto x = a->Bounds(), y = b->Bounds();
      if (!x || !y) return std::nullopt;
      return Box3{
          {std::min(x->lo.x, y->lo.x), std::min(x->lo.y, y->lo.y), std::min(x->lo.z, y->lo.z)},
          {std::max(x->hi.x, y->hi.x), std::max(x->hi.y, y->hi.y), std::max(x->hi.z, y->hi.z)}};
    }
    case Kind::kIntersection: {
      const auto x = a->Bounds(), y = b->Bounds();
      if (!x || !y) return x ? x : y;
      // An empty intersection keeps lo > hi: rasterising it visits no cell.
      return Box3{
          {std::max(x->lo.x, y->lo.x), std::max(x->lo.y, y->lo.y), std::max(x->lo.z, y->lo.z)},
          {std::min(x->hi.x, y->hi.x), std::min(x->hi.y, y->hi.y), std::min(x->hi.z, y->hi.z)}};
    }
    case Kind::kDifference:
      return a->Bounds();
    case Kind::kTransform: {
      const auto x = a->Bounds();
      if (!x) return std::nullopt;
      return TransformedBox(forward, *x);
    }
  }
  return std::nullopt;
}

ImplicitSolid ImplicitSolid::Sphere(const Point3& center, double radius) {
  auto n = MakeNode(Kind::kSphere);
  n->p[0] = center.x, n->p[1] = center.y, n->p[2] = center.z, n->p[3] = radius;
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::Box(const Point3& lo, const Point3& hi) {
  auto n = MakeNode(Kind::kBox);
  n->p[0] = 0.5 * (lo.x + hi.x), n->p[1] = 0.5 * (lo.y + hi.y), n->p[2] = 0.5 * (lo.z + hi.z);
  n->p[3] = 0.5 * (hi.x - lo.x), n->p[4] = 0.5 * (hi.y - lo.y), n->p[5] = 0.5 * (hi.z - lo.z);
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::Cylinder(double cx, double cy, double radius, double z0, double z1) {
  auto n = MakeNode(Kind::kCylinder);
  n->p[0] = cx, n->p[1] = cy, n->p[2] = radius, n->p[3] = 0.5 * (z0 + z1),
  n->p[4] = 0.5 * (z1 - z0);
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::HalfSpace(const Point3& normal, double offset) {
  auto n = MakeNode(Kind::kHalfSpace);
  n->p[0] = normal.x, n->p[1] = normal.y, n->p[2] = normal.z, n->p[3] = offset;
  n->p[4] = Length(normal.x, normal.y, normal.z);
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::Torus(const Point3& center, double major, double minor) {
  auto n = MakeNode(Kind::kTorus);
  n->p[0] = center.x, n->p[1] = center.y, n->p[2] = center.z, n->p[3] = major, n->p[4] = minor;
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::Periodic(std::vector<PeriodicTerm> terms) {
  auto n = MakeNode(Kind::kPeriodic);
  n->lipschitz = 0;
  for (const PeriodicTerm& t : terms) {
    const double w = kTwoPi * std::abs(t.kappa) * Length(t.a, t.b, t.c);
    n->lipschitz += std::abs(t.mu) * w;
    n->curvature += std::abs(t.mu) * w * w;
    n->magnitude += std::abs(t.mu);
  }
  n->size = 1 + terms.size();
  n->terms = std::move(terms);
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::Union(const ImplicitSolid& a, const ImplicitSolid& b) {
  return ImplicitSolid(Combine(Kind::kUnion, a.root_, b.root_));
}
ImplicitSolid ImplicitSolid::Intersection(const ImplicitSolid& a, const ImplicitSolid& b) {
  return ImplicitSolid(Combine(Kind::kIntersection, a.root_, b.root_));
}
ImplicitSolid ImplicitSolid::Difference(const ImplicitSolid& a, const ImplicitSolid& b) {
  return ImplicitSolid(Combine(Kind::kDifference, a.root_, b.root_));
}

Result<ImplicitSolid> ImplicitSolid::Transformed(const ImplicitSolid& solid,
                                                 const Affine3& world_from_local) {
  const auto& m = world_from_local.m;
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  double scale = 0;
  for (const auto& row : m) {
    for (const double v : row) scale = std::max(scale, std::abs(v));
  }
  if (!std::isfinite(det) || !(std::abs(det) > 1e-12 * scale * scale * scale)) {
    return Error{Status::kZeroVolume,
                 "the transform's matrix is singular (det " + std::to_string(det) + ")",
                 {}};
  }
  auto n = MakeNode(Kind::kTransform);
  n->a = solid.root_;
  n->forward = world_from_local;
  Affine3& inv = n->inverse;
  // The adjugate over the determinant; then t' = -m^-1 t.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv.m[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
    }
  }
  double frobenius = 0;
  for (int i = 0; i < 3; ++i) {
    inv.t[i] = -(inv.m[i][0] * world_from_local.t[0] + inv.m[i][1] * world_from_local.t[1] +
                 inv.m[i][2] * world_from_local.t[2]);
    for (int j = 0; j < 3; ++j) frobenius += inv.m[i][j] * inv.m[i][j];
  }
  n->stretch = std::sqrt(frobenius);
  n->lipschitz = solid.root_->lipschitz * n->stretch;
  n->magnitude = solid.root_->magnitude;
  n->size = 1 + solid.root_->size;
  return ImplicitSolid(n);
}

ImplicitSolid ImplicitSolid::Reflected(const ImplicitSolid& solid) {
  Affine3 minus;
  for (int i = 0; i < 3; ++i) minus.m[i][i] = -1;
  return Transformed(solid, minus).value();
}

double ImplicitSolid::Value(const Point3& p) const { return root_->Value(p); }
void ImplicitSolid::ValueRow(const Point3& start, const Point3& step, int n, double* out) const {
  root_->ValueRow(start, step, n, out);
}
void ImplicitSolid::RangeRow(const Point3& start, const Point3& step, int n, const Point3& e,
                             double rho, double* lo, double* hi) const {
  root_->RangeRow(start, step, n, e, rho, lo, hi);
}
double ImplicitSolid::Lipschitz() const { return root_->lipschitz; }
double ImplicitSolid::Magnitude() const { return root_->magnitude; }
std::size_t ImplicitSolid::Size() const { return root_->size; }
std::optional<Box3> ImplicitSolid::Bounds() const { return root_->Bounds(); }

}  // namespace cspace::geometry
