// The provisioning record: the bytes that tell a module who it is and what robot it belongs to. A module's image
// cannot read a robot file (TOML), so the host (or, for a real module, the factory programmer) writes this record
// into the module's config page; the image decodes it at boot and starts its node with
// node.init(record.profile, record.module, record.node_seed). The node must then learn exactly as a host node
// given the same profile, id and seed, so the record holds every field of the RobotProfile bit for bit (every
// array entry, used or not; floats as their IEEE-754 bit patterns) and decode(encode(p)) is p (same_profile()).
//
// Layout (little-endian), for the node capacity (app::Cap: A = kOutputs alphabet entries, K = kInputs input
// slots, T = kLevels - 1 thresholds per quantizer); offsets for A = 8, K = 4, T = 11 in brackets:
//   header, 10 bytes:
//     [0..3]   magic "VTPR"
//     [4]      format version (kProvisioningVersion)
//     [5]      A, [6] K, [7] T: a record written for another capacity is refused
//     [8..9]   total length in bytes, the CRC included (kProvisioningBytes: 366)
//   identity, 9 bytes:
//     [10]     module id (1..modules)
//     [11..18] the node's seed (u64): the seed its node is initialised with, not the run's
//   profile, RobotProfile's fields in declaration order:
//     [19] modules, [20] outputs, [21] alphabet_kind, [22] phases, [23] turn_outputs, [24] turn_deviation (i8),
//     [25] left_sign (i8)
//     [26..89]   alphabet: A entries of {horizontal f32, vertical f32}
//     [90..313]  inputs: K slots of 4 + 4 (T + 2) bytes: source, scope, quantizer kind, quantizer levels,
//                lo f32, hi f32, T thresholds f32
//     [314..350] learner (core::LearnerParams, 37 bytes): alpha f32, min_support u16, d0, d_max, test,
//                exploration f32, min_decision_length, min_decision_inputs, decision, optimism f32,
//                slice_budget u32, sample_work_in_budget (0/1), window u32, fixed_threshold (0/1), threshold i16,
//                retrial_samples u32, first_root
//     [351..354] cycle_timeout_us u32, [355] reward_horizon, [356] error_page_every, [357] experience,
//     [358] phase_advance, [359] phase_lag, [360..361] warmup_cycles u16
//   trailer, 4 bytes: [362..365] CRC-32 (hal/crc32.hpp) of every byte before it
// Enums are their underlying values. A quantizer is stored as its kind, levels, lo, hi and thresholds; a
// decoded one is rebuilt with Quantizer's own factories, so only the states they make are accepted (an absent
// quantizer is all zeroes, a uniform one has zero thresholds, a thresholds one zero lo/hi and zero thresholds
// past its levels, levels 0 meaning too many thresholds): any other bytes there are a bad field, and every
// record that decodes encodes again to the same bytes.
//
// Decoding checks, in order: the size against the header, the magic (an erased page, 0xFF, or zeroes: no record),
// the version, the capacity, the length, the size against the length, the CRC, every field's range (enums,
// flags, quantizers), the profile (RobotProfile::validate()) and the module id against its modules. `out` is
// written only when all of them pass. The bytes after the length (the rest of a flash page) are not read.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "firmware/app/robot_profile.hpp"
#include "hal/crc32.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::app {

struct Provisioning {
  std::uint8_t module = 0;      // this module's id, 1..profile.modules
  std::uint64_t node_seed = 0;  // the seed node.init() takes
  RobotProfile profile{};
};

inline constexpr std::array<std::uint8_t, 4> kProvisioningMagic = {'V', 'T', 'P', 'R'};
// 3: LearnerParams::retrial_samples; 4: RobotProfile::warmup_cycles; 5: LearnerParams::first_root
inline constexpr std::uint8_t kProvisioningVersion = 5;

inline constexpr std::size_t kProvisioningHeaderBytes = 10;
inline constexpr std::size_t kProvisioningIdentityBytes = 9;
inline constexpr std::size_t kProvisioningThresholds = Cap::kLevels - 1;
inline constexpr std::size_t kProvisioningInputBytes = 4 + 4 * (kProvisioningThresholds + 2);
inline constexpr std::size_t kProvisioningLearnerBytes = 37;
inline constexpr std::size_t kProvisioningProfileBytes =
    7 + 8 * Cap::kOutputs + Cap::kInputs * kProvisioningInputBytes + kProvisioningLearnerBytes + 11;
