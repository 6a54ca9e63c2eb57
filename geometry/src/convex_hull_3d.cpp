#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "coordinates_3d.h"
#include "cspace/geometry/assert.h"
#include "cspace/geometry/polytope_3d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/predicates_3d.h"

namespace cspace::geometry {
namespace {

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

struct Span {
  int a, b, c, d;
};

bool Collinear(const Point3& u, const Point3& w, const Point3& x);

// Indices of four points that span a tetrahedron, or an error: fewer than four
// distinct points, or all of them coplanar. Exact predicates.
Result<Span> CheckSpan(std::span<const Point3> points) {
  const std::size_t n = points.size();
  std::size_t i1 = 1, i2 = 0, i3 = 0;
  while (i1 < n && points[i1] == points[0]) ++i1;
  // Fewer than 4 distinct points (looked for among the first few differing ones).
  std::vector<Point3> distinct;
  for (std::size_t i = 0; i < n && distinct.size() < 4; ++i) {
    if (std::find(distinct.begin(), distinct.end(), points[i]) == distinct.end()) {
      distinct.push_back(points[i]);
    }
  }
  if (distinct.size() < 4) {
    return Error{Status::kTooFewVertices, "a polytope needs at least 4 distinct points", {}};
  }
  for (i2 = i1 + 1; i2 < n; ++i2) {
    if (!Collinear(points[0], points[i1], points[i2])) break;
  }
  if (i2 >= n) return Error{Status::kZeroVolume, "all points are collinear", {}};
  for (i3 = i2 + 1; i3 < n; ++i3) {
    if (Orient3d(points[0], points[i1], points[i2], points[i3]) != 0) break;
  }
  if (i3 >= n) return Error{Status::kZeroVolume, "all points are coplanar: the body is flat", {}};
  return Span{0, static_cast<int>(i1), static_cast<int>(i2), static_cast<int>(i3)};
}

// A larger first tetrahedron than CheckSpan's (fewer points survive its
// first distribution): the extremes in x, the point furthest from their
// line, the point furthest from that plane (floating point), kept only if
// exact predicates say it spans; otherwise `fallback`.
Span WideSpan(std::span<const Point3> p, Span fallback) {
  const int n = static_cast<int>(p.size());
  int a = 0, b = 0;
  for (int i = 1; i < n; ++i) {
    if (p[i].x < p[a].x) a = i;
    if (p[i].x > p[b].x) b = i;
  }
  const double ax = p[b].x - p[a].x, ay = p[b].y - p[a].y, az = p[b].z - p[a].z;
  int c = -1;
  double best = 0;
  for (int i = 0; i < n; ++i) {
    const double wx = p[i].x - p[a].x, wy = p[i].y - p[a].y, wz = p[i].z - p[a].z;
    const double cx = ay * wz - az * wy, cy = az * wx - ax * wz, cz = ax * wy - ay * wx;
    const double m = cx * cx + cy * cy + cz * cz;
    if (m > best) best = m, c = i;
  }
  if (c < 0 || a == b || Collinear(p[a], p[b], p[c])) return fallback;
  int d = -1;
  best = 0;
  const double bx = p[c].x - p[a].x, by = p[c].y - p[a].y, bz = p[c].z - p[a].z;
  for (int i = 0; i < n; ++i) {
    const double qx = p[i].x - p[a].x, qy = p[i].y - p[a].y, qz = p[i].z - p[a].z;
    const double h =
        std::fabs(qx * (ay * bz - az * by) + qy * (az * bx - ax * bz) + qz * (ax * by - ay * bx));
    if (h > best) best = h, d = i;
  }
  if (d < 0 || Orient3d(p[a], p[b], p[c], p[d]) == 0) return fallback;
  return {a, b, c, d};
}

// The hull's triangles while it grows (Barber, Dobkin & Huhdanpaa's
// quickhull, with every visibility decided by the exact Orient3d): each
// triangle is counter-clockwise seen from outside; edge i runs v[i] ->
// v[i + 1] and is shared with edge nbe[i] of triangle nb[i]. A point waits in
// the outside set of one triangle that sees it strictly (a linked list
// through next_point), until it is inserted or found inside.
struct Triangle {
  int v[3];
  int nb[3];
  int nbe[3];
  int first_point = -1;  // the outside set's head
  int furthest = -1;     // its point furthest from the plane (a heuristic)
  double furthest_distance = 0;
  bool alive = true;
  int visited = -1;      // the insertion that last tested it
  bool visible = false;  // in that insertion: strictly below the new point
};

class Quickhull {
 public:
  explicit Quickhull(std::span<const Point3> points)
      : p_(points), next_point_(points.size(), -1), horizon_start_(points.size(), -1) {}

