#include "cspace/planner/ros_map.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>

#include "text_errors.h"

namespace cspace::planner {
namespace {

using detail::MalformedText;

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// The PGM header and plain raster: whitespace-separated decimal tokens with
// # comments running to the end of the line.
class PgmTokens {
 public:
  explicit PgmTokens(std::string_view bytes) : bytes_(bytes) {}

  std::size_t pos() const { return pos_; }
  int line() const { return line_; }

  void SkipSpace() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (IsSpace(c)) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }
  // A decimal number up to `max`; nullopt when there is none or it is larger.
  std::optional<long> Number(long max) {
    SkipSpace();
    long v = 0;
    const std::size_t begin = pos_;
    while (pos_ < bytes_.size() && bytes_[pos_] >= '0' && bytes_[pos_] <= '9') {
      v = v * 10 + (bytes_[pos_] - '0');
      if (v > max) return std::nullopt;
      ++pos_;
    }
    if (pos_ == begin || (pos_ < bytes_.size() && !IsSpace(bytes_[pos_]) && bytes_[pos_] != '#'))
      return std::nullopt;
    return v;
  }
  // Past the single whitespace byte that ends a binary header.
  bool EndHeader() {
    if (pos_ >= bytes_.size() || !IsSpace(bytes_[pos_])) return false;
    ++pos_;
    return true;
  }
  void Advance(std::size_t n) { pos_ += n; }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  return s;
}

// The value without a trailing comment: # starts one at the start of the
// value or after whitespace, outside quotes.
std::string_view StripComment(std::string_view value) {
  char quote = 0;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const char c = value[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || IsSpace(value[i - 1]))) {
      return value.substr(0, i);
    }
  }
  return value;
}

// A plain or quoted scalar; nullopt for an unclosed quote, text after the
// closing quote, an escape in double quotes or an empty value.
std::optional<std::string> Scalar(std::string_view v) {
  v = Trim(v);
  if (v.empty()) return std::nullopt;
  const char q = v.front();
  if (q != '"' && q != '\'') {
    if (v.front() == '[' || v.front() == '{' || v.front() == '&' || v.front() == '*' ||
        v.front() == '|' || v.front() == '>' || v.front() == '!')
      return std::nullopt;
    return std::string(v);
  }
  std::string out;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] == q) {
      if (q == '\'' && i + 1 < v.size() && v[i + 1] == '\'') {
        out += '\'';
        ++i;
        continue;
      }
      if (i + 1 != v.size()) return std::nullopt;
      return out;
    }
    if (q == '"' && v[i] == '\\') return std::nullopt;
    out += v[i];
  }
  return std::nullopt;
}

std::optional<double> FiniteNumber(std::string_view s) {
  s = Trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

// [a, b, c] on one line: the numbers, nullopt for anything else.
std::optional<std::vector<double>> NumberList(std::string_view v) {
  v = Trim(v);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']') return std::nullopt;
  v = v.substr(1, v.size() - 2);
  std::vector<double> out;
  if (Trim(v).empty()) return out;
  while (true) {
    const std::size_t comma = v.find(',');
    const auto n = FiniteNumber(v.substr(0, comma));
    if (!n) return std::nullopt;
    out.push_back(*n);
    if (comma == std::string_view::npos) return out;
    v.remove_prefix(comma + 1);
  }
}

}  // namespace

