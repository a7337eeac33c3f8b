// hal::Storage in a file, for node processes on Linux. File layout (little-endian):
//   [0..3] magic "VTBS", [4..7] format version 1, [8..11] blob length, [12..15] CRC-32 of the blob, [16..] blob.
// save() writes PATH.tmp and renames it over PATH, so a crash mid-save leaves the previous blob intact.
// Every failure leaves a message naming the file and the problem in last_error().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hal/storage.hpp"

namespace vertebra::hal {

class FileStorage {
 public:
  static constexpr std::uint32_t kFormatVersion = 1;
  static constexpr std::size_t kHeaderSize = 16;

  FileStorage(std::string path, std::size_t capacity) : path_(std::move(path)), capacity_(capacity) {}

  std::size_t capacity() const { return capacity_; }
  StorageStatus save(const std::uint8_t* data, std::size_t size);
  LoadResult load(std::uint8_t* out, std::size_t capacity);
  StorageStatus erase();

  const std::string& path() const { return path_; }
  const std::string& last_error() const { return last_error_; }

 private:
  StorageStatus fail(StorageStatus status, const std::string& what);

  std::string path_;
  std::size_t capacity_;
  std::string last_error_;
};

static_assert(Storage<FileStorage>);

}  // namespace vertebra::hal