inline constexpr std::size_t kProvisioningTrailerBytes = 4;
// Every record of this format and capacity has this size.
inline constexpr std::size_t kProvisioningBytes =
    kProvisioningHeaderBytes + kProvisioningIdentityBytes + kProvisioningProfileBytes + kProvisioningTrailerBytes;
// The room a config page (or a buffer) keeps for a record: this format's size rounded up to 64 bytes, so that
// the reservation need not move with every change of the format, only when one outgrows it.
inline constexpr std::size_t kMaxProvisioningBytes = 384;
static_assert(kProvisioningBytes <= kMaxProvisioningBytes, "the record outgrew kMaxProvisioningBytes");
static_assert(kMaxProvisioningBytes <= 0xFFFF, "the length field is 16 bits");
static_assert(Cap::kOutputs <= 0xFF && Cap::kInputs <= 0xFF && kProvisioningThresholds <= 0xFF,
              "the header holds the capacity in bytes");

// The encoder takes RobotProfile, InputSpec, hal::JointTargets and core::LearnerParams apart with structured
// bindings, so a field added to one of them fails to compile until the record holds it (then bump
// kProvisioningVersion). Quantizer's fields are private: its size stands guard for them.
static_assert(sizeof(core::Quantizer<Cap::kLevels>) == 12 + 4 * kProvisioningThresholds,
              "Quantizer changed: update the provisioning record");

enum class ProvisioningError : std::uint8_t {
  kOk = 0,
  kTooShort,       // fewer bytes than the header, or than the length the header gives
  kNoRecord,       // bad magic: an erased page (0xFF), zeroes, or something else
  kBadVersion,     // a format version this firmware does not read
  kOtherCapacity,  // written for a firmware with another alphabet, input or level capacity
  kBadLength,      // the length field is not this format's record size
  kBadCrc,
  kBadField,    // an enum or flag value that does not exist, or a quantizer its factories cannot make
  kBadProfile,  // RobotProfile::validate() refused the profile (ProvisioningDetail::profile says why)
  kBadModule,   // the module id is 0 or beyond the profile's modules
};

constexpr const char* to_string(ProvisioningError e) {
  switch (e) {
    case ProvisioningError::kOk: return "ok";
    case ProvisioningError::kTooShort: return "provisioning record truncated";
    case ProvisioningError::kNoRecord: return "no provisioning record (bad magic: erased or blank page?)";
    case ProvisioningError::kBadVersion: return "unknown provisioning record version";
    case ProvisioningError::kOtherCapacity: return "provisioning record for a firmware of another capacity";
    case ProvisioningError::kBadLength: return "provisioning record length does not match its format";
    case ProvisioningError::kBadCrc: return "provisioning record CRC mismatch";
    case ProvisioningError::kBadField: return "a provisioning record field is out of range";
    case ProvisioningError::kBadProfile: return "the provisioned robot profile is invalid";
    case ProvisioningError::kBadModule: return "the provisioned module id is not one of the robot's modules";
  }
  return "invalid provisioning error";
}

// More about a refusal, for a person: kBadProfile's reason, kBadField's byte offset.
struct ProvisioningDetail {
  ProfileError profile = ProfileError::kOk;
  std::uint16_t offset = 0;
};

namespace provisioning_detail {

// Appends to a buffer that encode_provisioning() has checked is large enough; a write past it is dropped.
class Writer {
 public:
  constexpr Writer(std::uint8_t* out, std::size_t capacity) : out_(out), capacity_(capacity) {}
  constexpr void u8(std::uint8_t v) {
    if (at_ < capacity_) out_[at_] = v;
    ++at_;
  }
  constexpr void i8(std::int8_t v) { u8(static_cast<std::uint8_t>(v)); }
  constexpr void u16(std::uint16_t v) {
    std::array<std::uint8_t, 2> b{};
    protocol::le::put_u16(b.data(), v);
    bytes(b.data(), b.size());
  }
  constexpr void u32(std::uint32_t v) {
    std::array<std::uint8_t, 4> b{};
    protocol::le::put_u32(b.data(), v);
    bytes(b.data(), b.size());
  }
  constexpr void u64(std::uint64_t v) {
    std::array<std::uint8_t, 8> b{};
    protocol::le::put_u64(b.data(), v);
    bytes(b.data(), b.size());
  }
  constexpr void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  template <class E>
  constexpr void e8(E v) {
    u8(static_cast<std::uint8_t>(v));
  }
  constexpr std::size_t size() const { return at_; }

