// The learner image: what a module saves when asked to save its rules (the service kSaveRules), and restores
// when it starts. It holds the rule table and the experience window the rules were learned from, because the
// learner's statistics are exact sums over the window: a rule restored without its samples would have no
// estimate to decide with, and one restored with saved sums could never have them subtracted again. Replaying
// the samples rebuilds every statistic exactly, so the restored module decides as the saved one did.
//
// Layout (little-endian), for a capacity with K inputs per neuron:
//   header, 16 bytes:
//     [0..3]   magic "VLRN"
//     [4]      format version (kImageVersion)
//     [5]      the learner's own neuron (0-based; 0xFF for a learner of all neurons)
//     [6]      K (an image from a firmware with another input capacity is refused)
//     [7]      0
//     [8..11]  the robot profile's fingerprint (RobotProfile::fingerprint())
//     [12..13] rule count R
//     [14..15] sample count S
//   R rules, 3 + K bytes each, in table order:
//     [0] neuron (0xFF: a common rule), [1..K] level per input (0xFF: no condition), [K+1] output,
//     [K+2] flags: bit 0 the rule is a law (other bits 0)
//   S samples, 5 + K bytes each, oldest first:
//     [0] neuron, [1] output, [2..3] reward (int16, raw units), [4..3+K] level per input (0xFF: absent),
//     [4+K] flags: bit 0 the sample is "high" for the Fisher test (Learner::window_high()), other bits 0
//   trailer, 4 bytes: CRC-32 (hal/crc32.hpp) of every byte before it, so the image is checked whatever the storage
//   under it checks itself (MemoryStorage and a raw flash driver check nothing).
//
// Saving streams through the Storage in pieces of one record, so it needs no buffer the size of the image.
// Loading checks the whole image (length, fingerprint, CRC) before it restores anything.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/learner.hpp"
#include "hal/crc32.hpp"
#include "hal/storage.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::app {

inline constexpr std::array<std::uint8_t, 4> kImageMagic = {'V', 'L', 'R', 'N'};
inline constexpr std::uint8_t kImageVersion = 1;
inline constexpr std::size_t kImageHeaderSize = 16;
inline constexpr std::size_t kImageTrailerSize = 4;
inline constexpr std::uint8_t kImageRuleLaw = 0x01;
inline constexpr std::uint8_t kImageSampleHigh = 0x01;

template <class Cap>
inline constexpr std::size_t kImageRuleSize = 3 + Cap::kInputs;
template <class Cap>
inline constexpr std::size_t kImageSampleSize = 5 + Cap::kInputs;

template <class Cap>
constexpr std::size_t image_size(std::size_t rules, std::size_t samples) {
  return kImageHeaderSize + rules * kImageRuleSize<Cap> + samples * kImageSampleSize<Cap> + kImageTrailerSize;
}
// The largest image a learner of this capacity writes: a full table and a full window.
template <class Cap>
inline constexpr std::size_t kMaxImageSize = image_size<Cap>(Cap::kRules, Cap::kWindow);

enum class ImageError : std::uint8_t {
  kOk = 0,
  kEmpty,          // nothing saved
  kStorage,        // the storage failed (ImageResult::storage says how)
  kTooLarge,       // the image does not fit the storage
  kBadMagic,
  kBadVersion,
  kOtherCapacity,  // saved by a firmware with another number of inputs per neuron
  kOtherNeuron,    // saved by another module's learner
  kOtherProfile,   // saved under another robot profile (fingerprint)
  kBadLength,      // the blob's length does not match its counts, or a count exceeds the capacity
  kBadCrc,
  kBadRule,        // the learner refused rule `index` (ImageResult::restore says why)
  kBadSample,      // the learner refused sample `index`
};

struct ImageResult {
  ImageError error = ImageError::kOk;
  hal::StorageStatus storage = hal::StorageStatus::kOk;    // kStorage: the failed operation's status
  core::RestoreStatus restore = core::RestoreStatus::kOk;  // kBadRule: why the learner refused it
  std::uint16_t index = 0;                                 // kBadRule / kBadSample: which record
  std::uint16_t rules = 0;                                 // rules written or restored
  std::uint16_t samples = 0;                               // samples written or restored
  constexpr bool ok() const { return error == ImageError::kOk; }
};

constexpr const char* to_string(ImageError e) {
  switch (e) {
    case ImageError::kOk: return "ok";
    case ImageError::kEmpty: return "no image saved";
    case ImageError::kStorage: return "storage failed";
    case ImageError::kTooLarge: return "image larger than the storage";
    case ImageError::kBadMagic: return "not a learner image (bad magic)";
    case ImageError::kBadVersion: return "unknown image format version";
    case ImageError::kOtherCapacity: return "image from a firmware with another input capacity";
    case ImageError::kOtherNeuron: return "image saved by another module";
    case ImageError::kOtherProfile: return "image saved under another robot profile";
    case ImageError::kBadLength: return "image length does not match its rule and sample counts";
    case ImageError::kBadCrc: return "image CRC mismatch";
    case ImageError::kBadRule: return "the learner refused a saved rule";
    case ImageError::kBadSample: return "the learner refused a saved sample";
  }
  return "invalid image error";
}

