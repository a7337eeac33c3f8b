// Stack overflow detection with the MPU: the main stack sits at the bottom of RAM, and a no-access MPU region
// covers the 256 MiB just below it, so a push past the stack reserve faults (MemManage) at once. Without it, QEMU's
// mps2-an386 would let the stack run on: the addresses below its RAM are "reserved" space that ignores writes.
// The guard costs no RAM.
#pragma once

namespace vertebra::board {

// Enables the guard region; requires the stack reserve to start at the bottom of RAM (linker/sections.ld).
// Called once by the startup code.
void enable_stack_guard();

}  // namespace vertebra::board