 private:
  constexpr void bytes(const std::uint8_t* b, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) u8(b[i]);
  }
  std::uint8_t* out_;
  std::size_t capacity_;
  std::size_t at_ = 0;
};

// Reads `size` bytes from `in`: a read past them gives zeroes and marks the reader failed. A value out of range
// marks the first bad field's offset.
class Reader {
 public:
  constexpr Reader(const std::uint8_t* in, std::size_t size, std::size_t at) : in_(in), size_(size), at_(at) {}
  constexpr std::uint8_t u8() {
    if (at_ >= size_) {
      overrun_ = true;
      return 0;
    }
    return in_[at_++];
  }
  constexpr std::int8_t i8() { return static_cast<std::int8_t>(u8()); }
  constexpr std::uint16_t u16() {
    std::array<std::uint8_t, 2> b{};
    bytes(b.data(), b.size());
    return protocol::le::get_u16(b.data());
  }
  constexpr std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  constexpr std::uint32_t u32() {
    std::array<std::uint8_t, 4> b{};
    bytes(b.data(), b.size());
    return protocol::le::get_u32(b.data());
  }
  constexpr std::uint64_t u64() {
    std::array<std::uint8_t, 8> b{};
    bytes(b.data(), b.size());
    return protocol::le::get_u64(b.data());
  }
  constexpr float f32() { return std::bit_cast<float>(u32()); }
  // An enum stored as its underlying byte, whose values are 0..last.
  template <class E>
  constexpr E e8(E last) {
    const std::size_t at = at_;
    const std::uint8_t v = u8();
    if (v > static_cast<std::uint8_t>(last)) bad(at);
    return static_cast<E>(v);
  }
  constexpr bool flag() {
    const std::size_t at = at_;
    const std::uint8_t v = u8();
    if (v > 1) bad(at);
    return v == 1;
  }
  constexpr void bad(std::size_t at) {
    if (!bad_) bad_offset_ = at;
    bad_ = true;
  }
  constexpr std::size_t at() const { return at_; }
  constexpr bool overrun() const { return overrun_; }
  constexpr bool has_bad_field() const { return bad_; }
  constexpr std::size_t bad_offset() const { return bad_offset_; }

 private:
  constexpr void bytes(std::uint8_t* b, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) b[i] = u8();
  }
  const std::uint8_t* in_;
  std::size_t size_;
  std::size_t at_;
  bool overrun_ = false;
  bool bad_ = false;
  std::size_t bad_offset_ = 0;
};

using Quantizer = core::Quantizer<Cap::kLevels>;

constexpr void put_quantizer(Writer& w, const Quantizer& q) {
  w.e8(q.kind());
  w.u8(q.levels());
  w.f32(q.lo());
  w.f32(q.hi());
  for (std::size_t i = 0; i < kProvisioningThresholds; ++i) w.f32(q.threshold(i));
}

// The quantizer the bytes describe, rebuilt with Quantizer's factories; a bad field unless its state is exactly
// the stored one (see the layout comment).
constexpr Quantizer get_quantizer(Reader& r) {
  const std::size_t at = r.at();
  const std::uint8_t kind = r.u8();
  const std::uint8_t levels = r.u8();
  const std::uint32_t lo = r.u32();
  const std::uint32_t hi = r.u32();
  std::array<std::uint32_t, kProvisioningThresholds> raw{};
  std::array<float, kProvisioningThresholds> thresholds{};
  for (std::size_t i = 0; i < kProvisioningThresholds; ++i) {
    raw[i] = r.u32();
    thresholds[i] = std::bit_cast<float>(raw[i]);
  }
  Quantizer q;
  switch (kind) {
    case static_cast<std::uint8_t>(core::QuantizerKind::kNoInput): q = Quantizer::absent(); break;
    case static_cast<std::uint8_t>(core::QuantizerKind::kUniform):
      q = Quantizer::uniform(std::bit_cast<float>(lo), std::bit_cast<float>(hi), levels);
      break;
    case static_cast<std::uint8_t>(core::QuantizerKind::kThresholds):
      if (levels > Cap::kLevels) {
        r.bad(at);
        return Quantizer{};
      }
      // Levels 0 is the state thresholds() leaves when given too many: make it the same way.
      q = levels == 0 ? Quantizer::thresholds(nullptr, Cap::kLevels)
                      : Quantizer::thresholds(thresholds.data(), static_cast<std::size_t>(levels - 1));
      break;
    default: r.bad(at); return Quantizer{};
  }
  bool same = static_cast<std::uint8_t>(q.kind()) == kind && q.levels() == levels &&
              std::bit_cast<std::uint32_t>(q.lo()) == lo && std::bit_cast<std::uint32_t>(q.hi()) == hi;
  for (std::size_t i = 0; i < kProvisioningThresholds; ++i) {
    same = same && std::bit_cast<std::uint32_t>(q.threshold(i)) == raw[i];
  }
  if (!same) r.bad(at);
  return q;
}

