// The reward horizon: when a cycle's samples join the learner's window, and with which reward.
//
// A SYNC opens a cycle; its samples (every module's SAMPLE, and this node's own decision) are staged until its
// REWARD closes it. With a reward horizon H of 1 (the paper's reward: the speed over the period after the
// decision) the samples join the window at once. With H > 1 they wait for the rewards of the next H-1 cycles and
// join with the mean of the H rewards: a decision's effect on the speed outlasts its own period (the followers
// pass the head's output down the body one period per module), and the mean credits it. A missing REWARD (a lost
// frame) leaves a gap: every cycle whose horizon holds it joins, once its horizon is over, with the mean of the
// rewards that came (counted in gapped_horizons), the cycle whose own REWARD was lost included; a cycle none of
// whose rewards came (with H = 1, any cycle whose REWARD was lost) is dropped. An episode start drops them all.
// Each REWARD also repeats the reward of the cycle before it (protocol/messages.hpp): a reward the node missed is
// taken from there (counted in mended_rewards), so that one lost REWARD leaves no gap, and the node's window
// stays the same as its peers'.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/app/node_counters.hpp"
#include "firmware/app/robot_profile.hpp"
#include "firmware/core/learner_scope.hpp"
#include "firmware/core/sample.hpp"
#include "protocol/messages.hpp"

namespace vertebra::app {

// One cycle's samples, one per neuron, as the frames brought them.
struct StagedCycle {
  bool open = false;
  bool warmup = false;  // staged in the body's start-up (RobotProfile::warmup_cycles): not learned from
  std::uint32_t cycle = 0;
  std::array<bool, Cap::kNeurons> present{};
  std::array<core::Sample<Cap>, Cap::kNeurons> samples{};
};

class RewardHorizon {
 public:
  // Forgets every waiting cycle (learning off, or a fresh start).
  void clear() { count_ = 0; }

  // Cycle `unrewarded` closed without its REWARD (lost, or late): it waits for the rest of its horizon's rewards
  // and joins with their mean; with H = 1, or when none of them comes, it is dropped.
  void unrewarded(const StagedCycle& c) {
    if (count_ >= kMaxRewardHorizon) return;
    Pending& p = pending_[count_++];
    p.cycle = c.cycle;
    p.present = c.present;
    p.samples = c.samples;
    p.reward_sum = 0;
    p.rewards = 0;
    p.got = 0;
  }

  // Cycle `closed` got its reward. Feeds it to the cycles waiting for it, then adds every cycle whose horizon is
  // complete to the learner, oldest first, each module's sample in neuron order (so every module's window is the
  // same), or only neuron `own`'s with Experience::kOwn (the pooling ablation).
  // `previous` is the reward of cycle closed.cycle - 1 that the same REWARD repeats (protocol::kNoPreviousReward:
  // none); it mends the waiting cycles that missed it.
  template <class Learner>
  void reward(const StagedCycle& closed, std::int16_t reward, std::int16_t previous, const RobotProfile& profile,
              std::uint8_t own, Learner& learner, NodeCounters& counters) {
    if (previous != protocol::kNoPreviousReward && closed.cycle > 0) mend(closed.cycle - 1, previous, profile, counters);
    // Feed the waiting cycles. One whose horizon ended before this reward (the rewards at its end were lost)
    // joins the window now with the mean of those it got.
    std::uint8_t kept = 0;
    for (std::uint8_t i = 0; i < count_; ++i) {
      Pending& p = pending_[i];
      if (closed.cycle - p.cycle >= profile.reward_horizon || closed.cycle < p.cycle) {
        if (p.rewards == 0) {
          ++counters.broken_horizons;  // not one reward of its horizon came
        } else {
          add_to_window(p, profile, own, learner, counters);
        }
        continue;
      }
      add(p, closed.cycle - p.cycle, reward);
      if (kept != i) pending_[kept] = p;
      ++kept;
    }
    count_ = kept;
    // At most H-1 cycles wait after a flush, so there is always room (H <= kMaxRewardHorizon).
    if (count_ < kMaxRewardHorizon) {
      Pending& p = pending_[count_++];
      p.cycle = closed.cycle;
      p.present = closed.present;
      p.samples = closed.samples;
      p.reward_sum = reward;
      p.rewards = 1;
      p.got = 1;
    }
    // Oldest first: a cycle whose horizon is complete enters the window.
    kept = 0;
    for (std::uint8_t i = 0; i < count_; ++i) {
      const Pending& p = pending_[i];
      if (closed.cycle - p.cycle + 1u >= profile.reward_horizon && p.rewards > 0) {
        add_to_window(p, profile, own, learner, counters);
        continue;
      }
      if (kept != i) pending_[kept] = p;
      ++kept;
    }
    count_ = kept;
  }

