// Persistent storage for one blob of bounded size: the module's saved rule table. A flash sector on a module,
// a file (or memory) on the host. The blob is written whole or not at all: after a failed save, load() gives
// the previous blob or kEmpty, never a mixture.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

namespace vertebra::hal {

enum class StorageStatus : std::uint8_t {
  kOk,
  kEmpty,           // nothing saved (never, or erased)
  kTooLarge,        // save(): size > capacity()
  kBufferTooSmall,  // load(): the saved blob is larger than the caller's buffer
  kCorrupt,         // the saved blob failed its integrity check
  kIoError,         // the medium failed
};

struct LoadResult {
  StorageStatus status = StorageStatus::kEmpty;
  std::size_t size = 0;  // bytes written to the caller's buffer (kOk only)
};

// capacity():            the largest blob save() accepts.
// save(data, size):      replaces the saved blob.
// load(out, capacity):   copies the saved blob into out[0..capacity).
// erase():               forgets the blob (kOk also when there was none).
template <class S>
concept Storage = requires(S& storage, const std::uint8_t* data, std::size_t size, std::uint8_t* out) {
  { storage.capacity() } -> std::same_as<std::size_t>;
  { storage.save(data, size) } -> std::same_as<StorageStatus>;
  { storage.load(out, size) } -> std::same_as<LoadResult>;
  { storage.erase() } -> std::same_as<StorageStatus>;
};

constexpr const char* to_string(StorageStatus status) {
  switch (status) {
    case StorageStatus::kOk: return "ok";
    case StorageStatus::kEmpty: return "nothing saved";
    case StorageStatus::kTooLarge: return "blob larger than the storage";
    case StorageStatus::kBufferTooSmall: return "buffer smaller than the saved blob";
    case StorageStatus::kCorrupt: return "saved blob is corrupt";
    case StorageStatus::kIoError: return "storage I/O error";
  }
  return "invalid storage status";
}

}  // namespace vertebra::hal
