// vertebra: the simulator and the tools around it. Each subcommand lives in its own cmd_<name>.cpp.
#include "sim_host/cli/app.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Vertebra: a learning locomotion controller for modular robots (simulator and tools)", "vertebra"};
  vertebra::sim::cli::add_gait_command(app);
  vertebra::sim::cli::add_sweep_command(app);
  vertebra::sim::cli::add_learn_command(app);
  vertebra::sim::cli::add_node_command(app);
  vertebra::sim::cli::add_sim_command(app);
  vertebra::sim::cli::add_hil_command(app);
  vertebra::sim::cli::add_qemu_node_command(app);
  vertebra::sim::cli::add_credit_command(app);
  vertebra::sim::cli::add_baseline_command(app);
  vertebra::sim::cli::add_view_command(app);
  vertebra::sim::cli::add_render_command(app);
  vertebra::sim::cli::add_plot_command(app);
  return vertebra::sim::cli::run_app(app, argc, argv);
}
