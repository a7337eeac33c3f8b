#include "hal/host/file_storage.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "hal/crc32.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::hal {

namespace {

constexpr std::uint8_t kMagic[4] = {'V', 'T', 'B', 'S'};

struct FileCloser {
  void operator()(std::FILE* file) const {
    // NOLINTNEXTLINE(cppcoreguidelines-owning-memory): this deleter is the FILE's owner (unique_ptr).
    if (file != nullptr) (void)std::fclose(file);  // a read-only file: nothing to lose if close fails
  }
};

std::string errno_text() { return std::strerror(errno); }

// Writes all of data to fd (retrying short writes and EINTR).
bool write_all(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// The directory holding `path` ("." for a bare name).
std::string parent_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

StorageStatus FileStorage::fail(StorageStatus status, const std::string& what) {
  last_error_ = path_ + ": " + what;
  return status;
}

StorageStatus FileStorage::begin_save() {
  writing_.clear();
  is_writing_ = true;
  return StorageStatus::kOk;
}

StorageStatus FileStorage::append(const std::uint8_t* data, std::size_t size) {
  if (!is_writing_) return fail(StorageStatus::kNotWriting, "append without begin_save");
  if (size > capacity_ - writing_.size()) {
    const std::size_t total = writing_.size() + size;
    is_writing_ = false;
    writing_.clear();
    return fail(StorageStatus::kTooLarge,
                "blob of " + std::to_string(total) + " bytes exceeds capacity " + std::to_string(capacity_));
  }
  writing_.insert(writing_.end(), data, data + size);
  return StorageStatus::kOk;
}

StorageStatus FileStorage::commit() {
  if (!is_writing_) return fail(StorageStatus::kNotWriting, "commit without begin_save");
  const std::size_t size = writing_.size();
  std::uint8_t header[kHeaderSize] = {};
  std::memcpy(header, kMagic, sizeof kMagic);
  protocol::le::put_u32(header + 4, kFormatVersion);
  protocol::le::put_u32(header + 8, static_cast<std::uint32_t>(size));
  protocol::le::put_u32(header + 12, crc32(writing_.data(), size));

  // Atomic replacement: the whole file is written to PATH.tmp and flushed to the disk (fsync) before it is
  // renamed over PATH, and the directory is flushed after the rename, so a crash or a power cut leaves either
  // the previous file or the new one, never a truncated one.
  const std::string temp = path_ + ".tmp";
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg): POSIX's variadic open(), no other interface for fsync.
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fail(StorageStatus::kIoError, "cannot create " + temp + ": " + errno_text());
  bool written = write_all(fd, header, kHeaderSize) && (size == 0 || write_all(fd, writing_.data(), size));
  std::string reason = written ? std::string() : errno_text();
  if (written && ::fsync(fd) != 0) {
    written = false;
    reason = errno_text();
  }
  if (::close(fd) != 0 && written) {
    written = false;
    reason = errno_text();
  }
  if (!written) {
    (void)std::remove(temp.c_str());  // best effort: the error being reported is the write's
    return fail(StorageStatus::kIoError, "cannot write " + temp + ": " + reason);
  }
  if (std::rename(temp.c_str(), path_.c_str()) != 0) {
    reason = errno_text();
    (void)std::remove(temp.c_str());  // best effort: the error being reported is the write's
    return fail(StorageStatus::kIoError, "cannot replace the file: " + reason);
  }
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg): POSIX's variadic open(), no other interface for fsync.
  const int dir = ::open(parent_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    // The rename is done; a directory that cannot be flushed (some file systems refuse) does not undo it.
    (void)::fsync(dir);
    ::close(dir);
  }
  cache_.swap(writing_);
  cached_ = true;
  writing_.clear();
  is_writing_ = false;
  last_error_.clear();
  return StorageStatus::kOk;
}

LoadResult FileStorage::saved() {
  cached_ = false;
  cache_.clear();
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path_.c_str(), "rb"));
  if (!file) {
    if (errno == ENOENT) {
      last_error_.clear();
      return {StorageStatus::kEmpty, 0};
    }
    return {fail(StorageStatus::kIoError, "cannot open: " + errno_text()), 0};
  }
  std::uint8_t header[kHeaderSize] = {};
  if (std::fread(header, 1, kHeaderSize, file.get()) != kHeaderSize) {
    return {fail(StorageStatus::kCorrupt, "truncated header (shorter than 16 bytes)"), 0};
  }
  if (std::memcmp(header, kMagic, sizeof kMagic) != 0) {
    return {fail(StorageStatus::kCorrupt, "not a rule-table file (bad magic)"), 0};
  }
  const std::uint32_t version = protocol::le::get_u32(header + 4);
  if (version != kFormatVersion) {
    return {fail(StorageStatus::kCorrupt, "format version " + std::to_string(version) + ", expected " +
                                              std::to_string(kFormatVersion)),
            0};
  }
  const std::uint32_t size = protocol::le::get_u32(header + 8);
  if (size > capacity_) {
    return {fail(StorageStatus::kCorrupt, "blob length " + std::to_string(size) + " exceeds capacity " +
                                              std::to_string(capacity_)),
            0};
  }
  std::vector<std::uint8_t> blob(size);
  if (std::fread(blob.data(), 1, size, file.get()) != size) {
    return {fail(StorageStatus::kCorrupt, "truncated blob (header says " + std::to_string(size) + " bytes)"), 0};
  }
  if (std::fgetc(file.get()) != EOF) return {fail(StorageStatus::kCorrupt, "trailing bytes after the blob"), 0};
  if (crc32(blob.data(), size) != protocol::le::get_u32(header + 12)) {
    return {fail(StorageStatus::kCorrupt, "CRC mismatch"), 0};
  }
  cache_.swap(blob);
  cached_ = true;
  last_error_.clear();
  return {StorageStatus::kOk, size};
}

StorageStatus FileStorage::read(std::size_t offset, std::uint8_t* out, std::size_t size) {
  if (!cached_) {
    const LoadResult checked = saved();
    if (checked.status != StorageStatus::kOk) return checked.status;
  }
  if (offset > cache_.size() || size > cache_.size() - offset) {
    return fail(StorageStatus::kOutOfRange, "read of " + std::to_string(size) + " bytes at offset " +
                                                std::to_string(offset) + " past the blob's " +
                                                std::to_string(cache_.size()));
  }
  if (size > 0) std::memcpy(out, cache_.data() + offset, size);
  return StorageStatus::kOk;
}

StorageStatus FileStorage::erase() {
  cached_ = false;
  cache_.clear();
  if (std::remove(path_.c_str()) != 0 && errno != ENOENT) {
    return fail(StorageStatus::kIoError, "cannot remove: " + errno_text());
  }
  last_error_.clear();
  return StorageStatus::kOk;
}

}  // namespace vertebra::hal
