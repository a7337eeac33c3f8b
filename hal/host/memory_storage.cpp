#include "hal/host/memory_storage.hpp"

#include <algorithm>

namespace vertebra::hal {

std::optional<StorageStatus> MemoryStorage::take_injected() {
  std::optional<StorageStatus> status = injected_;
  injected_.reset();
  return status;
}

StorageStatus MemoryStorage::save(const std::uint8_t* data, std::size_t size) {
  if (auto injected = take_injected()) return *injected;
  if (size > buffer_.size()) return StorageStatus::kTooLarge;
  if (size > 0) std::copy(data, data + size, buffer_.begin());
  size_ = size;
  has_blob_ = true;
  ++saves_;
  return StorageStatus::kOk;
}

LoadResult MemoryStorage::load(std::uint8_t* out, std::size_t capacity) {
  if (auto injected = take_injected()) return {*injected, 0};
  if (!has_blob_) return {StorageStatus::kEmpty, 0};
  if (size_ > capacity) return {StorageStatus::kBufferTooSmall, 0};
  std::copy(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(size_), out);
  return {StorageStatus::kOk, size_};
}

StorageStatus MemoryStorage::erase() {
  if (auto injected = take_injected()) return *injected;
  has_blob_ = false;
  size_ = 0;
  return StorageStatus::kOk;
}

}  // namespace vertebra::hal