  // Neuron j's sample of cycle `cycle` (low bits), which the node lost and its sender repeated: it joins the
  // waiting cycle that lacks it. False when no waiting cycle is that one, or it has j's sample already.
  bool mend_sample(std::uint16_t cycle, std::uint8_t j, const core::Sample<Cap>& sample) {
    if (j >= Cap::kNeurons) return false;
    for (std::uint8_t i = 0; i < count_; ++i) {
      Pending& p = pending_[i];
      if (!protocol::is_cycle(cycle, p.cycle)) continue;
      if (p.present[j]) return false;
      p.samples[j] = sample;
      p.present[j] = true;
      return true;
    }
    return false;
  }

 private:
  // A cycle waiting for the rest of its reward horizon.
  struct Pending {
    std::uint32_t cycle = 0;
    std::int32_t reward_sum = 0;
    std::uint8_t rewards = 0;
    std::uint8_t got = 0;  // bit i: the reward of cycle `cycle + i` is in the sum (i < kMaxRewardHorizon)
    std::array<bool, Cap::kNeurons> present{};
    std::array<core::Sample<Cap>, Cap::kNeurons> samples{};
  };

  static_assert(kMaxRewardHorizon <= 8, "Pending::got has a bit per cycle of the horizon");

  // The reward of cycle `cycle + offset` joins p's sum, unless it is in already or outside p's horizon.
  static bool add(Pending& p, std::uint32_t offset, std::int16_t reward) {
    if (offset >= kMaxRewardHorizon) return false;
    const auto bit = static_cast<std::uint8_t>(1u << offset);
    if ((p.got & bit) != 0) return false;
    p.got = static_cast<std::uint8_t>(p.got | bit);
    p.reward_sum += reward;
    ++p.rewards;
    return true;
  }

  // Cycle `cycle`'s reward, repeated by the REWARD after it: every waiting cycle whose horizon holds it and that
  // missed it takes it now.
  void mend(std::uint32_t cycle, std::int16_t reward, const RobotProfile& profile, NodeCounters& counters) {
    bool mended = false;
    for (std::uint8_t i = 0; i < count_; ++i) {
      Pending& p = pending_[i];
      if (cycle < p.cycle || cycle - p.cycle >= profile.reward_horizon) continue;
      mended = add(p, cycle - p.cycle, reward) || mended;
    }
    if (mended) ++counters.mended_rewards;
  }

  template <class Learner>
  static void add_to_window(const Pending& p, const RobotProfile& profile, std::uint8_t own, Learner& learner,
                            NodeCounters& counters) {
    const std::int32_t n = p.rewards;
    if (n < profile.reward_horizon) ++counters.gapped_horizons;
    // Round half away from zero, so the mean of H equal rewards is that reward.
    const std::int32_t mean = p.reward_sum >= 0 ? (p.reward_sum + n / 2) / n : -((-p.reward_sum + n / 2) / n);
    for (std::uint8_t j = 0; j < profile.modules; ++j) {
      if (profile.experience == Experience::kOwn && j != own) continue;
      if (!p.present[j]) {
        ++counters.missing_samples;
        continue;
      }
      core::Sample<Cap> s = p.samples[j];
      s.reward = static_cast<std::int16_t>(mean);
      if (learner.add_sample(s) != core::SampleStatus::kOk) ++counters.rejected_samples;
    }
  }

  std::array<Pending, kMaxRewardHorizon> pending_{};
  std::uint8_t count_ = 0;
};

}  // namespace vertebra::app
