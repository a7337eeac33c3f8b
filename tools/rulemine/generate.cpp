#include "tools/rulemine/generate.hpp"

#include <cstdio>

#include "firmware/core/capacity.hpp"
#include "tools/rulemine/planted.hpp"

namespace vertebra::core::mine {

void write_planted_csv(std::ostream& out, std::uint32_t samples, std::uint64_t seed) {
  PlantedWorld world(seed);
  out << "neuron,x1,x2,y,r\n";
  for (std::uint32_t i = 0; i < samples; ++i) {
    const auto neuron = static_cast<std::uint8_t>(i % PlantedWorld::kNeurons);
    const Sample<MineCapacity> s = world.sample<MineCapacity>(neuron);
    char line[64];
    // The reward as an exact decimal of raw * 1e-4 (integer arithmetic, no float formatting).
    const int raw = s.reward;
    const int magnitude = raw < 0 ? -raw : raw;
    char x2[4] = "";
    if (s.levels[1] != kAbsent) std::snprintf(x2, sizeof x2, "%u", static_cast<unsigned>(s.levels[1]));
    std::snprintf(line, sizeof line, "%u,%u,%s,%u,%s%d.%04d\n", static_cast<unsigned>(neuron + 1),
                  static_cast<unsigned>(s.levels[0]), x2, static_cast<unsigned>(s.output), raw < 0 ? "-" : "",
                  magnitude / 10000, magnitude % 10000);
    out << line;
  }
}

}  // namespace vertebra::core::mine