constexpr void put_learner(Writer& w, const core::LearnerParams& l) {
  const auto& [alpha, min_support, d0, d_max, test, exploration, min_decision_length, min_decision_inputs, decision,
               optimism, slice_budget, sample_work_in_budget, window, fixed_threshold, threshold, retrial_samples,
               first_root] = l;
  w.f32(alpha);
  w.u16(min_support);
  w.u8(d0);
  w.u8(d_max);
  w.e8(test);
  w.f32(exploration);
  w.u8(min_decision_length);
  w.u8(min_decision_inputs);
  w.e8(decision);
  w.f32(optimism);
  w.u32(slice_budget);
  w.u8(sample_work_in_budget ? 1 : 0);
  w.u32(window);
  w.u8(fixed_threshold ? 1 : 0);
  w.u16(static_cast<std::uint16_t>(threshold));
  w.u32(retrial_samples);
  w.u8(first_root);
}

constexpr core::LearnerParams get_learner(Reader& r) {
  core::LearnerParams l{};
  l.alpha = r.f32();
  l.min_support = r.u16();
  l.d0 = r.u8();
  l.d_max = r.u8();
  l.test = r.e8(core::TestKind::kFisher);
  l.exploration = r.f32();
  l.min_decision_length = r.u8();
  l.min_decision_inputs = r.u8();
  l.decision = r.e8(core::DecisionRule::kOptimistic);
  l.optimism = r.f32();
  l.slice_budget = r.u32();
  l.sample_work_in_budget = r.flag();
  l.window = r.u32();
  l.fixed_threshold = r.flag();
  l.threshold = r.i16();
  l.retrial_samples = r.u32();
  l.first_root = r.u8();
  return l;
}

}  // namespace provisioning_detail

// Writes the record of `p` to out[0..capacity) and returns its size (kProvisioningBytes), or 0 when `capacity`
// is smaller than that (nothing written). The fields are written as they are, valid or not: decode checks them.
constexpr std::size_t encode_provisioning(const Provisioning& p, std::uint8_t* out, std::size_t capacity) {
  if (out == nullptr || capacity < kProvisioningBytes) return 0;
  using provisioning_detail::Writer;
  Writer w(out, capacity);
  for (std::uint8_t b : kProvisioningMagic) w.u8(b);
  w.u8(kProvisioningVersion);
  w.u8(static_cast<std::uint8_t>(Cap::kOutputs));
  w.u8(static_cast<std::uint8_t>(Cap::kInputs));
  w.u8(static_cast<std::uint8_t>(kProvisioningThresholds));
  w.u16(static_cast<std::uint16_t>(kProvisioningBytes));

  w.u8(p.module);
  w.u64(p.node_seed);

  const auto& [modules, outputs, alphabet_kind, phases, turn_outputs, turn_deviation, left_sign, alphabet, inputs,
               learner, cycle_timeout_us, reward_horizon, error_page_every, experience, phase_advance, phase_lag,
               warmup_cycles] = p.profile;
  w.u8(modules);
  w.u8(outputs);
  w.e8(alphabet_kind);
  w.u8(phases);
  w.u8(turn_outputs);
  w.i8(turn_deviation);
  w.i8(left_sign);
  for (const hal::JointTargets& t : alphabet) {
    const auto& [horizontal, vertical] = t;
    w.f32(horizontal);
    w.f32(vertical);
  }
  for (const InputSpec& in : inputs) {
    const auto& [source, scope, quantizer] = in;
    w.e8(source);
    w.e8(scope);
    provisioning_detail::put_quantizer(w, quantizer);
  }
  provisioning_detail::put_learner(w, learner);
  w.u32(cycle_timeout_us);
  w.u8(reward_horizon);
  w.u8(error_page_every);
  w.e8(experience);
  w.u8(phase_advance);
  w.u8(phase_lag);
  w.u16(warmup_cycles);

  w.u32(hal::crc32(out, w.size()));
  return w.size();
}

