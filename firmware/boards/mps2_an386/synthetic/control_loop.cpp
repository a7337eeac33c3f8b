#include "firmware/boards/mps2_an386/synthetic/control_loop.hpp"

#include "firmware/boards/mps2_an386/tick_counter.hpp"

namespace vertebra::board::synthetic {
namespace {

core::Levels<Cap> quantize(std::uint8_t j, const SyntheticRobot::Inputs& x) {
  core::Levels<Cap> levels = core::absent_levels<Cap>();
  for (std::size_t k = 0; k < Cap::kInputs; ++k) {
    levels[k] = kRobotConfig.neuron[j].inputs[k].quantize(x[k]);
  }
  return levels;
}

}  // namespace

void ControlLoop::run_cycle(CycleTicks* ticks) {
  const std::uint32_t t0 = TickCounter::now();
  if (have_pending_) {
    for (const core::Sample<Cap>& sample : pending_) {
      if (learner_.add_sample(sample) != core::SampleStatus::kOk) {
        ++rejected_;
      }
    }
  }
  const std::uint32_t t1 = TickCounter::now();
  const std::uint32_t units = learner_.learn_slice();
  const std::uint32_t t2 = TickCounter::now();

  SyntheticRobot::Outputs outputs{};
  std::array<core::Levels<Cap>, kNeurons> levels{};
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    levels[j] = quantize(j, robot_.inputs(j));
    if (learner_decides(j)) {
      outputs[j] = learner_.decide(j, levels[j], rng_).output;
      ++decisions_;
      if (levels[j][0] != core::kAbsent && outputs[j] == wave_output(levels[j][0])) {
        ++on_wave_;
      }
    } else {
      outputs[j] = robot_.scripted_output(levels[j]);
    }
  }
  const std::int16_t reward = robot_.step(outputs, levels);
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    pending_[j].neuron = j;
    pending_[j].output = outputs[j];
    pending_[j].reward = reward;
    pending_[j].levels = levels[j];
  }
  have_pending_ = true;
  ++cycles_;
  const std::uint32_t t3 = TickCounter::now();
  if (ticks != nullptr) {
    ticks->add = t1 - t0;
    ticks->learn = t2 - t1;
    ticks->decide = t3 - t2;
    ticks->total = t3 - t0;
    ticks->learn_units = units;
  }
}

}  // namespace vertebra::board::synthetic
