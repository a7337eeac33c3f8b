// The mps2-an386 board as a program sees it: how it ends, how it reports, how much stack it used.
// Startup (startup.cpp) has already enabled the FPU, initialised .data/.bss, enabled the configurable fault
// handlers, started the tick counter and run the static constructors when main() is called; main()'s return value
// becomes QEMU's exit status.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::board {

// Exit statuses the board itself produces (a program's own status is clamped to 0..kMaxProgramStatus).
inline constexpr int kMaxProgramStatus = 250;
inline constexpr int kExitAbort = 252;  // abort(), a failed assert(), a library exception
inline constexpr int kExitFault = 254;  // HardFault, MemManage (stack overflow), BusFault, UsageFault, NMI, stray IRQ

// Flushes the console and ends the program with `status` (clamped to 0..kMaxProgramStatus unless it is one of
// the board's own statuses above).
[[noreturn]] void exit(int status);

// Reports "<what> at <file>:<line>" on the console and exits with kExitAbort.
[[noreturn]] void panic(const char* what, const char* file, int line);

// Size of the main stack reserve (linker script) and the deepest use of it so far: the startup code paints the
// reserve with a pattern, and this scans for the lowest overwritten word.
std::size_t stack_reserve_bytes();
std::size_t stack_high_water_bytes();

}  // namespace vertebra::board
