#pragma once
// Shared by the libFuzzer targets: reading small geometry out of fuzz bytes,
// and a check that aborts (so libFuzzer keeps the input) when an invariant
// fails. Coordinates are small integers on purpose: collinear, touching and
// overlapping edges, the hard cases for exact predicates, are then common.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>

#include "cspace/geometry/types_2d.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::fuzz {

#define CSPACE_FUZZ_CHECK(cond, ...)                              \
  do {                                                            \
    if (!(cond)) {                                                \
      std::fprintf(stderr, "fuzz invariant failed: %s: ", #cond); \
      std::fprintf(stderr, __VA_ARGS__);                          \
      std::fprintf(stderr, "\n");                                 \
      std::abort();                                               \
    }                                                             \
  } while (0)

// Consumes bytes from the front of the input.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return size_ == 0; }
  uint8_t Byte() {
    if (size_ == 0) return 0;
    --size_;
    return *data_++;
  }
  // A coordinate in [-16, 15.75] on a quarter grid.
  double Coord() { return (static_cast<int>(Byte()) - 64) / 4.0; }
  geometry::Ring Ring(int max_vertices) {
    const int n = 3 + Byte() % (max_vertices - 2);
    geometry::Ring r;
    for (int i = 0; i < n && !empty(); ++i) r.push_back({Coord(), Coord()});
    return r;
  }
  geometry::PolygonWithHoles Polygon(int max_vertices, int max_holes) {
    geometry::PolygonWithHoles p{Ring(max_vertices), {}};
    const int holes = Byte() % (max_holes + 1);
    for (int h = 0; h < holes && !empty(); ++h) p.holes.push_back(Ring(max_vertices));
    return p;
  }
  std::vector<geometry::Point3> Points3(int max_points) {
    const int n = 4 + Byte() % (max_points - 3);
    std::vector<geometry::Point3> pts;
    for (int i = 0; i < n && !empty(); ++i) pts.push_back({Coord(), Coord(), Coord()});
    return pts;
  }

 private:
  const uint8_t* data_;
  size_t size_;
};

}  // namespace cspace::fuzz
