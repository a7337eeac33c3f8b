// Scratch space for a host test suite: one directory per process (so suites run from several build directories
// at once do not share files), one subdirectory per test, removed at the end when every test passed (a failed
// test's files stay for a look). Each suite names its own root, e.g. scratch_root_for("integration").
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

namespace vertebra::test {

inline std::filesystem::path scratch_root_for(const std::string& suite) {
  return std::filesystem::temp_directory_path() / ("vertebra_" + suite + "_tests." + std::to_string(::getpid()));
}

class ScratchCleanup : public ::testing::Environment {
 public:
  explicit ScratchCleanup(std::filesystem::path root) : root_(std::move(root)) {}
  void TearDown() override {
    std::error_code ignored;
    if (::testing::UnitTest::GetInstance()->Passed()) std::filesystem::remove_all(root_, ignored);
  }

 private:
  std::filesystem::path root_;
};

// `root`/<suite>.<test>[/sub], emptied; created when `create` (a run that creates its own output directory wants
// it absent).
inline std::string test_scratch_dir(const std::filesystem::path& root, const std::string& sub, bool create) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = root / (std::string(info->test_suite_name()) + "." + info->name());
  if (!sub.empty()) dir /= sub;
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace vertebra::test
