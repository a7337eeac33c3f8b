#include "hal/host/memory_storage.hpp"

namespace vertebra::hal {

std::optional<StorageStatus> MemoryStorage::take_injected() {
  std::optional<StorageStatus> status = injected_;
  injected_.reset();
  return status;
}

StorageStatus MemoryStorage::begin_save() {
  if (auto injected = take_injected()) return *injected;
  writing_.clear();
  is_writing_ = true;
  return StorageStatus::kOk;
}

StorageStatus MemoryStorage::append(const std::uint8_t* data, std::size_t size) {
  if (!is_writing_) return StorageStatus::kNotWriting;
  if (auto injected = take_injected()) {
    is_writing_ = false;
    return *injected;
  }
  if (size > capacity_ - writing_.size()) {
    is_writing_ = false;
    return StorageStatus::kTooLarge;
  }
  writing_.insert(writing_.end(), data, data + size);
  return StorageStatus::kOk;
}

StorageStatus MemoryStorage::commit() {
  if (!is_writing_) return StorageStatus::kNotWriting;
  if (auto injected = take_injected()) return *injected;
  saved_.swap(writing_);
  writing_.clear();
  is_writing_ = false;
  has_blob_ = true;
  ++commits_;
  return StorageStatus::kOk;
}

LoadResult MemoryStorage::saved() {
  if (auto injected = take_injected()) return {*injected, 0};
  if (!has_blob_) return {StorageStatus::kEmpty, 0};
  return {StorageStatus::kOk, saved_.size()};
}

StorageStatus MemoryStorage::read(std::size_t offset, std::uint8_t* out, std::size_t size) {
  if (auto injected = take_injected()) return *injected;
  if (!has_blob_) return StorageStatus::kEmpty;
  if (offset > saved_.size() || size > saved_.size() - offset) return StorageStatus::kOutOfRange;
  for (std::size_t i = 0; i < size; ++i) out[i] = saved_[offset + i];
  return StorageStatus::kOk;
}

StorageStatus MemoryStorage::erase() {
  if (auto injected = take_injected()) return *injected;
  has_blob_ = false;
  saved_.clear();
  return StorageStatus::kOk;
}

}  // namespace vertebra::hal
