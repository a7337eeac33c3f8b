#include "tools/rulemine/csv.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace vertebra::core::mine {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(trim(line.substr(start)));
      return cells;
    }
    cells.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

bool parse_unsigned(std::string_view cell, unsigned& value) {
  if (cell.empty()) return false;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool parse_real(std::string_view cell, double& value) {
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

std::string ParseError::describe(const std::string& source) const {
  std::string text = source;
  if (line > 0) text += ":" + std::to_string(line);
  if (column > 0) text += ":" + std::to_string(column);
  return text + ": " + message;
}

bool parse_samples(std::istream& in, Dataset& out, ParseError& error) {
  out = Dataset{};
  std::string line;
  std::size_t number = 0;
  std::vector<std::string> names;
  auto fail = [&error](std::size_t at_line, std::size_t column, std::string message) {
    error = ParseError{at_line, column, std::move(message)};
    return false;
  };

  // Header: the first line that is not blank or a comment.
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const std::vector<std::string_view> cells = split(text);
    for (const char* required : {"neuron", "y", "r"}) {
      bool found = false;
      for (std::string_view c : cells) found = found || c == required;
      if (!found) return fail(number, 0, std::string("missing column ") + quoted(required) +
                                             " (the header must be neuron,x1,...,xk,y,r)");
    }
    if (cells.size() - 3 > kMaxInputs) {
      return fail(number, 0, std::to_string(cells.size() - 3) + " input columns; at most " +
                                 std::to_string(kMaxInputs) + " are supported");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string expected;
      if (i == 0) {
        expected = "neuron";
      } else if (i == cells.size() - 2) {
        expected = "y";
      } else if (i == cells.size() - 1) {
        expected = "r";
      } else {
        expected = "x" + std::to_string(i);
      }
      if (cells[i] != expected) {
        return fail(number, i + 1, "header column " + std::to_string(i + 1) + " is " + quoted(cells[i]) +
                                       ", expected " + quoted(expected) + " (neuron,x1,...,xk,y,r)");
      }
      names.push_back(expected);
    }
    out.inputs = cells.size() - 3;
    have_header = true;
    break;
  }
  if (!have_header) return fail(number == 0 ? 1 : number, 0, "empty input: no header neuron,x1,...,xk,y,r");

  const std::size_t columns = out.inputs + 3;
  while (std::getline(in, line)) {
    ++number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const std::vector<std::string_view> cells = split(text);
    if (cells.size() != columns) {
      return fail(number, 0, std::to_string(cells.size()) + " columns, expected " + std::to_string(columns));
    }
    Row row;
    row.line = number;
    row.levels.fill(kAbsent);
    auto where = [&names](std::size_t i) { return " in column " + names[i]; };
    unsigned neuron = 0;
    if (!parse_unsigned(cells[0], neuron)) {
      return fail(number, 1, quoted(cells[0]) + " is not a neuron index" + where(0));
    }
    if (neuron < 1 || neuron > kMaxNeuron) {
      return fail(number, 1, "neuron " + std::to_string(neuron) + " out of range 1.." + std::to_string(kMaxNeuron));
    }
    row.neuron = static_cast<std::uint8_t>(neuron - 1);
    for (std::size_t k = 0; k < out.inputs; ++k) {
      const std::string_view cell = cells[1 + k];
      if (cell.empty()) continue;  // absent input
      unsigned level = 0;
      if (!parse_unsigned(cell, level)) {
        return fail(number, 2 + k, quoted(cell) + " is not a level" + where(1 + k));
      }
      if (level > kMaxLevel) {
        return fail(number, 2 + k, "level " + std::to_string(level) + " out of range 0.." +
                                       std::to_string(kMaxLevel) + where(1 + k));
      }
      row.levels[k] = static_cast<std::uint8_t>(level);
    }
    const std::size_t y_column = columns - 2;
    unsigned output = 0;
    if (!parse_unsigned(cells[y_column], output)) {
      return fail(number, y_column + 1, (cells[y_column].empty() ? std::string("empty output")
                                                                   : quoted(cells[y_column]) + " is not an output") +
                                            where(y_column));
    }
    if (output > kMaxOutput) {
      return fail(number, y_column + 1,
                  "output " + std::to_string(output) + " out of range 0.." + std::to_string(kMaxOutput));
    }
    row.output = static_cast<std::uint8_t>(output);
    if (!parse_real(cells[columns - 1], row.reward)) {
      return fail(number, columns, quoted(cells[columns - 1]) + " is not a finite real number" + where(columns - 1));
    }
    out.rows.push_back(row);
  }
  if (in.bad()) return fail(number, 0, "read error");
  // Named at the last line read (the header, or a blank line after it): a line after it may not exist, as in
  // a file whose header has no newline.
  if (out.rows.empty()) return fail(number, 0, "no samples after the header");
  return true;
}

}  // namespace vertebra::core::mine
