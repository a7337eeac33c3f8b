// The provisioning record (firmware/app/provisioning_record.hpp) on the target: the bytes the Cortex-M4F
// encodes are the ones the compiler computes at compile time, the node's profile and the shipped step profiles
// decode back bit for bit (a NaN's payload and a -0 included), no single-bit flip gets through, and decoding
// takes little of a module's 2 KiB stack.
#include <array>
#include <bit>
#include <cstdint>

#include "firmware/app/provisioning_record.hpp"
#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/stack_paint.hpp"
#include "firmware/boards/mps2_an386/synthetic/scripted_plant.hpp"
#include "hal/crc32.hpp"
#include "tests/target/harness/target_test.hpp"

namespace {

namespace app = vertebra::app;
namespace synthetic = vertebra::board::synthetic;

using Bytes = std::array<std::uint8_t, app::kMaxProvisioningBytes>;

constexpr app::Provisioning odd_bits() {
  app::Provisioning p{3, 0xFEDCBA9876543210ull, app::snake_step_profile(6)};
  p.profile.alphabet[7] = {std::bit_cast<float>(0x7FC01234u), -0.0f};  // unused entries: any bits
  return p;
}

constexpr std::uint32_t record_crc(const app::Provisioning& p) {
  Bytes b{};
  const std::size_t n = app::encode_provisioning(p, b.data(), b.size());
  return vertebra::hal::crc32(b.data(), n);
}

// volatile: computed by the target at run time, not folded by the compiler.
volatile std::uint32_t g_module = 3;

}  // namespace

VTEST(Provisioning, TheTargetEncodesTheBytesTheCompilerComputes) {
  constexpr std::uint32_t kCompiled = record_crc(odd_bits());
  app::Provisioning p = odd_bits();
  p.module = static_cast<std::uint8_t>(g_module);
  VCHECK_EQ(record_crc(p), kCompiled);
}

VTEST(Provisioning, ProfilesRoundTripBitForBit) {
  const app::Provisioning cases[] = {
      {synthetic::kNodeModule, synthetic::kNodeSeed, synthetic::node_profile()},
      {1, 1, app::multiped_step_profile(6)},
      odd_bits(),
  };
  for (const app::Provisioning& p : cases) {
    Bytes bytes{};
    VREQUIRE_EQ(app::encode_provisioning(p, bytes.data(), bytes.size()), app::kProvisioningBytes);
    app::Provisioning back{};
    VREQUIRE_EQ(app::decode_provisioning(bytes.data(), bytes.size(), back), app::ProvisioningError::kOk);
    VCHECK_EQ(back.module, p.module);
    VCHECK_EQ(back.node_seed, p.node_seed);
    VCHECK(app::same_profile(back.profile, p.profile));
    VCHECK_EQ(back.profile.fingerprint(), p.profile.fingerprint());
    Bytes again{};
    VCHECK_EQ(app::encode_provisioning(back, again.data(), again.size()), app::kProvisioningBytes);
    VCHECK(again == bytes);
  }
  app::Provisioning back{};
  Bytes bytes{};
  (void)app::encode_provisioning(odd_bits(), bytes.data(), bytes.size());
  VREQUIRE_EQ(app::decode_provisioning(bytes.data(), bytes.size(), back), app::ProvisioningError::kOk);
  VCHECK_EQ(std::bit_cast<std::uint32_t>(back.profile.alphabet[7].horizontal), 0x7FC01234u);
  VCHECK_EQ(std::bit_cast<std::uint32_t>(back.profile.alphabet[7].vertical), 0x80000000u);
}

VTEST(Provisioning, NoSingleBitFlipGetsThrough) {
  const app::Provisioning p{synthetic::kNodeModule, synthetic::kNodeSeed, synthetic::node_profile()};
  Bytes bytes{};
  VREQUIRE_EQ(app::encode_provisioning(p, bytes.data(), bytes.size()), app::kProvisioningBytes);
  std::uint32_t accepted = 0;
  for (std::size_t at = 0; at < app::kProvisioningBytes; ++at) {
    for (unsigned bit = 0; bit < 8; ++bit) {
      bytes[at] = static_cast<std::uint8_t>(bytes[at] ^ (1u << bit));
      app::Provisioning out{};
      if (app::decode_provisioning(bytes.data(), app::kProvisioningBytes, out) == app::ProvisioningError::kOk) {
        ++accepted;
      }
      bytes[at] = static_cast<std::uint8_t>(bytes[at] ^ (1u << bit));
    }
  }
  VCHECK_EQ(accepted, 0u);
}

// The image decodes its config page before it starts its node, so the decode's stack comes before init()'s,
// not on top of it. Measured beyond the test's own frames (the high water of a paint and a read alone).
VTEST(Provisioning, DecodingTakesLittleStack) {
  static Bytes bytes{};  // the page: not on the stack measured
  static app::Provisioning out{};
  const app::Provisioning p{synthetic::kNodeModule, synthetic::kNodeSeed, synthetic::node_profile()};
  VREQUIRE_EQ(app::encode_provisioning(p, bytes.data(), bytes.size()), app::kProvisioningBytes);
  vertebra::board::paint_stack();
  const std::size_t frames = vertebra::board::stack_high_water_bytes();
  vertebra::board::paint_stack();
  const app::ProvisioningError e = app::decode_provisioning(bytes.data(), bytes.size(), out);
  const std::size_t used = vertebra::board::stack_high_water_bytes();
  VCHECK_EQ(e, app::ProvisioningError::kOk);
  VREQUIRE(used >= frames);
  vertebra::board::console::write("main stack used by decode_provisioning(): ");
  vertebra::board::console::write_unsigned(static_cast<std::uint32_t>(used - frames));
  vertebra::board::console::write(" bytes beyond the test's ");
  vertebra::board::console::write_unsigned(static_cast<std::uint32_t>(frames));
  vertebra::board::console::write("\n");
  VCHECK_LT(used - frames, 1024u);
}
