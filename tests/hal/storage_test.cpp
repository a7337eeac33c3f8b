// MemoryStorage and FileStorage: save/load/erase, bounds, corruption, failure injection.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hal/host/crc32.hpp"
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
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kEmpty);
  ASSERT_EQ(storage.save(kBlob.data(), kBlob.size()), StorageStatus::kOk);
  const LoadResult loaded = storage.load(out.data(), out.size());
  ASSERT_EQ(loaded.status, StorageStatus::kOk);
  ASSERT_EQ(loaded.size, kBlob.size());
  EXPECT_TRUE(std::equal(kBlob.begin(), kBlob.end(), out.begin()));
  EXPECT_EQ(storage.load(out.data(), 9).status, StorageStatus::kBufferTooSmall);
  EXPECT_EQ(storage.erase(), StorageStatus::kOk);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kEmpty);
  EXPECT_EQ(storage.erase(), StorageStatus::kOk);  // erasing nothing is fine
}

TEST(MemoryStorage, BoundsAndInjectedFailures) {
  MemoryStorage storage(8);
  EXPECT_EQ(storage.capacity(), 8u);
  EXPECT_EQ(storage.save(kBlob.data(), kBlob.size()), StorageStatus::kTooLarge);
  EXPECT_FALSE(storage.has_blob());
  ASSERT_EQ(storage.save(kBlob.data(), 8), StorageStatus::kOk);
  storage.fail_next(StorageStatus::kIoError);
  EXPECT_EQ(storage.save(kBlob.data(), 2), StorageStatus::kIoError);
  std::vector<std::uint8_t> out(8);
  const LoadResult loaded = storage.load(out.data(), out.size());  // the failed save changed nothing
  EXPECT_EQ(loaded.status, StorageStatus::kOk);
  EXPECT_EQ(loaded.size, 8u);
  storage.fail_next(StorageStatus::kCorrupt);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_EQ(storage.saves(), 1u);
  ASSERT_EQ(storage.save(nullptr, 0), StorageStatus::kOk);  // an empty blob is a blob
  EXPECT_EQ(storage.load(out.data(), out.size()).size, 0u);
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
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kEmpty);
  ASSERT_EQ(storage.save(kBlob.data(), kBlob.size()), StorageStatus::kOk) << storage.last_error();
  const std::vector<char> bytes = file_bytes();
  ASSERT_EQ(bytes.size(), FileStorage::kHeaderSize + kBlob.size());
  EXPECT_EQ(std::string(bytes.data(), 4), "VTBS");
  EXPECT_EQ(bytes[4], 1);   // version
  EXPECT_EQ(bytes[8], 10);  // length
  EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));

  FileStorage reopened(path_, 64);  // another process, later
  const LoadResult loaded = reopened.load(out.data(), out.size());
  ASSERT_EQ(loaded.status, StorageStatus::kOk) << reopened.last_error();
  ASSERT_EQ(loaded.size, kBlob.size());
  EXPECT_TRUE(std::equal(kBlob.begin(), kBlob.end(), out.begin()));

  EXPECT_EQ(reopened.erase(), StorageStatus::kOk);
  EXPECT_FALSE(std::filesystem::exists(path_));
  EXPECT_EQ(reopened.load(out.data(), out.size()).status, StorageStatus::kEmpty);
  EXPECT_EQ(reopened.erase(), StorageStatus::kOk);
}

TEST_F(FileStorageTest, CorruptionIsDetectedAndNamed) {
  FileStorage storage(path_, 64);
  ASSERT_EQ(storage.save(kBlob.data(), kBlob.size()), StorageStatus::kOk);
  std::vector<std::uint8_t> out(64);
  const std::vector<char> good = file_bytes();

  std::vector<char> flipped = good;
  flipped[FileStorage::kHeaderSize + 3] ^= 0x10;
  write_file(flipped);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("CRC mismatch"), std::string::npos);
  EXPECT_NE(storage.last_error().find(path_), std::string::npos);

  write_file(std::vector<char>(good.begin(), good.begin() + 20));
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("truncated blob"), std::string::npos);

  write_file(std::vector<char>(good.begin(), good.begin() + 7));
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("truncated header"), std::string::npos);

  std::vector<char> magic = good;
  magic[0] = 'X';
  write_file(magic);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("bad magic"), std::string::npos);

  std::vector<char> version = good;
  version[4] = 2;
  write_file(version);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("format version 2"), std::string::npos);

  std::vector<char> trailing = good;
  trailing.push_back(0);
  write_file(trailing);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);

  std::vector<char> huge = good;
  huge[10] = 1;  // length 65546 > capacity 64
  write_file(huge);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kCorrupt);
  EXPECT_NE(storage.last_error().find("exceeds capacity"), std::string::npos);

  write_file(good);
  EXPECT_EQ(storage.load(out.data(), 4).status, StorageStatus::kBufferTooSmall);
  EXPECT_EQ(storage.load(out.data(), out.size()).status, StorageStatus::kOk);
}

TEST_F(FileStorageTest, BoundsAndIoErrors) {
  FileStorage storage(path_, 4);
  EXPECT_EQ(storage.save(kBlob.data(), kBlob.size()), StorageStatus::kTooLarge);
  EXPECT_NE(storage.last_error().find("exceeds capacity 4"), std::string::npos);
  FileStorage nowhere((dir_ / "missing_dir" / "rules.bin").string(), 64);
  EXPECT_EQ(nowhere.save(kBlob.data(), 4), StorageStatus::kIoError);
  EXPECT_NE(nowhere.last_error().find("cannot create"), std::string::npos);
  // A failed save keeps the previous blob.
  FileStorage storage2(path_, 64);
  ASSERT_EQ(storage2.save(kBlob.data(), 3), StorageStatus::kOk);
  EXPECT_EQ(storage2.save(kBlob.data(), 100), StorageStatus::kTooLarge);
  std::vector<std::uint8_t> out(64);
  EXPECT_EQ(storage2.load(out.data(), out.size()).size, 3u);
}

}  // namespace
}  // namespace vertebra::hal
