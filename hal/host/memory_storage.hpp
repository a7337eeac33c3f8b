// hal::Storage in memory, for tests and in-process runs; can be told to fail, to test a node's error paths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "hal/storage.hpp"

namespace vertebra::hal {

class MemoryStorage {
 public:
  explicit MemoryStorage(std::size_t capacity) : capacity_(capacity) {}

  std::size_t capacity() const { return capacity_; }
  StorageStatus begin_save();
  StorageStatus append(const std::uint8_t* data, std::size_t size);
  StorageStatus commit();
  LoadResult saved();
  StorageStatus read(std::size_t offset, std::uint8_t* out, std::size_t size);
  StorageStatus erase();

  // The next call of any of the six operations above fails with `status` (once). A failed append() voids the
  // blob being written, as on the medium; the other failures change nothing.
  void fail_next(StorageStatus status) { injected_ = status; }
  bool has_blob() const { return has_blob_; }
  std::uint32_t commits() const { return commits_; }
  // The saved bytes, for tests that corrupt them.
  std::vector<std::uint8_t>& bytes() { return saved_; }

 private:
  std::optional<StorageStatus> take_injected();

  std::size_t capacity_;
  std::vector<std::uint8_t> saved_;
  std::vector<std::uint8_t> writing_;
  bool has_blob_ = false;
  bool is_writing_ = false;
  std::uint32_t commits_ = 0;
  std::optional<StorageStatus> injected_;
};

static_assert(Storage<MemoryStorage>);

}  // namespace vertebra::hal
