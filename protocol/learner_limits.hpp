// The ranges of the learner parameters a service request can write, stated once: the learner checks them
// (firmware/core/config.hpp, validate()) and the protocol's parameter table derives its wire ranges from them
// (service.hpp, kParams: in the ratio unit of 1e-4, so the wire's smallest alpha is one unit, 1e-4).
#pragma once

#include <cstdint>

#include "protocol/units.hpp"

namespace vertebra::protocol {

struct LearnerLimits {
  static constexpr float kMinAlpha = 1e-6f;  // significance level of the law test
  static constexpr float kMaxAlpha = 0.5f;
  static constexpr float kMaxExploration = 1.0f;
  static constexpr float kMaxOptimism = 100.0f;              // standard deviations
  static constexpr std::uint32_t kMaxSliceBudget = 1u << 24;  // work units
};

// A real parameter limit in the ratio unit, rounded up (for a minimum) or down (for a maximum) to whole units, so
// that every wire value in range is a value the learner accepts.
constexpr std::int32_t ratio_floor(float x) { return static_cast<std::int32_t>(x * static_cast<float>(kRatioUnitsPerOne)); }
constexpr std::int32_t ratio_ceil(float x) {
  const std::int32_t down = ratio_floor(x);
  return static_cast<float>(down) < x * static_cast<float>(kRatioUnitsPerOne) ? down + 1 : down;
}

}  // namespace vertebra::protocol
