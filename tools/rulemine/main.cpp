// rulemine: learns probabilistic laws of form (0) from a CSV of samples with the module's own rule engine.
// Exit status: 0 on success, 2 on bad input or bad options (with a message naming the line and column).
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <string>

#include "tools/rulemine/csv.hpp"
#include "tools/rulemine/generate.hpp"
#include "tools/rulemine/mine.hpp"
#include "sim_host/cli/numbers.hpp"

namespace {

constexpr int kBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace vertebra::core;
  using namespace vertebra::core::mine;

  CLI::App app{"rulemine: learn the probabilistic laws (rules of form (0)) in a CSV of samples\n"
               "CSV header: neuron,x1,...,xk,y,r (neuron from 1, levels and output from 0, empty = absent)"};
  std::string file;
  MineOptions options;
  std::string test = "welch";
  bool json = false;
  std::uint64_t seed = 1;
  std::uint32_t generate = 0;
  unsigned d0 = options.d0;
  unsigned d_max = options.d_max;
  app.add_option("FILE", file, "sample CSV, - for standard input");
  app.add_option("--alpha", options.alpha, "significance level of each one-sided comparison")
      ->check(vertebra::cli_checks::finite_range(1e-6, 0.5))
      ->capture_default_str();
  app.add_option("--min-support", options.min_support, "samples required in R and in S\\R")
      ->check(vertebra::cli_checks::finite_range(2, 65535))
      ->capture_default_str();
  app.add_option("--d0", d0, "brute-force depth: rules shorter than d0 are refined whatever their status")
      ->check(vertebra::cli_checks::finite_range(1u, static_cast<unsigned>(MineCapacity::kPremise)))
      ->capture_default_str();
  app.add_option("--dmax", d_max, "longest premise, Y included")
      ->check(vertebra::cli_checks::finite_range(1u, static_cast<unsigned>(MineCapacity::kPremise)))
      ->capture_default_str();
  app.add_option("--window", options.window, "samples learnt from: the last N rows (0 = all)")
      ->check(vertebra::cli_checks::finite_range(0u, static_cast<unsigned>(MineCapacity::kWindow)))
      ->capture_default_str();
  app.add_option("--test", test, "law test: welch (t-test on means) or fisher (exact, reward above the mean)")
      ->check(CLI::IsMember({"welch", "fisher"}))
      ->capture_default_str();
  app.add_option("--max-slices", options.max_slices, "stop the search after this many slices")
      ->check(vertebra::cli_checks::finite_range(1u, 100000000u))
      ->capture_default_str();
  app.add_option("--digits", options.digits, "decimals of r in the text output")
      ->check(vertebra::cli_checks::finite_range(0, 9))
      ->capture_default_str();
  app.add_flag("--json", json, "machine-readable output");
  app.add_option("--seed", seed, "seed of the --generate dataset (the search itself is deterministic)")
      ->check(vertebra::cli_checks::unsigned_integer())
      ->capture_default_str();
  app.add_option("--generate", generate, "write N samples of the planted demo world as CSV and exit")
      ->check(vertebra::cli_checks::finite_range(1u, 10000000u));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rulemine: " << e.what() << "\n" << "run 'rulemine --help' for the options\n";
    return kBadInput;
  }

  if (generate > 0) {
    write_planted_csv(std::cout, generate, seed);
    return std::cout.good() ? 0 : 1;
  }
  if (file.empty()) {
    std::cerr << "rulemine: no input FILE (use - for standard input)\n";
    return kBadInput;
  }
  if (d0 > d_max) {
    std::cerr << "rulemine: --d0 " << d0 << " is above --dmax " << d_max << "\n";
    return kBadInput;
  }
  options.d0 = static_cast<std::uint8_t>(d0);
  options.d_max = static_cast<std::uint8_t>(d_max);
  options.test = test == "fisher" ? TestKind::kFisher : TestKind::kWelch;

  Dataset data;
  ParseError error;
  bool parsed = false;
  const std::string source = file == "-" ? "<stdin>" : file;
  if (file == "-") {
    parsed = parse_samples(std::cin, data, error);
  } else {
    std::ifstream in(file);
    if (!in) {
      std::cerr << "rulemine: cannot open " << file << "\n";
      return kBadInput;
    }
    parsed = parse_samples(in, data, error);
  }
  if (!parsed) {
    std::cerr << "rulemine: " << error.describe(source) << "\n";
    return kBadInput;
  }

  MineResult result;
  MineError problem;
  if (!mine_laws(data, options, result, problem)) {
    std::cerr << "rulemine: " << problem.describe(source) << "\n";
    return kBadInput;
  }
  std::cerr << "rulemine: " << result.samples << " samples, " << static_cast<int>(result.neurons)
            << " neurons, window " << result.window << "; reward scale " << result.scale
            << " per raw unit; " << result.slices << " slices, " << result.counters.generator_cycles
            << " generator cycles, " << (result.converged ? "converged" : "NOT converged (raise --max-slices)")
            << "; " << result.laws.size() << " laws\n";
  if (json) {
    write_json(std::cout, result, options);
  } else {
    write_text(std::cout, result);
  }
  return std::cout.good() ? 0 : 1;
}
