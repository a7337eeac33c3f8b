// Faults on purpose, so tests can check the board reports the fault and exits with board::kExitFault instead of
// hanging. The kind is chosen by the text QEMU passes with -append: "udf" (undefined instruction), "div0"
// (integer division by zero, trapped), "overflow" (unbounded recursion runs the stack off the bottom of RAM),
// "abort" (abort()).
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/semihosting.hpp"

namespace {

volatile std::uint32_t zero = 0u;

[[gnu::noinline]] std::uint32_t recurse(std::uint32_t depth) {
  volatile std::uint32_t frame[16];
  frame[depth % 16u] = depth;
  if (depth == 0xFFFFFFFFu) {
    return 0u;
  }
  return recurse(depth + 1u) + frame[depth % 16u];
}

}  // namespace

int main() {
  namespace board = vertebra::board;
  char line[128];
  board::semihosting::command_line(line, sizeof line);
  const char* space = std::strchr(line, ' ');
  const char* kind = space == nullptr ? "" : space + 1;
  board::console::write("fault probe: ");
  board::console::write(kind);
  board::console::write("\n");
  if (std::strcmp(kind, "udf") == 0) {
    __asm__ volatile("udf #0");
  } else if (std::strcmp(kind, "div0") == 0) {
    volatile std::uint32_t quotient = 7u / zero;
    (void)quotient;
  } else if (std::strcmp(kind, "overflow") == 0) {
    return static_cast<int>(recurse(0u));
  } else if (std::strcmp(kind, "abort") == 0) {
    std::abort();
  }
  board::console::write("fault probe: no fault happened\n");
  return 0;
}
