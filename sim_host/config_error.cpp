#include "sim_host/config_error.hpp"

namespace vertebra::sim {

std::string format_config_error(const SourcePosition& where, std::string_view key, std::string_view message) {
  std::string text = where.file;
  if (where.line > 0) {
    text += ':' + std::to_string(where.line);
    if (where.column > 0) text += ':' + std::to_string(where.column);
  }
  text += ": ";
  if (!key.empty()) {
    text += "key '";
    text += key;
    text += "': ";
  }
  text += message;
  return text;
}

void ConfigErrors::add(const SourcePosition& where, std::string_view key, std::string_view message) {
  messages_.push_back(format_config_error(where, key, message));
}

void ConfigErrors::add(std::string message) { messages_.push_back(std::move(message)); }

std::string ConfigErrors::joined() const {
  std::string text;
  for (const std::string& message : messages_) {
    if (!text.empty()) text += '\n';
    text += message;
  }
  return text;
}

}  // namespace vertebra::sim
