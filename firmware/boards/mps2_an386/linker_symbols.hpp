// Symbols the linker scripts (linker/sections.ld) define; the board's startup and diagnostics read them.
#pragma once

#include <cstdint>

extern "C" {
extern std::uint32_t __data_load;  // load address of .data in flash
extern std::uint32_t __data_start;
extern std::uint32_t __data_end;
extern std::uint32_t __bss_start;
extern std::uint32_t __bss_end;
extern std::uint32_t __stack_limit;  // lowest address of the main stack reserve
extern std::uint32_t __stack_top;    // initial main stack pointer
extern std::uint32_t __fault_stack_top;
extern std::uint32_t __ram_start;
extern std::uint32_t __ram_end;
using InitFunction = void (*)();
extern InitFunction __preinit_array_start[];
extern InitFunction __preinit_array_end[];
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];
}
