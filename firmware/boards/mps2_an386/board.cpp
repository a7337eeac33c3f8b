#include "firmware/boards/mps2_an386/board.hpp"

#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/semihosting.hpp"

namespace vertebra::board {

void exit(int status) {
  console::flush();
  const bool board_status = status == kExitAbort || status == kExitFault;
  if (!board_status) {
    status = status < 0 ? kMaxProgramStatus : (status > kMaxProgramStatus ? kMaxProgramStatus : status);
  }
  semihosting::exit(status);
}

void panic(const char* what, const char* file, int line) {
  console::select(console::Sink::kSemihosting);
  console::write("\n*** ");
  console::write(what);
  if (file != nullptr) {
    console::write(" at ");
    console::write(file);
    console::write(":");
    console::write_signed(line);
  }
  console::write("\n");
  exit(kExitAbort);
}

}  // namespace vertebra::board
