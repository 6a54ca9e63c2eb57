#pragma once
// The blocked cells of an occupancy grid as exact polygons, so that the
// planner's polygon machinery (exact shortest paths, tightening, proofs of
// separation) applies to grids.

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

// The closed blocked cells of grid, and everything off the map, as polygons
// in map units: cell (x, y) is the square [x, x+1] x [y, y+1] (so a cell's
// centre is (x + 0.5, y + 0.5)). Polygon 0 is the map's surroundings, the
// ring [-1, W+1] x [-1, H+1] with every blocked cell that reaches the map's
// edge; each further polygon is one 8-connected component of the other
// blocked cells (closed squares that touch at a corner leave no gap; first
// cell in row-major order first). Every hole is the whole boundary of one
// 4-connected region of free cells, the regions a free path can join (it
// cannot pass where two blocked cells touch), so two free cells are joined
// by a free path exactly when no hole holds one and not the other.
// Vertices are lattice points, exact; rings counter-clockwise (holes
// clockwise) with the blocked side on their left, no collinear vertices; a
// ring may touch another or itself only at a corner where two blocked cells
// touch diagonally (there it turns away from the blocked cells, a reflex
// corner of the polygon).
// O(W * H) time, 5 bytes per cell.
geometry::PolygonSet BlockedPolygons(const OccupancyGrid& grid);

// The number of vertices BlockedPolygons(grid) has, counted without making
// them (a lattice point where one or three of its four cells are blocked is
// one, where two diagonal ones are, two), so that a caller can refuse a grid
// whose polygons would be too large. O(W * H), no memory.
std::size_t BlockedPolygonVertices(const OccupancyGrid& grid);

// A 2D C-space grid's set cells as an occupancy grid: cell (i, j) blocked
// when set. Precondition: cells.frame().nz == 1. O(cells).
OccupancyGrid OccupancyOfBits(const geometry::BitGrid& cells);

// BlockedPolygons of a 2D C-space grid's set cells in the grid's own units:
// the lattice vertex (x, y) at (frame.X(x), frame.Y(y)), the expressions
// that bound the grid's cells, so the polygons are exactly the union of the
// set cells as the grid defines them (the surroundings from one cell past
// the frame). Axis-parallel edges, so nothing else is rounded.
// Precondition: cells.frame().nz == 1. O(cells).
geometry::PolygonSet BlockedPolygons(const geometry::BitGrid& cells);

}  // namespace cspace::planner
