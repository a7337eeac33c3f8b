// Shared by the integration tests: the shipped robot files, scratch directories, file and CSV helpers, and one
// in-process learning run.
#pragma once

#include <gtest/gtest.h>

#include "tests/support/files.hpp"
#include "tests/support/scratch.hpp"
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/lockstep/learn_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::lockstep::test {

using vertebra::test::source_path;

inline const std::filesystem::path& scratch_root() {
  static const std::filesystem::path root = vertebra::test::scratch_root_for("integration");
  return root;
}
inline ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new vertebra::test::ScratchCleanup(scratch_root()));

// An empty directory named after the running test (and `sub`, when a test needs several).
inline std::string scratch_dir(const std::string& sub = "") {
  return vertebra::test::test_scratch_dir(scratch_root(), sub, true);
}

using vertebra::test::read_file;
using vertebra::test::write_file;

inline std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

// Rows of a CSV file, the header first.
inline std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : split(read_file(path), '\n')) {
    if (!line.empty()) rows.push_back(split(line, ','));
  }
  return rows;
}

// configs/<name>.toml, or a robot file by its path in the repository ("examples/quadruped/quadruped4.toml").
inline LoadedConfig shipped(const std::string& name) {
  const bool path = name.find('/') != std::string::npos;
  auto loaded = load_robot_config(source_path(path ? name : "configs/" + name + ".toml"));
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  return loaded.ok() ? std::move(loaded.value()) : LoadedConfig{};
}

inline app::RobotProfile profile_of(const LoadedConfig& config) {
  auto profile = load_profile(config);
  EXPECT_TRUE(profile.ok()) << (profile.ok() ? "" : profile.error().message);
  return profile.ok() ? profile.value() : app::RobotProfile{};
}

// A learning run of the shipped robot `name` (as shipped() finds it) into `out`; the summary, or an empty object after a failure.
inline nlohmann::json learn(const std::string& name, double seconds, std::uint64_t seed, const std::string& out,
                            std::vector<ModuleKill> kills = {}, const std::string& images = "",
                            const Mission& mission = {}, FaultOptions faults = {}) {
  const LoadedConfig config = shipped(name);
  LearnOptions options;
  options.seconds = seconds;
  options.seed = seed;
  options.out = out;
  options.trajectory = false;
  options.kills = std::move(kills);
  options.images = images;
  options.mission = mission;
  options.faults = std::move(faults);
  auto summary = run_learn(config, profile_of(config), options);
  EXPECT_TRUE(summary.ok()) << (summary.ok() ? "" : summary.error().message);
  return summary.ok() ? summary.value() : nlohmann::json::object();
}

}  // namespace vertebra::sim::lockstep::test
