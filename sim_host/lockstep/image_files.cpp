#include "sim_host/lockstep/image_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

namespace vertebra::sim::lockstep {

std::string restore_problem(const app::ImageResult& r, const hal::FileStorage& store) {
  std::string why = app::to_string(r.error);
  if (r.error == app::ImageError::kStorage && !store.last_error().empty()) why += ": " + store.last_error();
  if (r.error == app::ImageError::kBadRule || r.error == app::ImageError::kBadSample) {
    why += " (record " + std::to_string(r.index) + ")";
  }
  return why;
}

std::string problem_suffix(const app::ImageResult& r) {
  switch (r.error) {
    case app::ImageError::kOtherProfile: return "other-profile";
    case app::ImageError::kOtherNeuron: return "other-module";
    case app::ImageError::kOtherCapacity: return "other-capacity";
    case app::ImageError::kBadRule:
    case app::ImageError::kBadSample: return "refused";
    case app::ImageError::kStorage:
      return r.storage == hal::StorageStatus::kCorrupt ? "corrupt" : "unreadable";
    case app::ImageError::kOk:
    case app::ImageError::kEmpty:
    case app::ImageError::kTooLarge:
    case app::ImageError::kBadMagic:
    case app::ImageError::kBadVersion:
    case app::ImageError::kBadLength:
    case app::ImageError::kBadCrc: break;
  }
  return "corrupt";
}

Result<std::string> move_image_aside(const std::string& path, const std::string& suffix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (int n = 1; n < 1000; ++n) {
    const std::string target = path + "." + suffix + (n == 1 ? std::string() : "." + std::to_string(n));
    if (fs::exists(fs::symlink_status(target, ec))) continue;
    // link() + unlink() rather than rename(): link() fails on an existing target, so a file that appeared
    // since the check is never replaced.
    if (::link(path.c_str(), target.c_str()) == 0) {
      if (::unlink(path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(target.c_str());
        return Error{path + ": cannot move it aside: " + reason};
      }
      return target;
    }
    if (errno == EEXIST) continue;
    // A file system without hard links: rename, after the existence check above.
    if (errno == EPERM || errno == EOPNOTSUPP) {
      fs::rename(path, target, ec);
      if (!ec) return target;
      return Error{path + ": cannot move it aside to " + target + ": " + ec.message()};
    }
    return Error{path + ": cannot move it aside to " + target + ": " + std::strerror(errno)};
  }
  return Error{path + ": cannot move it aside: " + path + "." + suffix + " .. .999 all exist"};
}

ImageCheck check_image(const app::RobotProfile& profile, int module, const std::string& path) {
  ImageCheck check;
  hal::FileStorage store(path, app::kMaxImageSize<app::Cap>);
  const auto neuron = static_cast<std::uint8_t>(module - 1);
  auto learner = std::make_unique<core::Learner<app::Cap>>();  // large: the node capacity's window
  if (!learner->configure(profile.shape(), profile.learner, neuron).ok()) {
    check.result.error = app::ImageError::kOtherProfile;
    check.problem = "the learner refused the robot profile";
    return check;
  }
  check.result = app::load_learner_image(store, profile.fingerprint(), *learner);
  if (!check.usable()) check.problem = restore_problem(check.result, store);
  return check;
}

}  // namespace vertebra::sim::lockstep
