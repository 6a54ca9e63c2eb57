#pragma once
// The boundary of a 3D grid's set cells as a triangle mesh, by marching
// cubes (Lorensen and Cline's method, its table derived from a rule for the
// ambiguous faces) or marching tetrahedra (no ambiguous cases).

#include <array>
#include <vector>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// Triangles over shared vertices, each listed counter-clockwise seen from
// outside.
struct TriangleMesh {
  std::vector<Point3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// The iso-surface 1/2 of the grid's cells as values 1 (set) and 0 (clear, and
// every cell off the grid), sampled at the cell centres: each cube of eight
// neighbouring centres is split into the six tetrahedra of its main diagonal
// (Kuhn's split, the same on both sides of every face, so the pieces meet),
// and each tetrahedron with set and clear corners gets one triangle or two,
// their vertices halfway along its mixed edges, shared by edge. The mesh is
// closed and consistently oriented (every edge in two triangles, once each
// way) and bounds the set cells' centres. Precondition: a 3D frame.
// Errors: kLimitExceeded (Limit::kGridCells) once the mesh would pass
// max_triangles, so that its memory stays bounded. O(cells).
Result<TriangleMesh> MarchingTetrahedra(const BitGrid& grid, std::size_t max_triangles);

// The same iso-surface by marching cubes: each cube of eight neighbouring
// centres gets the loops of its mixed edges' midpoints. The table of loops
// is derived, not typed: on each face, walked counter-clockwise seen from
// outside the cube, each run of set corners is cut off by one segment, so a
// face with two diagonal set corners cuts each off alone (the set cells are
// 6-connected through a face, never through its diagonal), and the two cubes
// of a face cut it the same way. A loop of three is one triangle, a quad two;
// longer loops are fanned around their centroid (one more vertex). Closed
// and consistently oriented like MarchingTetrahedra's mesh, with about 0.4 of
// its triangles (a ball 14 cells in radius: 10 252 against 24 872). Precondition and errors as
// MarchingTetrahedra. O(cells).
Result<TriangleMesh> MarchingCubes(const BitGrid& grid, std::size_t max_triangles);

}  // namespace cspace::geometry
