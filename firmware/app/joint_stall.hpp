// Notices a joint that does not follow its targets: a motor stuck at one angle, or a joint blocked.
//
// At each decision the node knows the targets it sent at the previous decision and the joint's readings then
// and now. An axis asked to move by more than kCommand that moved less than kMotion by the next cycle's reading
// is stalled: a healthy servo (the simulator's, gain 10/s and at most 6 rad/s) covers well over half of a
// 0.2 rad step within one 0.1 s period, and sensor noise of a few hundredths of a radian stays below kMotion.
// The node only counts it (`joint_stalls`, on the STATUS role and joint page): it keeps deciding and learning,
// and what a stall means for the gait is the learner's to find out. Freestanding: no heap, no OS.
#pragma once

#include <cstdint>

#include "hal/joint_io.hpp"

namespace vertebra::app {

class JointStallCheck {
 public:
  static constexpr float kCommand = 0.2f;  // rad: a step smaller than this is not checked
  static constexpr float kMotion = 0.05f;  // rad: a commanded axis that moved less than this is stalled

  // Forget the previous decision (a restart, a jump in the cycles): the next one is not compared.
  void reset() { armed_ = false; }

  // The decision of cycle `cycle`: `reading_in` when `reading` is this cycle's own measurement, `targets` what
  // the node now sends. True when the previous decision, of cycle - 1 and with a reading of its own, asked an
  // axis to move and this cycle's reading shows it did not.
  bool on_decision(std::uint32_t cycle, bool reading_in, const hal::JointReading& reading,
                   const hal::JointTargets& targets) {
    const bool comparable = armed_ && reading_in && cycle == cycle_ + 1u;
    const bool stalled = comparable && (stalled_axis(targets_.horizontal, reading_.horizontal, reading.horizontal) ||
                                        stalled_axis(targets_.vertical, reading_.vertical, reading.vertical));
    armed_ = reading_in;
    cycle_ = cycle;
    reading_ = reading;
    targets_ = targets;
    return stalled;
  }

 private:
  static constexpr float magnitude(float v) { return v < 0.0f ? -v : v; }
  static constexpr bool stalled_axis(float target, float from, float to) {
    return magnitude(target - from) > kCommand && magnitude(to - from) < kMotion;
  }

  bool armed_ = false;
  std::uint32_t cycle_ = 0;
  hal::JointReading reading_{};
  hal::JointTargets targets_{};
};

}  // namespace vertebra::app
