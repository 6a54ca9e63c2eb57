#include "json_document.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "plain_cbor_reader.h"
#include "plain_json_reader.h"

namespace cspace::server {
namespace {

// The binary subtype that marks a packed point list. A JSON text has no
// binary values, and the builder clears the subtype of a CBOR or
// MessagePack byte string (a MessagePack ext of type -59 would arrive as
// subtype 0xC5), so nothing else in a parsed document carries it.
constexpr std::uint64_t kPackedPoints = 0xC5;
// The subtype of packed index lists (an answer's polytope faces), which only
// answers hold: [count][count + 1 offsets][the indices as int32].
constexpr std::uint64_t kPackedIndexLists = 0xC6;
// The header: the point count (8 bytes) and the dimension (8 bytes).
constexpr std::size_t kHeader = 2 * sizeof(std::uint64_t);
// Integers up to 2^53 in magnitude are exact as doubles; larger ones stay
// unpacked. (Compared as integers: converted, 2^53 + 1 would pass.)
constexpr std::int64_t kExactInteger = std::int64_t{1} << 53;

// A point list being packed: [count][dimension][coordinates as doubles],
// then one bit per coordinate that says it was written as an integer. The
// first point fixes the dimension (2 or 3); every point must have it.
class PointPacker {
 public:
  void Start() {
    bytes_.assign(kHeader, 0);
    integer_bits_.clear();
    dimension_ = 0;
    coordinates_ = 0;
    in_point_ = false;
    count_ = 0;
  }
  bool in_point() const { return in_point_; }
  std::size_t coordinates() const { return coordinates_; }

  // Each returns false when the list cannot be packed from here on.
  bool BeginPoint() {
    if (in_point_) return false;
    in_point_ = true;
    coordinates_ = 0;
    return true;
  }
  bool Coordinate(double v, bool integer) {
    if (!in_point_ || coordinates_ == 3 || (dimension_ != 0 && coordinates_ == dimension_)) {
      return false;
    }
    pending_[coordinates_] = v;
    pending_integer_[coordinates_++] = integer;
    return true;
  }
  bool EndPoint() {
    if (dimension_ == 0 && (coordinates_ == 2 || coordinates_ == 3)) dimension_ = coordinates_;
    if (dimension_ == 0 || coordinates_ != dimension_) return false;
    for (std::size_t k = 0; k < dimension_; ++k) {
      const auto* raw = reinterpret_cast<const std::uint8_t*>(&pending_[k]);
      bytes_.insert(bytes_.end(), raw, raw + sizeof(double));
      const std::size_t bit = dimension_ * count_ + k;
      if (bit % 8 == 0) integer_bits_.push_back(0);
      if (pending_integer_[k]) integer_bits_.back() |= std::uint8_t(1u << (bit % 8));
    }
    ++count_;
    in_point_ = false;
    return true;
  }

  Json Finish() {
    const std::uint64_t header[2] = {count_, dimension_};
    std::memcpy(bytes_.data(), header, kHeader);
    bytes_.insert(bytes_.end(), integer_bits_.begin(), integer_bits_.end());
    return Json::binary(std::move(bytes_), kPackedPoints);
  }

  // The open point's coordinates, as parsed values.
  Json PendingValue(std::size_t k) const { return NumberValue(pending_[k], pending_integer_[k]); }

  static Json NumberValue(double v, bool integer) {
    return integer ? Json(static_cast<std::int64_t>(v)) : Json(v);
  }

