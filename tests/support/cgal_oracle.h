#pragma once
// CGAL's exact Minkowski sum as the independent oracle (tests and bench only).

#include <cstddef>
#include <utility>

#include "cspace/geometry/types_2d.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::testing {

// The signs of (b - a) x (d - c) and (b - a) . (d - c) in CGAL's exact
// rationals (Epeck's field type), for testing the predicates.
int OracleCrossSign(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                    const geometry::Point2& d);
int OracleDotSign(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                  const geometry::Point2& d);
// sign(det[b - a; c - a; d - a]) likewise (Orient3d's).
int OracleOrient3d(const geometry::Point3& a, const geometry::Point3& b, const geometry::Point3& c,
                   const geometry::Point3& d);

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

struct OracleComparison {
  double cgal_area = 0.0;
  double symmetric_difference_area = 0.0;  // |ours xor CGAL's|, exact then rounded
  std::size_t cgal_components = 0;
  std::size_t cgal_holes = 0;
  std::size_t our_components = 0;
  std::size_t our_holes = 0;
  double cgal_seconds = 0.0;  // minkowski_sum_2 alone
  // CGAL's (components, holes) that collapse when their exact vertices are
  // rounded to doubles (RemoveDegeneracies leaves fewer than 3 vertices):
  // slivers narrower than the rounding, which no double output can hold.
  std::pair<std::size_t, std::size_t> cgal_collapsed{0, 0};
};

// Compares our polygon set with CGAL's exact minkowski_sum_2 of a and b, with
// CGAL's exact Boolean operations (Epeck). ours must be valid polygons.
OracleComparison CompareWithCgal(const geometry::PolygonWithHoles& a,
                                 const geometry::PolygonWithHoles& b,
                                 const geometry::PolygonSet& ours);

// Area of the symmetric difference of two of our polygon sets (exact Boolean
// operations), for metamorphic tests.
double SymmetricDifferenceArea(const geometry::PolygonSet& x, const geometry::PolygonSet& y);

// Area of x minus y (exact Boolean operations, rounded once): 0 exactly when
// y contains x but for a set of no area. The containment oracle.
double DifferenceArea(const geometry::PolygonSet& x, const geometry::PolygonSet& y);

// The robot (its outer ring, about its reference) turned by theta, by the
// test's own rotation in doubles: the placements the oracles below check.
geometry::PolygonWithHoles Turned(const geometry::PolygonWithHoles& robot, double theta);

// Whether `robot` (its coordinates relative to its reference point) placed
// with the reference at `at` meets an obstacle, as closed sets: some edges
// meet or a vertex of one lies in the other (exact kernel, the placement an
// exact translation). Independent of any Minkowski sum.
bool CgalPlacedMeets(const geometry::PolygonWithHoles& robot, geometry::Point2 at,
                     const geometry::PolygonSet& obstacles);
// Whether the robot translating from a to b meets an obstacle: the region it
// sweeps is the robot at a and at b, each edge's parallelogram and each
// vertex's track, every piece tested as above.
bool CgalSweepMeets(const geometry::PolygonWithHoles& robot, geometry::Point2 a, geometry::Point2 b,
                    const geometry::PolygonSet& obstacles);

// Exact membership of x in a (+) b: whether a and x - b intersect (closed
// sets), decided by CGAL's Boolean do_intersect with the exact kernel.
// Independent of any convolution: the oracle for sampled points.
bool CgalInSum(const geometry::PolygonWithHoles& a, const geometry::PolygonWithHoles& b,
               geometry::Point2 x);

}  // namespace cspace::testing
