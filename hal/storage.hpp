// Persistent storage for one blob of bounded size: the module's saved learner state (firmware/app/learner_image.hpp).
// A flash sector on a module, a file (or memory) on the host.
//
// Writing streams, as flash is programmed: begin_save(), append() the bytes in any number of pieces, commit().
// The saved blob is replaced whole or not at all: until commit() returns kOk, saved() and read() still give the
// previous blob (or kEmpty), never a mixture, and a failed append() voids the blob being written. Reading is
// random access, so a reader needs no buffer as large as the blob.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

namespace vertebra::hal {

enum class StorageStatus : std::uint8_t {
  kOk,
  kEmpty,           // nothing saved (never, or erased)
  kTooLarge,        // append(): the blob would pass capacity()
  kBufferTooSmall,  // load_blob(): the saved blob is larger than the caller's buffer
  kCorrupt,         // the saved blob failed its integrity check
  kIoError,         // the medium failed
  kNotWriting,      // append() or commit() without begin_save(), or after a failed append()
  kOutOfRange,      // read(): past the end of the saved blob
};

struct LoadResult {
  StorageStatus status = StorageStatus::kEmpty;
  std::size_t size = 0;  // the saved blob's size (kOk only)
};

// capacity():                 the largest blob the storage holds.
// begin_save():               starts a new blob (abandoning one begun and not committed).
// append(data, size):         adds bytes to the new blob.
// commit():                   makes the new blob the saved one.
// saved():                    the saved blob's size, after checking its integrity (kEmpty, kCorrupt, kIoError).
// read(offset, out, size):    copies bytes [offset, offset + size) of the saved blob into out.
// erase():                    forgets the saved blob (kOk also when there was none).
template <class S>
concept Storage = requires(S& storage, const std::uint8_t* data, std::size_t size, std::uint8_t* out) {
  { storage.capacity() } -> std::same_as<std::size_t>;
  { storage.begin_save() } -> std::same_as<StorageStatus>;
  { storage.append(data, size) } -> std::same_as<StorageStatus>;
  { storage.commit() } -> std::same_as<StorageStatus>;
  { storage.saved() } -> std::same_as<LoadResult>;
  { storage.read(size, out, size) } -> std::same_as<StorageStatus>;
  { storage.erase() } -> std::same_as<StorageStatus>;
};

// The storage of a module that has none: it holds nothing and refuses every write.
struct NoStorage {
  std::size_t capacity() const { return 0; }
  StorageStatus begin_save() { return StorageStatus::kIoError; }
  StorageStatus append(const std::uint8_t*, std::size_t) { return StorageStatus::kNotWriting; }
  StorageStatus commit() { return StorageStatus::kNotWriting; }
  LoadResult saved() { return {StorageStatus::kEmpty, 0}; }
  StorageStatus read(std::size_t, std::uint8_t*, std::size_t) { return StorageStatus::kEmpty; }
  StorageStatus erase() { return StorageStatus::kOk; }
};
static_assert(Storage<NoStorage>);

// A whole blob in one call: begin_save(), one append(), commit().
template <Storage S>
StorageStatus save_blob(S& storage, const std::uint8_t* data, std::size_t size) {
  StorageStatus status = storage.begin_save();
  if (status == StorageStatus::kOk && size > 0) status = storage.append(data, size);
  if (status == StorageStatus::kOk) status = storage.commit();
  return status;
}

// The whole saved blob into out[0..capacity); kBufferTooSmall when it does not fit.
template <Storage S>
LoadResult load_blob(S& storage, std::uint8_t* out, std::size_t capacity) {
  const LoadResult saved = storage.saved();
  if (saved.status != StorageStatus::kOk) return {saved.status, 0};
  if (saved.size > capacity) return {StorageStatus::kBufferTooSmall, 0};
  if (saved.size > 0) {
    const StorageStatus status = storage.read(0, out, saved.size);
    if (status != StorageStatus::kOk) return {status, 0};
  }
  return saved;
}

constexpr const char* to_string(StorageStatus status) {
  switch (status) {
    case StorageStatus::kOk: return "ok";
    case StorageStatus::kEmpty: return "nothing saved";
    case StorageStatus::kTooLarge: return "blob larger than the storage";
    case StorageStatus::kBufferTooSmall: return "buffer smaller than the saved blob";
    case StorageStatus::kCorrupt: return "saved blob is corrupt";
    case StorageStatus::kIoError: return "storage I/O error";
    case StorageStatus::kNotWriting: return "no blob is being written";
    case StorageStatus::kOutOfRange: return "read past the end of the saved blob";
  }
  return "invalid storage status";
}

}  // namespace vertebra::hal
