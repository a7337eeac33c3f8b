// vertebra node: one module of the robot as a Linux process on a SocketCAN interface (host-in-the-loop).
// Runs until SIGINT or SIGTERM, then exits with status 0.
#include <memory>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/fault_flags.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/hil/node_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"

namespace vertebra::sim::cli {
namespace {

struct NodeCommand {
  RobotFlags robot;
  std::string iface;
  int id = 0;
  std::uint64_t seed = 1;
  double cycle_timeout_ms = 1000.0;
  bool quiet = false;
  std::string image;
  bool fresh_image = false;
  std::string status_file;
  NodeFaultFlags faults;
};

void run_node_command(const NodeCommand& cmd) {
  // Signals are blocked first, so a SIGTERM that comes while the robot file loads still ends the node cleanly.
  hil::StopSignals stop;
  const LoadedConfig loaded = load_robot(cmd.robot);
  auto profile = lockstep::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  const lockstep::FaultOptions faults =
      node_fault_options(cmd.faults, profile->modules, loaded.robot.control.period);  // before any socket opens
  hil::NodeOptions options;
  options.frame_loss = faults.frame_loss;
  options.jitter_us = static_cast<std::uint64_t>(faults.jitter_s * 1e6 + 0.5);
  options.faulty_types = faults.faulty_types;
  options.iface = cmd.iface;
  options.module = cmd.id;
  options.run_seed = cmd.seed;
  options.cycle_timeout_us = static_cast<std::uint32_t>(cmd.cycle_timeout_ms * 1000.0 + 0.5);
  options.quiet = cmd.quiet;
  options.image = cmd.image;
  options.fresh_image = cmd.fresh_image;
  options.status_file = cmd.status_file;
  auto report = hil::run_node(*profile, options, stop);
  if (!report) throw CommandError(report.error().message);
}

}  // namespace

void add_node_command(CLI::App& app) {
  auto state = std::make_shared<NodeCommand>();
  CLI::App* cmd = app.add_subcommand("node", "One module node on a SocketCAN interface (runs until SIGINT/SIGTERM)");
  cmd->add_option("--iface", state->iface, "SocketCAN interface, e.g. vcan0")->required()->type_name("IFACE");
  cmd->add_option("--id", state->id, "Module id (1 = the head)")->required()->check(cli_checks::finite_range(1, 60))->type_name("N");
  add_robot_flags(*cmd, state->robot);
  cmd->add_option("--seed", state->seed, "Seed of the run (the node's own seed is derived from it and --id, as in "
                                         "`vertebra learn`)")
      ->check(cli_checks::unsigned_integer())
      ->capture_default_str()
      ->type_name("S");
  cmd->add_option("--cycle-timeout-ms", state->cycle_timeout_ms,
                  "Wait this long after SYNC for REWARD and SENSOR before deciding without them")
      ->check(cli_checks::finite_range(1.0, 60000.0))
      ->capture_default_str()
      ->type_name("MS");
  cmd->add_flag("--quiet", state->quiet, "No start and stop lines on stderr");
  cmd->add_option("--image", state->image,
                  "The module's learner image file: restored at start if present, written on the service "
                  "request save-rules, removed on erase-rules")
      ->type_name("FILE");
  cmd->add_flag("--fresh-image", state->fresh_image,
                "If --image holds an image the node cannot use (another robot profile, another module's, corrupt), "
                "move it aside to FILE.<why> and start with no rules (without this flag the node refuses to start)");
  cmd->add_option("--status-file", state->status_file,
                  "Keep the node's cycle and state in FILE, one line rewritten as they change (docs/hil.md)")
      ->type_name("FILE");
  add_node_fault_flags(*cmd, state->faults);
  cmd->callback([state] { run_node_command(*state); });
}

}  // namespace vertebra::sim::cli
