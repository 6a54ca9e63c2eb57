#include "cspace/planner/point_query_3d.h"

#include <algorithm>
#include <cmath>

#include "cspace/geometry/convex_obstacle_3d.h"
#include "parallel_ranges.h"

namespace cspace::planner {
namespace {

using geometry::Point3;

struct V {
  double x, y, z;
};
V Sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double Dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V Cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

double SegmentDistance(const Point3& p, const Point3& a, const Point3& b) {
  const V d = Sub(b, a), w = Sub(p, a);
  const double len2 = Dot(d, d);
  const double t = len2 > 0 ? std::clamp(Dot(w, d) / len2, 0.0, 1.0) : 0.0;
  const V q{w.x - t * d.x, w.y - t * d.y, w.z - t * d.z};
  return std::sqrt(Dot(q, q));
}

struct Face {
  V n;       // unit outward normal
  double c;  // n . x = c on the plane
  std::vector<int> corners;
};

struct Body {
  geometry::ConvexObstacle3 exact;
  std::vector<Point3> v;
  std::vector<Face> faces;
  geometry::Box3 box;
  explicit Body(const geometry::Polytope3& p) : exact(p), v(p.vertices), box(exact.bounds()) {
    for (const auto& f : p.faces) {
      // Newell's normal: robust for any planar polygon.
      V n{0, 0, 0};
      for (std::size_t i = 0; i < f.size(); ++i) {
        const Point3& a = v[f[i]];
        const Point3& b = v[f[(i + 1) % f.size()]];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
      }
      const double len = std::sqrt(Dot(n, n));
      n = {n.x / len, n.y / len, n.z / len};
      faces.push_back({n, n.x * v[f[0]].x + n.y * v[f[0]].y + n.z * v[f[0]].z, f});
    }
  }
  double BoxDistance(const Point3& p) const {
    const double dx = std::max({box.lo.x - p.x, 0.0, p.x - box.hi.x});
    const double dy = std::max({box.lo.y - p.y, 0.0, p.y - box.hi.y});
    const double dz = std::max({box.lo.z - p.z, 0.0, p.z - box.hi.z});
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  // Distance from an outside point: over the faces it sees, the plane
  // distance when its projection falls in the face, else the nearest edge.
  double OutsideDistance(const Point3& p) const {
    double best = INFINITY;
    for (const Face& f : faces) {
      const double h = Dot(f.n, {p.x, p.y, p.z}) - f.c;
      if (h <= 0) continue;
      bool in_face = true;
      for (std::size_t i = 0; i < f.corners.size() && in_face; ++i) {
        const Point3& a = v[f.corners[i]];
        const Point3& b = v[f.corners[(i + 1) % f.corners.size()]];
        in_face = Dot(Cross(Sub(b, a), Sub(p, a)), f.n) >= 0;
      }
      if (in_face) {
        best = std::min(best, h);
        continue;
      }
      for (std::size_t i = 0; i < f.corners.size(); ++i) {
        best = std::min(
            best, SegmentDistance(p, v[f.corners[i]], v[f.corners[(i + 1) % f.corners.size()]]));
      }
    }
    return best;
  }
  double Depth(const Point3& p) const {
    double d = INFINITY;
    for (const Face& f : faces) d = std::min(d, f.c - Dot(f.n, {p.x, p.y, p.z}));
    return std::max(d, 0.0);
  }
};

}  // namespace

struct ClearanceIndex3d::Impl {
  std::vector<Body> bodies;

  void QueryRange(std::span<const Point3> points, std::size_t b, std::size_t e,
                  std::vector<char>& inside, std::vector<double>& distance) const {
    for (std::size_t i = b; i < e; ++i) {
      const Point3& p = points[i];
      bool in = false;
      double depth = 0, best = INFINITY;
      for (const Body& body : bodies) {
        const double lower = body.BoxDistance(p);
        if (lower > 0) {
          if (!in && lower < best) best = std::min(best, body.OutsideDistance(p));
          continue;
        }
        if (body.exact.Contains(p)) {
          in = true;
          depth = std::max(depth, body.Depth(p));
        } else if (!in) {
          best = std::min(best, body.OutsideDistance(p));
        }
      }
      inside[i] = in;
      distance[i] = in ? depth : best;
    }
  }
};

ClearanceIndex3d::ClearanceIndex3d(const std::vector<geometry::Polytope3>& c_obstacles)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& p : c_obstacles) impl_->bodies.emplace_back(p);
}

ClearanceIndex3d::~ClearanceIndex3d() = default;

void ClearanceIndex3d::Query(std::span<const Point3> points, std::vector<char>& inside,
                             std::vector<double>& distance, int threads) const {
  inside.assign(points.size(), 0);
  distance.assign(points.size(), INFINITY);
  detail::ParallelRanges(points.size(), threads, 1024, [&](std::size_t b, std::size_t e) {
    impl_->QueryRange(points, b, e, inside, distance);
  });
}

}  // namespace cspace::planner
