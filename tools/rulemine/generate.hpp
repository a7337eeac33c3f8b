// The demo dataset: samples of the planted world (tools/rulemine/planted.hpp) as rulemine's CSV, rewards in
// real units (raw * 1e-4, like the protocol's m/s), deterministic for a seed.
#pragma once

#include <cstdint>
#include <ostream>

namespace vertebra::core::mine {

void write_planted_csv(std::ostream& out, std::uint32_t samples, std::uint64_t seed);

}  // namespace vertebra::core::mine
