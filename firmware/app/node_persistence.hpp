// The node's saved learner image (learner_image.hpp: rules and window) on its Storage: restored in init(), saved
// on the service kSaveRules, forgotten on kEraseRules.
//
// A missing image means a fresh start. An unusable one (corrupt, another profile, another capacity, unreadable)
// is counted in storage_errors and the node starts fresh, but that image is kept: kSaveRules is refused
// (kNotPermitted) until kEraseRules has removed it, so a module never overwrites an image it could not read with
// one it learned from nothing. Without storage (nullptr) both requests are refused (kNotPermitted).
#pragma once

#include <cstdint>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/node_counters.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/storage.hpp"
#include "protocol/service.hpp"

namespace vertebra::app {

template <hal::Storage Store>
class NodePersistence {
 public:
  explicit NodePersistence(Store* store) : store_(store) {}

  // What restore() made of the saved image (kEmpty: none, or no storage). On a failure rules and samples are 0:
  // the learner was reset, so nothing of the image is in it (index still says which record was refused).
  const ImageResult& restored() const { return restored_; }
  // True while the storage holds an image restore() could not use: save() is refused until erase().
  bool keeps_unusable_image() const { return keep_image_; }

  // Restores the saved image into a freshly configured learner. False only if the learner could not be
  // configured again after a refused image (it was configured the same way just before, so never in practice).
  template <class Learner>
  [[nodiscard]] bool restore(Learner& learner, const RobotProfile& profile, std::uint8_t neuron,
                             NodeCounters& counters) {
    restored_ = ImageResult{};
    restored_.error = ImageError::kEmpty;
    keep_image_ = false;
    if (store_ == nullptr) return true;
    restored_ = load_learner_image(*store_, profile.fingerprint(), learner);
    if (restored_.ok() || restored_.error == ImageError::kEmpty) return true;
    ++counters.storage_errors;
    keep_image_ = true;
    // Part of it may be in: start from nothing rather than from a mixture, and say that nothing is in.
    restored_.rules = 0;
    restored_.samples = 0;
    return learner.configure(profile.shape(), profile.learner, neuron).ok();
  }

  // The whole table and window in one call. On a module that means erasing and programming a flash sector, which
  // takes far longer than a control period: a service tool saves while the robot stands still.
  template <class Learner>
  [[nodiscard]] protocol::ServiceError save(const Learner& learner, std::uint32_t fingerprint, std::uint16_t& rules_saved,
                              NodeCounters& counters) {
    rules_saved = 0;
    if (store_ == nullptr) return protocol::ServiceError::kNotPermitted;
    // The storage holds an image this node could not use (another profile, corrupt, ...): it is not replaced
    // by one learned without it. erase() lifts this.
    if (keep_image_) return protocol::ServiceError::kNotPermitted;
    const ImageResult r = save_learner_image(learner, fingerprint, *store_);
    if (!r.ok()) {
      ++counters.storage_errors;
      return protocol::ServiceError::kStorageFailed;
    }
    rules_saved = r.rules;
    return protocol::ServiceError::kOk;
  }

  // Forgets the saved image; the running learner keeps its rules until the module restarts.
  [[nodiscard]] protocol::ServiceError erase(std::uint16_t& rules_saved, NodeCounters& counters) {
    rules_saved = 0;
    if (store_ == nullptr) return protocol::ServiceError::kNotPermitted;
    if (store_->erase() != hal::StorageStatus::kOk) {
      ++counters.storage_errors;
      return protocol::ServiceError::kStorageFailed;
    }
    keep_image_ = false;
    return protocol::ServiceError::kOk;
  }

 private:
  Store* store_ = nullptr;
  ImageResult restored_{};
  bool keep_image_ = false;
};

}  // namespace vertebra::app