  // The hull from the tetrahedron a, b, c, d (not coplanar).
  std::vector<Triangle> Run(int a, int b, int c, int d) {
    if (Orient3d(p_[a], p_[b], p_[c], p_[d]) > 0) std::swap(b, c);  // d below (a, b, c)
    // Faces (a b c), (a d b), (b d c), (c d a), each counter-clockwise from outside.
    const int f[4][3] = {{a, b, c}, {a, d, b}, {b, d, c}, {c, d, a}};
    for (const auto& v : f) AddTriangle(v[0], v[1], v[2]);
    LinkAll();
    std::vector<int> pending;
    for (int i = 0; i < static_cast<int>(p_.size()); ++i) {
      if (i != a && i != b && i != c && i != d) pending.push_back(i);
    }
    Distribute(pending, 0, 4);
    for (int t = 0; t < 4; ++t) {
      if (tris_[t].first_point >= 0) stack_.push_back(t);
    }
    while (!stack_.empty()) {
      const int t = stack_.back();
      stack_.pop_back();
      if (!tris_[t].alive || tris_[t].first_point < 0) continue;
      Insert(tris_[t].furthest, t);
    }
    return std::move(tris_);
  }

 private:
  int AddTriangle(int a, int b, int c) {
    Triangle t{};
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
    t.nb[0] = t.nb[1] = t.nb[2] = -1;
    tris_.push_back(t);
    return static_cast<int>(tris_.size()) - 1;
  }

  // Neighbours of the first triangles, by matching opposite edges.
  void LinkAll() {
    for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
      for (int i = 0; i < 3; ++i) {
        for (int u = 0; u < static_cast<int>(tris_.size()); ++u) {
          for (int j = 0; j < 3; ++j) {
            if (tris_[u].v[j] == tris_[t].v[(i + 1) % 3] &&
                tris_[u].v[(j + 1) % 3] == tris_[t].v[i]) {
              tris_[t].nb[i] = u;
              tris_[t].nbe[i] = j;
            }
          }
        }
      }
    }
  }

  bool Sees(const Triangle& t, int point) const {
    return Orient3d(p_[t.v[0]], p_[t.v[1]], p_[t.v[2]], p_[point]) > 0;
  }

  // The point's height over the triangle's plane, unnormalized (floating
  // point: only which point to insert first depends on it).
  double Height(const Triangle& t, int point) const {
    const Point3 &a = p_[t.v[0]], &b = p_[t.v[1]], &c = p_[t.v[2]], &q = p_[point];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double wx = c.x - a.x, wy = c.y - a.y, wz = c.z - a.z;
    const double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    return nx * (q.x - a.x) + ny * (q.y - a.y) + nz * (q.z - a.z);
  }

  // Each point goes to the first of triangles [from, to) that sees it
  // strictly; one that none sees is inside the hull (or on it) and dropped.
  void Distribute(const std::vector<int>& points, int from, int to) {
    for (const int q : points) {
      for (int t = from; t < to; ++t) {
        Triangle& tri = tris_[t];
        if (!Sees(tri, q)) continue;
        next_point_[q] = tri.first_point;
        tri.first_point = q;
        const double h = Height(tri, q);
        if (tri.furthest < 0 || h > tri.furthest_distance) {
          tri.furthest = q;
          tri.furthest_distance = h;
        }
        break;
      }
    }
  }

