// rulemine's engine: the core learner (MineCapacity, all neurons) run over a parsed CSV until the search has
// converged, and the laws it holds then, sorted by premise length and then estimate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/counters.hpp"
#include "firmware/core/premise.hpp"
#include "firmware/core/stats.hpp"
#include "tools/rulemine/csv.hpp"

namespace vertebra::core::mine {

struct MineOptions {
  float alpha = 0.05f;
  std::uint16_t min_support = 5;
  std::uint8_t d0 = 2;
  std::uint8_t d_max = 4;
  TestKind test = TestKind::kWelch;
  std::uint32_t window = 0;             // 0: every sample (up to the capacity, 65,535)
  std::uint32_t max_slices = 1000000;   // bound on the search if it does not converge
  std::uint32_t slice_budget = 65536;   // work units per slice
  int digits = 3;                       // decimals of r in the text form
};

struct MinedLaw {
  Premise<MineCapacity> premise;
  Stats stats;           // raw units
  double estimate = 0;   // mean reward, real units
  double sd = 0;         // standard deviation of the covered rewards, real units
  double p_value = 1;    // largest one-sided p over the sub-rule comparisons
  std::size_t length = 1;
  std::string text;      // the formatter's form
};

struct MineResult {
  double scale = 1.0;            // real reward = raw * scale
  std::size_t samples = 0;       // rows read
  std::size_t window = 0;        // samples learnt from (the last `window` rows)
  std::uint8_t neurons = 0;
  std::int16_t threshold = 0;    // Fisher binarisation: raw reward > threshold is "high" (the window mean)
  bool converged = false;
  std::uint32_t slices = 0;
  Counters counters;
  std::vector<MinedLaw> laws;
};

// The raw-unit scale for rewards whose largest magnitude is max_abs: max |r| maps to 32767 (1 when all are 0).
double choose_scale(double max_abs);

// Why mine_laws() refused: a problem in the data (`data`; `line` names the row when one row is to blame, 0 for
// the file as a whole) or in the options.
struct MineError {
  bool data = false;
  std::size_t line = 0;
  std::string message;
  // "FILE:LINE: message" / "FILE: message" for a data problem, "bad option: message" for an option.
  std::string describe(const std::string& source) const;
};

// Returns false with the problem in `error`.
bool mine_laws(const Dataset& data, const MineOptions& options, MineResult& result, MineError& error);

void write_text(std::ostream& out, const MineResult& result);
void write_json(std::ostream& out, const MineResult& result, const MineOptions& options);

}  // namespace vertebra::core::mine
