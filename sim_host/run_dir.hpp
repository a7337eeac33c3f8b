// A run's output directory. Every run writes a known set of files (kRunFiles); a new run into a directory
// that still holds an earlier run's files would leave a mixture (say, the earlier run's rules/ beside the new
// log), so prepare_run_dir() refuses such a directory unless told to overwrite, and then clears exactly those
// files first. Other files in the directory are left alone.
#pragma once

#include <array>
#include <string>

#include "sim_host/result.hpp"

namespace vertebra::sim {

// What runs write at the top of their output directory (rules/ holds a learning run's rule files).
inline constexpr std::array<const char*, 9> kRunFiles = {"log.csv",   "summary.json",  "trajectory.bin",
                                                          "learning.csv", "decisions.csv", "sweep.csv",
                                                          "best.json", "rules",         "images"};

// Creates `dir` if needed. If it holds any of kRunFiles: an Error naming them (and the flag), or with
// `overwrite` they are removed (rules/ with its module_<i>.txt files; images/ is never touched: learner
// images are kept on purpose, see --images).
Result<void> prepare_run_dir(const std::string& dir, bool overwrite);

}  // namespace vertebra::sim
