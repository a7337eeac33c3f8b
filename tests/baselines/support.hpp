// Shared by the baseline tests: the shipped robot files, scratch directories, and one baseline run.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/baselines/runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/robot_config.hpp"
#include "sim_host/turn_credit.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch.hpp"

namespace vertebra::sim::baselines::test {

using vertebra::test::source_path;

inline const std::filesystem::path& scratch_root() {
  static const std::filesystem::path root = vertebra::test::scratch_root_for("baselines");
  return root;
}
inline ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new vertebra::test::ScratchCleanup(scratch_root()));

// A directory named after the running test, not yet created (a run creates its output directory).
inline std::string scratch_dir(const std::string& sub = "") {
  return vertebra::test::test_scratch_dir(scratch_root(), sub, false);
}

// One column of a CSV file with a header row, as numbers.
inline std::vector<double> csv_column(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  std::size_t index = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) index = i;
  }
  std::vector<double> values;
  if (index == header.size()) return values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= index && std::getline(row, cell, ','); ++i) {
    }
    values.push_back(std::stod(cell));
  }
  return values;
}

// The mean of values[from, to).
inline double mean(const std::vector<double>& values, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to && i < values.size(); ++i) sum += values[i];
  return to > from ? sum / static_cast<double>(to - from) : 0.0;
}

// A baseline run of a shipped robot with the default mission (the multiped's turn credit included), the given
// settings ("NAME=VALUE") and budget; the test fails if the run does.
inline nlohmann::json run(const std::string& robot, Method method, const std::vector<std::string>& settings,
                          double seconds, std::uint64_t seed, const std::string& out) {
  auto loaded = load_robot_config(source_path("configs/" + robot + ".toml"));
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  if (!loaded) return {};
  auto profile = lockstep::load_profile(*loaded);
  EXPECT_TRUE(profile.ok());
  if (!profile) return {};
  BaselineSettings s;
  s.method = method;
  for (const std::string& a : settings) {
    auto applied = apply_setting(s, a);
    EXPECT_TRUE(applied.ok()) << a << ": " << (applied.ok() ? "" : applied.error().message);
  }
  BaselineOptions options;
  options.seconds = seconds;
  options.seed = seed;
  options.out = out;
  options.mission.turn_credit_m = default_turn_credit_m(loaded->robot.kind);
  options.mission.turn_credit_heading = default_turn_credit_heading(loaded->robot.kind);
  auto summary = run_baseline(*loaded, *profile, s, options);
  EXPECT_TRUE(summary.ok()) << (summary.ok() ? "" : summary.error().message);
  return summary.ok() ? summary.value() : nlohmann::json{};
}

}  // namespace vertebra::sim::baselines::test
