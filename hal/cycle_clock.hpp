// A monotonic clock for timeouts (waiting for SYNC, for a service response, for a peer).
#pragma once

#include <concepts>
#include <cstdint>

namespace vertebra::hal {

// now_us(): microseconds since an arbitrary start; never goes backwards. 64 bits so it never wraps in
// practice (an MCU extends its 32-bit timer in the overflow interrupt).
template <class C>
concept CycleClock = requires(const C& clock) {
  { clock.now_us() } -> std::same_as<std::uint64_t>;
};

// Microseconds from `since` to `now`, zero if the clock was read out of order.
constexpr std::uint64_t elapsed_us(std::uint64_t since, std::uint64_t now) { return now > since ? now - since : 0; }

}  // namespace vertebra::hal
