// A free-running 32-bit tick counter for timing and benchmarks: timer 1 of the CMSDK dual timer, clocked at the
// 25 MHz system clock (one tick = 40 ns).
//
// Under `qemu-system-arm -icount shift=0` QEMU's virtual clock advances exactly 1 ns per executed instruction, so
// ticks * 40 is the instruction count, to within one tick (40 instructions). Checked on QEMU 7.2: the Cortex-M
// DWT cycle counter is not modelled (reads 0); SysTick, the CMSDK timers and the FPGA I/O counter all run at
// 25 MHz; semihosting SYS_ELAPSED reads the host's clock, not the emulated one.
#pragma once

#include <cstdint>

namespace vertebra::board {

class TickCounter {
 public:
  static constexpr std::uint32_t kTicksPerSecond = 25'000'000u;
  static constexpr std::uint32_t kNanosecondsPerTick = 1'000'000'000u / kTicksPerSecond;
  // Instructions per tick when QEMU runs with -icount shift=0 (1 ns per instruction).
  static constexpr std::uint32_t kInstructionsPerTickAtIcount0 = kNanosecondsPerTick;

  // Starts (or restarts) the counter from zero. The startup code calls this before main().
  static void start();
  // Ticks since start(); wraps after 2^32 ticks (171.8 s of emulated time), so take differences of readings
  // less than that apart in unsigned arithmetic.
  static std::uint32_t now();
};

}  // namespace vertebra::board
