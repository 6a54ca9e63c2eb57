#pragma once
// Internal: a fast reader for CBOR bodies (RFC 8949), feeding the same SAX
// interface as nlohmann's CBOR reader, as plain_json_reader.h does for JSON
// text (issue 14: nlohmann's reader took half of a 150 KB polygon body's
// time). It reads only definite-length arrays and maps with text-string
// keys, text strings, integers that fit int64 or uint64, float32 and
// float64, booleans and null. On anything else (indefinite lengths, byte
// strings, tags, half floats, other simple values, a truncated body,
// trailing bytes) it stops and says so, having told the handler of part of
// the body, and the caller parses the whole body again with nlohmann's
// reader, whose trees and errors stay the reference. On the bodies it reads
// it makes the calls nlohmann's reader makes, in the same order, with the
// same values.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace cspace::server::internal {

template <class Sax>
class PlainCborReader {
 public:
  PlainCborReader(std::string_view bytes, Sax* sax)
      : p_(reinterpret_cast<const unsigned char*>(bytes.data())),
        end_(p_ + bytes.size()),
        sax_(sax) {}

  // True when the body was one such CBOR value, every call made; false when
  // the reader stopped. Exceptions of the handler propagate.
  bool Read() {
    struct Open {
      std::uint64_t left;  // items (of a map: pairs) still to come
      bool map;
    };
    std::vector<Open> open;  // iterative: no recursion however deep
    for (;;) {
      if (!open.empty() && open.back().map && key_due_) {
        if (!Text(&text_) || !sax_->key(text_)) return false;
        key_due_ = false;
      }
      if (p_ == end_) return false;
      const unsigned char initial = *p_++;
      const int major = initial >> 5, info = initial & 31;
      std::uint64_t arg = 0;
      if (major != 7 && !Argument(info, &arg)) return false;
      switch (major) {
        case 0:
          if (!sax_->number_unsigned(arg)) return false;
          break;
        case 1:
          if (arg > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
            return false;
          }
          if (!sax_->number_integer(-1 - static_cast<std::int64_t>(arg))) return false;
          break;
        case 3:
          if (!Bytes(arg, &text_) || !sax_->string(text_)) return false;
          break;
        case 4:
        case 5: {
          const bool map = major == 5;
          if (arg > std::numeric_limits<std::size_t>::max()) return false;
          const auto len = static_cast<std::size_t>(arg);
          if (!(map ? sax_->start_object(len) : sax_->start_array(len))) return false;
          if (arg > 0) {
            open.push_back({arg, map});
            key_due_ = map;
            continue;  // its first item
          }
          if (!(map ? sax_->end_object() : sax_->end_array())) return false;
          break;
        }
        case 7:
          if (!Simple(info)) return false;
          break;
        default:  // byte strings, tags
          return false;
      }
      // A value is complete: count it in its container, closing those it
      // completes (each is then a complete value of its own container).
      for (;;) {
        if (open.empty()) return p_ == end_;
        Open& top = open.back();
        if (--top.left > 0) {
          key_due_ = top.map;
          break;
        }
        const bool map = top.map;
        open.pop_back();
        if (!(map ? sax_->end_object() : sax_->end_array())) return false;
      }
    }
  }

 private:
  // The argument of an initial byte's additional information: the value
  // itself below 24, then 1, 2, 4 or 8 bytes, big-endian; not 28-31
  // (reserved, indefinite length).
  bool Argument(int info, std::uint64_t* out) {
    if (info < 24) {
      *out = static_cast<std::uint64_t>(info);
      return true;
    }
    if (info > 27) return false;
    const std::size_t width = std::size_t{1} << (info - 24);
    if (static_cast<std::size_t>(end_ - p_) < width) return false;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < width; ++i) v = (v << 8) | p_[i];
    p_ += width;
    *out = v;
    return true;
  }

  bool Bytes(std::uint64_t n, std::string* out) {
    if (n > static_cast<std::uint64_t>(end_ - p_)) return false;
    out->assign(reinterpret_cast<const char*>(p_), static_cast<std::size_t>(n));
    p_ += n;
    return true;
  }

  // A map key: a definite-length text string.
  bool Text(std::string* out) {
    if (p_ == end_ || (*p_ >> 5) != 3) return false;
    const int info = *p_++ & 31;
    std::uint64_t n = 0;
    return Argument(info, &n) && Bytes(n, out);
  }

  // false (20), true (21), null (22), float32 (26), float64 (27).
  bool Simple(int info) {
    switch (info) {
      case 20:
        return sax_->boolean(false);
      case 21:
        return sax_->boolean(true);
      case 22:
        return sax_->null();
      case 26:
      case 27: {
        std::uint64_t bits = 0;
        if (!Argument(info, &bits)) return false;
        double v;
        if (info == 26) {
          const auto b32 = static_cast<std::uint32_t>(bits);
          float f;
          std::memcpy(&f, &b32, sizeof f);
          v = static_cast<double>(f);
        } else {
          std::memcpy(&v, &bits, sizeof v);
        }
        return sax_->number_float(v, no_text_);
      }
      default:
        return false;
    }
  }

  const unsigned char* p_;
  const unsigned char* end_;
  Sax* sax_;
  bool key_due_ = false;
  std::string text_;
  const std::string no_text_;
};

}  // namespace cspace::server::internal
