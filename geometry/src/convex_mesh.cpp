#include "convex_mesh.h"

#include "cspace/geometry/assert.h"

namespace cspace::geometry::detail {
namespace {

// Three corners spread around the face: better conditioned normals than three
// consecutive corners, and the same direction exactly (the face is planar).
std::array<Point3, 3> NormalSource(const std::vector<Point3>& points, const std::vector<int>& f) {
  const std::size_t k = f.size();
  return {points[f[0]], points[f[k / 3]], points[f[(2 * k) / 3]]};
}

// Pairs each half-edge u -> v with v -> u, found among v's outgoing
// half-edges (a CSR list by tail), and numbers the undirected edges.
void LinkTwins(ConvexMesh& m) {
  const int half_edges = static_cast<int>(m.tail.size());
  std::vector<int> begin(m.points.size() + 1, 0);
  for (int h = 0; h < half_edges; ++h) ++begin[m.tail[h] + 1];
  for (std::size_t v = 0; v < m.points.size(); ++v) begin[v + 1] += begin[v];
  std::vector<int> out(half_edges), fill(begin.begin(), begin.end() - 1);
  for (int h = 0; h < half_edges; ++h) out[fill[m.tail[h]]++] = h;
  m.twin.assign(half_edges, -1);
  m.edge.assign(half_edges, -1);
  for (int h = 0; h < half_edges; ++h) {
    if (m.twin[h] >= 0) continue;
    const int u = m.tail[h], v = m.Head(h);
    for (int k = begin[v]; k < begin[v + 1]; ++k) {
      const int t = out[k];
      if (m.Head(t) != u) continue;
      m.twin[h] = t;
      m.twin[t] = h;
      m.edge[h] = m.edge[t] = static_cast<int>(m.edge_he.size());
      m.edge_he.push_back(h);
      break;
    }
    CSPACE_ASSERT(m.twin[h] >= 0);
  }
}

}  // namespace

ConvexMesh BuildConvexMesh(const Polytope3& polytope) {
  ConvexMesh m;
  m.points = polytope.vertices;
  m.face_begin.reserve(polytope.faces.size() + 1);
  m.face_begin.push_back(0);
  m.normal_source.reserve(polytope.faces.size());
  std::size_t half_edges = 0;
  for (const auto& f : polytope.faces) half_edges += f.size();
  m.tail.reserve(half_edges);
  m.face.reserve(half_edges);
  m.normal.reserve(polytope.faces.size());
  for (std::size_t f = 0; f < polytope.faces.size(); ++f) {
    for (int v : polytope.faces[f]) {
      m.tail.push_back(v);
      m.face.push_back(static_cast<int>(f));
    }
    m.face_begin.push_back(static_cast<int>(m.tail.size()));
    m.normal_source.push_back(NormalSource(polytope.vertices, polytope.faces[f]));
  }
  for (const auto& src : m.normal_source) m.normal.push_back(MakeSphereDir(src.data()));
  const int n = static_cast<int>(m.tail.size());
  m.link.resize(n);
  for (int h = 0; h < n; ++h) {
    const int f = m.face[h];
    m.link[h].next = h + 1 < m.face_begin[f + 1] ? h + 1 : m.face_begin[f];
    m.link[h].prev = h > m.face_begin[f] ? h - 1 : m.face_begin[f + 1] - 1;
  }
  for (int h = 0; h < n; ++h) m.link[h].head = m.tail[m.link[h].next];
  LinkTwins(m);
  for (int h = 0; h < n; ++h) m.link[h].around = m.twin[m.link[h].prev];
  m.vertex_out.assign(m.points.size(), -1);
  for (int h = 0; h < static_cast<int>(m.tail.size()); ++h) m.vertex_out[m.tail[h]] = h;
  for (int v = 0; v < m.Vertices(); ++v) CSPACE_ASSERT(m.vertex_out[v] >= 0);
  return m;
}

}  // namespace cspace::geometry::detail
