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
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace cspace::server {

using Json = nlohmann::json;

// The encodings a body may come in (issue 14): the same documents, the same
// schema, as JSON text (RFC 8259), CBOR (RFC 8949) or MessagePack.
enum class BodyFormat {
  kJson,
  kCbor,
  kMessagePack
};  // in this order (json_document.cpp names them)

// The elements of a comma-separated header list (Accept, If-Match, ...),
// their surrounding blanks trimmed, empty ones left out.
std::vector<std::string_view> HeaderItems(std::string_view header);
// The format a request's Content-Type names: application/cbor;
// application/msgpack, application/x-msgpack or application/vnd.msgpack;
// JSON for anything else (parameters and case ignored).
BodyFormat FormatOfContentType(std::string_view content_type);
// The format an Accept header asks for: the first of its media ranges that
// names one of ours (q-values are not weighed); JSON when none does.
BodyFormat FormatOfAccept(std::string_view accept);
// Whether a Content-Type is application/octet-stream: raw little-endian
// float64 points, which only a scene's point query takes (no document).
bool IsRawPoints(std::string_view content_type);
// "application/json", "application/cbor" or "application/msgpack".
const char* MediaType(BodyFormat format);
// "JSON", "CBOR" or "MessagePack", for messages.
const char* FormatName(BodyFormat format);

// Thrown by ParseDocument when arrays and objects nest deeper than allowed,
// or a CBOR or MessagePack string is not UTF-8 or a number not finite.
struct DocumentRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Json::parse(bytes) (or from_cbor, from_msgpack), point lists packed;
// JSON text of printable ASCII without escapes, and CBOR of definite
// lengths, are read by faster readers (plain_json_reader.h,
// plain_cbor_reader.h) that make the same calls; any other, by nlohmann's;
// throws the same Json::parse_error, and DocumentRefused past max_depth
// nested containers (before the parser recurses further: the binary
// readers recurse) or for a string or key of a binary format that is not
// UTF-8, or a NaN or infinite number in one (the binary readers take both;
// JSON text can say neither, and no JSON answer could carry them). CBOR
// tags are refused. O(bytes) time; memory: the tree
// without the point lists, plus 8.125 bytes a coordinate (up to twice that
// while a list's buffer grows).
Json ParseDocument(std::string_view bytes, BodyFormat format = BodyFormat::kJson,
                   std::size_t max_depth = SIZE_MAX);

// The document as bytes of the format. JSON text is Json::dump's, compact,
// except for its numbers: each double is written as the shortest text that
// reads back bit-identical (std::to_chars; Json::dump's Grisu2 is not always
// the shortest), with ".0" after an integral one. CBOR and MessagePack are
// Json::to_cbor's and to_msgpack's, byte for byte. Packed lists (of points,
// parsed or PackPoints; of indices, PackIndexLists) are written as the
// arrays they stand for.
std::string EncodeDocument(const Json& document, BodyFormat format);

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

// Answers' large lists without a tree node per number (issue 14: building
// and freeing the tree of an 8192-vertex answer took longer than the sum):
// `count` points of `dimension` coordinates, all doubles, as ParseDocument
// packs a list (IsPackedPoints and the accessors above read it); and lists
// of indices (a polytope's faces). Only EncodeDocument and DumpDocument
// write them; Json::dump would write their bytes.
Json PackPoints(const void* coordinates, std::size_t count, int dimension);
Json PackIndexLists(const std::vector<std::vector<int>>& lists);
bool IsPackedIndexLists(const Json& j);
// Their list count, list i's size and its index k. Preconditions:
// IsPackedIndexLists(j), i < count, k < size.
std::size_t PackedListCount(const Json& j);
std::size_t PackedListSize(const Json& j, std::size_t i);
int PackedListIndex(const Json& j, std::size_t i, std::size_t k);

// For decoders, a list packed or parsed: whether it is one, and its size.
inline bool IsList(const Json& j) { return j.is_array() || IsPackedPoints(j); }
inline std::size_t ListSize(const Json& j) {
  return IsPackedPoints(j) ? PackedPointCount(j) : j.size();
}

// EncodeDocument(j, kJson): packed point lists written out as arrays again,
// so the text is what the unpacked tree encodes to (the cache keys and the
// stored text of a scene do not depend on packing).
std::string DumpDocument(const Json& j);

}  // namespace cspace::server
