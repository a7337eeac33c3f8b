// Compile-time capacities of the rule engine. Every buffer in firmware/core is sized from one of these, so the
// memory a learner needs is visible in its type (ETL style) and nothing grows at run time.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::core {

// Neurons : neurons a network may have (P predicate values; NetworkConfig rows)
// Inputs  : inputs per neuron (X attributes)
// Levels  : levels per input (quantizer bins)
// Outputs : output alphabet size per neuron (Y values)
// Rules   : rule table entries (base rules plus laws)
// Window  : experience window samples (pooled from all neurons)
// Premise : longest premise, Y included (upper bound for d_max)
// Batch   : candidates evaluated together by one backfill scan of the window
template <std::size_t Neurons, std::size_t Inputs, std::size_t Levels, std::size_t Outputs, std::size_t Rules,
          std::size_t Window, std::size_t Premise, std::size_t Batch = 4>
struct Capacity {
  static constexpr std::size_t kNeurons = Neurons;
  static constexpr std::size_t kInputs = Inputs;
  static constexpr std::size_t kLevels = Levels;
  static constexpr std::size_t kOutputs = Outputs;
  static constexpr std::size_t kRules = Rules;
  static constexpr std::size_t kWindow = Window;
  static constexpr std::size_t kPremise = Premise;
  static constexpr std::size_t kBatch = Batch;
  // Attributes a premise may constrain besides Y: P (index 0) and one X per input (index 1 + k).
  static constexpr std::size_t kAttributes = 1 + Inputs;
  // Sub-rules a rule keeps statistics for: one per removable (P or X) predicate.
  static constexpr std::size_t kSubRules = Premise - 1;

  // 0xFF is the "none/absent" marker for neuron, level and output bytes.
  static_assert(Neurons >= 1 && Neurons <= 254, "neuron indices are bytes; 0xFF means none");
  static_assert(Inputs >= 1 && Inputs <= 16, "inputs per neuron");
  static_assert(Levels >= 1 && Levels <= 254, "levels are bytes; 0xFF means absent");
  static_assert(Outputs >= 1 && Outputs <= 254, "output indices are bytes");
  static_assert(Rules >= 1 && Rules <= 65534, "rule indices are 16-bit");
  // n fits 16 bits, and n * sum(r^2) with |r| <= 32768 stays below 2^63 (exact Welch variance).
  static_assert(Window >= 2 && Window <= 65535, "window size");
  static_assert(Premise >= 1 && Premise <= Inputs + 2, "a premise has at most P, one X per input, and Y");
  static_assert(Batch >= 1 && Batch <= 255, "batch size");
};

// A module: one neuron's learner on an MCU (a robot of up to 24 neurons, 4 inputs of up to 12 levels, up to 8
// outputs, 1,024 pooled samples, premises up to length 4, e.g. (i=1)&(x1=a)&(x2=b)&(y=c)).
using ModuleCapacity = Capacity<24, 4, 12, 8, 160, 1024, 4, 4>;

// The module node (firmware/app): ModuleCapacity with an 8,192-sample window. A neuron's decision is worth
// learning from only with a few hundred samples in each context and output (docs/learning.md), which 1,024
// pooled samples do not give; 8,192 is about 270 s of a 6-module robot. About 80 KiB of learner, for a module
// MCU of 128 KiB of RAM (STM32G474 class; docs/target.md).
using NodeCapacity = Capacity<24, 4, 12, 8, 160, 8192, 4, 4>;

// The host tool rulemine: large tables, long windows, wide CSVs.
using MineCapacity = Capacity<64, 8, 32, 32, 8192, 65535, 6, 32>;

}  // namespace vertebra::core
