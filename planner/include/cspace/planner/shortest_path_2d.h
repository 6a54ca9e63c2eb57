#pragma once
// Exact shortest paths for a translating robot among 2D C-obstacles: the
// visibility graph of the C-obstacles' convex corners, searched lazily, and
// the taut-string shortening of any free path within its homotopy class.
//
// The C-obstacles are closed (touching is collision), so a shortest path
// only has an infimum: it wraps the convex corners it turns at. Both searches
// here turn at points moved off each corner by the tolerance eta (along the
// corner's outer bisector) instead, and check every segment exactly, so each
// path they return is exactly free and longer than the infimum by at most
// about 2 eta per turn.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/planner/edge_index_2d.h"
#include "cspace/planner/free_space_2d.h"
#include "cspace/planner/grid_astar.h"

namespace cspace::planner {

// The answer of an exact search. complete_to (on no_path): no path exists
// through any gap wider than it (four times the tolerance).
struct ExactPath {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<geometry::Point2> path;  // start to goal when found
  double length = 0.0;
  std::size_t expanded = 0;  // corners taken off the open list
  double complete_to = 0.0;
};

class ShortestPaths2d {
 public:
  // The C-obstacles (closed polygons with holes, which may overlap) and
  // their candidate turning points: every corner that is convex for its
  // polygon (reflex ones are never on a shortest path, nor are the crossings
  // of overlapping polygons' edges, where the union is reflex), moved out by
  // eta = 2^-40 times the largest coordinate magnitude (at least 1), and kept
  // when the moved point is exactly free. O(n) for n vertices, plus the
  // exact freedom test of each corner.
  // keep_corners: the most corners for which each one's mutually tangent
  // corners are all kept once computed; above it, lists are kept up to
  // keep_corners^2 / 4 entries in all (see Mutual); 0: none.
  // ellipse_from: the most corners searched without ellipses (Shortest).
  explicit ShortestPaths2d(geometry::PolygonSet c_obstacles,
                           std::size_t keep_corners = kKeepCorners,
                           std::size_t ellipse_from = kEllipseFrom);
  static constexpr std::size_t kKeepCorners = 3072;
  static constexpr std::size_t kEllipseFrom = 4096;

  // The shortest path from start to goal inside the closed box `bounds`
  // (the visibility graph of Lozano-Perez and Wesley, CACM 1979, searched
  // as lazy A* in the manner of Bohlin and Kavraki's Lazy PRM, ICRA 2000:
  // the Euclidean heuristic, and an edge checked exactly, against the
  // C-obstacle edges near it (EdgeIndex2d), only when it is taken off the
  // open list). Only
  // edges that can lie on a shortest path are generated: tangent to the
  // corners at both ends (Rohnert's condition, IPL 1986) and taut at the
  // corner they leave (the path bends round it); each corner keeps one open
  // entry, its best candidate parent, replaced by the next best when its
  // edge fails (from a heap of its candidates, made at its first failure).
  // Preconditions: start and goal exactly free and inside bounds (the
  // caller answers the collision and bounds statuses). Statuses: found,
  // no_path (no path through a gap wider than complete_to), timeout (the
  // deadline, checked at every expansion and every failed edge),
  // limit_exceeded (more than 2^22 open entries and kept candidates
  // together, 64 MB). O(X V) time for X expansions of the V corners in
  // bounds, plus O(V) for each corner's first failed edge and a segment
  // check and a heap step per failed edge; O(V + open entries + kept
  // candidates) memory. The length is exact up to the rounding of the sum
  // of its hypotenuses.
  // Above ellipse_from corners the search runs among the corners of an ellipse
  // about start and goal first, the turning points c with |start c| +
  // |c goal| <= limit (every turning point of a path of length L lies in
  // the ellipse of L), from limit = 1.04 |start goal|, and its answer is
  // final when it is no longer than the limit; else the limit's excess over
  // the distance grows fourfold, up to every corner (`expanded` counts every
  // search's). Where the optimum is close to the straight line this
  // searches a small part of the scene.
  ExactPath Shortest(const geometry::Box2& bounds, const geometry::Point2& start,
                     const geometry::Point2& goal, const geometry::Deadline& deadline) const;