geometry::Result<GrayImage> ParsePgm(std::string_view bytes, std::size_t max_cells) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2'))
    return MalformedText(1, "expected a PGM image: \"P5\" (binary) or \"P2\" (plain) first");
  const bool binary = bytes[1] == '5';
  PgmTokens t(bytes);
  t.Advance(2);
  if (t.pos() < bytes.size() && !IsSpace(bytes[t.pos()]) && bytes[t.pos()] != '#')
    return MalformedText(1, "expected whitespace after the magic number");
  GrayImage image;
  const auto width = t.Number(1000000);
  if (!width || *width < 1) return MalformedText(t.line(), "expected the width, 1 to 1000000");
  const auto height = t.Number(1000000);
  if (!height || *height < 1) return MalformedText(t.line(), "expected the height, 1 to 1000000");
  const auto max_value = t.Number(65535);
  if (!max_value || *max_value < 1)
    return MalformedText(t.line(), "expected the maximum value, 1 to 65535");
  image.width = static_cast<int>(*width);
  image.height = static_cast<int>(*height);
  image.max_value = static_cast<int>(*max_value);
  const std::size_t cells = std::size_t(image.width) * std::size_t(image.height);
  if (cells > max_cells) {
    return detail::TooManyCells(t.line(), "the image has " + std::to_string(cells) + " pixels",
                                max_cells);
  }
  const std::string cell_text = std::to_string(image.max_value);
  if (binary) {
    if (!t.EndHeader())
      return MalformedText(t.line(), "expected one whitespace byte before the raster");
    const std::size_t depth = image.max_value > 255 ? 2 : 1;
    const std::size_t start = t.pos();
    if (bytes.size() - start < cells * depth) {
      return MalformedText(0, "the raster has " + std::to_string(bytes.size() - start) +
                                  " bytes; " + std::to_string(image.width) + " x " +
                                  std::to_string(image.height) + " pixels need " +
                                  std::to_string(cells * depth));
    }
    image.pixels.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + start + i * depth);
      const unsigned v = depth == 2 ? (unsigned(p[0]) << 8) | p[1] : p[0];
      if (v > unsigned(image.max_value)) {
        return MalformedText(0, "pixel " + std::to_string(i) + " (byte " +
                                    std::to_string(start + i * depth) + ") is " +
                                    std::to_string(v) + ", above the maximum " + cell_text);
      }
      image.pixels[i] = static_cast<std::uint16_t>(v);
    }
    t.Advance(cells * depth);
  } else {
    // Each value takes a digit and a separator (the last none): refuse a
    // short raster before reserving for it.
    if ((bytes.size() - t.pos() + 1) / 2 < cells) {
      return MalformedText(0, "the plain raster has " + std::to_string(bytes.size() - t.pos()) +
                                  " bytes, too few for " + std::to_string(cells) + " pixels");
    }
    image.pixels.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      const auto v = t.Number(image.max_value);
      if (!v) {
        return MalformedText(0, "pixel " + std::to_string(i) + " (byte " + std::to_string(t.pos()) +
                                    "): expected a number from 0 to " + cell_text);
      }
      image.pixels[i] = static_cast<std::uint16_t>(*v);
    }
  }
  for (std::size_t i = t.pos(); i < bytes.size(); ++i) {
    if (!IsSpace(bytes[i]))
      return MalformedText(0, "byte " + std::to_string(i) + ": data after the last pixel");
  }
  return image;
}

