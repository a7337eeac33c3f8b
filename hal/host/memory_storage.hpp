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
  explicit MemoryStorage(std::size_t capacity) : buffer_(capacity) {}

  std::size_t capacity() const { return buffer_.size(); }
  StorageStatus save(const std::uint8_t* data, std::size_t size);
  LoadResult load(std::uint8_t* out, std::size_t capacity);
  StorageStatus erase();

  // The next save/load/erase fails with `status` (once) and changes nothing.
  void fail_next(StorageStatus status) { injected_ = status; }
  bool has_blob() const { return has_blob_; }
  std::uint32_t saves() const { return saves_; }

 private:
  std::optional<StorageStatus> take_injected();

  std::vector<std::uint8_t> buffer_;
  std::size_t size_ = 0;
  bool has_blob_ = false;
  std::uint32_t saves_ = 0;
  std::optional<StorageStatus> injected_;
};

static_assert(Storage<MemoryStorage>);

}  // namespace vertebra::hal