 private:
  std::vector<std::uint8_t> bytes_;
  std::vector<std::uint8_t> integer_bits_;
  std::size_t count_ = 0;
  std::size_t dimension_ = 0;  // 0 until the first point ends
  double pending_[3] = {0, 0, 0};
  bool pending_integer_[3] = {false, false, false};
  std::size_t coordinates_ = 0;
  bool in_point_ = false;
};

// Well-formed UTF-8 (RFC 3629): no overlong forms, no surrogates, nothing
// past U+10FFFF; what the JSON lexer accepts.
bool ValidUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return false;
    }
    if (i + n >= s.size()) return false;  // cut short
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

// The largest container sizes the tree can hold (nlohmann's DOM parser
// refuses a stated size beyond them).
const std::size_t kMaxArray = Json::array_t().max_size();
const std::size_t kMaxObject = Json::object_t().max_size();

// nlohmann's SAX interface, building the tree as its own DOM parser does
// (a stack of open containers; a key's slot receives the next value), with
// point lists diverted to the packer.
class DocumentBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  // binary: a CBOR or MessagePack body, whose strings and numbers the
  // reader does not hold to what JSON text can say.
  DocumentBuilder(std::size_t max_depth, bool binary) : max_depth_(max_depth), binary_(binary) {}

  Json Take() { return std::move(root_); }

  bool null() { return Unpack() && Value(nullptr); }
  bool boolean(bool v) { return Unpack() && Value(v); }
  bool number_integer(number_integer_t v) {
    const bool exact = v >= -kExactInteger && v <= kExactInteger;
    if (packing_ && exact && packer_.Coordinate(static_cast<double>(v), true)) return true;
    return Unpack() && Value(v);
  }
  bool number_unsigned(number_unsigned_t v) {
    if (packing_ && v <= static_cast<number_unsigned_t>(kExactInteger) &&
        packer_.Coordinate(static_cast<double>(v), true)) {
      return true;
    }
    return Unpack() && Value(v);
  }
  bool number_float(number_float_t v, const string_t&) {
    if (binary_ && !std::isfinite(v)) throw DocumentRefused("number is not finite");
    if (packing_ && packer_.Coordinate(v, false)) return true;
    return Unpack() && Value(v);
  }
  bool string(string_t& v) {
    CheckText(v);
    return Unpack() && Value(std::move(v));
  }
  bool binary(binary_t& v) {
    v.clear_subtype();  // never taken for a packed list
    return Unpack() && Value(Json::binary(std::move(v)));
  }

  bool start_object(std::size_t len) {
    Deeper();
    Sized(len, kMaxObject, "object");
    if (!Unpack()) return false;
    Open(Value(Json::value_t::object), false);
    return true;
  }
  bool key(string_t& k) {
    CheckText(k);
    key_holds_points_ = k == "outer" || k == "points" || k == "vertices";
    key_is_holes_ = k == "holes";
    slot_ = &(*stack_.back())[k];
    return true;
  }
  bool end_object() {
    --depth_;
    stack_.pop_back();
    holes_.pop_back();
    return true;
  }

  bool start_array(std::size_t len) {
    Deeper();
    Sized(len, kMaxArray, "array");
    if (packing_ && packer_.BeginPoint()) return true;
    if (!Unpack()) return false;
    const bool parent_object = !stack_.empty() && stack_.back()->is_object();
    const bool points = !stack_.empty() && ((parent_object && key_holds_points_) || holes_.back());
    if (points) {
      packing_ = true;
      packer_.Start();
      return true;
    }
    Open(Value(Json::value_t::array), parent_object && key_is_holes_);
    return true;
  }
  bool end_array() {
    --depth_;
    if (packing_) {
      if (packer_.in_point()) {
        if (packer_.EndPoint()) return true;
      } else {
        packing_ = false;
        Value(packer_.Finish());
        return true;
      }
      Unpack();
    }
    stack_.pop_back();
    holes_.pop_back();
    return true;
  }

