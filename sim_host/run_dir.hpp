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

// Creates `dir` if needed and checks that a file can be created in it (and removed again), so that a run that
// could not write its files there fails before it starts. `what` names the flag in the message ("--images").
Result<void> check_writable_dir(const std::string& dir, const std::string& what);

// Where a run writes while it runs: OUT/.incomplete-run/. commit() moves its files into OUT once all are
// written; a run that fails (its StagedRun is destroyed without commit) or is killed leaves none of its files
// in OUT, so OUT never holds a mixture of two runs, or a run's files without the rest. begin() removes the
// staging folder a killed run left behind, and checks before the run that OUT and OUT/rules take files.
inline constexpr const char* kStagingDir = ".incomplete-run";

class StagedRun {
 public:
  // `out` as prepare_run_dir() left it.
  static Result<StagedRun> begin(const std::string& out);
  StagedRun(StagedRun&& other) noexcept;
  StagedRun& operator=(StagedRun&&) = delete;
  StagedRun(const StagedRun&) = delete;
  StagedRun& operator=(const StagedRun&) = delete;
  ~StagedRun();

  // The directory the run's writers write to.
  const std::string& dir() const { return staging_; }
  // Moves every file into OUT (rules/ file by file). On a failure the files already moved are removed again
  // and the Error says which file and why.
  Result<void> commit();

 private:
  StagedRun(std::string out, std::string staging) : out_(std::move(out)), staging_(std::move(staging)) {}
  std::string out_;
  std::string staging_;
  bool active_ = true;
};

}  // namespace vertebra::sim