namespace image_detail {

// Appends one piece to the storage and to the running CRC.
template <hal::Storage S>
bool emit(S& storage, hal::Crc32& crc, const std::uint8_t* data, std::size_t size, ImageResult& result) {
  crc.add(data, size);
  const hal::StorageStatus status = storage.append(data, size);
  if (status == hal::StorageStatus::kOk) return true;
  result.error = status == hal::StorageStatus::kTooLarge ? ImageError::kTooLarge : ImageError::kStorage;
  result.storage = status;
  return false;
}

template <hal::Storage S>
bool fetch(S& storage, std::size_t offset, std::uint8_t* out, std::size_t size, ImageResult& result) {
  const hal::StorageStatus status = storage.read(offset, out, size);
  if (status == hal::StorageStatus::kOk) return true;
  result.error = ImageError::kStorage;
  result.storage = status;
  return false;
}

}  // namespace image_detail

// Writes the learner's table and window as the saved image (replacing the previous one only on success).
template <class Cap, hal::Storage S>
[[nodiscard]] ImageResult save_learner_image(const core::Learner<Cap>& learner, std::uint32_t fingerprint, S& storage) {
  using namespace image_detail;
  ImageResult result;
  const std::size_t rules = learner.rule_count();
  const std::size_t samples = learner.window_size();
  if (image_size<Cap>(rules, samples) > storage.capacity()) {
    result.error = ImageError::kTooLarge;
    return result;
  }
  hal::StorageStatus status = storage.begin_save();
  if (status != hal::StorageStatus::kOk) {
    result.error = ImageError::kStorage;
    result.storage = status;
    return result;
  }
  hal::Crc32 crc;
  std::array<std::uint8_t, kImageHeaderSize> header{};
  for (std::size_t i = 0; i < kImageMagic.size(); ++i) header[i] = kImageMagic[i];
  header[4] = kImageVersion;
  header[5] = learner.own_neuron();
  header[6] = static_cast<std::uint8_t>(Cap::kInputs);
  protocol::le::put_u32(&header[8], fingerprint);
  protocol::le::put_u16(&header[12], static_cast<std::uint16_t>(rules));
  protocol::le::put_u16(&header[14], static_cast<std::uint16_t>(samples));
  if (!emit(storage, crc, header.data(), header.size(), result)) return result;

  for (std::size_t i = 0; i < rules; ++i) {
    const core::RuleInfo<Cap> info = learner.rule(i);
    std::array<std::uint8_t, kImageRuleSize<Cap>> record{};
    record[0] = info.premise.neuron;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) record[1 + k] = info.premise.levels[k];
    record[1 + Cap::kInputs] = info.premise.output;
    record[2 + Cap::kInputs] = info.law ? kImageRuleLaw : std::uint8_t{0};
    if (!emit(storage, crc, record.data(), record.size(), result)) return result;
    ++result.rules;
  }
  for (std::size_t i = 0; i < samples; ++i) {
    const core::Sample<Cap> s = learner.window_sample(i);
    std::array<std::uint8_t, kImageSampleSize<Cap>> record{};
    record[0] = s.neuron;
    record[1] = s.output;
    protocol::le::put_u16(&record[2], static_cast<std::uint16_t>(s.reward));
    for (std::size_t k = 0; k < Cap::kInputs; ++k) record[4 + k] = s.levels[k];
    record[4 + Cap::kInputs] = learner.window_high(i) ? kImageSampleHigh : std::uint8_t{0};
    if (!emit(storage, crc, record.data(), record.size(), result)) return result;
    ++result.samples;
  }
  std::array<std::uint8_t, kImageTrailerSize> trailer{};
  protocol::le::put_u32(trailer.data(), crc.value());
  if (!emit(storage, crc, trailer.data(), trailer.size(), result)) return result;
  status = storage.commit();
  if (status != hal::StorageStatus::kOk) {
    result.error = ImageError::kStorage;
    result.storage = status;
  }
  return result;
}

