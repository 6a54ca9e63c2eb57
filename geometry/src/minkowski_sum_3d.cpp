#include "cspace/geometry/minkowski_sum_3d.h"

#include <algorithm>
#include <deque>

#include "convex_mesh.h"
#include "cspace/geometry/assert.h"
#include "cspace/geometry/helper_threads.h"
#include "cspace/geometry/polytope_3d.h"
#include "slope_diagram_overlay.h"

namespace cspace::geometry {
namespace {

using detail::ConvexMesh;
using detail::Overlay;

// Inputs with fewer vertices than this build their two slope diagrams on one
// thread: a helper's wake-up would cost more than half the building.
constexpr std::size_t kMeshesAtOnceFrom = 1024;

// Step 4: the faces of the overlay (cycles of next), each a vertex of C.
int OverlayFaces(const Overlay& o, std::vector<int>& face_of, std::vector<int>& face_first) {
  face_of.assign(o.he.size(), -1);
  int faces = 0;
  for (std::size_t s0 = 0; s0 < o.he.size(); ++s0) {
    if (face_of[s0] >= 0) continue;
    face_first.push_back(static_cast<int>(s0));
    int s = static_cast<int>(s0);
    do {
      face_of[s] = faces;
      s = o.he[s].next;
    } while (s != static_cast<int>(s0));
    ++faces;
  }
  return faces;
}

// Step 5: positions by traversal. Crossing overlay half-edge s from its left
// face to its right face subtracts the edge vectors it carries; an edge of A
// from tail to head takes the A-summand from head to tail, so positions stay
// exact pairs (vertex of A, vertex of B). Every visit of an already labelled
// face re-checks that the pairs agree.
void LabelByTraversal(const Overlay& o, const ConvexMesh& a, const ConvexMesh& b,
                      const std::vector<int>& face_of, const std::vector<int>& face_first,
                      std::vector<int>& la, std::vector<int>& lb) {
  const std::size_t faces = face_first.size();
  la.assign(faces, -1);
  lb.assign(faces, -1);
  const int start = face_of[o.start_he];
  la[start] = o.start_a;
  lb[start] = o.start_b;
  std::deque<int> queue{start};
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    int s = face_first[f];
    do {
      int na = la[f], nb = lb[f];
      if (o.he[s].a_he >= 0) {
        CSPACE_ASSERT(a.Head(o.he[s].a_he) == na);
        na = a.tail[o.he[s].a_he];
      }
      if (o.he[s].b_he >= 0) {
        CSPACE_ASSERT(b.Head(o.he[s].b_he) == nb);
        nb = b.tail[o.he[s].b_he];
      }
      const int g = face_of[s ^ 1];
      if (la[g] < 0) {
        la[g] = na;
        lb[g] = nb;
        queue.push_back(g);
      } else {
        CSPACE_ASSERT(la[g] == na && lb[g] == nb);
      }
      s = o.he[s].next;
    } while (s != face_first[f]);
  }
}

double MaxX(const std::vector<Point3>& points) {
  double m = points.front().x;
  for (const Point3& p : points) m = std::max(m, p.x);
  return m;
}

}  // namespace

Result<MinkowskiSum3> ConvexMinkowskiSum3(const Polytope3& a, const Polytope3& b,
                                          const Minkowski3Options& options) {
  ConvexMesh ma, mb;
  auto build_a = [&] { ma = detail::BuildConvexMesh(a); };
  auto build_b = [&] { mb = detail::BuildConvexMesh(b); };
  if (a.vertices.size() + b.vertices.size() >= kMeshesAtOnceFrom) {
    RunPair(build_a, build_b);
  } else {
    build_a();
    build_b();
  }
  Result<Overlay> overlay = detail::OverlaySlopeDiagrams(ma, mb, options);
  if (!overlay.ok()) return overlay.error();
  const Overlay& o = overlay.value();
  std::vector<int> face_of, face_first, la, lb;
  const int faces = OverlayFaces(o, face_of, face_first);
  LabelByTraversal(o, ma, mb, face_of, face_first, la, lb);

  MinkowskiSum3 sum;
  sum.stats = o.stats;
  sum.stats.overlay_faces = static_cast<std::size_t>(faces);
  sum.polytope.vertices.reserve(faces);
  for (int f = 0; f < faces; ++f) {
    CSPACE_ASSERT(la[f] >= 0);
    const Point3& p = a.vertices[la[f]];
    const Point3& q = b.vertices[lb[f]];
    sum.polytope.vertices.push_back({p.x + q.x, p.y + q.y, p.z + q.z});
  }
  // The dual: an overlay vertex is a face of C whose corners, counter-clockwise,
  // are the overlay faces between its consecutive outgoing half-edges.
  for (int v = 0; v < o.vertices; ++v) {
    if (o.out_begin[v + 1] == o.out_begin[v]) continue;
    std::vector<int>& poly = sum.polytope.faces.emplace_back();
    for (int k = o.out_begin[v]; k < o.out_begin[v + 1]; ++k) poly.push_back(face_of[o.out[k]]);
  }
  // Step 6 as an invariant: with exact pairs the shift is zero.
  CSPACE_ASSERT(MaxX(sum.polytope.vertices) == MaxX(a.vertices) + MaxX(b.vertices));
  const long euler = static_cast<long>(faces) - static_cast<long>(o.he.size() / 2) +
                     static_cast<long>(sum.polytope.faces.size());
  CSPACE_ASSERT(euler == 2);
  sum.volume = Volume(sum.polytope);
  return sum;
}

}  // namespace cspace::geometry
