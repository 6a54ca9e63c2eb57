#pragma once
// Base64 (RFC 4648 §4, the standard alphabet): binary files inside JSON
// requests, such as a ROS map's PGM image.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace cspace::server {

// With = padding to a multiple of 4 characters. O(n).
std::string Base64Encode(std::string_view bytes);

// The bytes, or nullopt with *bad_at the index of the first character that
// is not base64 (a character outside the alphabet, padding anywhere but at
// the end, bits left over in the last character, or a length that leaves a
// single character; padding is optional). O(n).
std::optional<std::string> Base64Decode(std::string_view text, std::size_t* bad_at);

}  // namespace cspace::server
