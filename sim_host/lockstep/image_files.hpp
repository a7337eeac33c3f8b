// Learner image files on the host (`vertebra learn --images DIR`, `vertebra hil --images DIR`,
// `vertebra node --image FILE`): an image a module could not use is never overwritten. The run refuses at the
// start and names each such image and why, or, when asked (--fresh-images / --fresh-image), moves it aside
// under a name that says why (module_3.image.other-profile) and the module starts with no rules.
#pragma once

#include <string>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/host/file_storage.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::lockstep {

// Why a restore failed, for a person: the image error, the file storage's own message, the refused record.
std::string restore_problem(const app::ImageResult& restored, const hal::FileStorage& store);

// A short name of the problem for the moved-aside file: "other-profile", "other-module", "other-capacity",
// "corrupt", "refused" (the learner refused a record) or "unreadable" (an I/O error).
std::string problem_suffix(const app::ImageResult& restored);

// Renames `path` to `path.<suffix>`, or `path.<suffix>.2`, `.3`, ... if that exists, and returns the new name.
// Never replaces an existing file.
Result<std::string> move_image_aside(const std::string& path, const std::string& suffix);

// What module `module` (1-based) of `profile` would make of the image at `path`, without starting a node (the
// supervisor of `vertebra hil` checks its nodes' images before it starts them). kEmpty when there is no file;
// `problem` is restore_problem()'s text otherwise.
struct ImageCheck {
  app::ImageResult result;
  std::string problem;
  bool usable() const { return result.ok() || result.error == app::ImageError::kEmpty; }
};
ImageCheck check_image(const app::RobotProfile& profile, int module, const std::string& path);

}  // namespace vertebra::sim::lockstep
