// Entry point of every target test image: runs the registered cases, optionally filtered by the text QEMU passes
// with -append, and returns the number of failed checks (QEMU's exit status).
#include <cstring>

#include "firmware/boards/mps2_an386/semihosting.hpp"
#include "tests/target/harness/target_test.hpp"

int main() {
  // The command line is "<image path> [filter]".
  static char command_line[256];
  const char* filter = nullptr;
  if (vertebra::board::semihosting::command_line(command_line, sizeof command_line)) {
    char* space = std::strchr(command_line, ' ');
    if (space != nullptr) {
      filter = space + 1;
    }
  }
  return vertebra::target_test::run_all(filter);
}