  // Adds point q, which triangle t sees: the triangles it sees strictly (a
  // cap, connected, found from t over neighbours) give way to a cone from q
  // over the cap's boundary, the horizon.
  void Insert(int q, int t) {
    const int stamp = ++insertions_;
    std::vector<int>& cap = cap_;
    cap.clear();
    horizon_.clear();
    tris_[t].visited = stamp;
    tris_[t].visible = true;
    cap.push_back(t);
    for (std::size_t k = 0; k < cap.size(); ++k) {
      const int c = cap[k];
      for (int i = 0; i < 3; ++i) {
        const int u = tris_[c].nb[i];
        Triangle& nu = tris_[u];
        if (nu.visited != stamp) {
          nu.visited = stamp;
          nu.visible = Sees(nu, q);
          if (nu.visible) cap.push_back(u);
        }
        if (!nu.visible) horizon_.push_back({c, i});
      }
    }
    // The points waiting on the cap, q excepted, to be distributed again.
    std::vector<int>& orphans = orphans_;
    orphans.clear();
    for (const int c : cap) {
      for (int x = tris_[c].first_point; x >= 0; x = next_point_[x]) {
        if (x != q) orphans.push_back(x);
      }
      tris_[c].alive = false;
    }
    // The cone: one triangle (u, w, q) over each horizon edge u -> w.
    const int first = static_cast<int>(tris_.size());
    for (const auto& [c, i] : horizon_) {
      const int u = tris_[c].v[i], w = tris_[c].v[(i + 1) % 3];
      const int out = tris_[c].nb[i], oe = tris_[c].nbe[i];
      const int n = AddTriangle(u, w, q);
      tris_[n].nb[0] = out;
      tris_[n].nbe[0] = oe;
      tris_[out].nb[oe] = n;
      tris_[out].nbe[oe] = 0;
      horizon_start_[u] = n;
    }
    // Around q: the side w -> q of the triangle over u -> w meets the side
    // q -> w of the triangle whose horizon edge starts at w.
    const int last = static_cast<int>(tris_.size());
    for (int n = first; n < last; ++n) {
      const int w = tris_[n].v[1];
      const int m = horizon_start_[w];
      tris_[n].nb[1] = m;
      tris_[n].nbe[1] = 2;
      tris_[m].nb[2] = n;
      tris_[m].nbe[2] = 1;
    }
    for (int n = first; n < last; ++n) horizon_start_[tris_[n].v[0]] = -1;
    Distribute(orphans, first, last);
    for (int n = first; n < last; ++n) {
      if (tris_[n].first_point >= 0) stack_.push_back(n);
    }
  }

  std::span<const Point3> p_;
  std::vector<Triangle> tris_;
  std::vector<int> next_point_;
  std::vector<int> horizon_start_;  // per vertex: the cone triangle over the horizon edge from it
  std::vector<int> stack_;
  std::vector<int> cap_, orphans_;
  std::vector<std::pair<int, int>> horizon_;  // (triangle, edge) of the cap on its boundary
  int insertions_ = 0;
};

// Merges exactly coplanar neighbouring triangles into one face: a union-find
// over triangles, then each group's boundary cycle (halfedge 3 t + i is edge
// i of triangle t).
std::vector<std::vector<int>> MergeCoplanar(std::span<const Point3> p,
                                            const std::vector<Triangle>& tris) {
  const int nt = static_cast<int>(tris.size());
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  for (int t = 0; t < nt; ++t) {
    if (!tris[t].alive) continue;
    for (int i = 0; i < 3; ++i) {
      const int u = tris[t].nb[i];
      if (u < t) continue;
      const int opposite = tris[u].v[(tris[t].nbe[i] + 2) % 3];
      if (Orient3d(p[tris[t].v[0]], p[tris[t].v[1]], p[tris[t].v[2]], p[opposite]) == 0) {
        parent[Find(parent, t)] = Find(parent, u);
      }
    }
  }
  auto group = [&](int h) { return Find(parent, h / 3); };
  auto opposite = [&](int h) { return 3 * tris[h / 3].nb[h % 3] + tris[h / 3].nbe[h % 3]; };
  auto next = [](int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; };
  auto target = [&](int h) { return tris[h / 3].v[(h % 3 + 1) % 3]; };
  std::vector<char> used(3 * static_cast<std::size_t>(nt), 0);
  std::vector<std::vector<int>> faces;
  for (int h0 = 0; h0 < 3 * nt; ++h0) {
    if (!tris[h0 / 3].alive || used[h0] || group(h0) == group(opposite(h0))) continue;
    const int g = group(h0);
    std::vector<int>& cycle = faces.emplace_back();
    int h = h0;
    do {
      used[h] = 1;
      cycle.push_back(target(h));
      int n = next(h);
      while (group(opposite(n)) == g) n = next(opposite(n));
      h = n;
    } while (h != h0);
  }
  return faces;
}

// Whether w lies on the line through u and x: every coordinate plane's
// projection of (w - u) x (x - u) is exactly zero.
bool Collinear(const Point3& u, const Point3& w, const Point3& x) {
  return CrossSign({u.x, u.y}, {w.x, w.y}, {u.x, u.y}, {x.x, x.y}) == 0 &&
         CrossSign({u.y, u.z}, {w.y, w.z}, {u.y, u.z}, {x.y, x.z}) == 0 &&
         CrossSign({u.z, u.x}, {w.z, w.x}, {u.z, u.x}, {x.z, x.x}) == 0;
}

// Drops corners lying exactly on the segment between their neighbours (a
// point on a hull edge), then renumbers the vertices that remain.
Polytope3 DropStraightCorners(std::span<const Point3> p, std::vector<std::vector<int>> faces) {
  for (auto& f : faces) {
    bool changed = true;
    while (changed && f.size() > 3) {
      changed = false;
      for (std::size_t i = 0; i < f.size() && f.size() > 3; ++i) {
        const int u = f[(i + f.size() - 1) % f.size()], w = f[i], x = f[(i + 1) % f.size()];
        if (Collinear(p[u], p[w], p[x])) {
          f.erase(f.begin() + static_cast<long>(i));
          changed = true;
        }
      }
    }
  }
  std::vector<int> index(p.size(), -1);
  Polytope3 out;
  for (auto& f : faces) {
    for (int& v : f) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p[v]);
      }
      v = index[v];
    }
  }
  out.faces = std::move(faces);
  return out;
}

