#pragma once
// Internal: the floating-point stage of the mutual tangent test between one
// corner and every corner of a set, as a loop the compiler vectorizes.

#include <cstddef>
#include <cstdint>

namespace cspace::planner::internal {

// Corners as columns: vertex (x, y), the differences prev - vertex (ux, uy)
// and next - vertex (vx, vy), each rounded once as orient2d computes them,
// and usable (0 or 1).
struct CornerColumns {
  const double *x, *y, *ux, *uy, *vx, *vy;
  const std::uint8_t* usable;
  std::size_t n;
};

enum : std::uint8_t { kNotMutual = 0, kMutual = 1, kUndecided = 2 };

// code[j] for every corner j of `corners` against corner c (its columns at
// index c): kMutual when the line through both vertices is tangent to both
// corners (each corner's two edges on one side of it: Rohnert's condition)
// and j is usable, kNotMutual when not, both by orient2d's filter
// (Shewchuk), kUndecided when the filter cannot decide one of the four
// orientations (a zero among them, c itself, magnitudes near underflow or
// overflow): the caller decides those exactly. O(n), no branch per corner.
// lanes: corners per step, kFour (AVX2) and kTwo (SSE2) where the machine
// has them (a wider one than it has runs as WidestLanes), the same answers
// either way.
enum class Lanes { kOne, kTwo, kFour };
Lanes WidestLanes();
void MutualTangentCodes(const CornerColumns& corners, std::size_t c, std::uint8_t* code,
                        Lanes lanes = WidestLanes());

}  // namespace cspace::planner::internal
