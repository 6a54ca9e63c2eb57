#pragma once
// Internal: a fast reader for the JSON text geometry comes in, feeding the
// same SAX interface as nlohmann's parser (issue 14: the lexer and strtod
// took four fifths of a large body's handling). It reads only plain
// documents: strings of printable ASCII without escapes, and numbers whose
// value needs no more care than std::from_chars gives it. On anything else
// (an escape, a byte past ASCII, a syntax error, a float that overflows or
// underflows) it stops and says so, having told the
// handler of part of the document, and the caller parses the whole text
// again with nlohmann's parser: its tree and its error messages are the
// reference, and this reader never has to reproduce them. On a plain
// document it makes the same calls, in the same order, with the same values
// (from_chars and strtod both round correctly; an integer is int64 when
// negative and uint64 otherwise, as nlohmann's lexer has it).

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace cspace::server::internal {

template <class Sax>
class PlainJsonReader {
 public:
  PlainJsonReader(std::string_view text, Sax* sax)
      : p_(text.data()), end_(p_ + text.size()), sax_(sax) {}

  // True when the text was one plain JSON value, every call made; false
  // when the reader stopped (the handler may have had some calls).
  // Exceptions of the handler propagate.
  bool Read() {
    // The open containers: true for an object. Iterative: no recursion,
    // however deep the text (the handler refuses depth).
    std::vector<bool> open;
    for (;;) {
      SkipBlank();
      if (p_ == end_) return false;
      // A value.
      const char c = *p_;
      if (c == '{' || c == '[') {
        const bool object = c == '{';
        ++p_;
        const std::size_t unknown = static_cast<std::size_t>(-1);  // JSON states no sizes
        if (!(object ? sax_->start_object(unknown) : sax_->start_array(unknown))) return false;
        SkipBlank();
        if (p_ != end_ && *p_ == (object ? '}' : ']')) {
          ++p_;
          if (!(object ? sax_->end_object() : sax_->end_array())) return false;
        } else {
          open.push_back(object);
          if (object && !Key()) return false;
          continue;
        }
      } else if (c == '"') {
        if (!String(&text_) || !sax_->string(text_)) return false;
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        if (!Number()) return false;
      } else if (Literal("true")) {
        if (!sax_->boolean(true)) return false;
      } else if (Literal("false")) {
        if (!sax_->boolean(false)) return false;
      } else if (Literal("null")) {
        if (!sax_->null()) return false;
      } else {
        return false;
      }
      // After a value: a separator, or the ends of containers.
      for (;;) {
        SkipBlank();
        if (open.empty()) return p_ == end_;
        if (p_ == end_) return false;
        const bool object = open.back();
        if (*p_ == ',') {
          ++p_;
          if (object && !Key()) return false;
          break;
        }
        if (*p_ != (object ? '}' : ']')) return false;
        ++p_;
        open.pop_back();
        if (!(object ? sax_->end_object() : sax_->end_array())) return false;
      }
    }
  }

 private:
  void SkipBlank() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }

  bool Literal(std::string_view word) {
    if (static_cast<std::size_t>(end_ - p_) < word.size() ||
        std::string_view(p_, word.size()) != word) {
      return false;
    }
    p_ += word.size();
    return true;
  }

  // A member's key and its colon.
  bool Key() {
    SkipBlank();
    if (p_ == end_ || *p_ != '"' || !String(&text_) || !sax_->key(text_)) return false;
    SkipBlank();
    if (p_ == end_ || *p_ != ':') return false;
    ++p_;
    return true;
  }

  // A string of printable ASCII without escapes, from its opening quote.
  bool String(std::string* out) {
    const char* begin = ++p_;
    while (p_ != end_) {
      const auto b = static_cast<unsigned char>(*p_);
      if (b == '"') {
        out->assign(begin, p_);
        ++p_;
        return true;
      }
      if (b < 0x20 || b >= 0x80 || b == '\\') return false;
      ++p_;
    }
    return false;
  }

  // RFC 8259's number: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
  bool Number() {
    const char* begin = p_;
    if (*p_ == '-') ++p_;
    if (p_ == end_) return false;
    if (*p_ == '0') {
      ++p_;
    } else if (!Digits()) {
      return false;
    }
    bool integer = true;
    if (p_ != end_ && *p_ == '.') {
      ++p_;
      integer = false;
      if (!Digits()) return false;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      integer = false;
      if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (!Digits()) return false;
    }
    if (integer) {
      // As nlohmann's lexer: int64 when negative, uint64 otherwise, and a
      // float when the integer does not fit.
      std::from_chars_result r;
      if (*begin == '-') {
        std::int64_t v;
        r = std::from_chars(begin, p_, v);
        if (r.ec == std::errc() && r.ptr == p_) return sax_->number_integer(v);
      } else {
        std::uint64_t v;
        r = std::from_chars(begin, p_, v);
        if (r.ec == std::errc() && r.ptr == p_) return sax_->number_unsigned(v);
      }
      if (r.ec != std::errc::result_out_of_range) return false;
    }
    double v;
    const auto r = std::from_chars(begin, p_, v);
    // Out of range (overflow, or underflow to a subnormal or zero, which
    // from_chars and strtod may report differently) is left to nlohmann.
    if (r.ec != std::errc() || r.ptr != p_) return false;
    return sax_->number_float(v, no_text_);
  }

  bool Digits() {
    const char* begin = p_;
    while (p_ != end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    return p_ != begin;
  }

  const char* p_;
  const char* end_;
  Sax* sax_;
  std::string text_;           // the last string or key read
  const std::string no_text_;  // number_float's text: not kept
};

}  // namespace cspace::server::internal
