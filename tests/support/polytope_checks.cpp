#include "polytope_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace cspace::testing {
namespace {

using geometry::Point3;

struct Plane {
  double nx, ny, nz, d;  // unit normal, offset: n . x = d on the plane
};

// The plane through corner i of a face with the normal of its two edges
// there. For a sliver (a long thin parallelogram) a corner's edges give a
// well-conditioned normal where Newell's sum of diagonal terms does not.
Plane CornerPlane(const geometry::Polytope3& p, const std::vector<int>& face, std::size_t i) {
  const Point3& a = p.vertices[face[(i + face.size() - 1) % face.size()]];
  const Point3& b = p.vertices[face[i]];
  const Point3& c = p.vertices[face[(i + 1) % face.size()]];
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - b.x, vy = c.y - b.y, vz = c.z - b.z;
  double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
  nx /= len, ny /= len, nz /= len;
  return {nx, ny, nz, nx * b.x + ny * b.y + nz * b.z};
}

double Dist(const Plane& pl, const Point3& v);

// Of the corner planes, the one with the smallest largest residual.
Plane FacePlane(const geometry::Polytope3& p, const std::vector<int>& face) {
  Plane best{};
  double best_residual = INFINITY;
  for (std::size_t i = 0; i < face.size(); ++i) {
    const Plane pl = CornerPlane(p, face, i);
    double residual = 0.0;
    for (int v : face) residual = std::max(residual, std::fabs(Dist(pl, p.vertices[v])));
    if (residual < best_residual) {
      best_residual = residual;
      best = pl;
    }
  }
  return best;
}

double Dist(const Plane& pl, const Point3& v) {
  return pl.nx * v.x + pl.ny * v.y + pl.nz * v.z - pl.d;
}

double Distance(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

// Vertices sorted by x for window queries.
struct XIndex {
  std::vector<Point3> pts;
  explicit XIndex(std::vector<Point3> p) : pts(std::move(p)) {
    std::sort(pts.begin(), pts.end(), [](const Point3& a, const Point3& b) { return a.x < b.x; });
  }
  bool Near(const Point3& q, double tol) const {
    auto it = std::lower_bound(pts.begin(), pts.end(), q.x - tol,
                               [](const Point3& a, double x) { return a.x < x; });
    for (; it != pts.end() && it->x <= q.x + tol; ++it) {
      if (Distance(*it, q) <= tol) return true;
    }
    return false;
  }
};

std::string Str(const Point3& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

}  // namespace

std::string CheckConvexBoundary(const geometry::Polytope3& p, double tol) {
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const auto& face = p.faces[f];
    if (face.size() < 3) return "face " + std::to_string(f) + " has fewer than 3 vertices";
    for (std::size_t i = 0; i < face.size(); ++i) {
      const int u = face[i], v = face[(i + 1) % face.size()];
      if (!directed.emplace(std::make_pair(u, v), static_cast<int>(f)).second) {
        return "directed edge used twice at face " + std::to_string(f);
      }
    }
  }
  for (const auto& [key, f] : directed) {
    if (!directed.count({key.second, key.first})) return "open edge at face " + std::to_string(f);
  }
  const long euler = static_cast<long>(p.vertices.size()) - static_cast<long>(directed.size() / 2) +
                     static_cast<long>(p.faces.size());
  if (euler != 2) return "V - E + F = " + std::to_string(euler);
  {
    std::vector<Point3> sorted = p.vertices;
    std::sort(sorted.begin(), sorted.end(), [](const Point3& a, const Point3& b) {
      return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    });
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return "duplicate vertex";
  }
  const bool all_pairs = static_cast<double>(p.vertices.size()) * p.faces.size() <= 1e7;
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const Plane pl = FacePlane(p, p.faces[f]);
    for (int v : p.faces[f]) {
      if (std::fabs(Dist(pl, p.vertices[v])) > tol) {
        std::ostringstream s;
        s << "face " << f << " not planar:";
        for (int w : p.faces[f]) s << ' ' << Str(p.vertices[w]);
        return s.str();
      }
    }
    if (all_pairs) {
      for (const Point3& v : p.vertices) {
        if (Dist(pl, v) > tol) {
          return "vertex " + Str(v) + " above face " + std::to_string(f) +
                 " (not convex or not outward)";
        }
      }
    }
  }
  return {};
}

std::string CompareVertexSets(const geometry::Polytope3& ours, const std::vector<Point3>& oracle,
                              double tol, bool allow_on_boundary) {
  const XIndex theirs(oracle), mine(ours.vertices);
  for (const Point3& v : ours.vertices) {
    if (!theirs.Near(v, tol)) return "our vertex " + Str(v) + " is not an oracle vertex";
  }
  std::vector<Plane> planes;
  if (allow_on_boundary) {
    for (const auto& f : ours.faces) planes.push_back(FacePlane(ours, f));
  }
  for (const Point3& v : oracle) {
    if (mine.Near(v, tol)) continue;
    if (!allow_on_boundary) return "oracle vertex " + Str(v) + " is missing";
    double worst = -1e300;
    for (const Plane& pl : planes) worst = std::max(worst, Dist(pl, v));
    if (std::fabs(worst) > tol)
      return "oracle vertex " + Str(v) + " is neither ours nor on our boundary";
  }
  return {};
}

}  // namespace cspace::testing
