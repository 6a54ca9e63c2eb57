#include "convex_mesh.h"

#include <cstdint>
#include <unordered_map>

#include "cspace/geometry/assert.h"

namespace cspace::geometry::detail {
namespace {

std::uint64_t DirectedKey(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

// Three corners spread around the face: better conditioned normals than three
// consecutive corners, and the same direction exactly (the face is planar).
SphereDir FaceNormal(const std::vector<Point3>& points, const std::vector<int>& f) {
  const std::size_t k = f.size();
  return MakeSphereDir(points[f[0]], points[f[k / 3]], points[f[(2 * k) / 3]]);
}

}  // namespace

ConvexMesh BuildConvexMesh(const Polytope3& polytope) {
  ConvexMesh m;
  m.points = polytope.vertices;
  m.face_begin.reserve(polytope.faces.size() + 1);
  m.face_begin.push_back(0);
  for (std::size_t f = 0; f < polytope.faces.size(); ++f) {
    const auto& cycle = polytope.faces[f];
    for (int v : cycle) {
      m.tail.push_back(v);
      m.face.push_back(static_cast<int>(f));
    }
    m.face_begin.push_back(static_cast<int>(m.tail.size()));
    m.normal.push_back(FaceNormal(polytope.vertices, cycle));
  }
  const int half_edges = static_cast<int>(m.tail.size());
  m.twin.assign(half_edges, -1);
  m.edge.assign(half_edges, -1);
  m.vertex_out.assign(polytope.vertices.size(), -1);
  std::unordered_map<std::uint64_t, int> by_key;
  by_key.reserve(static_cast<std::size_t>(half_edges) * 2);
  for (int h = 0; h < half_edges; ++h) {
    const int from = m.tail[h], to = m.Head(h);
    m.vertex_out[from] = h;
    const auto it = by_key.find(DirectedKey(to, from));
    if (it != by_key.end()) {
      m.twin[h] = it->second;
      m.twin[it->second] = h;
      const int e = static_cast<int>(m.edge_he.size());
      m.edge_he.push_back(it->second);
      m.edge[h] = m.edge[it->second] = e;
    } else {
      by_key.emplace(DirectedKey(from, to), h);
    }
  }
  for (int h = 0; h < half_edges; ++h) CSPACE_ASSERT(m.twin[h] >= 0);
  for (int v = 0; v < m.Vertices(); ++v) CSPACE_ASSERT(m.vertex_out[v] >= 0);
  return m;
}

}  // namespace cspace::geometry::detail
