#include "cspace/geometry/result.h"

namespace cspace::geometry {

const char* StatusName(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kTooFewVertices:
      return "too_few_vertices";
    case Status::kNonFiniteCoordinate:
      return "non_finite_coordinate";
    case Status::kCoordinateTooLarge:
      return "coordinate_too_large";
    case Status::kZeroArea:
      return "zero_area";
    case Status::kSelfIntersection:
      return "self_intersection";
    case Status::kHoleNotInside:
      return "hole_not_inside";
    case Status::kHolesIntersect:
      return "holes_intersect";
    case Status::kNotConvex:
      return "not_convex";
    case Status::kLimitExceeded:
      return "limit_exceeded";
    case Status::kCancelled:
      return "cancelled";
    case Status::kZeroVolume:
      return "zero_volume";
    case Status::kNotClosed:
      return "not_closed";
    case Status::kNonPlanarFace:
      return "non_planar_face";
    case Status::kWrongOrientation:
      return "wrong_orientation";
    case Status::kPrecisionExceeded:
      return "precision_exceeded";
    case Status::kMalformedText:
      return "malformed_text";
  }
  return "unknown";
}

const char* LimitName(Limit limit) {
  switch (limit) {
    case Limit::kNone:
      return "";
    case Limit::kCandidatePairs:
      return "too_many_candidate_pairs";
    case Limit::kCrossings:
      return "too_many_crossings";
    case Limit::kConvolutionSegments:
      return "too_many_convolution_segments";
    case Limit::kOverlayEdges3d:
      return "too_many_edges_3d";
    case Limit::kGridCells:
      return "too_many_cells";
    case Limit::kDiskVertices:
      return "too_many_disk_vertices";
    case Limit::kWorkingMemory:
      return "working_memory";
  }
  return "";
}

}  // namespace cspace::geometry
