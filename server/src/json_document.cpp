#include "json_document.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace cspace::server {
namespace {

// The binary subtype that marks a packed ring. A JSON text has no binary
// values, so nothing else in a parsed document carries it.
constexpr std::uint64_t kPackedRing = 0xC5;
constexpr std::size_t kHeader = sizeof(std::uint64_t);  // the vertex count
// Integers up to 2^53 in magnitude are exact as doubles; larger ones stay
// unpacked. (Compared as integers: converted, 2^53 + 1 would pass.)
constexpr std::int64_t kExactInteger = std::int64_t{1} << 53;

// A ring being packed: [count][x0 y0 x1 y1 ...] as doubles, and one bit per
// coordinate that says it was written as an integer.
class RingPacker {
 public:
  void Start() {
    bytes_.assign(kHeader, 0);
    integer_bits_.clear();
    coordinates_ = 0;
    in_vertex_ = false;
    count_ = 0;
  }
  bool in_vertex() const { return in_vertex_; }
  std::size_t coordinates() const { return coordinates_; }

  // Each returns false when the ring cannot be packed from here on.
  bool BeginVertex() {
    if (in_vertex_) return false;
    in_vertex_ = true;
    coordinates_ = 0;
    return true;
  }
  bool Coordinate(double v, bool integer) {
    if (!in_vertex_ || coordinates_ == 2) return false;
    pending_[coordinates_] = v;
    pending_integer_[coordinates_++] = integer;
    return true;
  }
  bool EndVertex() {
    if (coordinates_ != 2) return false;
    for (int k = 0; k < 2; ++k) {
      const auto* raw = reinterpret_cast<const std::uint8_t*>(&pending_[k]);
      bytes_.insert(bytes_.end(), raw, raw + sizeof(double));
      const std::size_t bit = 2 * count_ + k;
      if (bit % 8 == 0) integer_bits_.push_back(0);
      if (pending_integer_[k]) integer_bits_.back() |= std::uint8_t(1u << (bit % 8));
    }
    ++count_;
    in_vertex_ = false;
    return true;
  }

  Json Finish() {
    const std::uint64_t n = count_;
    std::memcpy(bytes_.data(), &n, kHeader);
    bytes_.insert(bytes_.end(), integer_bits_.begin(), integer_bits_.end());
    return Json::binary(std::move(bytes_), kPackedRing);
  }

  // The vertices so far as parsed arrays; the open vertex's coordinates
  // through pending().
  std::size_t count() const { return count_; }
  Json VertexValue(std::size_t i, int k) const {
    double v;
    std::memcpy(&v, bytes_.data() + kHeader + (2 * i + k) * sizeof(double), sizeof v);
    const std::size_t bit = 2 * i + k;
    return NumberValue(v, (integer_bits_[bit / 8] >> (bit % 8)) & 1);
  }
  Json PendingValue(std::size_t k) const { return NumberValue(pending_[k], pending_integer_[k]); }

  static Json NumberValue(double v, bool integer) {
    return integer ? Json(static_cast<std::int64_t>(v)) : Json(v);
  }