// Faces in breadth-first order over shared edges from face 0, vertices in
// order of first use: neighbours on the surface (and so on the slope diagram)
// end up near each other in memory, which the overlay walks reward. The
// faces are moved, not copied; edges are found through each vertex's list
// of outgoing edges (a hull vertex has few).
Polytope3 OrderForLocality(Polytope3 p) {
  const std::size_t nv = p.vertices.size(), nf = p.faces.size();
  std::vector<int> start(nv + 1, 0);
  for (const auto& c : p.faces) {
    for (const int v : c) ++start[v + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> head(start[nv]), face_of(start[nv]), fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& c = p.faces[f];
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int k = fill[c[i]]++;
      head[k] = c[(i + 1) % c.size()];
      face_of[k] = static_cast<int>(f);
    }
  }
  auto face_with_edge = [&](int u, int w) {
    for (int k = start[u]; k < start[u + 1]; ++k) {
      if (head[k] == w) return face_of[k];
    }
    CSPACE_ASSERT(false);  // a closed surface: every edge has its opposite
    return 0;
  };
  std::vector<char> seen(nf, 0);
  std::vector<int> order{0};
  order.reserve(nf);
  seen[0] = 1;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& c = p.faces[order[k]];
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int g = face_with_edge(c[(i + 1) % c.size()], c[i]);
      if (!seen[g]) {
        seen[g] = 1;
        order.push_back(g);
      }
    }
  }
  Polytope3 out;
  out.vertices.reserve(nv);
  out.faces.reserve(nf);
  std::vector<int> index(nv, -1);
  for (const int f : order) {
    std::vector<int>& face = out.faces.emplace_back(std::move(p.faces[f]));
    for (int& v : face) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p.vertices[v]);
      }
      v = index[v];
    }
  }
  return out;
}

}  // namespace

Result<Polytope3> ConvexHull3(std::span<const Point3> points) {
  if (auto e = detail::CheckCoordinates3(points)) return *e;
  Result<Span> span = CheckSpan(points);
  if (!span.ok()) return span.error();
  const Span s = WideSpan(points, span.value());
  const std::vector<Triangle> triangles = Quickhull(points).Run(s.a, s.b, s.c, s.d);
  return OrderForLocality(DropStraightCorners(points, MergeCoplanar(points, triangles)));
}

}  // namespace cspace::geometry
