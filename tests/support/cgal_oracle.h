#pragma once
// CGAL's exact Minkowski sum as the independent oracle (tests and bench only).

#include <cstddef>

#include "cspace/geometry/types_2d.h"

namespace cspace::testing {

struct OracleSum {
  double area = 0.0;               // exact area, rounded once
  std::size_t components = 0;      // polygons with holes
  std::size_t holes = 0;           // holes over all components
  std::size_t vertices = 0;        // all rings, collinear vertices removed exactly
  std::size_t outer_vertices = 0;  // outer rings only, collinear vertices removed
};

// CGAL::minkowski_sum_2 (reduced convolution) with the exact kernel
// (Epeck) on the given polygons, which must be valid and normalized. When
// sum_seconds is given it receives the time of minkowski_sum_2 alone (input
// conversion and the measures above excluded).
OracleSum CgalMinkowskiSum(const geometry::PolygonWithHoles& a, const geometry::PolygonWithHoles& b,
                           double* sum_seconds = nullptr);

}  // namespace cspace::testing
