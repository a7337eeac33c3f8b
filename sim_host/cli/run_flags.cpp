#include "sim_host/cli/run_flags.hpp"

#include "sim_host/cli/app.hpp"

namespace vertebra::sim::cli {

void add_robot_flags(CLI::App& command, RobotFlags& flags) {
  command.add_option("--robot", flags.robot, "Robot and world description (TOML), e.g. configs/snake6.toml")
      ->required()
      ->type_name("FILE");
  flags.segments_option =
      command.add_option("--segments", flags.segments, "Segments of a snake / modules of a multiped (overrides the file)")
          ->check(CLI::Range(1, 64))
          ->type_name("N");
  flags.friction_option = command.add_option("--friction", flags.friction, "Ground friction model (overrides the file)")
                              ->check(CLI::IsMember({"anisotropic", "isotropic"}))
                              ->type_name("MODEL");
  flags.step_option = command.add_option("--step", flags.step, "Physics step in s (overrides world.step)")
                          ->check(CLI::Range(1e-4, 0.02))
                          ->type_name("S");
  flags.iterations_option =
      command.add_option("--solver-iterations", flags.solver_iterations, "QuickStep iterations (overrides the file)")
          ->check(CLI::Range(1, 1000))
          ->type_name("N");
  flags.period_option = command.add_option("--period", flags.period, "Control period in s (overrides control.period)")
                            ->check(CLI::Range(1e-4, 10.0))
                            ->type_name("S");
}

void add_run_flags(CLI::App& command, RunFlags& flags, double default_seconds, const std::string& seconds_help) {
  flags.seconds = default_seconds;
  command.add_option("--seconds", flags.seconds, seconds_help)
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str()
      ->type_name("T");
  // A leading '-' would wrap around to a huge unsigned seed: rejected instead.
  command.add_option("--seed", flags.seed, "Seed of the run (ODE's solver ordering), 0 .. 2^64-1")
      ->check(CLI::Validator(
          [](const std::string& text) {
            return text.find_first_not_of("0123456789") == std::string::npos ? std::string()
                                                                               : "not a non-negative integer: " + text;
          },
          "UINT64"))
      ->capture_default_str()
      ->type_name("S");
  command.add_option("--out", flags.out, "Output directory (created if missing)")->required()->type_name("DIR");
}

LoadedConfig load_robot(const RobotFlags& flags) {
  auto loaded = load_robot_config(flags.robot);
  if (!loaded) throw CommandError(loaded.error().message);
  RobotConfig& c = loaded->robot;
  if (flags.segments_option->count() > 0) {
    if (c.kind == RobotKind::kSnake && flags.segments < 2) {
      throw CommandError("--segments " + std::to_string(flags.segments) + ": a snake needs at least 2 segments");
    }
    c.set_module_count(flags.segments);
  }
  if (flags.friction_option->count() > 0) {
    c.friction.model = flags.friction == "isotropic" ? FrictionModel::kIsotropic : FrictionModel::kAnisotropic;
  }
  if (flags.step_option->count() > 0) c.world.step = flags.step;
  if (flags.iterations_option->count() > 0) c.world.solver_iterations = flags.solver_iterations;
  if (flags.period_option->count() > 0) c.control.period = flags.period;
  if (auto valid = validate(c); !valid) {
    throw CommandError(flags.robot + " with the command-line overrides: " + valid.error().message);
  }
  return std::move(*loaded);
}

}  // namespace vertebra::sim::cli
