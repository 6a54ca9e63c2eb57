#pragma once
// CGAL's approximated offset of a polygon (tests and bench only): the
// baseline a conservative polygon (+) disk is measured against.

#include "cspace/geometry/types_2d.h"

namespace cspace::testing {

struct OracleOffset {
  double seconds = 0;      // of approximated_offset_2 alone
  double area = 0;         // of its circle-segment boundary, arcs integrated exactly
  std::size_t curves = 0;  // x-monotone pieces (lines and arcs) of its boundary
};

// CGAL::approximated_offset_2(polygon, radius, eps) with the exact kernel
// (Epeck), its boundary's pieces counted and its area summed (a segment's
// shoelace term, an arc's chord term plus its circular segment). CGAL's
// result contains the exact offset and lies within eps of it.
// Precondition: polygon from ValidatePolygon (outer ring only is offset;
// holes are ignored). Cost: CGAL's, O(n log n) arrangement of arcs.
OracleOffset CgalApproximatedOffset(const geometry::PolygonWithHoles& polygon, double radius,
                                    double eps);

}  // namespace cspace::testing
