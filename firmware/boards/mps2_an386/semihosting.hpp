// Arm semihosting (the debugger-hosted I/O protocol QEMU implements with -semihosting-config enable=on): the only
// channel a QEMU test image needs to print text and to hand its exit status to QEMU. A real module without a
// debugger must not execute these calls (BKPT would fault), so only the board's console/exit paths use them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::board::semihosting {

// Writes a NUL-terminated string to the host console (SYS_WRITE0). QEMU prints it on its standard error.
void write(const char* text);

// Ends the program; QEMU exits with `status` (SYS_EXIT_EXTENDED, reason ADP_Stopped_ApplicationExit).
// Host shells keep the low 8 bits of an exit status, so callers clamp to 0..255 first.
[[noreturn]] void exit(int status);

// Copies the program's command line into `out` (NUL-terminated) and returns true; false (and an empty string)
// when the host has none or it does not fit. QEMU passes the image path followed by the -append text.
bool command_line(char* out, std::size_t capacity);

// Host time in nanoseconds since QEMU started (SYS_ELAPSED; QEMU's tick frequency is 1 GHz). This is the host's
// monotonic clock, NOT the emulated clock: it does not count instructions even under -icount. Kept for
// diagnostics only; benchmarks use board::TickCounter.
std::uint64_t host_elapsed_ns();

}  // namespace vertebra::board::semihosting
