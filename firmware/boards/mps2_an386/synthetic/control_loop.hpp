// The control cycle (docs/protocol.md, "The control cycle") run against SyntheticRobot:
//   1. add the previous cycle's samples (every neuron's, with the reward that came back for it),
//   2. run one learning slice,
//   3. decide: the learner decides for the neurons it drives, the other modules are scripted,
//   4. apply the outputs to the robot, which returns the reward for this cycle.
// Each phase can be timed with the board's tick counter.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/boards/mps2_an386/synthetic/synthetic_robot.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/rng.hpp"

namespace vertebra::board::synthetic {

// Ticks (board::TickCounter) each phase of one cycle took.
struct CycleTicks {
  std::uint32_t add = 0;
  std::uint32_t learn = 0;
  std::uint32_t decide = 0;  // quantizing, deciding and the robot's step
  std::uint32_t total = 0;
  std::uint32_t learn_units = 0;  // work units the slice reported (core::Learner::learn_slice)
};

enum class Deciders : std::uint8_t {
  kOwnNeuron,   // a module: one decision (its own neuron), the other five modules scripted
  kAllNeurons,  // six decisions per cycle by this learner (the cycle tools/target-cycle-count measures)
};

class ControlLoop {
 public:
  ControlLoop(core::Learner<Cap>& learner, SyntheticRobot& robot, std::uint64_t seed, std::uint8_t own_neuron,
              Deciders deciders)
      : learner_(learner), robot_(robot), rng_(seed), own_(own_neuron), deciders_(deciders) {}

  // One control cycle; fills `ticks` when it is not null.
  void run_cycle(CycleTicks* ticks);

  std::uint32_t cycles() const { return cycles_; }
  // Decisions of the learner-driven neurons that followed the planted wave, and all of them.
  std::uint32_t decisions_on_wave() const { return on_wave_; }
  std::uint32_t decisions() const { return decisions_; }
  std::uint32_t rejected_samples() const { return rejected_; }

 private:
  bool learner_decides(std::uint8_t j) const { return deciders_ == Deciders::kAllNeurons || j == own_; }

  core::Learner<Cap>& learner_;
  SyntheticRobot& robot_;
  core::Rng rng_;
  std::uint8_t own_;
  Deciders deciders_;
  std::array<core::Sample<Cap>, kNeurons> pending_{};
  bool have_pending_ = false;
  std::uint32_t cycles_ = 0;
  std::uint32_t on_wave_ = 0;
  std::uint32_t decisions_ = 0;
  std::uint32_t rejected_ = 0;
};

}  // namespace vertebra::board::synthetic
