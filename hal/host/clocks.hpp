// Host implementations of hal::CycleClock.
#pragma once

#include <chrono>
#include <cstdint>

#include "hal/cycle_clock.hpp"

namespace vertebra::hal {

// Microseconds of std::chrono::steady_clock since construction.
class SteadyClock {
 public:
  SteadyClock() : start_(std::chrono::steady_clock::now()) {}
  std::uint64_t now_us() const {
    const auto elapsed = std::chrono::steady_clock::now() - start_;
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count());
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// A clock that moves only when told to (tests, and the lockstep runner's simulated time).
class ManualClock {
 public:
  explicit ManualClock(std::uint64_t start_us = 0) : now_(start_us) {}
  std::uint64_t now_us() const { return now_; }
  void advance_us(std::uint64_t us) { now_ += us; }
  // Moves the clock to `us`; a time before now is ignored (the clock is monotonic). Returns whether it moved.
  bool set_us(std::uint64_t us) {
    if (us < now_) return false;
    now_ = us;
    return true;
  }

 private:
  std::uint64_t now_;
};

static_assert(CycleClock<SteadyClock>);
static_assert(CycleClock<ManualClock>);

}  // namespace vertebra::hal
