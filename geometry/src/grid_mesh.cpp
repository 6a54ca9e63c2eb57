#include "cspace/geometry/grid_mesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace cspace::geometry {

namespace {

// A lattice point of the dual grid: cell centre (i, j, k), i in [-1, nx].
struct Corner {
  int i, j, k;
};

// The marching-cubes table, made rather than typed: for each of the 256
// sets of a cube's corners (bit a + 2b + 4c for the corner at offset
// (a, b, c)), the loops of cube edges the surface crosses, each oriented so
// that its fan faces away from the set corners. On each face, walked
// counter-clockwise seen from outside the cube, every run of set corners
// gets one segment from the mixed edge entering it to the one leaving it; a
// face whose diagonal corners are set therefore cuts each set corner off
// alone, and since the neighbour sees the same corners the other way round,
// the two cubes' segments on a face are each other's reverse.
struct CubeLoops {
  struct Loop {
    std::vector<int> edges;  // cube edges in order
    bool distinct_faces;     // no face holds two of its segments
  };
  std::vector<Loop> loops;
};

// The cube edge along `axis` through `corner` (its bit on the axis is
// ignored): 4 axis + the corner's bits on the next two axes, the nearer one
// lowest.
int CubeEdge(int axis, int corner) {
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  return axis * 4 + ((corner >> u) & 1) + 2 * ((corner >> w) & 1);
}

std::array<CubeLoops, 256> MakeCubeTable() {
  std::array<CubeLoops, 256> table;
  for (int set = 0; set < 256; ++set) {
    int next[12], face_of[12];
    for (int e = 0; e < 12; ++e) next[e] = -1;
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int side = 0; side < 2; ++side) {
        // Counter-clockwise seen from +axis: (0,0), (1,0), (1,1), (0,1) in (u, w).
        int ring[4];
        const int uw[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int n = 0; n < 4; ++n) {
          const int m = side == 1 ? n : 3 - n;  // seen from outside
          ring[n] = (side << axis) | (uw[m][0] << u) | (uw[m][1] << w);
        }
        const auto in = [&](int n) { return ((set >> ring[(n + 4) % 4]) & 1) != 0; };
        const auto edge = [&](int n) {  // between ring[n] and ring[n + 1]
          const int a = ring[n % 4], b = ring[(n + 1) % 4];
          int along = 0;
          while (((a ^ b) >> along) != 1) ++along;
          return CubeEdge(along, a & b);
        };
        for (int n = 0; n < 4; ++n) {
          if (in(n) || !in(n + 1)) continue;  // edge n enters a run of set corners
          int end = n + 1;
          while (in(end + 1)) ++end;  // the run is ring[n + 1 .. end]
          next[edge(n)] = edge(end % 4);
          face_of[edge(n)] = axis * 2 + side;
        }
      }
    }
    bool used[12] = {};
    for (int e = 0; e < 12; ++e) {
      if (next[e] < 0 || used[e]) continue;
      CubeLoops::Loop loop{{}, true};
      unsigned faces = 0;
      for (int v = e; !used[v]; v = next[v]) {
        used[v] = true;
        loop.edges.push_back(v);
        if (faces & (1u << face_of[v])) loop.distinct_faces = false;
        faces |= 1u << face_of[v];
      }
      table[set].loops.push_back(std::move(loop));
    }
  }
  return table;
}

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

  // One cube of the dual grid, corner (i, j, k) lowest: its loops as
  // triangles. A triangle is one; a quad on four faces is split by a
  // diagonal, which then lies inside the cube; longer loops, and loops that
  // meet a face twice, are fanned around their centroid, so no edge of a
  // fan can be another cube's.
  void Cube(int i, int j, int k) {
    static const std::array<CubeLoops, 256> kTable = MakeCubeTable();
    int set = 0;
    Corner corners[8];
    for (int c = 0; c < 8; ++c) {
      corners[c] = {i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)};
      if (Inside(corners[c])) set |= 1 << c;
    }
    for (const CubeLoops::Loop& loop : kTable[set].loops) {
      std::vector<int> v;
      for (const int e : loop.edges) {
        const int axis = e / 4, u = (axis + 1) % 3, w = (axis + 2) % 3;
        const int a = ((e & 1) << u) | (((e >> 1) & 1) << w);
        v.push_back(Midpoint(corners[a], corners[a | (1 << axis)]));
      }
      if (v.size() == 3) {
        mesh_.triangles.push_back({v[0], v[1], v[2]});
      } else if (v.size() == 4 && loop.distinct_faces) {
        mesh_.triangles.push_back({v[0], v[1], v[2]});
        mesh_.triangles.push_back({v[0], v[2], v[3]});
      } else {
        Point3 c{0, 0, 0};
        for (const int n : v) {
          const Point3& p = mesh_.vertices[n];
          c = {c.x + p.x / v.size(), c.y + p.y / v.size(), c.z + p.z / v.size()};
        }
        const int centre = int(mesh_.vertices.size());
        mesh_.vertices.push_back(c);
        for (std::size_t n = 0; n < v.size(); ++n) {
          mesh_.triangles.push_back({centre, v[n], v[(n + 1) % v.size()]});
        }
      }
    }
  }

  Result<TriangleMesh> Build(bool cubes) {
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
          if (cubes) {
            Cube(i, j, k);
            continue;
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
  return MeshBuilder(grid, max_triangles).Build(false);
}

Result<TriangleMesh> MarchingCubes(const BitGrid& grid, std::size_t max_triangles) {
  return MeshBuilder(grid, max_triangles).Build(true);
}

}  // namespace cspace::geometry
