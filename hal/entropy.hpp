// A seed source for the module's random number generator (random outputs, exploration). A hardware RNG or
// the noise of an ADC on a module; a fixed, seeded sequence on the host so runs repeat exactly.
#pragma once

#include <concepts>
#include <cstdint>

namespace vertebra::hal {

// seed(): 64 bits to seed a PRNG; successive calls give different values.
template <class E>
concept Entropy = requires(E& entropy) {
  { entropy.seed() } -> std::same_as<std::uint64_t>;
};

}  // namespace vertebra::hal