 private:
  std::vector<std::uint8_t> bytes_;
  std::vector<std::uint8_t> integer_bits_;
  std::size_t count_ = 0;
  double pending_[2] = {0, 0};
  bool pending_integer_[2] = {false, false};
  std::size_t coordinates_ = 0;
  bool in_vertex_ = false;
};

// nlohmann's SAX interface, building the tree as its own DOM parser does
// (a stack of open containers; a key's slot receives the next value), with
// rings diverted to the packer.
class DocumentBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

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
    if (packing_ && packer_.Coordinate(v, false)) return true;
    return Unpack() && Value(v);
  }
  bool string(string_t& v) { return Unpack() && Value(std::move(v)); }
  bool binary(binary_t& v) { return Unpack() && Value(Json::binary(std::move(v))); }

  bool start_object(std::size_t) {
    if (!Unpack()) return false;
    Open(Value(Json::value_t::object), false);
    return true;
  }
  bool key(string_t& k) {
    key_is_outer_ = k == "outer";
    key_is_holes_ = k == "holes";
    slot_ = &(*stack_.back())[k];
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    holes_.pop_back();
    return true;
  }

  bool start_array(std::size_t) {
    if (packing_ && packer_.BeginVertex()) return true;
    if (!Unpack()) return false;
    const bool parent_object = !stack_.empty() && stack_.back()->is_object();
    const bool ring = !stack_.empty() && ((parent_object && key_is_outer_) || holes_.back());
    if (ring) {
      packing_ = true;
      packer_.Start();
      return true;
    }
    Open(Value(Json::value_t::array), parent_object && key_is_holes_);
    return true;
  }
  bool end_array() {
    if (packing_) {
      if (packer_.in_vertex()) {
        if (packer_.EndVertex()) return true;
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
  void Open(Json* container, bool holds_rings) {
    stack_.push_back(container);
    holes_.push_back(holds_rings);
  }

  // The ring being packed turned out not to be [[x, y], ...]: it becomes
  // the parsed arrays it would have been, left open where the parser is.
  bool Unpack() {
    if (!packing_) return true;
    packing_ = false;
    Json* ring = Value(Json::value_t::array);
    auto& vertices = ring->get_ref<Json::array_t&>();
    for (std::size_t i = 0; i < packer_.count(); ++i) {
      vertices.push_back(Json::array({packer_.VertexValue(i, 0), packer_.VertexValue(i, 1)}));
    }
    Open(ring, false);
    if (packer_.in_vertex()) {
      Json* vertex = Value(Json::value_t::array);
      for (std::size_t k = 0; k < packer_.coordinates(); ++k) {
        vertex->push_back(packer_.PendingValue(k));
      }
      Open(vertex, false);
    }
    return true;
  }

  Json root_;
  std::vector<Json*> stack_;
  std::vector<bool> holes_;  // per open container: an array of rings ("holes")
  Json* slot_ = nullptr;
  bool key_is_outer_ = false, key_is_holes_ = false;
  bool packing_ = false;
  RingPacker packer_;
};

bool HoldsPackedRing(const Json& j) {
  if (IsPackedRing(j)) return true;
  if (!j.is_structured()) return false;
  for (const Json& e : j) {
    if (HoldsPackedRing(e)) return true;
  }
  return false;
}

// As Json::dump writes a number (its float printer appends ".0" to an
// integral value), so a packed ring dumps to the same text as the parsed one:
// the document's cache keys and stored text do not depend on packing.
void AppendNumber(std::string& out, double v, bool integer) {
  char buf[64];
  char* end = integer ? std::to_chars(buf, buf + sizeof buf, static_cast<std::int64_t>(v)).ptr
                      : nlohmann::detail::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<std::size_t>(end - buf));
}

void Dump(const Json& j, std::string& out) {
  if (IsPackedRing(j)) {
    const auto& bytes = j.get_binary();
    const std::size_t n = PackedRingSize(j);
    const std::uint8_t* bits = bytes.data() + kHeader + 2 * n * sizeof(double);
    out.push_back('[');
    for (std::size_t i = 0; i < n; ++i) {
      const geometry::Point2 p = PackedRingVertex(j, i);
      out.append(i == 0 ? "[" : ",[");
      AppendNumber(out, p.x, (bits[(2 * i) / 8] >> ((2 * i) % 8)) & 1);
      out.push_back(',');
      AppendNumber(out, p.y, (bits[(2 * i + 1) / 8] >> ((2 * i + 1) % 8)) & 1);
      out.push_back(']');
    }
    out.push_back(']');
  } else if (!HoldsPackedRing(j)) {
    out.append(j.dump());
  } else if (j.is_object()) {
    out.push_back('{');
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it != j.begin()) out.push_back(',');
      out.append(Json(it.key()).dump()).push_back(':');
      Dump(it.value(), out);
    }
    out.push_back('}');
  } else {
    out.push_back('[');
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i > 0) out.push_back(',');
      Dump(j[i], out);
    }
    out.push_back(']');
  }
}

}  // namespace

Json ParseDocument(std::string_view text) {
  DocumentBuilder builder;
  Json::sax_parse(text, &builder);
  return builder.Take();
}

bool IsPackedRing(const Json& j) {
  return j.is_binary() && j.get_binary().has_subtype() && j.get_binary().subtype() == kPackedRing;
}

std::size_t PackedRingSize(const Json& j) {
  std::uint64_t n;
  std::memcpy(&n, j.get_binary().data(), kHeader);
  return static_cast<std::size_t>(n);
}

geometry::Point2 PackedRingVertex(const Json& j, std::size_t i) {
  double xy[2];
  std::memcpy(xy, j.get_binary().data() + kHeader + 2 * i * sizeof(double), sizeof xy);
  return {xy[0], xy[1]};
}

std::string DumpDocument(const Json& j) {
  std::string out;
  Dump(j, out);
  return out;
}

}  // namespace cspace::server