  // Rethrown as its own type, as nlohmann's DOM parser does.
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    if (e.id / 100 == 1) throw static_cast<const Json::parse_error&>(e);
    if (e.id / 100 == 4) throw static_cast<const Json::out_of_range&>(e);
    throw e;
  }

 private:
  // Stores v where the parser is: the root, the open array's next element,
  // or the slot of the last key.
  template <class V>
  Json* Value(V&& v) {
    if (stack_.empty()) {
      root_ = Json(std::forward<V>(v));
      return &root_;
    }
    Json& top = *stack_.back();
    if (top.is_array()) {
      auto& elements = top.get_ref<Json::array_t&>();
      elements.emplace_back(std::forward<V>(v));
      return &elements.back();
    }
    *slot_ = Json(std::forward<V>(v));
    return slot_;
  }
  void Open(Json* container, bool holds_point_lists) {
    stack_.push_back(container);
    holes_.push_back(holds_point_lists);
  }

  // The list being packed turned out not to be points of one dimension: it
  // becomes the parsed arrays it would have been, left open where the
  // parser is.
  bool Unpack() {
    if (!packing_) return true;
    packing_ = false;
    const Json packed = packer_.Finish();  // the points so far
    Json* list = Value(Json::value_t::array);
    for (std::size_t i = 0; i < PackedPointCount(packed); ++i)
      list->push_back(PackedPoint(packed, i));
    Open(list, false);
    if (packer_.in_point()) {
      Json* point = Value(Json::value_t::array);
      for (std::size_t k = 0; k < packer_.coordinates(); ++k) {
        point->push_back(packer_.PendingValue(k));
      }
      Open(point, false);
    }
    return true;
  }

  void Deeper() {
    if (++depth_ > max_depth_) {
      throw DocumentRefused("nesting is deeper than " + std::to_string(max_depth_) + " levels");
    }
  }

  // A binary format states a container's size up front: one no container
  // can hold is nlohmann's error 408, as its own reader raises it.
  static void Sized(std::size_t len, std::size_t max, const char* what) {
    if (len != static_cast<std::size_t>(-1) && len > max) {
      throw Json::out_of_range::create(
          408, std::string("excessive ") + what + " size: " + std::to_string(len),
          static_cast<const Json*>(nullptr));
    }
  }

  void CheckText(const string_t& text) const {
    if (binary_ && !ValidUtf8(text)) throw DocumentRefused("string is not UTF-8");
  }

  std::size_t depth_ = 0, max_depth_;
  bool binary_;
  Json root_;
  std::vector<Json*> stack_;
  std::vector<bool> holes_;  // per open container: an array of rings ("holes")
  Json* slot_ = nullptr;
  bool key_holds_points_ = false, key_is_holes_ = false;
  bool packing_ = false;
  PointPacker packer_;
};

// A number as the shortest text that reads back to the same double
// (std::to_chars: Ryu), with ".0" appended to an integral value as
// Json::dump does, so the text still reads back as a float. A NaN or an
// infinity (which no answer should hold) is null, as Json::dump writes it.
void AppendFloat(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out.append("null");
    return;
  }
  char buf[32];
  const char* end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.append(buf, static_cast<std::size_t>(end - buf));
  if (std::none_of(static_cast<const char*>(buf), end,
                   [](char c) { return c == '.' || c == 'e'; })) {
    out.append(".0");
  }
}

template <typename Integer>
void AppendInteger(std::string& out, Integer v) {
  char buf[24];
  const char* end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.append(buf, static_cast<std::size_t>(end - buf));
}

// A string needs escaping, or UTF-8 checking, only if it has a quote, a
// backslash, a control character or a byte past ASCII; Json::dump does
// both (and throws on text that is not UTF-8) for those few.
void AppendString(std::string& out, const std::string& s) {
  const bool plain = std::all_of(s.begin(), s.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return b >= 0x20 && b < 0x80 && b != '"' && b != '\\';
  });
  if (plain) {
    out.push_back('"');
    out.append(s);
    out.push_back('"');
  } else {
    out.append(Json(s).dump());
  }
}

