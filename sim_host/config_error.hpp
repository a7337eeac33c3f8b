// One way of reporting configuration mistakes, shared by every parser of a Vertebra TOML file (the robot
// parser here, the learner's [learner]/[neurons] parser): "FILE:LINE:COLUMN: key 'table.key': what is wrong".
// The parsers collect every mistake of a file before giving up, so a person fixes them in one pass.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vertebra::sim {

struct SourcePosition {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown (the message then names the file only)
  int column = 0;  // 1-based; 0 when unknown
};

// "FILE:LINE:COLUMN: key 'KEY': MESSAGE"; without a key: "FILE:LINE:COLUMN: MESSAGE".
std::string format_config_error(const SourcePosition& where, std::string_view key, std::string_view message);

class ConfigErrors {
 public:
  void add(const SourcePosition& where, std::string_view key, std::string_view message);
  void add(std::string message);
  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  // Every message, one per line.
  std::string joined() const;

 private:
  std::vector<std::string> messages_;
};

}  // namespace vertebra::sim
