#pragma once
// Validity checking for external planners: for many configurations, whether
// each lies in a 2D C-obstacle and its distance to the nearest C-obstacle
// boundary.

#include <memory>
#include <span>
#include <vector>

#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::planner {

class ClearanceIndex2d {
 public:
  // Precondition: disjoint polygons with holes (outer rings counter-clockwise,
  // holes clockwise), e.g. a C-space union. Builds a FLANN k-d tree over
  // samples of the boundary edges, spaced h apart (h = the mean edge length,
  // every edge sampled at both ends). O(n log n).
  explicit ClearanceIndex2d(const geometry::PolygonSet& cspace);
  // The same over regions bounded by rings of lines and circular arcs (as
  // CurvedObstacles gives them; B-spline pieces are not taken), arcs sampled
  // along their length. Distances to an arc are computed in doubles, and
  // inside is decided by the side of its circle (or, at a joint, of the
  // pieces' tangents), where two features tie by the even-odd rule over the
  // rings: to rounding, not exactly as for segments.
  explicit ClearanceIndex2d(const std::vector<geometry::CurvedPolygon2>& cspace);
  ~ClearanceIndex2d();
  ClearanceIndex2d(const ClearanceIndex2d&) = delete;
  ClearanceIndex2d& operator=(const ClearanceIndex2d&) = delete;

  // For each point: inside (closed: on the boundary counts as inside) and the
  // Euclidean distance to the nearest boundary point (0 on it).
  // Broad phase: the k nearest samples (FLANN); every edge with a sample
  // within d + h/2 of the point, where d is the best exact point-to-segment
  // distance found, must be examined, since the nearest boundary point lies
  // within h/2 of a sample of its edge; when the k samples do not reach that
  // radius a radius search supplies the rest. Refinement: point-to-segment
  // distances, and inside decided by the exact side of the nearest feature
  // (edge interior, or vertex with its two edges), with an exact point-in-
  // polygon test where two features tie. Points are split over `threads`.
  void Query(std::span<const geometry::Point2> points, std::vector<char>& inside,
             std::vector<double>& distance, int threads = 1) const;

  std::size_t Samples() const;
  std::size_t Edges() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace::planner
