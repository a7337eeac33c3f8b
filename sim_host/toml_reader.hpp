// Typed, range-checked reading of one TOML table, with the error style of config_error.hpp. Every key a parser
// asks for (or reserves) is marked as known; finish() reports every other key as unknown, with its position.
// Missing keys keep the caller's default. Reused by the learner's parser for [learner] and [neurons]:
//
//   vertebra::sim::ConfigErrors errors;
//   vertebra::sim::TableReader learner(loaded.table->get_as<toml::table>("learner"), loaded.path, "learner", errors);
//   learner.number("alpha", options.alpha, 0.0, 1.0, /*min_exclusive=*/true);
//   learner.finish();
//   if (!errors.empty()) ... errors.joined() ...
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "sim_host/config_error.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim {

// Parses FILE; a missing file or a syntax error becomes an Error naming the file (and the line for syntax).
Result<std::shared_ptr<const toml::table>> parse_toml_file(const std::string& file);

SourcePosition position_of(const toml::source_region& region, std::string_view file);

class TableReader {
 public:
  // `table` may be null (an optional table that is absent): every read then keeps its default. `prefix` is the
  // table's dotted path ("world"), used in messages; "" for the root table.
  TableReader(const toml::table* table, std::string_view file, std::string prefix, ConfigErrors& errors);

  bool present() const { return table_ != nullptr; }
  bool has(std::string_view key) const;
  // Whether the key is given as a boolean (for a key that may be a boolean or a table).
  bool is_boolean(std::string_view key) const;
  const std::string& file() const { return file_; }

  // A float or an integer in [min, max] (or (min, max] with min_exclusive). Returns true when the key was given
  // and valid.
  bool number(std::string_view key, double& out, double min, double max, bool min_exclusive = false);
  bool integer(std::string_view key, int& out, int min, int max);
  bool boolean(std::string_view key, bool& out);
  // A string that must be one of `choices`.
  bool choice(std::string_view key, std::string& out, std::initializer_list<std::string_view> choices);
  // A name: a lower-case letter, then lower-case letters, digits, '_' or '-', not ending in a digit (a count is
  // appended to it), at most 32 characters.
  bool name(std::string_view key, std::string& out);
  // A sub-table; null when absent or not a table (the latter is reported).
  const toml::table* table(std::string_view key);
  // An array of tables ([[key]] in the file); null when absent or not such an array (the latter is reported).
  const toml::array* table_array(std::string_view key);
  // Accepts the key without looking at it (a table another parser owns).
  void reserve(std::string_view key);
  // Reports every key of the table that was never read or reserved.
  void finish();

  // Position and dotted name of a key, for callers that report cross-key mistakes.
  SourcePosition where(std::string_view key) const;
  std::string dotted(std::string_view key) const;

 private:
  const toml::node* find(std::string_view key);
  // The key's string, or null when absent or not a string (the latter is reported).
  const toml::value<std::string>* string_value(std::string_view key);
  void wrong_type(std::string_view key, const toml::node& node, std::string_view expected);

  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  ConfigErrors& errors_;
  std::set<std::string, std::less<>> known_;
};

}  // namespace vertebra::sim
