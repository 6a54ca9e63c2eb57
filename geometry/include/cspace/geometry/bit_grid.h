#pragma once
// Bit-packed occupancy grids in 2D and 3D (a 2D grid has nz = 1): the cells
// of a configuration space decided by volume translation
// (volume_translation.h) and the rasterised implicit solids
// (implicit_solid.h) it starts from.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// Cell (i, j, k) is the half-open box [X(i), X(i+1)) x [Y(j), Y(j+1)) x
// [Z(k), Z(k+1)) with X(i) = origin.x + i * cell (one rounding, the same for
// both neighbours of a face). A 2D frame has nz = 1 and its z is ignored.
struct GridFrame {
  Point3 origin;
  double cell = 1.0;
  int nx = 0, ny = 0, nz = 1;

  std::size_t Cells() const { return std::size_t(nx) * ny * nz; }
  int Dimension() const { return nz == 1 ? 2 : 3; }
  double X(int i) const { return origin.x + i * cell; }
  double Y(int j) const { return origin.y + j * cell; }
  double Z(int k) const { return origin.z + k * cell; }
  Point3 Center(int i, int j, int k) const {
    return {origin.x + (i + 0.5) * cell, origin.y + (j + 0.5) * cell,
            Dimension() == 2 ? 0.0 : origin.z + (k + 0.5) * cell};
  }
  friend bool operator==(const GridFrame&, const GridFrame&) = default;
};

// The cells of a frame, one bit each: x fastest in 64-bit words, every row
// (fixed j, k) starting a new word; bits past nx in a row's last word are 0.
class BitGrid {
 public:
  BitGrid() = default;
  explicit BitGrid(const GridFrame& frame)
      : frame_(frame),
        words_per_row_((frame.nx + 63) / 64),
        words_(std::size_t(words_per_row_) * frame.ny * frame.nz, 0) {}

  const GridFrame& frame() const { return frame_; }
  int words_per_row() const { return words_per_row_; }
  bool Inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < frame_.nx && j < frame_.ny && k < frame_.nz;
  }
  bool Get(int i, int j, int k) const { return (Row(j, k)[i >> 6] >> (i & 63)) & 1u; }
  void Set(int i, int j, int k) { Row(j, k)[i >> 6] |= std::uint64_t{1} << (i & 63); }
  // The words of row (j, k).
  std::uint64_t* Row(int j, int k) {
    return words_.data() + (std::size_t(k) * frame_.ny + j) * words_per_row_;
  }
  const std::uint64_t* Row(int j, int k) const {
    return words_.data() + (std::size_t(k) * frame_.ny + j) * words_per_row_;
  }
  const std::vector<std::uint64_t>& words() const { return words_; }
  // Number of set cells. O(cells / 64).
  std::size_t Count() const;
  // The grid as bytes, one bit per cell, x fastest and no padding between
  // rows: cell n (n = i + nx * (j + ny * k)) is bit n % 8 of byte n / 8.
  // O(cells).
  std::vector<std::uint8_t> PackedBytes() const;
  // The inverse of PackedBytes. Precondition: bytes holds (cells + 7) / 8
  // bytes. O(cells).
  static BitGrid FromPackedBytes(const GridFrame& frame, std::string_view bytes);
  friend bool operator==(const BitGrid&, const BitGrid&) = default;

 private:
  GridFrame frame_;
  int words_per_row_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace cspace::geometry
