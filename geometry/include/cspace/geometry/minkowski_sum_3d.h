#pragma once
// Minkowski sums of convex polytopes in 3D.

#include <cstddef>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"
#include "cspace/geometry/working_memory.h"

namespace cspace::geometry {

struct Minkowski3Options {
  Deadline deadline;
  // Overlay edges (= edges of the sum, about 150 bytes each in flight);
  // kLimitExceeded beyond. Two convex polytopes of n vertices can have a sum
  // with Theta(n^2) edges.
  std::size_t max_overlay_edges = 20'000'000;
  // Asked for kSumBytesPerEdge3 per overlay edge as the walks make them
  // (TakeMemory, 2^16 edges at a time); a refusal is kLimitExceeded with
  // Limit::kWorkingMemory. Null: nothing is asked.
  MemoryGrant* memory = nullptr;
};

// What a 3D sum holds per overlay edge at its peak (the overlay and the sum
// side by side): 104 bytes measured on crossed prisms of 1 000 and 2 000
// sides (1 M and 4 M edges), with slack for vector growth.
inline constexpr std::size_t kSumBytesPerEdge3 = 128;

struct Minkowski3Stats {
  std::size_t crossings = 0;         // proper crossings of an arc of SD(A) with one of SD(B)
  std::size_t coincident_nodes = 0;  // parallel faces of A and B (equal outward normals)
  std::size_t nodes_on_arcs = 0;     // a face normal of one on an arc of the other
  std::size_t overlapping_arcs = 0;  // overlay edges that stem from an arc of A and one of B
  std::size_t walk_steps = 0;        // slope-diagram faces entered by the overlay walks
  std::size_t exact_fallbacks = 0;   // sphere predicates the floating-point filter left open
  std::size_t overlay_vertices = 0;  // = faces of the sum
  std::size_t overlay_edges = 0;     // = edges of the sum
  std::size_t overlay_faces = 0;     // = vertices of the sum
};

struct MinkowskiSum3 {
  Polytope3 polytope;
  double volume = 0.0;
  Minkowski3Stats stats;
};

// A (+) B for convex polytopes, by Bekker & Roerdink, "An Efficient Algorithm
// to Calculate the Minkowski Sum of Convex 3D Polyhedra", method 4:
//  1-2. the slope diagrams SD(A), SD(B): a node per face (its outward normal),
//       an arc per edge, a spherical face per vertex; every arc carries its
//       edge's vector;
//  3.   their overlay SD(C) on the sphere, each overlay edge carrying the edge
//       of A and/or of B it stems from (both where arcs overlap). The overlay
//       is built by walking every arc of one diagram through the faces of the
//       other, starting where the previous walk ended, so its cost is the
//       number of faces crossed: O(e_A + e_B + k) face visits for k crossings,
//       each visit linear in that face's degree; no pair of arcs is tested
//       unless they are neighbours on the walk;
//  4.   the dual graph of SD(C), which is C's boundary (overlay vertices are
//       C's faces, overlay faces C's vertices);
//  5.   vertex positions by traversal from one node across overlay edges,
//       each crossing adding the edge vectors it carries. The vectors are kept
//       as the vertex transitions they are (an edge of A takes the A-summand
//       from tail to head), so a position is an exact sum a_i + b_j rounded
//       once, with no error accumulated along the traversal;
//  6.   the shift by the extreme points: since step 5 starts from a node whose
//       summands are known, the shift is zero; it is checked (max x of C is
//       max x of A plus max x of B) as an invariant.
// Decisions are exact sphere predicates (signs of determinants of face
// normals, with a floating-point filter and an exact fallback), so parallel
// faces, overlapping arcs, a normal on an arc or node of the other diagram
// are handled as such. Preconditions: a and b satisfy the Polytope3
// invariants (ConvexHull3 / ValidateConvexPolytope). Output: faces
// counter-clockwise seen from outside, V - E + F = 2; vertices rounded to
// nearest. Errors: kCancelled, kLimitExceeded.
Result<MinkowskiSum3> ConvexMinkowskiSum3(const Polytope3& a, const Polytope3& b,
                                          const Minkowski3Options& options = {});

}  // namespace cspace::geometry
