// Restoring a learner image (firmware/app/learner_image.hpp) from arbitrary bytes: the whole image is checked
// before anything is restored, every failure has its ImageError, and nothing reads outside the blob. An
// image that restores, and holds every rule the learner then has, saves again to the identical bytes (the
// restore rebuilt the table and window exactly).
// Input: [0] mode, then
//   mode even: the blob itself, as the storage holds it;
//   mode odd:  [1] rule count R (mod 64), then the body: a valid header for module 2 of the shipped snake
//              profile (magic, version, neuron, K, fingerprint, R and as many samples as the bytes fill) and a
//              correct CRC are put around it, so the fuzzer reaches the record checks and the learner's
//              restore_rule()/restore_sample() with arbitrary records.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/crc32.hpp"
#include "hal/host/memory_storage.hpp"

namespace {

using namespace vertebra;
using app::Cap;

constexpr std::uint8_t kNeuron = 1;  // module 2

const app::RobotProfile& profile() {
  static const app::RobotProfile p = app::snake_step_profile(5);
  return p;
}

core::Learner<Cap>& fresh_learner() {
  static auto* learner = new core::Learner<Cap>();  // large (the node's window): made once, never freed
  if (!learner->configure(profile().shape(), profile().learner, kNeuron).ok()) std::abort();
  return *learner;
}

void put_u16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFFu);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::vector<std::uint8_t> framed_image(const std::uint8_t* data, std::size_t size) {
  const std::size_t rules = size > 0 ? data[0] % 64u : 0u;
  const std::uint8_t* body = size > 0 ? data + 1 : data;
  const std::size_t body_size = size > 0 ? size - 1 : 0;
  const std::size_t rule_bytes = rules * app::kImageRuleSize<Cap>;
  const std::size_t samples = body_size > rule_bytes ? (body_size - rule_bytes) / app::kImageSampleSize<Cap> : 0;
  const std::size_t total = app::image_size<Cap>(rules, samples);
  std::vector<std::uint8_t> image(total, 0);
  for (std::size_t i = 0; i < 4; ++i) image[i] = app::kImageMagic[i];
  image[4] = app::kImageVersion;
  image[5] = kNeuron;
  image[6] = static_cast<std::uint8_t>(Cap::kInputs);
  put_u32(image, 8, profile().fingerprint());
  put_u16(image, 12, static_cast<std::uint16_t>(rules));
  put_u16(image, 14, static_cast<std::uint16_t>(samples));
  const std::size_t records = total - app::kImageHeaderSize - app::kImageTrailerSize;
  for (std::size_t i = 0; i < records && i < body_size; ++i) image[app::kImageHeaderSize + i] = body[i];
  put_u32(image, total - app::kImageTrailerSize, hal::crc32(image.data(), total - app::kImageTrailerSize));
  return image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::vector<std::uint8_t> blob =
      (data[0] & 1u) != 0 ? framed_image(data + 1, size - 1) : std::vector<std::uint8_t>(data + 1, data + size);
  if (blob.size() > app::kMaxImageSize<Cap>) return 0;
  hal::MemoryStorage store(app::kMaxImageSize<Cap>);
  if (hal::save_blob(store, blob.data(), blob.size()) != hal::StorageStatus::kOk) std::abort();

  core::Learner<Cap>& learner = fresh_learner();
  const app::ImageResult r = app::load_learner_image(store, profile().fingerprint(), learner);
  if (r.error == app::ImageError::kEmpty || r.error == app::ImageError::kStorage) std::abort();  // it is there
  if (!r.ok()) {
    // Refused before restoring anything unless a record was refused.
    if (r.error != app::ImageError::kBadRule && r.error != app::ImageError::kBadSample &&
        (r.rules != 0 || r.samples != 0)) {
      std::abort();
    }
    return 0;
  }
  // The table holds what was restored, plus the roots a configured learner always has (an image may omit them).
  if (r.rules > learner.rule_count() || r.samples != learner.window_size()) std::abort();
  if (r.rules != learner.rule_count()) return 0;  // roots added: a re-save holds more than the image did
  hal::MemoryStorage again(app::kMaxImageSize<Cap>);
  const app::ImageResult saved = app::save_learner_image(learner, profile().fingerprint(), again);
  if (!saved.ok() || again.bytes() != blob) std::abort();
  return 0;
}
