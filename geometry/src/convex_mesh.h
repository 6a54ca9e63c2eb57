#pragma once
// A convex polytope as a half-edge structure, and its slope diagram read off
// the same arrays (Bekker & Roerdink, §2: the slope diagram is the embedding
// of the dual graph on the sphere).
//
// Half-edges are grouped by face: face f owns [face_begin[f], face_begin[f+1])
// in counter-clockwise order seen from outside, so next/prev are index
// arithmetic. Face f's node on the sphere is its outward normal normal[f].
// The arc of half-edge h runs from node face(h) to node face(twin(h)); seen
// from outside it has the vertex head(h) on its left and tail(h) on its right
// (the spherical face of a vertex is its normal cone). Around node f the arcs
// of f's half-edges are in counter-clockwise order, and the spherical face
// between the arcs of h and next(h) is the vertex head(h).

#include <array>
#include <vector>

#include "cspace/geometry/types_3d.h"
#include "sphere_predicates.h"

namespace cspace::geometry::detail {

struct ConvexMesh {
  std::vector<Point3> points;
  std::vector<int> face_begin;  // size faces + 1
  std::vector<int> tail;        // per half-edge
  std::vector<int> twin;
  std::vector<int> face;
  std::vector<int> edge;        // undirected edge id of a half-edge
  std::vector<int> edge_he;     // the canonical half-edge of an edge (its lower index)
  std::vector<int> vertex_out;  // one outgoing half-edge per vertex
  // Precomputed neighbours per half-edge, one record each: the walks follow
  // them on every step, and one cache line beats four arrays.
  struct Link {
    int next, prev, head, around;
  };
  std::vector<Link> link;
  std::vector<SphereDir> normal;  // per face; points into normal_source
  std::vector<std::array<Point3, 3>> normal_source;

  ConvexMesh() = default;
  ConvexMesh(ConvexMesh&&) = default;  // moving keeps normal's pointers valid
  ConvexMesh& operator=(ConvexMesh&&) = default;
  ConvexMesh(const ConvexMesh&) = delete;
  ConvexMesh& operator=(const ConvexMesh&) = delete;

  int Faces() const { return static_cast<int>(face_begin.size()) - 1; }
  int Vertices() const { return static_cast<int>(points.size()); }
  int Edges() const { return static_cast<int>(edge_he.size()); }
  int Next(int h) const { return link[h].next; }
  int Prev(int h) const { return link[h].prev; }
  int Head(int h) const { return link[h].head; }
  // The next outgoing half-edge counter-clockwise around tail(h).
  int NextAroundTail(int h) const { return link[h].around; }
};

// Builds the mesh. Precondition: the Polytope3 invariants (a closed convex
// boundary, every edge shared by two faces in opposite directions).
// O(n): twins are found among the head's outgoing half-edges.
ConvexMesh BuildConvexMesh(const Polytope3& polytope);

}  // namespace cspace::geometry::detail
