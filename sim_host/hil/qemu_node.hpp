// `vertebra qemu-node`: one module of the robot as the cross-compiled bus node image
// (firmware/boards/mps2_an386/bus_node_image) running in `qemu-system-arm -M mps2-an386`. Its provisioning
// record (who the module is, the robot's profile) is loaded into the board's provisioning page; its console
// (semihosting) goes to a log file. Its UART is a socket of QEMU's, which the runner relays to a
// pseudo-terminal of its own, where `tools/vcan-run --slcan` attaches it to the bus as an slcanN interface: the
// runner plays the USB-serial chip of a CAN adapter. It passes what the module sends a whole SLCAN line at a time
// (QEMU's UART sends every byte on its own, and on the far side, inside user-mode Linux, each wake of a reader
// costs several system calls), and what the bus sends as it comes. The runner leaves a symlink to the pty where
// the caller said, then relays until QEMU ends (a failure: the module died) or it is asked to stop
// (SIGINT/SIGTERM: QEMU is stopped, the link removed).
#pragma once

#include <string>
#include <vector>

#include "sim_host/hil/io_wait.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::hil {

struct QemuNodeOptions {
  std::string qemu = "qemu-system-arm";  // the emulator: a path, or a name looked up in PATH
  std::string image;                     // the bus node image (ELF)
  std::string provisioning;              // the provisioning record file (provisioning_file.hpp)
  std::string tty_link;                  // where to leave the symlink to the UART's pty (QEMU's socket: + ".uart")
  std::string log;                       // the image's console output
  // -icount shift=0: QEMU's clock counts instructions (1 ns each), so the image's busy ticks (40 ns) are
  // instruction counts / 40. Slower; for measuring what a cycle costs.
  bool icount = false;
  double start_timeout_s = 10.0;         // for QEMU to open its UART socket
};

// The QEMU command line for `options` (without the program itself).
std::vector<std::string> qemu_arguments(const QemuNodeOptions& options);

// Runs until QEMU ends or `stop` fires. An Error when QEMU cannot be started or opens no UART socket in time,
// and when it ends by itself (the message says how, and points at the log); ok when it was stopped.
Result<void> run_qemu_node(const QemuNodeOptions& options, StopSignals& stop);

}  // namespace vertebra::sim::hil
