// File helpers every host test suite uses: paths in the source tree, and whole-file writes and reads.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace vertebra::test {

// A path below the source tree (VERTEBRA_SOURCE_DIR is defined by the suite's CMakeLists).
inline std::string source_path(const std::string& relative) { return std::string(VERTEBRA_SOURCE_DIR) + "/" + relative; }

inline std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The whole file, or "" when it cannot be read.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace vertebra::test
