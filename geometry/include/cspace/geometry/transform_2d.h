#pragma once
// Rigid transformations used to place a robot in configuration space.

#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// The polygon moved by t. O(n). Each coordinate is rounded once.
PolygonWithHoles Translate(const PolygonWithHoles& polygon, Vector2 t);

// The robot seen from its reference point and negated: every point p becomes
// reference - p. The C-space obstacle of obstacle O for robot R with
// reference point r is O (+) ReflectAboutReference(R, r): the configurations c
// at which the placed robot R - r + c meets O. A point reflection keeps
// orientation, so rings stay counter-clockwise / clockwise. O(n); exact when
// reference is the origin, otherwise one rounding per coordinate.
PolygonWithHoles ReflectAboutReference(const PolygonWithHoles& robot, Point2 reference);

}  // namespace cspace::geometry