geometry::Result<RosMapInfo> ParseRosMapYaml(std::string_view text) {
  RosMapInfo info;
  std::set<std::string, std::less<>> seen;
  int line_no = 0;
  bool content = false;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view raw = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    const std::string_view line = Trim(StripComment(raw));
    if (line.empty()) continue;
    if (line == "---" && !content) continue;
    content = true;
    if (IsSpace(raw.front()))
      return MalformedText(line_no, "indented: a map file is one flat mapping of key: value lines");
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || colon == 0 ||
        (colon + 1 < line.size() && !IsSpace(line[colon + 1])))
      return MalformedText(line_no, "expected \"key: value\"");
    const std::string key(line.substr(0, colon));
    const bool plain_key = std::all_of(key.begin(), key.end(), [](char c) {
      return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    });
    if (!plain_key) return MalformedText(line_no, "expected \"key: value\" with a plain key");
    const std::string_view value = line.substr(colon + 1);
    if (!seen.insert(key).second) return MalformedText(line_no, key + " is given twice");
    const std::optional<double> number = FiniteNumber(value);
    const std::optional<std::string> scalar = Scalar(value);
    auto not_a_number = [&] { return MalformedText(line_no, key + " must be a finite number"); };
    if (key == "image") {
      if (!scalar || scalar->empty())
        return MalformedText(line_no, "image must name the image file");
      info.image = *scalar;
    } else if (key == "resolution") {
      if (!number) return not_a_number();
      if (!(*number > 0))
        return MalformedText(line_no, "resolution must be above 0 (metres per cell)");
      info.resolution = *number;
    } else if (key == "origin") {
      const auto list = NumberList(value);
      if (!list || list->size() != 3)
        return MalformedText(line_no, "origin must be [x, y, yaw], three finite numbers");
      info.origin = {(*list)[0], (*list)[1]};
      info.yaw = (*list)[2];
    } else if (key == "negate") {
      if (scalar && (*scalar == "0" || *scalar == "false" || *scalar == "False")) {
        info.negate = false;
      } else if (scalar && (*scalar == "1" || *scalar == "true" || *scalar == "True")) {
        info.negate = true;
      } else {
        return MalformedText(line_no, "negate must be 0 or 1 (or false or true)");
      }
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      if (!number) return not_a_number();
      (key == "occupied_thresh" ? info.occupied_thresh : info.free_thresh) = *number;
    } else if (key == "mode") {
      if (scalar && *scalar == "trinary") {
        info.mode = MapMode::kTrinary;
      } else if (scalar && *scalar == "scale") {
        info.mode = MapMode::kScale;
      } else if (scalar && *scalar == "raw") {
        info.mode = MapMode::kRaw;
      } else {
        return MalformedText(line_no, "mode must be trinary, scale or raw");
      }
    }
  }
  for (const char* key :
       {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    if (seen.find(std::string_view(key)) == seen.end())
      return MalformedText(0, std::string("the map file has no ") + key);
  }
  for (const double thresh : {info.occupied_thresh, info.free_thresh}) {
    if (!(thresh >= 0 && thresh <= 1))
      return MalformedText(0, "occupied_thresh and free_thresh must be from 0 to 1");
  }
  if (!(info.free_thresh < info.occupied_thresh))
    return MalformedText(0, "free_thresh must be below occupied_thresh");
  return info;
}

geometry::Point2 MapFrame::ToCells(geometry::Point2 world) const {
  const double dx = world.x - origin.x, dy = world.y - origin.y;
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {(c * dx + s * dy) / resolution, (c * dy - s * dx) / resolution};
}

geometry::Point2 MapFrame::ToWorld(geometry::Point2 cells) const {
  const double x = cells.x * resolution, y = cells.y * resolution;
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {origin.x + c * x - s * y, origin.y + s * x + c * y};
}

RosMap MakeRosMap(const GrayImage& image, const RosMapInfo& info, UnknownCells unknown) {
  RosMap out;
  out.grid = OccupancyGrid(image.width, image.height);
  out.frame = {info.resolution, info.origin, info.yaw};
  out.unknown_cells = unknown;
  const double max = image.max_value;
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;
    for (int x = 0; x < image.width; ++x) {
      const double v = image.pixels[std::size_t(row) * image.width + x];
      bool occupied = false, free = false;
      if (info.mode == MapMode::kRaw) {
        occupied = v <= 100 && v >= info.occupied_thresh * 100;
        free = v <= 100 && !occupied && v <= info.free_thresh * 100;
      } else {
        const double p = info.negate ? v / max : 1.0 - v / max;
        occupied = p >= info.occupied_thresh;
        free = !occupied && p <= info.free_thresh;
      }
      const bool is_unknown = !occupied && !free;
      out.occupied += occupied;
      out.unknown += is_unknown;
      out.grid.SetBlocked(x, y, occupied || (is_unknown && unknown == UnknownCells::kBlocked));
    }
  }
  return out;
}

}  // namespace cspace::planner