void Write(const Json& j, std::string& out) {
  if (IsPackedIndexLists(j)) {
    out.push_back('[');
    for (std::size_t i = 0; i < PackedListCount(j); ++i) {
      out.append(i == 0 ? "[" : ",[");
      const std::size_t n = PackedListSize(j, i);
      for (std::size_t k = 0; k < n; ++k) {
        if (k > 0) out.push_back(',');
        AppendInteger(out, PackedListIndex(j, i, k));
      }
      out.push_back(']');
    }
    out.push_back(']');
    return;
  }
  if (IsPackedPoints(j)) {
    out.push_back('[');
    for (std::size_t i = 0; i < PackedPointCount(j); ++i) {
      out.append(i == 0 ? "[" : ",[");
      for (int k = 0; k < PackedPointDimension(j); ++k) {
        if (k > 0) out.push_back(',');
        const double v = PackedCoordinate(j, i, k);
        if (PackedIsInteger(j, i, k)) {
          AppendInteger(out, static_cast<std::int64_t>(v));
        } else {
          AppendFloat(out, v);
        }
      }
      out.push_back(']');
    }
    out.push_back(']');
    return;
  }
  switch (j.type()) {
    case Json::value_t::object: {
      out.push_back('{');
      bool first = true;
      for (const auto& [key, value] : j.items()) {
        if (!first) out.push_back(',');
        first = false;
        AppendString(out, key);
        out.push_back(':');
        Write(value, out);
      }
      out.push_back('}');
      return;
    }
    case Json::value_t::array:
      out.push_back('[');
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i > 0) out.push_back(',');
        Write(j[i], out);
      }
      out.push_back(']');
      return;
    case Json::value_t::string:
      AppendString(out, j.get_ref<const std::string&>());
      return;
    case Json::value_t::number_float:
      AppendFloat(out, j.get<double>());
      return;
    case Json::value_t::number_integer:
      AppendInteger(out, j.get<std::int64_t>());
      return;
    case Json::value_t::number_unsigned:
      AppendInteger(out, j.get<std::uint64_t>());
      return;
    default:  // null, booleans, and binary values (a CBOR byte string) as Json::dump writes them
      out.append(j.dump());
      return;
  }
}

// CBOR or MessagePack as nlohmann's to_cbor / to_msgpack would write the
// tree with its packed lists written out as arrays, byte for byte: the
// heads of containers, strings and the integers of packed lists, and the
// floats of packed lists, here (nlohmann's choices of width); every other
// value by nlohmann's writer.
class BinaryWriter {
 public:
  BinaryWriter(BodyFormat format, std::string& out)
      : cbor_(format == BodyFormat::kCbor),
        out_(out),
        writer_(nlohmann::detail::output_adapter<char>(out)) {}

  void Write(const Json& j) {
    if (IsPackedPoints(j)) {
      const std::size_t n = PackedPointCount(j);
      const int d = PackedPointDimension(j);
      out_.reserve(out_.size() + 5 + n * (3 + 9 * static_cast<std::size_t>(d)));
      Head(kArray, n);
      for (std::size_t i = 0; i < n; ++i) {
        Head(kArray, static_cast<std::size_t>(d));
        for (int k = 0; k < d; ++k) {
          const double v = PackedCoordinate(j, i, k);
          if (PackedIsInteger(j, i, k)) {
            Leaf(Json(static_cast<std::int64_t>(v)));
          } else if (std::isfinite(v)) {
            Float(v);
          } else {
            Leaf(Json(v));
          }
        }
      }
      return;
    }
    if (IsPackedIndexLists(j)) {
      const std::size_t n = PackedListCount(j);
      Head(kArray, n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t m = PackedListSize(j, i);
        Head(kArray, m);
        for (std::size_t k = 0; k < m; ++k) {
          const int v = PackedListIndex(j, i, k);
          if (v >= 0) {
            Head(kUnsigned, static_cast<std::uint64_t>(v));
          } else {
            Leaf(Json(v));
          }
        }
      }
      return;
    }
    switch (j.type()) {
      case Json::value_t::object:
        Head(kMap, j.size());
        for (const auto& [key, value] : j.items()) {
          Text(key);
          Write(value);
        }
        return;
      case Json::value_t::array:
        Head(kArray, j.size());
        for (const Json& e : j) Write(e);
        return;
      case Json::value_t::string:
        Text(j.get_ref<const std::string&>());
        return;
      default:  // numbers, booleans, null, binary values
        Leaf(j);
        return;
    }
  }

