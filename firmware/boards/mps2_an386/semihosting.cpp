#include "firmware/boards/mps2_an386/semihosting.hpp"

namespace vertebra::board::semihosting {
namespace {

enum class Operation : std::uint32_t {
  kWrite0 = 0x04u,
  kGetCommandLine = 0x15u,
  kElapsed = 0x30u,
  kExitExtended = 0x20u,
};

inline constexpr std::uint32_t kApplicationExit = 0x20026u;  // ADP_Stopped_ApplicationExit

// Semihosting on M-profile: operation in r0, argument in r1, "bkpt 0xAB"; the host's answer comes back in r0.
std::uint32_t call(Operation operation, const void* argument) {
  register std::uint32_t r0 __asm__("r0") = static_cast<std::uint32_t>(operation);
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write(const char* text) { call(Operation::kWrite0, text); }

void exit(int status) {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(status)};
  call(Operation::kExitExtended, block);
  // Not reached under QEMU; without a host, stop here rather than run off the end.
  for (;;) {
    __asm__ volatile("wfi");
  }
}

bool command_line(char* out, std::size_t capacity) {
  if (capacity == 0u) {
    return false;
  }
  out[0] = '\0';
  // In: buffer and its size; out: the host overwrites the size with the length of the command line.
  std::uint32_t block[2] = {static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(out)),
                            static_cast<std::uint32_t>(capacity)};
  if (call(Operation::kGetCommandLine, block) != 0u) {
    out[0] = '\0';
    return false;
  }
  return true;
}

std::uint64_t host_elapsed_ns() {
  std::uint32_t ticks[2] = {0u, 0u};  // low word, high word
  if (call(Operation::kElapsed, ticks) != 0u) {
    return 0u;
  }
  return (static_cast<std::uint64_t>(ticks[1]) << 32u) | ticks[0];
}

}  // namespace vertebra::board::semihosting
