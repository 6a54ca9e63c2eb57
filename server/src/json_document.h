#pragma once
// Request documents with their point lists packed. nlohmann's tree spends
// about 70 bytes on a vertex [x, y] (a vector of two 16-byte values behind
// a heap node, and a slot in the list's vector): 4-5x the text it came from,
// which dominated a large body's memory. ParseDocument builds the same tree
// through nlohmann's SAX interface, except that each point list (the array
// under "outer", "points" or "vertices", and each array in "holes") becomes
// one binary value holding its points as doubles: 8 bytes and a bit per
// coordinate. Only lists of points of one dimension, 2 or 3, are packed;
// any other array under those keys is kept as parsed, so decoders report
// the same errors at the same JSON Pointers as before.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace cspace::server {

using Json = nlohmann::json;

// Json::parse(text), point lists packed; throws the same Json::parse_error.
// O(text) time; memory: the tree without the point lists, plus 8.125 bytes
// a coordinate (up to twice that while a list's buffer grows).
Json ParseDocument(std::string_view text);

// A point list that ParseDocument packed.
bool IsPackedPoints(const Json& j);
// Its point count and dimension (2 or 3), and the points. Preconditions:
// IsPackedPoints(j), i < count, k < dimension.
std::size_t PackedPointCount(const Json& j);
int PackedPointDimension(const Json& j);
double PackedCoordinate(const Json& j, std::size_t i, int k);
// Whether the coordinate was written as an integer.
bool PackedIsInteger(const Json& j, std::size_t i, int k);
// Point i as the array it was parsed from, for decoders to report on.
Json PackedPoint(const Json& j, std::size_t i);

// For decoders, a list packed or parsed: whether it is one, and its size.
inline bool IsList(const Json& j) { return j.is_array() || IsPackedPoints(j); }
inline std::size_t ListSize(const Json& j) {
  return IsPackedPoints(j) ? PackedPointCount(j) : j.size();
}

// j.dump() with packed point lists written out as arrays again, number for number
// as Json::dump writes them: the text is what the unpacked tree dumps to.
std::string DumpDocument(const Json& j);

}  // namespace cspace::server
