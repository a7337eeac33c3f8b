// Shared by the simulator tests: the shipped configs, scratch directories, small file helpers.
#pragma once

#include <gtest/gtest.h>

#include "tests/support/files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_host/robot_config.hpp"

namespace vertebra::sim::test {

using vertebra::test::source_path;

inline RobotConfig shipped(const std::string& name) {
  auto loaded = load_robot_config(source_path("configs/" + name + ".toml"));
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  return loaded.ok() ? loaded->robot : RobotConfig{};
}

// An empty directory named after the running test.
inline std::string scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vertebra_sim_tests" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

using vertebra::test::read_file;
using vertebra::test::write_file;

}  // namespace vertebra::sim::test
