// hal::Storage in a file, for node processes on Linux. File layout (little-endian):
//   [0..3] magic "VTBS", [4..7] format version 1, [8..11] blob length, [12..15] CRC-32 of the blob, [16..] blob.
// The blob being written is kept in memory; commit() writes PATH.tmp, fsyncs it, renames it over PATH and
// fsyncs the directory, so a crash or power cut mid-save leaves the previous blob intact. saved() reads and checks the whole file and keeps it for read().
// Every failure leaves a message naming the file and the problem in last_error().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/storage.hpp"

namespace vertebra::hal {

class FileStorage {
 public:
  static constexpr std::uint32_t kFormatVersion = 1;
  static constexpr std::size_t kHeaderSize = 16;

  FileStorage(std::string path, std::size_t capacity) : path_(std::move(path)), capacity_(capacity) {}

  std::size_t capacity() const { return capacity_; }
  StorageStatus begin_save();
  StorageStatus append(const std::uint8_t* data, std::size_t size);
  StorageStatus commit();
  LoadResult saved();
  StorageStatus read(std::size_t offset, std::uint8_t* out, std::size_t size);
  StorageStatus erase();

  const std::string& path() const { return path_; }
  const std::string& last_error() const { return last_error_; }

 private:
  StorageStatus fail(StorageStatus status, const std::string& what);

  std::string path_;
  std::size_t capacity_;
  std::string last_error_;
  std::vector<std::uint8_t> writing_;
  bool is_writing_ = false;
  std::vector<std::uint8_t> cache_;  // the file's blob as saved() last checked it
  bool cached_ = false;
};

static_assert(Storage<FileStorage>);

}  // namespace vertebra::hal
