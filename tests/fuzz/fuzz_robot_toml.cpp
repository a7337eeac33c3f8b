// The TOML robot loader (sim_host/robot_config.hpp) and the module profile built from it
// (sim_host/lockstep/profile_config.hpp) on arbitrary file contents: every input is either a robot whose
// relations hold (validate() passes, the profile validates) or an Error whose every line names the file, and
// the loader never throws.
// Input: the file's bytes.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/robot_config.hpp"

namespace {

const std::string& file_path() {
  static const std::string path = "/tmp/vertebra_fuzz_robot." + std::to_string(::getpid()) + ".toml";
  return path;
}

// Every line of an error message starts with the file's name (file:line:column: key: problem, or file: ...).
void check_message(const std::string& message) {
  if (message.empty()) std::abort();
  std::size_t at = 0;
  while (at < message.size()) {
    const std::size_t end = message.find('\n', at);
    const std::string line = message.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (!line.empty() && line.rfind(file_path(), 0) != 0 && line.rfind("  ", 0) != 0) std::abort();
    if (end == std::string::npos) break;
    at = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(file_path().c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();

  auto loaded = vertebra::sim::load_robot_config(file_path());
  if (!loaded) {
    check_message(loaded.error().message);
    return 0;
  }
  if (!vertebra::sim::validate(loaded->robot)) std::abort();  // the loader validated it
  auto profile = vertebra::sim::lockstep::load_profile(*loaded);
  if (!profile) {
    check_message(profile.error().message);
    return 0;
  }
  if (profile->validate() != vertebra::app::ProfileError::kOk) std::abort();
  return 0;
}
