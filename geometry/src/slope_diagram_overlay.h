#pragma once
// The overlay of two slope diagrams on the sphere (Bekker & Roerdink,
// method 4, step 3), as a half-edge structure whose edges carry the edges of
// A and B they stem from.

#include <cstddef>
#include <vector>

#include "convex_mesh.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/result.h"

namespace cspace::geometry::detail {

// Overlay vertex ids: [0, FA) are the nodes of SD(A) (faces of A),
// [FA, FA + FB) the nodes of SD(B) (an id left without edges when that node
// coincides with a node of A, which then stands for both), then one id per
// crossing of an arc of A with an arc of B.
// Half-edges come in twin pairs (s, s ^ 1). he[s].a_he is the half-edge of A
// whose arc contains s in the same direction (-1: none), likewise b_he; s
// carries the edge vector head - tail of each. Around every vertex the
// outgoing half-edges out[out_begin[v] .. out_begin[v + 1]) are
// counter-clockwise seen from outside, and he[s].next follows the face on the
// left of s.
struct OverlayHalfEdge {
  int origin;
  int a_he, b_he;
  int next;
};

struct Overlay {
  int vertices = 0;
  std::vector<OverlayHalfEdge> he;  // one record per half-edge: the traversals touch all four
  std::vector<int> out_begin, out;
  // One half-edge whose left face is known: it lies in the normal cones of
  // vertex start_a of A and vertex start_b of B.
  int start_he = -1;
  int start_a = -1;
  int start_b = -1;
  Minkowski3Stats stats;
};

// Walks every arc of SD(A) through SD(B) and every arc of SD(B) through SD(A),
// each from where the previous walk of its diagram left off (a breadth-first
// order over the nodes), and links the pieces. Exact sphere predicates decide
// every crossing, coincidence and order. Cost: one step per face entered,
// O(e_A + e_B + k) steps for k crossings, each linear in the face's degree,
// plus a sort around each node where arcs of both diagrams meet. From 2 048
// edges in all, B's walks run on a helper thread beside A's (RunPair) and
// are linked after them, so the overlay is the same either way.
// Errors: kCancelled, kLimitExceeded (more than options.max_overlay_edges).
Result<Overlay> OverlaySlopeDiagrams(const ConvexMesh& a, const ConvexMesh& b,
                                     const Minkowski3Options& options);

}  // namespace cspace::geometry::detail
