#include "cspace/planner/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "text_errors.h"

namespace cspace::planner {
namespace {

// -1 for a character that is not a Moving AI cell.
int CellValue(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return 0;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return 1;
    default:
      return -1;
  }
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

using detail::MalformedText;

geometry::Error TooManyCells(int line, size_t cells, size_t max_cells) {
  return detail::TooManyCells(line, "the grid has " + std::to_string(cells) + " cells", max_cells);
}

// Reads "key N" with 1 <= N <= 1e6.
bool ReadHeader(std::string_view line, std::string_view key, int* value) {
  line = Trim(line);
  if (line.substr(0, key.size()) != key || line.size() <= key.size() || line[key.size()] != ' ')
    return false;
  std::string_view num = Trim(line.substr(key.size()));
  if (num.empty() || num.size() > 7) return false;
  int v = 0;
  for (char c : num) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  *value = v;
  return v >= 1 && v <= 1000000;
}

std::optional<geometry::Error> FillRow(OccupancyGrid& grid, int y, std::string_view row, int line) {
  if (static_cast<int>(row.size()) != grid.width()) {
    return MalformedText(line, "row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                                   " cells, expected " + std::to_string(grid.width()));
  }
  for (int x = 0; x < grid.width(); ++x) {
    const int v = CellValue(row[x]);
    if (v < 0) {
      return MalformedText(line, "row " + std::to_string(y) + " column " + std::to_string(x) +
                                     ": '" + std::string(1, row[x]) +
                                     "' is not one of . G S @ O T W");
    }
    grid.SetBlocked(x, y, v == 1);
  }
  return std::nullopt;
}

// Felzenszwalb & Huttenlocher's 1D squared distance transform of f into d.
void Transform1d(const std::vector<int64_t>& f, std::vector<int64_t>& d, std::vector<int>& v,
                 std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr int64_t kInf = std::numeric_limits<int64_t>::max() / 4;
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kInf) continue;
    while (k >= 0) {
      const double s =
          ((f[q] + int64_t(q) * q) - (f[v[k]] + int64_t(v[k]) * v[k])) / (2.0 * (q - v[k]));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity()
                  : ((f[q] + int64_t(q) * q) - (f[v[k - 1]] + int64_t(v[k - 1]) * v[k - 1])) /
                        (2.0 * (q - v[k - 1]));
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[j + 1] < q) ++j;
    const int64_t dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

}  // namespace

geometry::Result<OccupancyGrid> ParseMovingAiMap(std::string_view text, size_t max_cells) {
  std::vector<std::string_view> lines;
  for (size_t start = 0; start <= text.size();) {
    const size_t end = text.find('\n', start);
    lines.push_back(
        text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  if (lines.size() < 4 || Trim(lines[0]) != "type octile")
    return MalformedText(1, "expected \"type octile\"");
  int height = 0, width = 0;
  if (!ReadHeader(lines[1], "height", &height))
    return MalformedText(2, "expected \"height H\" with 1 <= H <= 1000000");
  if (!ReadHeader(lines[2], "width", &width))
    return MalformedText(3, "expected \"width W\" with 1 <= W <= 1000000");
  if (Trim(lines[3]) != "map") return MalformedText(4, "expected \"map\"");
  if (size_t(width) * height > max_cells) return TooManyCells(2, size_t(width) * height, max_cells);
  OccupancyGrid grid(width, height);
  for (int y = 0; y < height; ++y) {
    const size_t li = 4 + size_t(y);
    if (li >= lines.size())
      return MalformedText(static_cast<int>(li + 1), "missing row " + std::to_string(y));
    if (auto error = FillRow(grid, y, Trim(lines[li]), static_cast<int>(li + 1))) return *error;
  }
  for (size_t li = 4 + size_t(height); li < lines.size(); ++li) {
    if (!Trim(lines[li]).empty())
      return MalformedText(static_cast<int>(li + 1), "text after the last row");
  }
  return grid;
}

geometry::Result<OccupancyGrid> GridFromRows(int width, int height,
                                             const std::vector<std::string>& rows,
                                             size_t max_cells) {
  if (width < 1 || height < 1) return MalformedText(0, "width and height must be at least 1");
  if (size_t(width) * height > max_cells) return TooManyCells(0, size_t(width) * height, max_cells);
  if (static_cast<int>(rows.size()) != height) {
    return MalformedText(static_cast<int>(std::min<size_t>(rows.size(), height)),
                         std::to_string(rows.size()) + " rows, expected " + std::to_string(height));
  }
  OccupancyGrid grid(width, height);
  for (int y = 0; y < height; ++y) {
    if (auto error = FillRow(grid, y, rows[y], y)) return *error;
  }
  return grid;
}

OccupancyGrid DilateByDisk(const OccupancyGrid& grid, double radius) {
  const int w = grid.width(), h = grid.height();
  constexpr int64_t kInf = std::numeric_limits<int64_t>::max() / 4;
  std::vector<int64_t> dist(size_t(w) * h);
  std::vector<int64_t> f(std::max(w, h)), d(std::max(w, h));
  std::vector<int> v(std::max(w, h));
  std::vector<double> z(std::max(w, h) + 1);
  // Columns, then rows: squared distance to the nearest blocked cell centre.
  f.resize(h);
  d.resize(h);
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = grid.Blocked(x, y) ? 0 : kInf;
    Transform1d(f, d, v, z);
    for (int y = 0; y < h; ++y) dist[grid.Index(x, y)] = d[y];
  }
  f.resize(w);
  d.resize(w);
  OccupancyGrid out(w, h);
  const double r2 = radius < 0 ? -1 : radius * radius;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f[x] = dist[grid.Index(x, y)];
    Transform1d(f, d, v, z);
    // Squared distances are integers, compared with r^2 exactly. Cells
    // outside the grid count as blocked: the nearest one is beyond the
    // closest border.
    const int64_t border_y = std::min(y + 1, h - y);
    for (int x = 0; x < w; ++x) {
      const int64_t border = std::min<int64_t>(border_y, std::min(x + 1, w - x));
      const bool near_obstacle = d[x] < kInf && static_cast<double>(d[x]) <= r2;
      out.SetBlocked(x, y, near_obstacle || static_cast<double>(border * border) <= r2);
    }
  }
  return out;
}

OccupancyGrid DilateByOffsets(const OccupancyGrid& grid,
                              const std::vector<std::pair<int, int>>& offsets) {
  const int w = grid.width(), h = grid.height();
  const int words = (w + 63) / 64;
  std::vector<uint64_t> bits(size_t(words) * h, 0), acc(size_t(words) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (grid.Blocked(x, y)) bits[size_t(y) * words + x / 64] |= uint64_t{1} << (x % 64);
    }
  }
  for (const auto& [dx, dy] : offsets) {
    // out(x, y) |= in(x + dx, y + dy): shift row y + dy right by dx bits.
    for (int y = 0; y < h; ++y) {
      const int sy = y + dy;
      if (sy < 0 || sy >= h) continue;
      const uint64_t* src = &bits[size_t(sy) * words];
      uint64_t* dst = &acc[size_t(y) * words];
      const int word_shift = dx >= 0 ? dx / 64 : -((-dx + 63) / 64);
      const int bit_shift = dx - word_shift * 64;  // 0..63
      for (int i = 0; i < words; ++i) {
        const int j = i + word_shift;
        uint64_t value = 0;
        if (j >= 0 && j < words) value = src[j] >> bit_shift;
        if (bit_shift != 0 && j + 1 >= 0 && j + 1 < words) value |= src[j + 1] << (64 - bit_shift);
        dst[i] |= value;
      }
    }
  }
  OccupancyGrid out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      out.SetBlocked(x, y, (acc[size_t(y) * words + x / 64] >> (x % 64)) & 1);
  }
  // Cells outside the grid count as blocked: an offset that leaves it blocks.
  for (const auto& [dx, dy] : offsets) {
    for (int y = 0; y < h; ++y) {
      const bool row_out = y + dy < 0 || y + dy >= h;
      for (int x = row_out ? 0 : std::max(0, w - dx); x < w; ++x) out.SetBlocked(x, y, true);
      if (!row_out) {
        for (int x = 0; x < std::min(w, -dx); ++x) out.SetBlocked(x, y, true);
      }
    }
  }
  return out;
}

}  // namespace cspace::planner
