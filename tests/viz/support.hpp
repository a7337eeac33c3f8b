// Shared by the picture tests: scratch directories, run directories made by `vertebra gait` or written by hand,
// and checks that a file is a PNG or an SVG.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/support/files.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::viz::test {

using vertebra::test::read_file;
using vertebra::test::source_path;
using vertebra::test::write_file;

// An empty directory named after the running test (and `sub`).
inline std::string scratch_dir(const std::string& sub = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "vertebra_viz_tests" /
                              (std::string(info->test_suite_name()) + "." + info->name());
  if (!sub.empty()) dir /= sub;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A scripted snake6 run of `seconds` in `dir` (log.csv, summary.json, trajectory.bin).
inline void make_gait_run(const std::string& dir, double seconds = 2.0) {
  const auto o = vertebra::test::vertebra("gait --robot configs/snake6.toml --seconds " + std::to_string(seconds) +
                                          " --out " + dir + " --overwrite");
  ASSERT_EQ(o.status, 0) << o.output;
}

// A learning run written by hand: the centre of mass goes straight along +x at `speed` m/s for `seconds`
// (period 0.1 s) while the rule counts grow; learning.csv and summary.json as `vertebra learn` writes them.
inline void make_learning_run(const std::string& dir, double speed = 0.2, double seconds = 30.0) {
  std::string log = "t,com_x,com_y,com_z,speed_mps,heading_speed_mps,bearing_rad\n";
  std::string learning = "t,speed_mps,reward,common_rules,specific_rules,random_share\n";
  const int periods = static_cast<int>(seconds / 0.1 + 0.5);
  for (int i = 1; i <= periods; ++i) {
    const double t = 0.1 * i;
    char line[200];
    std::snprintf(line, sizeof line, "%.6f,%.6f,0.000000,0.020000,%.6f,%.6f,0.000000\n", t, speed * t, speed, speed);
    log += line;
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%d,%.6f\n", t, speed, speed, std::min(3.0, t / 5.0), i / 100,
                  i < periods / 2 ? 0.5 : 0.0);
    learning += line;
  }
  write_file(dir, "log.csv", log);
  write_file(dir, "learning.csv", learning);
  write_file(dir, "summary.json",
             R"({"robot": "snake6", "seed": 5, "seconds": 30, "control_period_s": 0.1,
                 "reference_net_speed_mps": 0.56, "goal": {"kind": "direction", "direction": [1.0, 0.0]}})");
}

inline bool is_png(const std::string& path) {
  const std::string bytes = read_file(path);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// An SVG document that was finished (cairo writes the closing tag last).
inline bool is_svg(const std::string& path) {
  const std::string text = read_file(path);
  return text.rfind("<?xml", 0) == 0 && text.find("<svg") != std::string::npos &&
         text.find("</svg>") != std::string::npos;
}

}  // namespace vertebra::viz::test
