#pragma once
// Brute-force answer of a 2D point query (tests and bench only): every
// boundary edge's distance and an exact point-in-polygon test per polygon.

#include "cspace/geometry/types_2d.h"

namespace cspace::testing {

struct Clearance {
  bool inside = false;  // in a polygon, its boundary included
  double distance = 0;  // to the nearest boundary point
};

Clearance BruteForceClearance(const geometry::PolygonSet& set, geometry::Point2 p);

}  // namespace cspace::testing
