// Cross builds only: the scenario linked into a bare-metal program against the installed Cortex-M4F libraries,
// so a symbol the package lacks, or a call that reaches stdio or the heap, fails the link (the toolchain file
// links no system calls). A real image adds its board's startup code and linker script (docs/target.md).
#include "ground_scenario.hpp"

extern "C" [[noreturn]] void _start() {
  static volatile std::uint8_t answer = 0;
  answer = ground_example::train_and_ask(1000, 7).on[ground_example::kGrippy].decision.output;
  for (;;) {
  }
}
