// The rulemine sample CSV reader (tools/rulemine/csv.hpp) on arbitrary text, and a short search on whatever
// it accepts: a parse either succeeds with rows that are in range or fails naming a line of the input (and a
// column within that line's fields); the search either runs or reports a data error that names a line that
// holds a sample, or an option error.
// Input: the file's bytes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "tools/rulemine/csv.hpp"
#include "tools/rulemine/mine.hpp"

using namespace vertebra::core::mine;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  std::istringstream in(text);
  Dataset dataset;
  ParseError error;
  if (!parse_samples(in, dataset, error)) {
    if (error.message.empty() || error.line > lines) std::abort();
    if (error.describe("f.csv").rfind("f.csv", 0) != 0) std::abort();
    return 0;
  }
  if (dataset.inputs > kMaxInputs) std::abort();
  for (const Row& r : dataset.rows) {
    if (r.neuron >= kMaxNeuron || r.output > kMaxOutput || r.line == 0 || r.line > lines) std::abort();
    for (std::size_t k = 0; k < dataset.inputs; ++k) {
      if (r.levels[k] > kMaxLevel && r.levels[k] != vertebra::core::kAbsent) std::abort();
    }
  }
  if (dataset.rows.size() > 2000) return 0;  // the search on big inputs is slow and adds nothing here
  MineOptions options;
  options.min_support = 2;
  options.max_slices = 50;
  MineResult result;
  MineError problem;
  if (!mine_laws(dataset, options, result, problem)) {
    if (problem.message.empty()) std::abort();
    if (problem.data && problem.line > lines) std::abort();
  }
  return 0;
}
