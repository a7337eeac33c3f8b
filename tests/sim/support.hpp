// Shared by the simulator tests: the shipped configs, scratch directories, small file helpers.
#pragma once

#include <gtest/gtest.h>

#include "tests/support/files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_host/gaits.hpp"
#include "sim_host/plant.hpp"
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

// Every joint of `plant` set to `gait`'s targets at the plant's time now.
inline void set_gait_targets(Plant& plant, const Gait& gait) {
  for (int j = 0; j < plant.joint_count(); ++j) {
    const JointAngles t = gait.target(j, plant.time());
    plant.set_targets(j, t.h, t.v);
  }
}

using vertebra::test::read_file;
using vertebra::test::write_file;

}  // namespace vertebra::sim::test
