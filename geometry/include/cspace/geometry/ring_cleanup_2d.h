#pragma once
// Removing the degeneracies that rounding to doubles can leave in a ring.

#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// The ring without repeated vertices, collinear vertices and zero-width
// spikes (a vertex whose neighbours lie on one line with it), repeated until
// none is left: the same region up to sets of zero area. A ring that
// collapses (a sliver narrower than the rounding) comes back with fewer than
// 3 vertices. Decisions use exact orientation on the given doubles. O(n).
Ring RemoveDegeneracies(const Ring& ring);

}  // namespace cspace::geometry
