#include "cspace/geometry/grid_mesh.h"

#include <cstdint>
#include <string>
#include <unordered_map>

namespace cspace::geometry {

namespace {

// A lattice point of the dual grid: cell centre (i, j, k), i in [-1, nx].
struct Corner {
  int i, j, k;
};

class MeshBuilder {
 public:
  MeshBuilder(const BitGrid& grid, std::size_t max_triangles)
      : grid_(grid), f_(grid.frame()), max_triangles_(max_triangles) {}

  bool Inside(const Corner& c) const {
    return grid_.Inside(c.i, c.j, c.k) && grid_.Get(c.i, c.j, c.k);
  }

  // The vertex halfway between corners a and b, made once per edge.
  int Midpoint(const Corner& a, const Corner& b) {
    std::uint64_t ka = Key(a), kb = Key(b);
    if (ka > kb) std::swap(ka, kb);
    const std::uint64_t key = ka * (std::uint64_t(f_.nx + 2) * (f_.ny + 2) * (f_.nz + 2)) + kb;
    const auto [it, fresh] = index_.try_emplace(key, int(mesh_.vertices.size()));
    if (fresh) {
      const Point3 p = Centre(a), q = Centre(b);
      mesh_.vertices.push_back({0.5 * (p.x + q.x), 0.5 * (p.y + q.y), 0.5 * (p.z + q.z)});
    }
    return it->second;
  }

  // Triangle (a, b, c) turned to face away from `inner`.
  void Triangle(int a, int b, int c, const Point3& inner) {
    const Point3 &p = mesh_.vertices[a], &q = mesh_.vertices[b], &r = mesh_.vertices[c];
    const double ux = q.x - p.x, uy = q.y - p.y, uz = q.z - p.z;
    const double vx = r.x - p.x, vy = r.y - p.y, vz = r.z - p.z;
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double out = nx * (p.x - inner.x) + ny * (p.y - inner.y) + nz * (p.z - inner.z);
    if (out >= 0) {
      mesh_.triangles.push_back({a, b, c});
    } else {
      mesh_.triangles.push_back({a, c, b});
    }
  }

  void Tetrahedron(const Corner (&t)[4]) {
    int in[4], out[4], ni = 0, no = 0;
    for (int v = 0; v < 4; ++v) (Inside(t[v]) ? in[ni++] : out[no++]) = v;
    if (ni == 0 || no == 0) return;
    Point3 inner{0, 0, 0};
    for (int v = 0; v < ni; ++v) {
      const Point3 c = Centre(t[in[v]]);
      inner = {inner.x + c.x / ni, inner.y + c.y / ni, inner.z + c.z / ni};
    }
    if (ni == 1 || no == 1) {
      // One corner apart from the other three: one triangle across its edges.
      const int lone = ni == 1 ? in[0] : out[0];
      const int* others = ni == 1 ? out : in;
      const int a = Midpoint(t[lone], t[others[0]]), b = Midpoint(t[lone], t[others[1]]),
                c = Midpoint(t[lone], t[others[2]]);
      Triangle(a, b, c, inner);
      return;
    }
    // Two and two: the quad across the four mixed edges, in cyclic order.
    const int a = Midpoint(t[in[0]], t[out[0]]), b = Midpoint(t[in[0]], t[out[1]]),
              c = Midpoint(t[in[1]], t[out[1]]), d = Midpoint(t[in[1]], t[out[0]]);
    Triangle(a, b, c, inner);
    Triangle(a, c, d, inner);
  }

  Result<TriangleMesh> Build() {
    // Kuhn's six tetrahedra: from corner 0 to corner 7 one axis at a time.
    static constexpr int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                          {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = -1; k < f_.nz; ++k) {
      for (int j = -1; j < f_.ny; ++j) {
        for (int i = -1; i < f_.nx; ++i) {
          if (!AnyInside(i, j, k)) continue;
          if (mesh_.triangles.size() > max_triangles_) {
            Error e{Status::kLimitExceeded,
                    "the boundary mesh would have more than " + std::to_string(max_triangles_) +
                        " triangles",
                    {}};
            e.limit = Limit::kGridCells;
            return e;
          }
          for (const auto& order : kOrders) {
            Corner t[4];
            int d[3] = {0, 0, 0};
            t[0] = {i, j, k};
            for (int s = 0; s < 3; ++s) {
              d[order[s]] = 1;
              t[s + 1] = {i + d[0], j + d[1], k + d[2]};
            }
            Tetrahedron(t);
          }
        }
      }
    }
    return std::move(mesh_);
  }

 private:
  bool AnyInside(int i, int j, int k) const {
    for (int c = 0; c < 8; ++c) {
      if (Inside({i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)})) return true;
    }
    return false;
  }
  std::uint64_t Key(const Corner& c) const {
    return (std::uint64_t(c.k + 1) * (f_.ny + 2) + std::uint64_t(c.j + 1)) * (f_.nx + 2) +
           std::uint64_t(c.i + 1);
  }
  Point3 Centre(const Corner& c) const {
    return {f_.origin.x + (c.i + 0.5) * f_.cell, f_.origin.y + (c.j + 0.5) * f_.cell,
            f_.origin.z + (c.k + 0.5) * f_.cell};
  }

  const BitGrid& grid_;
  const GridFrame& f_;
  std::size_t max_triangles_;
  TriangleMesh mesh_;
  std::unordered_map<std::uint64_t, int> index_;
};

}  // namespace

Result<TriangleMesh> MarchingTetrahedra(const BitGrid& grid, std::size_t max_triangles) {
  return MeshBuilder(grid, max_triangles).Build();
}

}  // namespace cspace::geometry
