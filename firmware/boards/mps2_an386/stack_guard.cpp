#include "firmware/boards/mps2_an386/stack_guard.hpp"

#include <cstdint>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/linker_symbols.hpp"
#include "firmware/boards/mps2_an386/memory_map.hpp"

namespace vertebra::board {
namespace {

// A PMSAv7 region is 2^(SIZE+1) bytes and aligned to its size; 256 MiB ends exactly at 0x20000000.
constexpr std::uint32_t kGuardLog2Size = 28u;
constexpr std::uint32_t kGuardBytes = 1u << kGuardLog2Size;
constexpr std::uint32_t kGuardRegion = 0u;

}  // namespace

void enable_stack_guard() {
  const auto stack_limit = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_limit));
  if (stack_limit % kGuardBytes != 0u ||
      stack_limit != static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__ram_start))) {
    panic("stack reserve is not at a 256 MiB-aligned bottom of RAM; no stack guard", __FILE__, __LINE__);
  }
  using namespace mmio;
  reg(kMpuRegionNumber) = kGuardRegion;
  reg(kMpuRegionBase) = stack_limit - kGuardBytes;
  reg(kMpuRegionAttributes) = kMpuAttributeExecuteNever | ((kGuardLog2Size - 1u) << 1u) | kMpuAttributeEnable;
  reg(kMpuControl) = kMpuControlEnable | kMpuControlPrivilegedDefault;
  __asm__ volatile("dsb\nisb" ::: "memory");
}

}  // namespace vertebra::board
