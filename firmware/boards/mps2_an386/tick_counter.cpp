#include "firmware/boards/mps2_an386/tick_counter.hpp"

#include "firmware/boards/mps2_an386/memory_map.hpp"

namespace vertebra::board {
namespace {

volatile std::uint32_t& timer_register(std::uintptr_t offset) { return mmio::reg(mmio::kDualTimer1 + offset); }

}  // namespace

void TickCounter::start() {
  timer_register(mmio::kTimerControl) = 0u;
  timer_register(mmio::kTimerLoad) = 0xFFFFFFFFu;
  // Free-running (not periodic), 32-bit, prescale 1, no interrupt: counts down from 0xFFFFFFFF and wraps.
  timer_register(mmio::kTimerControl) = mmio::kTimerControlEnable | mmio::kTimerControl32Bit;
}

std::uint32_t TickCounter::now() { return ~timer_register(mmio::kTimerValue); }

}  // namespace vertebra::board
