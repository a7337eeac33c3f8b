// TwoSectorStorage over EmulatedFlash: blobs survive a reboot (a new storage object on the same flash), saves
// alternate sectors, a power cut at any point of a save leaves the previous blob, a corrupt sector falls back to
// the other one, and the bounds and the device's rules are enforced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hal/emulated_flash.hpp"
#include "hal/two_sector_storage.hpp"

namespace vertebra::hal {
namespace {

using Storage2 = TwoSectorStorage<EmulatedFlash>;
static_assert(Storage<Storage2>);

constexpr std::size_t kSector = 256;
constexpr std::size_t kUnit = 8;

std::vector<std::uint8_t> pattern(std::size_t n, std::uint8_t seed) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return v;
}

// Saves `blob` in pieces of 1, 2, 3, ... bytes (none aligned to the program unit).
StorageStatus save_in_pieces(Storage2& s, const std::vector<std::uint8_t>& blob) {
  StorageStatus status = s.begin_save();
  if (status != StorageStatus::kOk) return status;
  std::size_t done = 0;
  for (std::size_t piece = 1; done < blob.size(); ++piece) {
    const std::size_t n = std::min(piece, blob.size() - done);
    status = s.append(blob.data() + done, n);
    if (status != StorageStatus::kOk) return status;
    done += n;
  }
  return s.commit();
}

std::vector<std::uint8_t> load(Storage2& s) {
  std::vector<std::uint8_t> out(kSector);
  const LoadResult r = load_blob(s, out.data(), out.size());
  if (r.status != StorageStatus::kOk) return {};
  out.resize(r.size);
  return out;
}

struct Rig {
  std::vector<std::uint8_t> memory = std::vector<std::uint8_t>(3 * kSector, 0x00);  // not erased yet: any content
  EmulatedFlash flash{memory.data(), 3, kSector, kUnit};
};

TEST(TwoSectorStorage, BlobsSurviveARebootAndSavesAlternateSectors) {
  Rig rig;
  ASSERT_EQ(rig.flash.erase(1), StorageStatus::kOk);
  ASSERT_EQ(rig.flash.erase(2), StorageStatus::kOk);
  Storage2 s(rig.flash, 1);
  ASSERT_TRUE(s.usable());
  EXPECT_EQ(s.capacity(), kSector - 16);
  EXPECT_EQ(s.saved().status, StorageStatus::kEmpty);
  const auto a = pattern(101, 1);
  ASSERT_EQ(save_in_pieces(s, a), StorageStatus::kOk);
  EXPECT_EQ(load(s), a);
  // The first save went to sector 1 (the first of the pair); its header is programmed.
  EXPECT_NE(rig.memory[kSector], 0xFF);
  EXPECT_EQ(rig.memory[2 * kSector], 0xFF);

  Storage2 rebooted(rig.flash, 1);
  EXPECT_EQ(load(rebooted), a);
  const auto b = pattern(240, 9);  // the whole capacity
  ASSERT_EQ(save_in_pieces(rebooted, b), StorageStatus::kOk);
  EXPECT_NE(rig.memory[2 * kSector], 0xFF);  // the other sector
  Storage2 third(rig.flash, 1);
  EXPECT_EQ(load(third), b);
  const auto c = pattern(3, 200);
  ASSERT_EQ(save_in_pieces(rebooted, c), StorageStatus::kOk);
  Storage2 again(rig.flash, 1);
  EXPECT_EQ(load(again), c);
  // Sector 0, outside the pair, was never touched.
  for (std::size_t i = 0; i < kSector; ++i) ASSERT_EQ(rig.memory[i], 0x00) << i;
  // An empty blob is a blob.
  ASSERT_EQ(save_blob(again, nullptr, 0), StorageStatus::kOk);
  EXPECT_EQ(again.saved().status, StorageStatus::kOk);
  EXPECT_EQ(again.saved().size, 0u);
}

TEST(TwoSectorStorage, APowerCutAnywhereInASaveLeavesThePreviousBlob) {
  const auto a = pattern(150, 3);
  const auto b = pattern(200, 77);
  // Every point of the second save: after 0, 8, 16, ... programmed bytes (the header is the last 16).
  int interrupted_saves = 0;
  int completed_saves = 0;
  for (std::size_t cut = 0; cut <= 200 + 8 + 16; cut += kUnit) {
    Rig rig;
    Storage2 s(rig.flash, 1);
    ASSERT_EQ(s.erase(), StorageStatus::kOk);
    ASSERT_EQ(save_in_pieces(s, a), StorageStatus::kOk);
    rig.flash.lose_power_after(cut);
    const StorageStatus interrupted = save_in_pieces(s, b);
    rig.flash.restore_power();
    Storage2 rebooted(rig.flash, 1);
    if (interrupted == StorageStatus::kOk) {
      ++completed_saves;
      EXPECT_EQ(load(rebooted), b) << "cut after " << cut;
    } else {
      ++interrupted_saves;
      EXPECT_EQ(load(rebooted), a) << "cut after " << cut;
    }
  }
  // 200 bytes are 25 units, the header 2 more: cuts after 0 to 208 bytes interrupt it, 216 and 224 do not.
  EXPECT_EQ(interrupted_saves, 27);
  EXPECT_EQ(completed_saves, 2);
}

TEST(TwoSectorStorage, ACorruptSectorFallsBackToTheOther) {
  Rig rig;
  Storage2 s(rig.flash, 1);
  ASSERT_EQ(s.erase(), StorageStatus::kOk);
  const auto a = pattern(60, 5);
  const auto b = pattern(70, 6);
  ASSERT_EQ(save_in_pieces(s, a), StorageStatus::kOk);  // sector 1
  ASSERT_EQ(save_in_pieces(s, b), StorageStatus::kOk);  // sector 2, newer
  rig.memory[2 * kSector + 16 + 10] ^= 0x01;           // a bit of b's blob flips
  Storage2 rebooted(rig.flash, 1);
  EXPECT_EQ(load(rebooted), a);
  rig.memory[kSector + 16 + 3] ^= 0x80;  // and one of a's
  Storage2 both(rig.flash, 1);
  EXPECT_EQ(both.saved().status, StorageStatus::kCorrupt);
  std::uint8_t byte = 0;
  EXPECT_EQ(both.read(0, &byte, 1), StorageStatus::kCorrupt);
  // A new save over two corrupt sectors works, and erase forgets everything.
  ASSERT_EQ(save_in_pieces(both, b), StorageStatus::kOk);
  EXPECT_EQ(load(both), b);
  ASSERT_EQ(both.erase(), StorageStatus::kOk);
  EXPECT_EQ(both.saved().status, StorageStatus::kEmpty);
  EXPECT_EQ(both.read(0, &byte, 1), StorageStatus::kEmpty);
}

TEST(TwoSectorStorage, BoundsAndGeometry) {
  Rig rig;
  Storage2 s(rig.flash, 1);
  ASSERT_EQ(s.erase(), StorageStatus::kOk);
  const auto big = pattern(241, 1);
  EXPECT_EQ(save_blob(s, big.data(), big.size()), StorageStatus::kTooLarge);
  EXPECT_EQ(s.commit(), StorageStatus::kNotWriting);
  EXPECT_EQ(s.append(big.data(), 1), StorageStatus::kNotWriting);
  EXPECT_EQ(s.saved().status, StorageStatus::kEmpty);
  const auto a = pattern(20, 2);
  ASSERT_EQ(save_blob(s, a.data(), a.size()), StorageStatus::kOk);
  std::uint8_t out[4] = {};
  EXPECT_EQ(s.read(18, out, 2), StorageStatus::kOk);
  EXPECT_EQ(out[1], a[19]);
  EXPECT_EQ(s.read(18, out, 3), StorageStatus::kOutOfRange);
  EXPECT_EQ(s.read(21, out, 0), StorageStatus::kOutOfRange);

  Storage2 last(rig.flash, 2);  // only one sector left from there
  EXPECT_FALSE(last.usable());
  EXPECT_EQ(last.capacity(), 0u);
  EXPECT_EQ(last.begin_save(), StorageStatus::kIoError);
  EXPECT_EQ(last.saved().status, StorageStatus::kIoError);
  std::vector<std::uint8_t> memory(2 * kSector);
  EmulatedFlash wide(memory.data(), 2, kSector, 32);  // a program unit the 16-byte header cannot be aligned to
  TwoSectorStorage<EmulatedFlash> unaligned(wide, 0);
  EXPECT_FALSE(unaligned.usable());
}

TEST(EmulatedFlash, KeepsNorFlashRules) {
  std::vector<std::uint8_t> memory(2 * kSector, 0x00);
  EmulatedFlash f(memory.data(), 2, kSector, kUnit);
  const auto d = pattern(16, 4);
  EXPECT_EQ(f.program(0, 0, d.data(), 8), StorageStatus::kIoError);  // not erased
  ASSERT_EQ(f.erase(0), StorageStatus::kOk);
  EXPECT_EQ(f.program(0, 4, d.data(), 8), StorageStatus::kIoError);  // unaligned offset
  EXPECT_EQ(f.program(0, 0, d.data(), 5), StorageStatus::kIoError);  // not whole units
  ASSERT_EQ(f.program(0, 0, d.data(), 16), StorageStatus::kOk);
  EXPECT_EQ(f.program(0, 8, d.data(), 8), StorageStatus::kIoError);  // programmed twice
  EXPECT_EQ(f.program(0, kSector - 8, d.data(), 16), StorageStatus::kIoError);  // past the sector
  EXPECT_EQ(f.erase(2), StorageStatus::kIoError);
  std::uint8_t out[16] = {};
  ASSERT_EQ(f.read(0, 0, out, 16), StorageStatus::kOk);
  EXPECT_EQ(out[15], d[15]);
  EXPECT_EQ(f.read(1, kSector - 1, out, 2), StorageStatus::kIoError);
  f.lose_power_after(8);
  ASSERT_EQ(f.erase(1), StorageStatus::kOk);
  EXPECT_EQ(f.program(1, 0, d.data(), 16), StorageStatus::kIoError);  // the first unit made it, then power went
  f.restore_power();
  ASSERT_EQ(f.read(1, 0, out, 16), StorageStatus::kOk);
  EXPECT_EQ(out[7], d[7]);
  EXPECT_EQ(out[8], 0xFF);
}

}  // namespace
}  // namespace vertebra::hal
