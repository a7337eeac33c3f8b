// Shared by the simulator tests: the shipped configs, scratch directories, small file helpers.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_host/robot_config.hpp"

namespace vertebra::sim::test {

inline std::string source_path(const std::string& relative) { return std::string(VERTEBRA_SOURCE_DIR) + "/" + relative; }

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

inline std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace vertebra::sim::test
