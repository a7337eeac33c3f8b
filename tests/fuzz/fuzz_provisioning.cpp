// Decoding a provisioning record (firmware/app/provisioning_record.hpp) from arbitrary bytes: nothing reads
// outside them, every failure has its ProvisioningError and leaves the caller's Provisioning as it was, and a
// record that decodes holds a profile that validates and one of its modules, and encodes again to the
// identical bytes (the decoder accepts only what the encoder writes).
// Input: [0] mode, then
//   mode even: the bytes themselves, as a config page holds them (the page may be longer than the record);
//   mode odd:  the record's body (module, seed, profile): a valid header and a correct CRC are put around it,
//              zeroes filling what the input leaves short, so the fuzzer reaches the field, profile and module
//              checks.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "firmware/app/provisioning_record.hpp"
#include "hal/crc32.hpp"
#include "protocol/little_endian.hpp"

namespace {

using namespace vertebra;

constexpr std::size_t kBody = app::kProvisioningBytes - app::kProvisioningTrailerBytes;

std::vector<std::uint8_t> framed_record(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> record(app::kProvisioningBytes, 0);
  for (std::size_t i = 0; i < app::kProvisioningMagic.size(); ++i) record[i] = app::kProvisioningMagic[i];
  record[4] = app::kProvisioningVersion;
  record[5] = static_cast<std::uint8_t>(app::Cap::kOutputs);
  record[6] = static_cast<std::uint8_t>(app::Cap::kInputs);
  record[7] = static_cast<std::uint8_t>(app::kProvisioningThresholds);
  protocol::le::put_u16(&record[8], static_cast<std::uint16_t>(app::kProvisioningBytes));
  for (std::size_t i = 0; i < size && app::kProvisioningHeaderBytes + i < kBody; ++i) {
    record[app::kProvisioningHeaderBytes + i] = data[i];
  }
  protocol::le::put_u32(&record[kBody], hal::crc32(record.data(), kBody));
  return record;
}

// What a decode must not touch unless it succeeds.
app::Provisioning sentinel() {
  app::Provisioning s{0xAB, 0x5EED5EED5EED5EEDull, app::multiped_step_profile(12)};
  s.profile.cycle_timeout_us = 4242;
  return s;
}

bool same(const app::Provisioning& a, const app::Provisioning& b) {
  return a.module == b.module && a.node_seed == b.node_seed && app::same_profile(a.profile, b.profile);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool framed = (data[0] & 1u) != 0;
  // An exact-size copy, so that ASan sees any read past the bytes given.
  const std::vector<std::uint8_t> bytes =
      framed ? framed_record(data + 1, size - 1) : std::vector<std::uint8_t>(data + 1, data + size);

  static const app::Provisioning kSentinel = sentinel();
  app::Provisioning out = kSentinel;
  app::ProvisioningDetail detail;
  const app::ProvisioningError e = app::decode_provisioning(bytes.data(), bytes.size(), out, &detail);
  if (e != app::ProvisioningError::kOk) {
    if (!same(out, kSentinel)) std::abort();
    if (static_cast<int>(e) > static_cast<int>(app::ProvisioningError::kBadModule)) std::abort();
    // Header and CRC are right in a framed record: only the checks after them can refuse it.
    if (framed && e != app::ProvisioningError::kBadField && e != app::ProvisioningError::kBadProfile &&
        e != app::ProvisioningError::kBadModule) {
      std::abort();
    }
    if (e == app::ProvisioningError::kBadField &&
        (detail.offset < app::kProvisioningHeaderBytes || detail.offset >= kBody)) {
      std::abort();
    }
    if (e == app::ProvisioningError::kBadProfile && detail.profile == app::ProfileError::kOk) std::abort();
    return 0;
  }
  if (out.profile.validate() != app::ProfileError::kOk) std::abort();
  if (out.module < 1 || out.module > out.profile.modules) std::abort();
  std::array<std::uint8_t, app::kMaxProvisioningBytes> again{};
  if (app::encode_provisioning(out, again.data(), again.size()) != app::kProvisioningBytes) std::abort();
  if (bytes.size() < app::kProvisioningBytes) std::abort();
  for (std::size_t i = 0; i < app::kProvisioningBytes; ++i) {
    if (again[i] != bytes[i]) std::abort();
  }
  // Decoded again, the same provisioning.
  app::Provisioning twice = kSentinel;
  if (app::decode_provisioning(again.data(), app::kProvisioningBytes, twice) != app::ProvisioningError::kOk ||
      !same(twice, out)) {
    std::abort();
  }
  return 0;
}