// Restores the saved image into `learner`, which must be configured (for the same neuron, under the profile
// whose fingerprint is given) and must not have learned anything yet. The whole image is checked first; if a
// record is then refused, the learner is left part-restored and the caller must configure it again.
template <class Cap, hal::Storage S>
[[nodiscard]] ImageResult load_learner_image(S& storage, std::uint32_t fingerprint, core::Learner<Cap>& learner) {
  using namespace image_detail;
  ImageResult result;
  const hal::LoadResult saved = storage.saved();
  if (saved.status == hal::StorageStatus::kEmpty) {
    result.error = ImageError::kEmpty;
    return result;
  }
  if (saved.status != hal::StorageStatus::kOk) {
    result.error = ImageError::kStorage;
    result.storage = saved.status;
    return result;
  }
  if (saved.size < kImageHeaderSize + kImageTrailerSize) {
    result.error = ImageError::kBadLength;
    return result;
  }
  std::array<std::uint8_t, kImageHeaderSize> header{};
  if (!fetch(storage, 0, header.data(), header.size(), result)) return result;
  for (std::size_t i = 0; i < kImageMagic.size(); ++i) {
    if (header[i] != kImageMagic[i]) {
      result.error = ImageError::kBadMagic;
      return result;
    }
  }
  if (header[4] != kImageVersion) {
    result.error = ImageError::kBadVersion;
    return result;
  }
  if (header[6] != Cap::kInputs) {
    result.error = ImageError::kOtherCapacity;
    return result;
  }
  if (header[5] != learner.own_neuron()) {
    result.error = ImageError::kOtherNeuron;
    return result;
  }
  if (protocol::le::get_u32(&header[8]) != fingerprint) {
    result.error = ImageError::kOtherProfile;
    return result;
  }
  const std::uint16_t rules = protocol::le::get_u16(&header[12]);
  const std::uint16_t samples = protocol::le::get_u16(&header[14]);
  if (rules > Cap::kRules || samples > Cap::kWindow || saved.size != image_size<Cap>(rules, samples)) {
    result.error = ImageError::kBadLength;
    return result;
  }

  // The CRC over everything before the trailer, read in small pieces.
  hal::Crc32 crc;
  const std::size_t body_end = saved.size - kImageTrailerSize;
  std::array<std::uint8_t, 32> chunk{};
  for (std::size_t offset = 0; offset < body_end;) {
    const std::size_t n = body_end - offset < chunk.size() ? body_end - offset : chunk.size();
    if (!fetch(storage, offset, chunk.data(), n, result)) return result;
    crc.add(chunk.data(), n);
    offset += n;
  }
  std::array<std::uint8_t, kImageTrailerSize> trailer{};
  if (!fetch(storage, body_end, trailer.data(), trailer.size(), result)) return result;
  if (protocol::le::get_u32(trailer.data()) != crc.value()) {
    result.error = ImageError::kBadCrc;
    return result;
  }

  std::size_t offset = kImageHeaderSize;
  // A root (a rule of Y alone) is in a configured learner already, so restore_rule() takes it and sets its law
  // flag; in an image it appears once, like every rule. A second one is refused here (kDuplicate), so an image
  // that restores is exactly the table the learner then has.
  std::array<bool, 256> root_seen{};
  for (std::uint16_t i = 0; i < rules; ++i) {
    std::array<std::uint8_t, kImageRuleSize<Cap>> record{};
    if (!fetch(storage, offset, record.data(), record.size(), result)) return result;
    offset += record.size();
    core::Premise<Cap> premise;
    premise.neuron = record[0];
    for (std::size_t k = 0; k < Cap::kInputs; ++k) premise.levels[k] = record[1 + k];
    premise.output = record[1 + Cap::kInputs];
    const std::uint8_t flags = record[2 + Cap::kInputs];
    const bool root = premise.length() == 1;
    const core::RestoreStatus status =
        (flags & ~kImageRuleLaw) != 0      ? core::RestoreStatus::kNotApplicable
        : root && root_seen[premise.output] ? core::RestoreStatus::kDuplicate
                                            : learner.restore_rule(premise, (flags & kImageRuleLaw) != 0);
    if (root) root_seen[premise.output] = true;
    if (status != core::RestoreStatus::kOk) {
      result.error = ImageError::kBadRule;
      result.restore = status;
      result.index = i;
      return result;
    }
    ++result.rules;
  }
  for (std::uint16_t i = 0; i < samples; ++i) {
    std::array<std::uint8_t, kImageSampleSize<Cap>> record{};
    if (!fetch(storage, offset, record.data(), record.size(), result)) return result;
    offset += record.size();
    core::Sample<Cap> s;
    s.neuron = record[0];
    s.output = record[1];
    s.reward = static_cast<std::int16_t>(protocol::le::get_u16(&record[2]));
    for (std::size_t k = 0; k < Cap::kInputs; ++k) s.levels[k] = record[4 + k];
    const std::uint8_t flags = record[4 + Cap::kInputs];
    if ((flags & ~kImageSampleHigh) != 0 ||
        learner.restore_sample(s, (flags & kImageSampleHigh) != 0) != core::SampleStatus::kOk) {
      result.error = ImageError::kBadSample;
      result.index = i;
      return result;
    }
    ++result.samples;
  }
  return result;
}

}  // namespace vertebra::app
