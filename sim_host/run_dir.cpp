#include "sim_host/run_dir.hpp"

#include <filesystem>
#include <string_view>
#include <system_error>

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

}  // namespace vertebra::sim
