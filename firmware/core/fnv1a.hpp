// 32-bit FNV-1a (Fowler-Noll-Vo): one number that summarises a long byte stream, so that two dumps (a rule table,
// a test report) printed on two machines can be compared by their hashes. Freestanding and constexpr. It detects
// accidental differences only: the saved learner image and the storage headers use CRC-32 (hal/crc32.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::core {

class Fnv1a {
 public:
  constexpr void add_byte(std::uint8_t byte) { hash_ = (hash_ ^ byte) * kPrime; }

  // The characters of a NUL-terminated text, without the NUL.
  constexpr void add(const char* text) {
    for (; *text != '\0'; ++text) add_byte(static_cast<std::uint8_t>(*text));
  }

  // The low `bytes` bytes of an integer, least significant first (so the hash does not depend on the host's
  // byte order).
  constexpr void add_le(std::uint64_t value, unsigned bytes) {
    for (unsigned i = 0; i < bytes; ++i) add_byte(static_cast<std::uint8_t>(value >> (8u * i)));
  }

  constexpr std::uint32_t value() const { return hash_; }

 private:
  static constexpr std::uint32_t kOffsetBasis = 2166136261u;
  static constexpr std::uint32_t kPrime = 16777619u;
  std::uint32_t hash_ = kOffsetBasis;
};

}  // namespace vertebra::core