  // The path shortened within its homotopy class to a locally shortest one
  // (the problem of Hershberger and Snoeyink, CGTA 1994, here by local steps):
  // while a turning point w_i can go, the sub-path w_{i-1} w_i w_{i+1} is
  // replaced by the convex chain of the turning points of the C-obstacle
  // corners in its closed triangle, its third side included (obstacles enter
  // that triangle only through the third side, so the chain sweeps no
  // obstacle; a corner touching that side blocks it), and kept only
  // when every new segment is exactly free and the path gets shorter. The
  // endpoints stay. Precondition: every segment of path is exactly free.
  // Stops after 64 passes without change or at the deadline; O(passes *
  // (corners in the triangles + segment checks)).
  std::vector<geometry::Point2> Tighten(std::vector<geometry::Point2> path,
                                        const geometry::Deadline& deadline) const;

  // The convex corners of the C-obstacles (usable or not).
  std::size_t corners() const { return corners_.size(); }

  // eta: how far a turning point sits off its corner.
  double tolerance() const { return eta_; }
  const FreeSpace2d& free_space() const { return free_; }

 private:
  // A convex corner: its vertex, its ring neighbours (the tangent test), its
  // turning point off the corner and whether that point is exactly free.
  struct Corner {
    geometry::Point2 at, prev, next, turn;
    bool usable = false;
  };

  // Whether the line from p to c.at is tangent to c's polygon at c.
  static bool Tangent(const Corner& c, const geometry::Point2& p);
  // Shortest among the corners of the ellipse of `limit` (every corner when
  // limit is infinite), no entry of the open list past it; every_corner:
  // none was left out (then nothing is pruned, and the answer is final).
  ExactPath ShortestWithin(const geometry::Box2& bounds, const geometry::Point2& start,
                           const geometry::Point2& goal, const geometry::Deadline& deadline,
                           double limit, bool* every_corner) const;
  // The side of the line from `from` through c.at that c's edges lie on
  // (+1 left, -1 right, 0 when both are on it).
  static int Side(const geometry::Point2& from, const Corner& c);
  // The corners' turning points that replace b in a -> b -> c: the convex
  // chain of the corners inside the triangle abc; false (chain empty) when
  // there is none, a chain corner has no usable turning point, or the chain
  // is not exactly free and shorter.
  bool TautChain(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                 std::vector<geometry::Point2>& chain) const;

  FreeSpace2d free_;
  double eta_ = 0.0;
  // The usable corners mutually tangent with usable corner i (indices into
  // corners_): computed on i's first expansion and kept, so a scene's later
  // queries scan only those, not all V. With at most keep_corners corners
  // every list is kept (at most V^2 4-byte entries: 36 MB at 3072; about a
  // quarter of that in practice); with more, lists are kept while they fit
  // in keep_corners^2 / 4 entries together (9 MB at 3072), the corners
  // expanded first (those near where queries go) first. Null for a corner
  // whose list is not kept (the search then tests every corner).
  // Thread-safe (one flag per corner, an atomic count of kept entries).
  const std::vector<std::uint32_t>* Mutual(std::uint32_t i) const;
  // The usable corners mutually tangent with corner i, increasing. O(V),
  // four or two corners per vector step (internal::MutualTangentCodes).
  std::vector<std::uint32_t> MutualScan(std::uint32_t i) const;

  std::vector<Corner> corners_;  // every convex corner of every ring
  // The corners as columns for Mutual's scan (internal::CornerColumns);
  // empty when no list is kept.
  struct Columns {
    std::vector<double> x, y, ux, uy, vx, vy;
    std::vector<std::uint8_t> usable;
  };
  Columns columns_;
  std::unique_ptr<std::once_flag[]> mutual_once_;
  mutable std::vector<std::vector<std::uint32_t>> mutual_;
  mutable std::vector<char> mutual_kept_;  // written once, under the corner's flag
  std::size_t mutual_budget_ = 0;          // entries
  std::size_t ellipse_from_ = kEllipseFrom;
  mutable std::atomic<std::size_t> mutual_entries_{0};
  // The segment checks: both ends of every segment checked are known free.
  EdgeIndex2d edges_;
};

}  // namespace cspace::planner
