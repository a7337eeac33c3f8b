// Fixed-point units of the wire format and conversions to and from real values.
//
//   angle   int16, 1 unit = 1e-4 rad, |raw| <= 31416 (pi rad): joint angles and targets
//   speed   int16, 1 unit = 1e-4 m/s, |raw| <= 32767 (3.2767 m/s): the reward; the core's reward scale
//   ratio   int16/uint16 parameter values in 1e-4 (exploration rate, alpha)
//   prob    uint16, 1 unit = 1/65535: a rule's p-value
//
// Conversions from real values round to nearest, clamp to the unit's range and say whether (and how) they
// clamped, so a caller can count saturations instead of silently sending a wrong value. NaN gives raw 0 and
// Saturation::kNotANumber.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

namespace vertebra::protocol {

inline constexpr std::int16_t kMaxAngleRaw = 31416;   // pi rad in 1e-4 rad
inline constexpr std::int16_t kMaxSpeedRaw = 32767;   // 3.2767 m/s in 1e-4 m/s (-32768 is not used)
inline constexpr std::uint16_t kMaxProbabilityRaw = 65535;

inline constexpr int kAngleUnitsPerRadian = 10000;
inline constexpr int kSpeedUnitsPerMps = 10000;
inline constexpr int kRatioUnitsPerOne = 10000;

constexpr bool angle_raw_in_range(std::int16_t raw) { return raw >= -kMaxAngleRaw && raw <= kMaxAngleRaw; }
constexpr bool speed_raw_in_range(std::int16_t raw) { return raw >= -kMaxSpeedRaw; }  // <= 32767 always

enum class Saturation : std::uint8_t {
  kNone,
  kLow,         // value was below the range: clamped to the minimum
  kHigh,        // value was above the range: clamped to the maximum
  kNotANumber,  // NaN: raw 0
};

template <class Raw>
struct Fixed {
  Raw raw = 0;
  Saturation saturation = Saturation::kNone;
  constexpr bool saturated() const { return saturation != Saturation::kNone; }
};

// value * units_per_one rounded to nearest and clamped to [lo, hi].
template <class Raw, std::floating_point F>
Fixed<Raw> to_fixed(F value, F units_per_one, Raw lo, Raw hi) {
  if (std::isnan(value)) return {Raw{0}, Saturation::kNotANumber};
  const F rounded = std::round(value * units_per_one);
  // Compare in floating point before converting: converting an out-of-range float to an integer is undefined.
  // A value less than half a unit beyond a limit rounds onto the limit and is not a saturation.
  if (rounded < static_cast<F>(lo)) return {lo, Saturation::kLow};
  if (rounded > static_cast<F>(hi)) return {hi, Saturation::kHigh};
  return {static_cast<Raw>(rounded), Saturation::kNone};
}

template <std::floating_point F>
Fixed<std::int16_t> angle_to_raw(F radians) {
  return to_fixed<std::int16_t>(radians, static_cast<F>(kAngleUnitsPerRadian),
                                static_cast<std::int16_t>(-kMaxAngleRaw), kMaxAngleRaw);
}

template <std::floating_point F = float>
constexpr F raw_to_angle(std::int16_t raw) {
  return static_cast<F>(raw) / static_cast<F>(kAngleUnitsPerRadian);
}

template <std::floating_point F>
Fixed<std::int16_t> speed_to_raw(F metres_per_second) {
  return to_fixed<std::int16_t>(metres_per_second, static_cast<F>(kSpeedUnitsPerMps),
                                static_cast<std::int16_t>(-kMaxSpeedRaw), kMaxSpeedRaw);
}

template <std::floating_point F = float>
constexpr F raw_to_speed(std::int16_t raw) {
  return static_cast<F>(raw) / static_cast<F>(kSpeedUnitsPerMps);
}

template <std::floating_point F>
Fixed<std::uint16_t> probability_to_raw(F p) {
  return to_fixed<std::uint16_t>(p, static_cast<F>(kMaxProbabilityRaw), std::uint16_t{0}, kMaxProbabilityRaw);
}

template <std::floating_point F = float>
constexpr F raw_to_probability(std::uint16_t raw) {
  return static_cast<F>(raw) / static_cast<F>(kMaxProbabilityRaw);
}

// A 32-bit counter as the 16-bit value STATUS carries: it sticks at 65535 instead of wrapping.
constexpr Fixed<std::uint16_t> saturate_counter(std::uint32_t count) {
  if (count > std::numeric_limits<std::uint16_t>::max()) {
    return {std::numeric_limits<std::uint16_t>::max(), Saturation::kHigh};
  }
  return {static_cast<std::uint16_t>(count), Saturation::kNone};
}

// The low 16 bits of a cycle number (SENSOR, MOTOR and SAMPLE carry only these).
constexpr std::uint16_t cycle_low(std::uint32_t cycle) { return static_cast<std::uint16_t>(cycle & 0xFFFFu); }

// True when the low 16 bits `low` belong to `cycle` (the receiver knows the full cycle from SYNC).
constexpr bool is_cycle(std::uint16_t low, std::uint32_t cycle) { return low == cycle_low(cycle); }

}  // namespace vertebra::protocol