 private:
  enum Kind { kUnsigned, kText, kArray, kMap };

  void Leaf(const Json& j) {
    if (cbor_) {
      writer_.write_cbor(j);
    } else {
      writer_.write_msgpack(j);
    }
  }

  void Text(const std::string& s) {
    Head(kText, s.size());
    out_.append(s);
  }

  // A non-negative integer, or the length of a string, array or map, as
  // nlohmann writes it. CBOR: the major type with the shortest argument.
  // MessagePack: the fix form (positive fixint up to 127, fixstr up to 31,
  // fixarray and fixmap up to 15), then the narrowest of the kind's wider
  // forms (strings and integers have an 8-bit one, containers do not;
  // only integers a 64-bit one).
  void Head(Kind kind, std::uint64_t n) {
    if (cbor_) {
      static constexpr int kMajor[] = {0x00, 0x60, 0x80, 0xA0};
      if (n <= 0x17) {
        out_.push_back(static_cast<char>(kMajor[kind] + n));
        return;
      }
      const int w = n <= 0xFF ? 0 : n <= 0xFFFF ? 1 : n <= 0xFFFFFFFFu ? 2 : 3;
      out_.push_back(static_cast<char>(kMajor[kind] + 0x18 + w));
      Bytes(n, 1 << w);
      return;
    }
    struct Forms {
      std::uint64_t fix_max;
      int fix, u8, u16, u32, u64;  // -1: the kind has no such form
    };
    static constexpr Forms kForms[] = {{0x7F, 0x00, 0xCC, 0xCD, 0xCE, 0xCF},
                                       {31, 0xA0, 0xD9, 0xDA, 0xDB, -1},
                                       {15, 0x90, -1, 0xDC, 0xDD, -1},
                                       {15, 0x80, -1, 0xDE, 0xDF, -1}};
    const Forms& f = kForms[kind];
    if (n <= f.fix_max) {
      out_.push_back(static_cast<char>(f.fix | n));
    } else if (n <= 0xFF && f.u8 >= 0) {
      out_.push_back(static_cast<char>(f.u8));
      Bytes(n, 1);
    } else if (n <= 0xFFFF) {
      out_.push_back(static_cast<char>(f.u16));
      Bytes(n, 2);
    } else if (n <= 0xFFFFFFFFu || f.u64 < 0) {
      out_.push_back(static_cast<char>(f.u32));
      Bytes(n, 4);
    } else {
      out_.push_back(static_cast<char>(f.u64));
      Bytes(n, 8);
    }
  }

  // A finite double as nlohmann's write_compact_float: as a float when it is
  // one exactly (CBOR 0xFA, MessagePack 0xCA), else as a double (0xFB, 0xCB),
  // big-endian.
  void Float(double v) {
    const bool single = v >= static_cast<double>(std::numeric_limits<float>::lowest()) &&
                        v <= static_cast<double>(std::numeric_limits<float>::max()) &&
                        static_cast<double>(static_cast<float>(v)) == v;
    if (single) {
      const float f = static_cast<float>(v);
      std::uint32_t bits;
      std::memcpy(&bits, &f, sizeof bits);
      out_.push_back(static_cast<char>(cbor_ ? 0xFA : 0xCA));
      Bytes(bits, 4);
    } else {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      out_.push_back(static_cast<char>(cbor_ ? 0xFB : 0xCB));
      Bytes(bits, 8);
    }
  }

  // v's low `width` bytes, big-endian, in one append.
  void Bytes(std::uint64_t v, int width) {
    char buf[8];
    for (int b = 0; b < width; ++b) buf[b] = static_cast<char>((v >> (8 * (width - 1 - b))) & 0xFF);
    out_.append(buf, static_cast<std::size_t>(width));
  }

  bool cbor_;
  std::string& out_;
  nlohmann::detail::binary_writer<Json, char> writer_;
};

}  // namespace

