#include "cspace/geometry/bit_grid.h"

#include <bit>

namespace cspace::geometry {

std::size_t BitGrid::Count() const {
  std::size_t n = 0;
  for (const std::uint64_t w : words_) n += static_cast<std::size_t>(std::popcount(w));
  return n;
}

std::vector<std::uint8_t> BitGrid::PackedBytes() const {
  std::vector<std::uint8_t> out((frame_.Cells() + 7) / 8, 0);
  std::size_t n = 0;
  for (int k = 0; k < frame_.nz; ++k) {
    for (int j = 0; j < frame_.ny; ++j) {
      const std::uint64_t* row = Row(j, k);
      for (int i = 0; i < frame_.nx; ++i, ++n) {
        if ((row[i >> 6] >> (i & 63)) & 1u) out[n >> 3] |= std::uint8_t(1u << (n & 7));
      }
    }
  }
  return out;
}

BitGrid BitGrid::FromPackedBytes(const GridFrame& frame, std::string_view bytes) {
  BitGrid g(frame);
  std::size_t n = 0;
  for (int k = 0; k < frame.nz; ++k) {
    for (int j = 0; j < frame.ny; ++j) {
      for (int i = 0; i < frame.nx; ++i, ++n) {
        if ((static_cast<unsigned char>(bytes[n >> 3]) >> (n & 7)) & 1u) g.Set(i, j, k);
      }
    }
  }
  return g;
}

}  // namespace cspace::geometry
