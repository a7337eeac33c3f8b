// Real input -> level index. Uniform bins over [lo, hi] (values outside clamp to the end bins) or explicit
// sorted thresholds; an absent quantizer stands for an input the neuron does not have.
//
// Uniform: level = floor((x - lo) * levels / (hi - lo)) computed in float, clamped to [0, levels-1]; so bin i
//          is [lo + i*w, lo + (i+1)*w) with w = (hi - lo) / levels, and hi itself falls in the last bin.
// Thresholds t_0 < t_1 < ... < t_{m-1}: level = number of thresholds <= x (bins are closed below), m+1 levels.
// NaN, and any input of an absent or invalid quantizer, gives kAbsent (no X predicate matches it).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "firmware/core/config_error.hpp"
#include "firmware/core/sample.hpp"

namespace vertebra::core {

enum class QuantizerKind : std::uint8_t { kNoInput, kUniform, kThresholds };

template <std::size_t MaxLevels>
class Quantizer {
 public:
  static_assert(MaxLevels >= 1 && MaxLevels <= 254);

  constexpr Quantizer() = default;

  static constexpr Quantizer absent() { return Quantizer{}; }

  static constexpr Quantizer uniform(float lo, float hi, std::uint8_t levels) {
    Quantizer q;
    q.kind_ = QuantizerKind::kUniform;
    q.levels_ = levels;
    q.lo_ = lo;
    q.hi_ = hi;
    return q;
  }

  // `count` thresholds give count + 1 levels. More than MaxLevels - 1 thresholds are refused by validate().
  static constexpr Quantizer thresholds(const float* values, std::size_t count) {
    Quantizer q;
    q.kind_ = QuantizerKind::kThresholds;
    if ((values == nullptr && count > 0) || count + 1 > MaxLevels) {
      q.levels_ = 0;
      q.overflow_ = true;
      return q;
    }
    q.levels_ = static_cast<std::uint8_t>(count + 1);
    for (std::size_t i = 0; i < count; ++i) q.thresholds_[i] = values[i];
    return q;
  }

  constexpr QuantizerKind kind() const { return kind_; }
  constexpr bool present() const { return kind_ != QuantizerKind::kNoInput; }
  // Levels this input takes (0 for an absent input).
  constexpr std::uint8_t levels() const { return present() ? levels_ : std::uint8_t{0}; }
  constexpr float lo() const { return lo_; }
  constexpr float hi() const { return hi_; }
  constexpr float threshold(std::size_t i) const { return i < thresholds_.size() ? thresholds_[i] : 0.0f; }

  [[nodiscard]] constexpr ConfigError validate() const {
    switch (kind_) {
      case QuantizerKind::kNoInput: return ConfigError::kOk;
      case QuantizerKind::kUniform:
        if (levels_ == 0) return ConfigError::kNoLevels;
        if (levels_ > MaxLevels) return ConfigError::kTooManyLevels;
        if (!finite(lo_) || !finite(hi_) || !(lo_ < hi_)) return ConfigError::kBadRange;
        return ConfigError::kOk;
      case QuantizerKind::kThresholds:
        if (overflow_) return ConfigError::kTooManyLevels;
        for (std::size_t i = 0; i + 1 < levels_; ++i) {
          if (!finite(thresholds_[i])) return ConfigError::kThresholdsNotSorted;
          if (i > 0 && !(thresholds_[i - 1] < thresholds_[i])) return ConfigError::kThresholdsNotSorted;
        }
        return ConfigError::kOk;
    }
    return ConfigError::kBadRange;
  }

  constexpr std::uint8_t quantize(float x) const {
    if (x != x || validate() != ConfigError::kOk) return kAbsent;
    switch (kind_) {
      case QuantizerKind::kNoInput: return kAbsent;
      case QuantizerKind::kUniform: {
        const float position = (x - lo_) * static_cast<float>(levels_) / (hi_ - lo_);
        if (!(position >= 0.0f)) return 0;
        if (position >= static_cast<float>(levels_)) return static_cast<std::uint8_t>(levels_ - 1);
        const auto level = static_cast<std::uint8_t>(position);  // truncation = floor for position >= 0
        return level < levels_ ? level : static_cast<std::uint8_t>(levels_ - 1);
      }
      case QuantizerKind::kThresholds: {
        std::uint8_t level = 0;
        while (level + 1 < levels_ && x >= thresholds_[level]) ++level;
        return level;
      }
    }
    return kAbsent;
  }

 private:
  static constexpr bool finite(float v) {
    return v == v && v <= std::numeric_limits<float>::max() && v >= -std::numeric_limits<float>::max();
  }

  QuantizerKind kind_ = QuantizerKind::kNoInput;
  std::uint8_t levels_ = 0;
  bool overflow_ = false;
  float lo_ = 0.0f;
  float hi_ = 0.0f;
  std::array<float, (MaxLevels > 1 ? MaxLevels - 1 : 1)> thresholds_{};
};

}  // namespace vertebra::core
