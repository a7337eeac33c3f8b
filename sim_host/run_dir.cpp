#include "sim_host/run_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace vertebra::sim {

Result<void> prepare_run_dir(const std::string& dir, bool overwrite) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir + ": cannot create the output directory: " + ec.message()};
  std::string found;
  for (const char* name : kRunFiles) {
    if (std::string_view(name) == "images") continue;  // a learner image folder is kept across runs
    const fs::path p = fs::path(dir) / name;
    if (!fs::exists(p, ec)) continue;
    if (!overwrite) {
      found += found.empty() ? name : std::string(", ") + name;
      continue;
    }
    if (fs::is_directory(p, ec)) {
      // rules/: only the files a run writes there, then the folder if nothing else is in it.
      for (const fs::directory_entry& e : fs::directory_iterator(p, ec)) {
        const std::string file = e.path().filename().string();
        if (file.rfind("module_", 0) == 0 && e.path().extension() == ".txt") fs::remove(e.path(), ec);
        if (ec) return Error{e.path().string() + ": cannot remove it: " + ec.message()};
      }
      if (fs::is_empty(p, ec)) fs::remove(p, ec);
    } else {
      fs::remove(p, ec);
    }
    if (ec) return Error{p.string() + ": cannot remove it: " + ec.message()};
  }
  if (!found.empty()) {
    return Error{dir + " holds an earlier run's files (" + found +
                 "): pass --overwrite to replace them, or choose another --out"};
  }
  return {};
}

Result<void> check_writable_dir(const std::string& dir, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{what + " " + dir + ": cannot create the directory: " + ec.message()};
  if (!fs::is_directory(dir, ec)) return Error{what + " " + dir + ": not a directory"};
  const std::string probe = (fs::path(dir) / (".write-test-" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return Error{what + " " + dir + ": cannot write in it: " + std::strerror(errno)};
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

Result<StagedRun> StagedRun::begin(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path staging = fs::path(out) / kStagingDir;
  fs::remove_all(staging, ec);
  if (ec) return Error{staging.string() + ": cannot remove a killed run's files: " + ec.message()};
  if (auto w = check_writable_dir(out, "--out"); !w) return w.error();
  // A name the run will write that is taken by something else (a folder called summary.json, a file called
  // rules) would fail only at commit(), after the run: said now.
  for (const char* name : kRunFiles) {
    const std::string_view n(name);
    if (n == "rules" || n == "images") continue;
    const fs::path p = fs::path(out) / name;
    const fs::file_status st = fs::symlink_status(p, ec);
    if (fs::exists(st) && !fs::is_regular_file(st)) {
      return Error{p.string() + ": not a regular file, so the run's " + std::string(n) + " cannot replace it"};
    }
  }
  // rules/ is kept when it holds other files (prepare_run_dir): then it must take the new ones.
  const fs::path rules = fs::path(out) / "rules";
  if (fs::exists(fs::symlink_status(rules, ec))) {
    if (!fs::is_directory(rules, ec)) return Error{rules.string() + ": not a directory, so the rule files cannot go there"};
    if (auto w = check_writable_dir(rules.string(), "--out"); !w) return w.error();
  }
  fs::create_directory(staging, ec);
  if (ec) return Error{staging.string() + ": cannot create it: " + ec.message()};
  return StagedRun(out, staging.string());
}

StagedRun::StagedRun(StagedRun&& other) noexcept
    : out_(std::move(other.out_)), staging_(std::move(other.staging_)), active_(other.active_) {
  other.active_ = false;
}

StagedRun::~StagedRun() {
  if (!active_) return;
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

Result<void> StagedRun::commit() {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> moved;     // files now in OUT
  std::vector<fs::path> created;   // folders created in OUT
  auto undo = [&] {
    std::error_code ignored;
    for (const fs::path& p : moved) fs::remove(p, ignored);
    for (const fs::path& p : created) fs::remove(p, ignored);
  };
  auto move = [&](const fs::path& from, const fs::path& to) -> Result<void> {
    fs::rename(from, to, ec);
    if (ec) return Error{to.string() + ": cannot write it: " + ec.message()};
    moved.push_back(to);
    return {};
  };
  std::vector<fs::path> entries;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) entries.push_back(e.path());
  if (ec) return Error{staging_ + ": cannot list it: " + ec.message()};
  for (const fs::path& from : entries) {
    const fs::path to = fs::path(out_) / from.filename();
    if (fs::is_directory(from, ec)) {
      if (!fs::exists(to, ec)) {
        fs::create_directory(to, ec);
        if (ec) {
          undo();
          return Error{to.string() + ": cannot create it: " + ec.message()};
        }
        created.push_back(to);
      }
      for (const fs::directory_entry& f : fs::directory_iterator(from, ec)) {
        if (auto m = move(f.path(), to / f.path().filename()); !m) {
          undo();
          return m.error();
        }
      }
    } else if (auto m = move(from, to); !m) {
      undo();
      return m.error();
    }
  }
  fs::remove_all(staging_, ec);
  active_ = false;
  return {};
}

}  // namespace vertebra::sim
