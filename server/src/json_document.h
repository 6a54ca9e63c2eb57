#pragma once
// Request documents with their polygon rings packed. nlohmann's tree spends
// about 70 bytes on a vertex [x, y] (a vector of two 16-byte values behind
// a heap node, and a slot in the ring's vector): 4-5x the text it came from,
// which dominated a large body's memory. ParseDocument builds the same tree
// through nlohmann's SAX interface, except that each ring (the array under
// "outer", and each array in "holes") becomes one binary value holding its
// vertices as doubles: 16 bytes and a bit per coordinate. Only rings are
// packed, and only rings that are arrays of [number, number] pairs; any
// other array under those keys is kept as parsed, so decoders report the
// same errors at the same JSON Pointers as before.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cspace/geometry/types_2d.h"

namespace cspace::server {

using Json = nlohmann::json;

// Json::parse(text), rings packed; throws the same Json::parse_error.
// O(text) time; memory: the tree without the rings, plus 16.25 bytes a
// vertex (up to twice that while a ring's buffer grows).
Json ParseDocument(std::string_view text);

// A ring that ParseDocument packed.
bool IsPackedRing(const Json& j);
// Its vertex count and vertices. Precondition: IsPackedRing(j), i < size.
std::size_t PackedRingSize(const Json& j);
geometry::Point2 PackedRingVertex(const Json& j, std::size_t i);

// j.dump() with packed rings written out as arrays again, number for number
// as Json::dump writes them: the text is what the unpacked tree dumps to.
std::string DumpDocument(const Json& j);

}  // namespace cspace::server