// Decodes the record at in[0..size) (size may be a whole config page: the bytes after the record's length are
// ignored). On kOk `out` holds it; on any error `out` is untouched and `detail`, when given, says more.
constexpr ProvisioningError decode_provisioning(const std::uint8_t* in, std::size_t size, Provisioning& out,
                                                ProvisioningDetail* detail = nullptr) {
  if (in == nullptr || size < kProvisioningHeaderBytes) return ProvisioningError::kTooShort;
  for (std::size_t i = 0; i < kProvisioningMagic.size(); ++i) {
    if (in[i] != kProvisioningMagic[i]) return ProvisioningError::kNoRecord;
  }
  if (in[4] != kProvisioningVersion) return ProvisioningError::kBadVersion;
  if (in[5] != Cap::kOutputs || in[6] != Cap::kInputs || in[7] != kProvisioningThresholds) {
    return ProvisioningError::kOtherCapacity;
  }
  const std::size_t length = protocol::le::get_u16(&in[8]);
  if (length != kProvisioningBytes) return ProvisioningError::kBadLength;
  if (size < length) return ProvisioningError::kTooShort;
  const std::size_t body = length - kProvisioningTrailerBytes;
  if (protocol::le::get_u32(&in[body]) != hal::crc32(in, body)) return ProvisioningError::kBadCrc;

  provisioning_detail::Reader r(in, body, kProvisioningHeaderBytes);
  Provisioning p{};
  p.module = r.u8();
  p.node_seed = r.u64();

  RobotProfile& f = p.profile;
  f.modules = r.u8();
  f.outputs = r.u8();
  f.alphabet_kind = r.e8(AlphabetKind::kStep);
  f.phases = r.u8();
  f.turn_outputs = r.u8();
  f.turn_deviation = r.i8();
  f.left_sign = r.i8();
  for (hal::JointTargets& t : f.alphabet) {
    t.horizontal = r.f32();
    t.vertical = r.f32();
  }
  for (InputSpec& spec : f.inputs) {
    spec.source = r.e8(InputSource::kGoalBearing);
    spec.scope = r.e8(InputScope::kFollowers);
    spec.quantizer = provisioning_detail::get_quantizer(r);
  }
  f.learner = provisioning_detail::get_learner(r);
  f.cycle_timeout_us = r.u32();
  f.reward_horizon = r.u8();
  f.error_page_every = r.u8();
  f.experience = r.e8(Experience::kOwn);
  f.phase_advance = r.u8();
  f.phase_lag = r.u8();
  f.warmup_cycles = r.u16();

  // The layout above reads exactly the body: anything else is a bug here, reported rather than trusted.
  if (r.overrun() || r.at() != body) return ProvisioningError::kBadLength;
  if (r.has_bad_field()) {
    if (detail != nullptr) detail->offset = static_cast<std::uint16_t>(r.bad_offset());
    return ProvisioningError::kBadField;
  }
  const ProfileError why = f.validate();
  if (why != ProfileError::kOk) {
    if (detail != nullptr) detail->profile = why;
    return ProvisioningError::kBadProfile;
  }
  if (p.module < 1 || p.module > f.modules) return ProvisioningError::kBadModule;
  out = p;
  return ProvisioningError::kOk;
}

namespace provisioning_detail {
// Encode, decode, encode again: the same provisioning and the same bytes.
constexpr bool round_trips(const Provisioning& p) {
  std::array<std::uint8_t, kMaxProvisioningBytes> bytes{};
  if (encode_provisioning(p, bytes.data(), bytes.size()) != kProvisioningBytes) return false;
  Provisioning back{};
  if (decode_provisioning(bytes.data(), bytes.size(), back) != ProvisioningError::kOk) return false;
  std::array<std::uint8_t, kMaxProvisioningBytes> again{};
  if (encode_provisioning(back, again.data(), again.size()) != kProvisioningBytes) return false;
  return back.module == p.module && back.node_seed == p.node_seed && same_profile(back.profile, p.profile) &&
         bytes == again;
}
}  // namespace provisioning_detail

// Checked at compile time, by every build that includes this header (the Cortex-M4 one too).
static_assert(provisioning_detail::round_trips({2, 0x0123456789ABCDEFull, snake_step_profile(6)}));
static_assert(provisioning_detail::round_trips({6, 7, multiped_profile(6)}));

}  // namespace vertebra::app
