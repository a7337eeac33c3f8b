// MemoryStorage and FileStorage: streamed saves, whole-blob helpers, reads, bounds, corruption, failure injection.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hal/crc32.hpp"
#include "hal/host/file_storage.hpp"
#include "hal/host/memory_storage.hpp"

namespace vertebra::hal {
namespace {

const std::vector<std::uint8_t> kBlob = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};

TEST(Crc32, CheckValue) {
  const char* text = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(text), 9), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(MemoryStorage, SaveLoadErase) {
  MemoryStorage storage(16);
  std::vector<std::uint8_t> out(16);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kEmpty);
  ASSERT_EQ(save_blob(storage, kBlob.data(), kBlob.size()), StorageStatus::kOk);
  const LoadResult loaded = load_blob(storage, out.data(), out.size());
  ASSERT_EQ(loaded.status, StorageStatus::kOk);
  ASSERT_EQ(loaded.size, kBlob.size());
  EXPECT_TRUE(std::equal(kBlob.begin(), kBlob.end(), out.begin()));
  EXPECT_EQ(load_blob(storage, out.data(), 9).status, StorageStatus::kBufferTooSmall);
  EXPECT_EQ(storage.erase(), StorageStatus::kOk);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kEmpty);
  EXPECT_EQ(storage.erase(), StorageStatus::kOk);  // erasing nothing is fine
}

TEST(MemoryStorage, BoundsAndInjectedFailures) {
  MemoryStorage storage(8);
  EXPECT_EQ(storage.capacity(), 8u);
  EXPECT_EQ(save_blob(storage, kBlob.data(), kBlob.size()), StorageStatus::kTooLarge);
  EXPECT_FALSE(storage.has_blob());
  ASSERT_EQ(save_blob(storage, kBlob.data(), 8), StorageStatus::kOk);
  storage.fail_next(StorageStatus::kIoError);
  EXPECT_EQ(save_blob(storage, kBlob.data(), 2), StorageStatus::kIoError);
  std::vector<std::uint8_t> out(8);
  const LoadResult loaded = load_blob(storage, out.data(), out.size());  // the failed save changed nothing
  EXPECT_EQ(loaded.status, StorageStatus::kOk);
  EXPECT_EQ(loaded.size, 8u);
  storage.fail_next(StorageStatus::kCorrupt);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_EQ(storage.commits(), 1u);
  ASSERT_EQ(save_blob(storage, nullptr, 0), StorageStatus::kOk);  // an empty blob is a blob
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).size, 0u);
}

TEST(MemoryStorage, StreamedSaveReplacesWholeOrNothing) {
  MemoryStorage storage(8);
  ASSERT_EQ(save_blob(storage, kBlob.data(), 4), StorageStatus::kOk);
  EXPECT_EQ(storage.append(kBlob.data(), 1), StorageStatus::kNotWriting);
  EXPECT_EQ(storage.commit(), StorageStatus::kNotWriting);
  ASSERT_EQ(storage.begin_save(), StorageStatus::kOk);
  ASSERT_EQ(storage.append(kBlob.data() + 4, 3), StorageStatus::kOk);
  ASSERT_EQ(storage.append(kBlob.data() + 7, 3), StorageStatus::kOk);
  // Not committed yet: the old blob is still the saved one.
  std::uint8_t byte = 0;
  ASSERT_EQ(storage.saved().size, 4u);
  ASSERT_EQ(storage.read(3, &byte, 1), StorageStatus::kOk);
  EXPECT_EQ(byte, 4);
  ASSERT_EQ(storage.commit(), StorageStatus::kOk);
  ASSERT_EQ(storage.saved().size, 6u);
  std::uint8_t out[6] = {};
  ASSERT_EQ(storage.read(0, out, 6), StorageStatus::kOk);
  EXPECT_EQ(out[0], 5);
  EXPECT_EQ(out[5], 10);
  EXPECT_EQ(storage.read(5, out, 2), StorageStatus::kOutOfRange);
  EXPECT_EQ(storage.read(7, out, 0), StorageStatus::kOutOfRange);
  // Overflow voids the blob being written; the saved one stays.
  ASSERT_EQ(storage.begin_save(), StorageStatus::kOk);
  ASSERT_EQ(storage.append(kBlob.data(), 5), StorageStatus::kOk);
  EXPECT_EQ(storage.append(kBlob.data(), 4), StorageStatus::kTooLarge);
  EXPECT_EQ(storage.commit(), StorageStatus::kNotWriting);
  EXPECT_EQ(storage.saved().size, 6u);
  // An injected append failure does the same.
  ASSERT_EQ(storage.begin_save(), StorageStatus::kOk);
  storage.fail_next(StorageStatus::kIoError);
  EXPECT_EQ(storage.append(kBlob.data(), 1), StorageStatus::kIoError);
  EXPECT_EQ(storage.commit(), StorageStatus::kNotWriting);
  EXPECT_EQ(storage.saved().size, 6u);
  EXPECT_EQ(storage.commits(), 2u);
}

class FileStorageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vertebra_storage_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "rules.bin").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::vector<char> file_bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write_file(const std::vector<char>& bytes) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }

  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(FileStorageTest, SaveLoadEraseAndFormat) {
  FileStorage storage(path_, 64);
  std::vector<std::uint8_t> out(64);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kEmpty);
  ASSERT_EQ(save_blob(storage, kBlob.data(), kBlob.size()), StorageStatus::kOk) << storage.last_error();
  const std::vector<char> bytes = file_bytes();
  ASSERT_EQ(bytes.size(), FileStorage::kHeaderSize + kBlob.size());
  EXPECT_EQ(std::string(bytes.data(), 4), "VTBS");
  EXPECT_EQ(bytes[4], 1);   // version
  EXPECT_EQ(bytes[8], 10);  // length
  EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));

  FileStorage reopened(path_, 64);  // another process, later
  const LoadResult loaded = load_blob(reopened, out.data(), out.size());
  ASSERT_EQ(loaded.status, StorageStatus::kOk) << reopened.last_error();
  ASSERT_EQ(loaded.size, kBlob.size());
  EXPECT_TRUE(std::equal(kBlob.begin(), kBlob.end(), out.begin()));

  EXPECT_EQ(reopened.erase(), StorageStatus::kOk);
  EXPECT_FALSE(std::filesystem::exists(path_));
  EXPECT_EQ(load_blob(reopened, out.data(), out.size()).status, StorageStatus::kEmpty);
  EXPECT_EQ(reopened.erase(), StorageStatus::kOk);
}

TEST_F(FileStorageTest, CorruptionIsDetectedAndNamed) {
  FileStorage storage(path_, 64);
  ASSERT_EQ(save_blob(storage, kBlob.data(), kBlob.size()), StorageStatus::kOk);
  std::vector<std::uint8_t> out(64);
  const std::vector<char> good = file_bytes();

  std::vector<char> flipped = good;
  flipped[FileStorage::kHeaderSize + 3] ^= 0x10;
  write_file(flipped);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("CRC mismatch"), std::string::npos);
  EXPECT_NE(storage.last_error().find(path_), std::string::npos);

  write_file(std::vector<char>(good.begin(), good.begin() + 20));
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("truncated blob"), std::string::npos);

  write_file(std::vector<char>(good.begin(), good.begin() + 7));
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("truncated header"), std::string::npos);

  std::vector<char> magic = good;
  magic[0] = 'X';
  write_file(magic);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("bad magic"), std::string::npos);

  std::vector<char> version = good;
  version[4] = 2;
  write_file(version);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("format version 2"), std::string::npos);

  std::vector<char> trailing = good;
  trailing.push_back(0);
  write_file(trailing);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);

  std::vector<char> huge = good;
  huge[10] = 1;  // length 65546 > capacity 64
  write_file(huge);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("exceeds capacity"), std::string::npos);

  write_file(good);
  EXPECT_EQ(load_blob(storage, out.data(), 4).status, StorageStatus::kBufferTooSmall);
  EXPECT_EQ(load_blob(storage, out.data(), out.size()).status, StorageStatus::kOk);
}

TEST_F(FileStorageTest, BoundsAndIoErrors) {
  FileStorage storage(path_, 4);
  EXPECT_EQ(save_blob(storage, kBlob.data(), kBlob.size()), StorageStatus::kTooLarge);
  EXPECT_NE(storage.last_error().find("exceeds capacity 4"), std::string::npos);
  FileStorage nowhere((dir_ / "missing_dir" / "rules.bin").string(), 64);
  EXPECT_EQ(save_blob(nowhere, kBlob.data(), 4), StorageStatus::kIoError);
  EXPECT_NE(nowhere.last_error().find("cannot create"), std::string::npos);
  // A failed save keeps the previous blob.
  FileStorage storage2(path_, 64);
  ASSERT_EQ(save_blob(storage2, kBlob.data(), 3), StorageStatus::kOk);
  EXPECT_EQ(save_blob(storage2, kBlob.data(), 100), StorageStatus::kTooLarge);
  std::vector<std::uint8_t> out(64);
  EXPECT_EQ(load_blob(storage2, out.data(), out.size()).size, 3u);
}

TEST_F(FileStorageTest, StreamedSaveAndRandomReads) {
  FileStorage storage(path_, 64);
  ASSERT_EQ(storage.begin_save(), StorageStatus::kOk);
  ASSERT_EQ(storage.append(kBlob.data(), 6), StorageStatus::kOk);
  EXPECT_FALSE(std::filesystem::exists(path_));  // nothing reaches the file before commit()
  ASSERT_EQ(storage.append(kBlob.data() + 6, 4), StorageStatus::kOk);
  ASSERT_EQ(storage.commit(), StorageStatus::kOk) << storage.last_error();
  FileStorage reopened(path_, 64);
  std::uint8_t out[3] = {};
  ASSERT_EQ(reopened.read(7, out, 3), StorageStatus::kOk) << reopened.last_error();  // checks the file first
  EXPECT_EQ(out[0], 8);
  EXPECT_EQ(out[2], 10);
  EXPECT_EQ(reopened.read(8, out, 3), StorageStatus::kOutOfRange);
  EXPECT_NE(reopened.last_error().find("past the blob's 10"), std::string::npos);
  EXPECT_EQ(reopened.append(out, 1), StorageStatus::kNotWriting);
  EXPECT_NE(reopened.last_error().find("append without begin_save"), std::string::npos);
  // A corrupted file is refused by read() as by saved().
  std::vector<char> bytes = file_bytes();
  bytes[FileStorage::kHeaderSize] ^= 1;
  write_file(bytes);
  EXPECT_EQ(reopened.saved().status, StorageStatus::kCorrupt);
  EXPECT_EQ(reopened.read(0, out, 1), StorageStatus::kCorrupt);
}

}  // namespace
}  // namespace vertebra::hal