Json ParseDocument(std::string_view bytes, BodyFormat format, std::size_t max_depth) {
  DocumentBuilder builder(max_depth, /*binary=*/format != BodyFormat::kJson);
  switch (format) {
    case BodyFormat::kJson: {
      // The plain reader first; for text it does not read, nlohmann's
      // parser, from the start, with a new tree.
      if (internal::PlainJsonReader<DocumentBuilder>(bytes, &builder).Read()) break;
      DocumentBuilder again(max_depth, /*binary=*/false);
      Json::sax_parse(bytes, &again);
      return again.Take();
    }
    case BodyFormat::kCbor: {
      // Likewise for CBOR: the plain reader, else nlohmann's from the start.
      if (internal::PlainCborReader<DocumentBuilder>(bytes, &builder).Read()) break;
      DocumentBuilder again(max_depth, /*binary=*/true);
      Json::sax_parse(bytes, &again, Json::input_format_t::cbor);
      return again.Take();
    }
    case BodyFormat::kMessagePack:
      Json::sax_parse(bytes, &builder, Json::input_format_t::msgpack);
      break;
  }
  return builder.Take();
}

namespace {

// The media type of one element of a header list, lower case, without its
// parameters or surrounding blanks.
std::string MediaRange(std::string_view item) {
  item = item.substr(0, item.find(';'));
  const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
  std::string out = b == std::string_view::npos ? "" : std::string(item.substr(b, e - b + 1));
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<BodyFormat> FormatNamed(const std::string& media) {
  if (media == "application/cbor") return BodyFormat::kCbor;
  if (media == "application/msgpack" || media == "application/x-msgpack" ||
      media == "application/vnd.msgpack") {
    return BodyFormat::kMessagePack;
  }
  if (media == "application/json" || media == "application/*" || media == "*/*") {
    return BodyFormat::kJson;
  }
  return std::nullopt;
}

}  // namespace

BodyFormat FormatOfContentType(std::string_view content_type) {
  return FormatNamed(MediaRange(content_type)).value_or(BodyFormat::kJson);
}

bool IsRawPoints(std::string_view content_type) {
  return MediaRange(content_type) == "application/octet-stream";
}

std::vector<std::string_view> HeaderItems(std::string_view header) {
  std::vector<std::string_view> items;
  for (std::size_t at = 0; at <= header.size();) {
    const std::size_t comma = std::min(header.find(',', at), header.size());
    const std::string_view item = header.substr(at, comma - at);
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b != std::string_view::npos) items.push_back(item.substr(b, e - b + 1));
    at = comma + 1;
  }
  return items;
}

BodyFormat FormatOfAccept(std::string_view accept) {
  for (const std::string_view item : HeaderItems(accept)) {
    if (auto format = FormatNamed(MediaRange(item))) return *format;
  }
  return BodyFormat::kJson;
}

namespace {

// Per format, in BodyFormat's order: its media type and its name.
struct FormatNames {
  const char* media;
  const char* name;
};
constexpr FormatNames kFormatNames[] = {
    {"application/json", "JSON"},
    {"application/cbor", "CBOR"},
    {"application/msgpack", "MessagePack"},
};

}  // namespace

const char* MediaType(BodyFormat format) { return kFormatNames[static_cast<int>(format)].media; }

const char* FormatName(BodyFormat format) { return kFormatNames[static_cast<int>(format)].name; }

std::string EncodeDocument(const Json& document, BodyFormat format) {
  std::string out;
  switch (format) {
    case BodyFormat::kJson:
      Write(document, out);
      break;
    case BodyFormat::kCbor:
    case BodyFormat::kMessagePack:
      BinaryWriter(format, out).Write(document);
      break;
  }
  return out;
}

bool IsPackedPoints(const Json& j) {
  return j.is_binary() && j.get_binary().has_subtype() && j.get_binary().subtype() == kPackedPoints;
}

