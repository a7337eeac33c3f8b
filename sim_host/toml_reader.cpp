#include "sim_host/toml_reader.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace vertebra::sim {
namespace {

std::string_view type_name(toml::node_type type) {
  switch (type) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

// toml++'s description quotes the input it stopped at, which may hold a newline or another control character:
// written as an escape, so the message stays one line that starts with file:line:column (found by
// fuzz_robot_toml: "expected 'nan', saw 'n" followed by the input's newline).
std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

std::string format_number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

}  // namespace

Result<std::shared_ptr<const toml::table>> parse_toml_file(const std::string& file) {
  std::ifstream probe(file);
  if (!probe) return Error{format_config_error({file, 0, 0}, "", "cannot open the file for reading")};
  try {
    return std::make_shared<const toml::table>(toml::parse_file(file));
  } catch (const toml::parse_error& error) {
    return Error{format_config_error(position_of(error.source(), file), "",
                                     "TOML syntax error: " + printable(error.description()))};
  }
}

SourcePosition position_of(const toml::source_region& region, std::string_view file) {
  return {std::string(file), static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

TableReader::TableReader(const toml::table* table, std::string_view file, std::string prefix, ConfigErrors& errors)
    : table_(table), file_(file), prefix_(std::move(prefix)), errors_(errors) {}

bool TableReader::has(std::string_view key) const { return table_ != nullptr && table_->contains(key); }

std::string TableReader::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

SourcePosition TableReader::where(std::string_view key) const {
  if (table_ != nullptr) {
    if (const toml::node* node = table_->get(key)) return position_of(node->source(), file_);
    return position_of(table_->source(), file_);
  }
  return {file_, 0, 0};
}

const toml::node* TableReader::find(std::string_view key) {
  known_.emplace(key);
  return table_ == nullptr ? nullptr : table_->get(key);
}

void TableReader::wrong_type(std::string_view key, const toml::node& node, std::string_view expected) {
  errors_.add(position_of(node.source(), file_), dotted(key),
              "expected " + std::string(expected) + ", got " + std::string(type_name(node.type())));
}

bool TableReader::number(std::string_view key, double& out, double min, double max, bool min_exclusive) {
  const toml::node* node = find(key);
  if (node == nullptr) return false;
  double value = 0.0;
  if (const auto* f = node->as_floating_point()) {
    value = f->get();
  } else if (const auto* i = node->as_integer()) {
    value = static_cast<double>(i->get());
  } else {
    wrong_type(key, *node, "a number");
    return false;
  }
  const bool below = min_exclusive ? !(value > min) : !(value >= min);
  if (!std::isfinite(value) || below || !(value <= max)) {
    errors_.add(position_of(node->source(), file_), dotted(key),
                format_number(value) + " is out of range " + (min_exclusive ? "(" : "[") + format_number(min) +
                    ", " + format_number(max) + "]");
    return false;
  }
  out = value;
  return true;
}

bool TableReader::integer(std::string_view key, int& out, int min, int max) {
  const toml::node* node = find(key);
  if (node == nullptr) return false;
  const auto* i = node->as_integer();
  if (i == nullptr) {
    wrong_type(key, *node, "an integer");
    return false;
  }
  const std::int64_t value = i->get();
  if (value < min || value > max) {
    errors_.add(position_of(node->source(), file_), dotted(key),
                std::to_string(value) + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) +
                    "]");
    return false;
  }
  out = static_cast<int>(value);
  return true;
}

bool TableReader::boolean(std::string_view key, bool& out) {
  const toml::node* node = find(key);
  if (node == nullptr) return false;
  const auto* b = node->as_boolean();
  if (b == nullptr) {
    wrong_type(key, *node, "a boolean");
    return false;
  }
  out = b->get();
  return true;
}

const toml::value<std::string>* TableReader::string_value(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  const auto* s = node->as_string();
  if (s == nullptr) wrong_type(key, *node, "a string");
  return s;
}

bool TableReader::choice(std::string_view key, std::string& out, std::initializer_list<std::string_view> choices) {
  const auto* s = string_value(key);
  if (s == nullptr) return false;
  for (std::string_view allowed : choices) {
    if (s->get() == allowed) {
      out = s->get();
      return true;
    }
  }
  std::string list;
  for (std::string_view allowed : choices) {
    if (!list.empty()) list += ", ";
    list += '"';
    list += allowed;
    list += '"';
  }
  errors_.add(position_of(s->source(), file_), dotted(key), "\"" + s->get() + "\" is not one of " + list);
  return false;
}

const toml::table* TableReader::table(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  const auto* t = node->as_table();
  if (t == nullptr) wrong_type(key, *node, "a table");
  return t;
}

bool TableReader::name(std::string_view key, std::string& out) {
  const auto* s = string_value(key);
  if (s == nullptr) return false;
  const std::string& text = s->get();
  bool ok = !text.empty() && text.size() <= 32 && text.front() >= 'a' && text.front() <= 'z' &&
            !(text.back() >= '0' && text.back() <= '9');
  for (char c : text) ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-');
  if (!ok) {
    errors_.add(position_of(s->source(), file_), dotted(key),
                "\"" + printable(text) +
                    "\" is not a name: a lower-case letter, then lower-case letters, digits, '_' or '-', not ending "
                    "in a digit, at most 32 characters");
    return false;
  }
  out = text;
  return true;
}

bool TableReader::is_boolean(std::string_view key) const {
  const toml::node* node = table_ == nullptr ? nullptr : table_->get(key);
  return node != nullptr && node->is_boolean();
}

const toml::array* TableReader::table_array(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  const auto* a = node->as_array();
  if (a == nullptr || !a->is_array_of_tables()) {
    wrong_type(key, *node, "an array of tables ([[" + dotted(key) + "]])");
    return nullptr;
  }
  return a;
}

void TableReader::reserve(std::string_view key) { known_.emplace(key); }

void TableReader::finish() {
  if (table_ == nullptr) return;
  for (auto&& [key, node] : *table_) {
    if (known_.find(key.str()) != known_.end()) continue;
    errors_.add(position_of(key.source(), file_), dotted(key.str()), "unknown key");
  }
}

}  // namespace vertebra::sim
