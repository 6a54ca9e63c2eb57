#pragma once
// Test data files read whole.

#include <fstream>
#include <sstream>
#include <string>

namespace cspace::testing {

// The bytes of the file at `path` (empty when it cannot be read).
inline std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace cspace::testing
