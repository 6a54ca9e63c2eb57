#pragma once
// ROS maps: a PGM image and the YAML file map_server reads beside it
// (image, resolution, origin, negate, occupied_thresh, free_thresh, mode),
// made an occupancy grid in world units.
//
// The image's top row is the map's far edge: the grid made from it has its
// row 0 at the bottom, so cell (x, y) is the square [x, x + 1] x [y, y + 1]
// of cell units with y up, and MapFrame takes cell units to the world.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

// A grey image, row-major from the top row, values 0..max_value.
struct GrayImage {
  int width = 0;
  int height = 0;
  int max_value = 255;
  std::vector<std::uint16_t> pixels;
};

// Parses a binary (P5) or plain (P2) PGM: the magic, width, height and
// maximum value (1 to 65535) separated by whitespace and # comments, then
// width x height values (one byte each, or two big-endian bytes above a
// maximum of 255, after exactly one whitespace byte; decimal in P2). Only
// whitespace may follow the raster. Errors: kMalformedText naming the
// 1-based line of the header (Error::line; 0 for the raster, its byte in the
// message), kLimitExceeded (Limit::kGridCells) over max_cells pixels.
// O(bytes).
geometry::Result<GrayImage> ParsePgm(std::string_view bytes, std::size_t max_cells);

enum class MapMode { kTrinary, kScale, kRaw };

// What map_server's YAML file says (the keys as Nav2's map_io requires them:
// image, resolution, origin, negate, occupied_thresh and free_thresh; mode
// is optional, trinary by default).
struct RosMapInfo {
  std::string image;  // the image file, as written
  double resolution = 0.0;
  geometry::Point2 origin;  // the world position of the image's lower-left corner
  double yaw = 0.0;         // origin's third value: the map's rotation, radians
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// Parses the flat YAML of a map file: one `key: value` per line, values
// plain or quoted scalars or a one-line flow sequence ([x, y, yaw]), # comments,
// an optional leading "---". Keys other than RosMapInfo's are ignored.
// Errors, kMalformedText naming the 1-based line (0 for a missing key): a
// line that is not `key: value` (nested or multi-line YAML is not a map
// file), a key given twice, a value of the wrong kind, resolution not
// finite and above 0, origin not three finite numbers, thresholds outside
// [0, 1] or free_thresh not below occupied_thresh, a mode other than
// trinary, scale or raw. O(bytes).
geometry::Result<RosMapInfo> ParseRosMapYaml(std::string_view text);

// Where a grid in cell units sits in the world: cell units scaled by
// resolution, turned by yaw about the origin, moved to origin.
struct MapFrame {
  double resolution = 1.0;
  geometry::Point2 origin;
  double yaw = 0.0;
  geometry::Point2 ToCells(geometry::Point2 world) const;
  geometry::Point2 ToWorld(geometry::Point2 cells) const;
};

// What to make of a cell that is neither free nor occupied.
enum class UnknownCells { kBlocked, kFree };

struct RosMap {
  OccupancyGrid grid;  // row 0 at the bottom (the image's last row)
  MapFrame frame;
  std::size_t occupied = 0;  // cells, as the thresholds say
  std::size_t unknown = 0;   // neither free nor occupied: blocked or free as asked
  UnknownCells unknown_cells = UnknownCells::kBlocked;  // as asked
};

// map_server's reading of each pixel v: p = v / max_value with negate, else
// 1 - v / max_value; occupied when p >= occupied_thresh, free when
// p <= free_thresh, unknown in between (in scale mode too: a probability
// between the thresholds is not free). In raw mode v is the occupancy
// itself: 0 to 100 compared with the thresholds times 100, above 100
// unknown. O(pixels).
RosMap MakeRosMap(const GrayImage& image, const RosMapInfo& info, UnknownCells unknown);

}  // namespace cspace::planner
