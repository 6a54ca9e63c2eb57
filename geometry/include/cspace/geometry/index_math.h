#pragma once
// Conversions from floating-point cell coordinates to integer indices that
// cannot overflow: the value is clamped in double before it is converted, so
// a coordinate of 1e300 (or an infinity) becomes the end of the range instead
// of undefined behaviour. NaN maps to lo.

#include <cmath>
#include <limits>

namespace cspace::geometry {

// floor(v) clamped to [lo, hi]. O(1).
inline int FloorIndex(double v, int lo, int hi) {
  if (!(v >= lo)) return lo;
  if (v >= hi) return hi;
  return static_cast<int>(std::floor(v));
}

// ceil(v) clamped to [lo, hi]. O(1).
inline int CeilIndex(double v, int lo, int hi) {
  if (!(v > lo)) return lo;
  if (v >= hi) return hi;
  return static_cast<int>(std::ceil(v));
}

// A bound on the absolute rounding error of a few floating-point operations
// (a subtraction, a division and an affine interpolation) on values of
// magnitude at most `magnitude`: 16 units in the last place of it.
inline double RoundingSlack(double magnitude) {
  return 16 * std::numeric_limits<double>::epsilon() * magnitude;
}

}  // namespace cspace::geometry
