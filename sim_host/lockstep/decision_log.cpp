#include "sim_host/lockstep/decision_log.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "firmware/core/format.hpp"
#include "sim_host/recorder.hpp"

namespace vertebra::sim::lockstep {

std::string decision_text(const core::Decision<app::Cap>& d, float reward_scale) {
  if (!d.valid) return kNoDecision;
  if (d.random) return kRandomDecision;
  std::array<char, 256> buffer{};
  core::format_rule(d.premise, d.stats, reward_scale, buffer.data(), buffer.size());
  return std::string(buffer.data());
}

Result<DecisionLog> DecisionLog::open(const std::string& dir, int modules) {
  const std::string path = (std::filesystem::path(dir) / "decisions.csv").string();
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) return Error{path + ": cannot create the file: " + std::strerror(errno)};
  std::string header = "t";
  for (int i = 1; i <= modules; ++i) header += ",m" + std::to_string(i) + "_rule";
  header += '\n';
  DecisionLog log(file, path);
  if (std::fputs(header.c_str(), file) < 0) log.failed_ = true;
  return log;
}

DecisionLog::DecisionLog(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}

DecisionLog::DecisionLog(DecisionLog&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), path_(std::move(other.path_)), failed_(other.failed_) {}

DecisionLog& DecisionLog::operator=(DecisionLog&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
    failed_ = other.failed_;
  }
  return *this;
}

DecisionLog::~DecisionLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void DecisionLog::row(double t, const std::vector<std::string>& rules) {
  if (file_ == nullptr) return;
  std::string line;
  append_csv_number(line, t);
  for (const std::string& r : rules) line.append(",").append(r);
  line += '\n';
  if (std::fputs(line.c_str(), file_) < 0) failed_ = true;
}

Result<void> DecisionLog::finish() {
  if (file_ != nullptr) {
    if (std::fclose(file_) != 0) failed_ = true;
    file_ = nullptr;
  }
  if (failed_) return Error{path_ + ": write failed"};
  return {};
}

}  // namespace vertebra::sim::lockstep
