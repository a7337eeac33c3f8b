// The `vertebra` command line: one executable, one subcommand per file (cmd_<name>.cpp), each registered from
// main.cpp with add_<name>_command(app). A subcommand does its work in its CLI11 callback and reports a user
// mistake (a bad flag value, an unreadable or invalid file) by throwing CommandError; run_app() prints it and
// exits with status 2, as it does for CLI11's own parse errors. --help works on every subcommand.
#pragma once

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace vertebra::sim::cli {

inline constexpr int kExitUsage = 2;  // bad flag, bad file, bad config
inline constexpr int kExitImagesNotSaved = 3;  // the run completed and wrote its files, but a learner image was not saved

struct CommandError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by a subcommand that has reported its outcome itself and must end with `status` (run_app returns it
// without printing anything).
struct ExitStatus {
  int status = 1;
};

// Parses argv and runs the chosen subcommand; returns the process exit status. `vertebra --version` prints
// the build's version (sim_host/version.hpp).
int run_app(CLI::App& app, int argc, const char* const* argv);

// The command line run_app() was given, as one shell-quoted string (for summary.json).
const std::string& command_line();

void add_gait_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_learn_command(CLI::App& app);
void add_node_command(CLI::App& app);
void add_sim_command(CLI::App& app);
void add_hil_command(CLI::App& app);
void add_qemu_node_command(CLI::App& app);
void add_credit_command(CLI::App& app);
void add_baseline_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_view_command(CLI::App& app);

}  // namespace vertebra::sim::cli
