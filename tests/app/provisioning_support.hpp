// Shared by the provisioning record's tests: a record as bytes, its CRC made again after an edit, a sentinel
// that a refused decode must leave as it was, and the round trip every good record must make.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "firmware/app/provisioning_record.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/crc32.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::app::test {

using Bytes = std::vector<std::uint8_t>;

inline Bytes encoded(const Provisioning& p) {
  Bytes b(kMaxProvisioningBytes);
  b.resize(encode_provisioning(p, b.data(), b.size()));
  return b;
}

// The CRC of an edited record, so that a check after the CRC's sees the edit.
inline void reseal(Bytes& b) {
  constexpr std::size_t body = kProvisioningBytes - kProvisioningTrailerBytes;
  protocol::le::put_u32(&b[body], hal::crc32(b.data(), body));
}

inline bool same_provisioning(const Provisioning& a, const Provisioning& b) {
  return a.module == b.module && a.node_seed == b.node_seed && same_profile(a.profile, b.profile);
}

// What a decode fills in first: a refused record must leave it exactly so.
inline Provisioning sentinel() {
  Provisioning s{0xAB, 0x5EED5EED5EED5EEDull, multiped_step_profile(12)};
  s.profile.cycle_timeout_us = 4242;
  s.profile.learner.slice_budget = 999;
  return s;
}

// Encodes, decodes and encodes again: the same provisioning (every field, every float bit), the same
// fingerprint and the same bytes. Returns the decoded one.
inline Provisioning expect_round_trip(const Provisioning& p) {
  const Bytes bytes = encoded(p);
  EXPECT_EQ(bytes.size(), kProvisioningBytes);
  Provisioning back = sentinel();
  ProvisioningDetail detail;
  const ProvisioningError e = decode_provisioning(bytes.data(), bytes.size(), back, &detail);
  EXPECT_EQ(e, ProvisioningError::kOk) << to_string(e) << " (" << to_string(detail.profile) << ", byte "
                                       << detail.offset << ")";
  EXPECT_TRUE(same_provisioning(back, p));
  EXPECT_EQ(back.profile.fingerprint(), p.profile.fingerprint());
  EXPECT_EQ(encoded(back), bytes);
  return back;
}

}  // namespace vertebra::app::test