namespace {
// The field-th 64-bit word of a packed value (its header; a list's offsets).
std::uint64_t HeaderField(const Json& j, std::size_t field) {
  std::uint64_t v;
  std::memcpy(&v, j.get_binary().data() + field * sizeof v, sizeof v);
  return v;
}
}  // namespace

std::size_t PackedPointCount(const Json& j) { return static_cast<std::size_t>(HeaderField(j, 0)); }

int PackedPointDimension(const Json& j) { return static_cast<int>(HeaderField(j, 1)); }

double PackedCoordinate(const Json& j, std::size_t i, int k) {
  double v;
  const std::size_t at = PackedPointDimension(j) * i + k;
  std::memcpy(&v, j.get_binary().data() + kHeader + at * sizeof v, sizeof v);
  return v;
}

bool PackedIsInteger(const Json& j, std::size_t i, int k) {
  const std::size_t d = PackedPointDimension(j), bit = d * i + k;
  const std::uint8_t* bits =
      j.get_binary().data() + kHeader + d * PackedPointCount(j) * sizeof(double);
  return (bits[bit / 8] >> (bit % 8)) & 1;
}

Json PackedPoint(const Json& j, std::size_t i) {
  Json point = Json::array();
  for (int k = 0; k < PackedPointDimension(j); ++k) {
    point.push_back(PointPacker::NumberValue(PackedCoordinate(j, i, k), PackedIsInteger(j, i, k)));
  }
  return point;
}

Json PackPoints(const void* coordinates, std::size_t count, int dimension) {
  const std::size_t values = count * static_cast<std::size_t>(dimension);
  std::vector<std::uint8_t> bytes(kHeader + values * sizeof(double) + (values + 7) / 8, 0);
  const std::uint64_t header[2] = {count, static_cast<std::uint64_t>(dimension)};
  std::memcpy(bytes.data(), header, kHeader);
  if (values > 0) std::memcpy(bytes.data() + kHeader, coordinates, values * sizeof(double));
  return Json::binary(std::move(bytes), kPackedPoints);
}

Json PackIndexLists(const std::vector<std::vector<int>>& lists) {
  std::size_t total = 0;
  for (const auto& l : lists) total += l.size();
  const std::size_t n = lists.size();
  std::vector<std::uint64_t> offsets(n + 2);
  offsets[0] = n;
  std::vector<std::int32_t> indices;
  indices.reserve(total);
  for (std::size_t i = 0; i < n; ++i) {
    offsets[1 + i] = indices.size();
    indices.insert(indices.end(), lists[i].begin(), lists[i].end());
  }
  offsets[1 + n] = indices.size();
  const std::size_t head = offsets.size() * sizeof(std::uint64_t);
  std::vector<std::uint8_t> bytes(head + indices.size() * sizeof(std::int32_t));
  std::memcpy(bytes.data(), offsets.data(), head);
  if (!indices.empty()) {
    std::memcpy(bytes.data() + head, indices.data(), indices.size() * sizeof(std::int32_t));
  }
  return Json::binary(std::move(bytes), kPackedIndexLists);
}

bool IsPackedIndexLists(const Json& j) {
  return j.is_binary() && j.get_binary().has_subtype() &&
         j.get_binary().subtype() == kPackedIndexLists;
}

std::size_t PackedListCount(const Json& j) { return static_cast<std::size_t>(HeaderField(j, 0)); }

std::size_t PackedListSize(const Json& j, std::size_t i) {
  return static_cast<std::size_t>(HeaderField(j, 2 + i) - HeaderField(j, 1 + i));
}

int PackedListIndex(const Json& j, std::size_t i, std::size_t k) {
  const std::size_t n = PackedListCount(j);
  std::int32_t v;
  std::memcpy(&v,
              j.get_binary().data() + sizeof(std::uint64_t) * (n + 2) +
                  sizeof(std::int32_t) * (HeaderField(j, 1 + i) + k),
              sizeof v);
  return v;
}

std::string DumpDocument(const Json& j) {
  std::string out;
  Write(j, out);
  return out;
}

}  // namespace cspace::server
