// vertebra qemu-node: one module of the robot as the cross-compiled bus node image under QEMU, its UART a
// pseudo-terminal for `tools/vcan-run --slcan` to attach to the bus (sim_host/hil/qemu_node.hpp). `vertebra hil
// --nodes qemu` starts one per module; by hand it serves to watch one emulated module on a bus of one's own.
// Runs until SIGINT or SIGTERM (status 0) or until QEMU ends (status 1, saying how).
#include <memory>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/hil/qemu_node.hpp"

namespace vertebra::sim::cli {

void add_qemu_node_command(CLI::App& app) {
  auto state = std::make_shared<hil::QemuNodeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "qemu-node", "One module as the bus node image under QEMU (mps2-an386), its UART a pty speaking SLCAN (runs "
                   "until SIGINT/SIGTERM)");
  cmd->add_option("--image", state->image, "The bus node image (vertebra_bus_node_image.elf of the cortex-m4 build)")
      ->required()
      ->type_name("ELF");
  cmd->add_option("--provisioning", state->provisioning,
                  "The module's provisioning record (written by `vertebra hil --nodes qemu`, docs/hil.md)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--tty-link", state->tty_link, "Leave a symlink to the UART's pseudo-terminal here")
      ->required()
      ->type_name("PATH");
  cmd->add_option("--log", state->log, "The image's console output (semihosting)")->required()->type_name("FILE");
  cmd->add_option("--qemu", state->qemu, "The emulator")->capture_default_str()->type_name("PROGRAM");
  cmd->add_option("--start-timeout", state->start_timeout_s, "Seconds QEMU may take to open its UART socket")
      ->check(cli_checks::finite_range(0.1, 600.0))
      ->capture_default_str()
      ->type_name("S");
  cmd->add_flag("--icount", state->icount,
                "Run QEMU with -icount shift=0, so that the busy ticks the image reports count instructions (x 40)");
  cmd->callback([state] {
    hil::StopSignals stop;
    auto ran = hil::run_qemu_node(*state, stop);
    if (!ran) throw CommandError(ran.error().message);
  });
}

}  // namespace vertebra::sim::cli
