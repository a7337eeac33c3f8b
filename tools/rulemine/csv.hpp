// The sample CSV rulemine reads: header `neuron,x1,...,xk,y,r`, one sample per line; neuron from 1, input
// levels and the output from 0, an empty input cell = an absent input, r a real number. Blank lines and lines
// starting with '#' are skipped. Every error names its line and column.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "firmware/core/capacity.hpp"
#include "firmware/core/sample.hpp"

namespace vertebra::core::mine {

inline constexpr std::size_t kMaxInputs = MineCapacity::kInputs;
inline constexpr unsigned kMaxNeuron = MineCapacity::kNeurons;       // neurons 1..kMaxNeuron
inline constexpr unsigned kMaxLevel = MineCapacity::kLevels - 1;     // levels 0..kMaxLevel
inline constexpr unsigned kMaxOutput = MineCapacity::kOutputs - 1;   // outputs 0..kMaxOutput

struct Row {
  std::uint8_t neuron = 0;  // 0-based
  std::array<std::uint8_t, kMaxInputs> levels{};
  std::uint8_t output = 0;
  double reward = 0.0;
  std::size_t line = 0;
};

struct Dataset {
  std::size_t inputs = 0;  // k
  std::vector<Row> rows;
};

struct ParseError {
  std::size_t line = 0;    // 1-based; 0 when not about a line
  std::size_t column = 0;  // 1-based field index; 0 when about the whole line
  std::string message;
  std::string describe(const std::string& source) const;  // "FILE:LINE:COLUMN: message"
};

// Returns false and fills `error` on the first problem.
bool parse_samples(std::istream& in, Dataset& out, ParseError& error);

}  // namespace vertebra::core::mine
