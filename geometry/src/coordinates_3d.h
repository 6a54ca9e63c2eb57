#pragma once
// The coordinate checks every 3D entry point makes before any predicate.

#include <optional>
#include <span>

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry::detail {

// kNonFiniteCoordinate or kCoordinateTooLarge (above kMaxCoordinate3), with
// Location::vertex naming the first offending point; nullopt when all pass.
std::optional<Error> CheckCoordinates3(std::span<const Point3> points);

}  // namespace cspace::geometry::detail
