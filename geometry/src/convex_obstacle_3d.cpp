#include "cspace/geometry/convex_obstacle_3d.h"

#include <algorithm>
#include <map>

#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/predicates_3d.h"

namespace cspace::geometry {
namespace {

double Coord(const Point3& p, int k) { return k == 0 ? p.x : (k == 1 ? p.y : p.z); }

// The projection along axis k onto the plane of the other two, in cyclic
// order (k + 1, k + 2), so that Orientation there is the sign of the k-th
// component of a cross product.
Point2 Project(const Point3& p, int k) { return {Coord(p, (k + 1) % 3), Coord(p, (k + 2) % 3)}; }

}  // namespace

ConvexObstacle3::ConvexObstacle3(const Polytope3& polytope) : v_(polytope.vertices) {
  bounds_ = {v_.front(), v_.front()};
  for (const Point3& p : v_) {
    bounds_.lo = {std::min(bounds_.lo.x, p.x), std::min(bounds_.lo.y, p.y),
                  std::min(bounds_.lo.z, p.z)};
    bounds_.hi = {std::max(bounds_.hi.x, p.x), std::max(bounds_.hi.y, p.y),
                  std::max(bounds_.hi.z, p.z)};
  }
  std::map<std::pair<int, int>, int> directed;  // (u, v) -> face
  for (std::size_t f = 0; f < polytope.faces.size(); ++f) {
    const auto& c = polytope.faces[f];
    const std::size_t k = c.size();
    Face face{c[0], c[k / 3], c[(2 * k) / 3], {}};
    for (int axis = 0; axis < 3; ++axis) {
      face.sign[axis] = Orientation(Project(v_[face.v0], axis), Project(v_[face.v1], axis),
                                    Project(v_[face.v2], axis));
    }
    faces_.push_back(face);
    for (std::size_t i = 0; i < k; ++i) directed[{c[i], c[(i + 1) % k]}] = static_cast<int>(f);
  }
  for (const auto& [key, f] : directed) {
    if (key.first > key.second) continue;
    const int g = directed.at({key.second, key.first});
    // A corner of f off the edge: f is strictly convex, so any other corner.
    int w = -1;
    for (int x : polytope.faces[f]) {
      if (x != key.first && x != key.second) {
        w = x;
        break;
      }
    }
    const int e = static_cast<int>(edges_.size());
    edges_.push_back({key.first, key.second, f, g, w});
    for (int axis = 0; axis < 3; ++axis) {
      if (faces_[f].sign[axis] * faces_[g].sign[axis] < 0) {
        const int side = Orientation(Project(v_[key.first], axis), Project(v_[key.second], axis),
                                     Project(v_[w], axis));
        silhouette_[axis].push_back({e, side});
      }
    }
  }
}

bool ConvexObstacle3::Contains(const Point3& x) const {
  for (const Face& f : faces_) {
    if (Orient3d(v_[f.v0], v_[f.v1], v_[f.v2], x) > 0) return false;
  }
  return true;
}

bool ConvexObstacle3::MeetsBox(const Box3& box) const {
  if (bounds_.hi.x < box.lo.x || box.hi.x < bounds_.lo.x || bounds_.hi.y < box.lo.y ||
      box.hi.y < bounds_.lo.y || bounds_.hi.z < box.lo.z || box.hi.z < bounds_.lo.z) {
    return false;
  }
  for (const Face& f : faces_) {
    // The corner least far along the outward normal.
    const Point3 c{f.sign[0] > 0 ? box.lo.x : box.hi.x, f.sign[1] > 0 ? box.lo.y : box.hi.y,
                   f.sign[2] > 0 ? box.lo.z : box.hi.z};
    if (Orient3d(v_[f.v0], v_[f.v1], v_[f.v2], c) > 0) return false;
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    for (const Silhouette& s : silhouette_[axis]) {
      const Edge& e = edges_[s.edge];
      const Point2 a = Project(v_[e.a], axis), b = Project(v_[e.b], axis);
      // P lies where side * Orientation(a, b, .) >= 0; the box is beyond the
      // line when even its corner nearest P's side is strictly on the other.
      // Orientation(a, b, c) = (b - a) x (c - a) has coefficient -(b.y - a.y)
      // for c.u and (b.x - a.x) for c.v: take the corner maximising side * it.
      const double dx = b.x - a.x, dy = b.y - a.y;
      const bool low_u = (s.side > 0) == (dy > 0);  // side * coefficient of u < 0
      const bool low_v = (s.side > 0) == (dx < 0);
      const Point2 c{low_u ? Coord(box.lo, i) : Coord(box.hi, i),
                     low_v ? Coord(box.lo, j) : Coord(box.hi, j)};
      if (s.side * Orientation(a, b, c) < 0) return false;
    }
  }
  return true;
}

bool ConvexObstacle3::MeetsSegment(const Point3& p, const Point3& q) const {
  if (p == q) return Contains(p);
  if (bounds_.hi.x < std::min(p.x, q.x) || std::max(p.x, q.x) < bounds_.lo.x ||
      bounds_.hi.y < std::min(p.y, q.y) || std::max(p.y, q.y) < bounds_.lo.y ||
      bounds_.hi.z < std::min(p.z, q.z) || std::max(p.z, q.z) < bounds_.lo.z) {
    return false;
  }
  std::vector<int> along(faces_.size());  // sign(n_f . (q - p))
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Face& f = faces_[k];
    const Point3 &f0 = v_[f.v0], &f1 = v_[f.v1], &f2 = v_[f.v2];
    if (Orient3d(f0, f1, f2, p) > 0 && Orient3d(f0, f1, f2, q) > 0) return false;
    along[k] = DetOfDifferences(f0, f1, f0, f2, p, q);
  }
  for (const Edge& e : edges_) {
    if (along[e.f] * along[e.g] >= 0) continue;  // not on the silhouette along d
    const Point3 &a = v_[e.a], &b = v_[e.b];
    const int side_w = DetOfDifferences(p, q, a, b, a, v_[e.w]);
    const int side_p = DetOfDifferences(p, q, a, b, a, p);
    if (side_w * side_p < 0) return false;
  }
  return true;
}

std::vector<ConvexObstacle3> ContactTests(const std::vector<Polytope3>& polytopes) {
  std::vector<ConvexObstacle3> out;
  out.reserve(polytopes.size());
  for (const Polytope3& p : polytopes) out.emplace_back(p);
  return out;
}

}  // namespace cspace::geometry
