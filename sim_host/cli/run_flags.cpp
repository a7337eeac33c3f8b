#include "sim_host/cli/run_flags.hpp"

#include <cstdio>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/run_dir.hpp"
#include "sim_host/turn_credit.hpp"

namespace vertebra::sim::cli {
namespace {
std::string range_text(IntRange r) { return std::to_string(r.min) + ".." + std::to_string(r.max); }
}  // namespace

void add_robot_flags(CLI::App& command, RobotFlags& flags) {
  command.add_option("--robot", flags.robot, "Robot and world description (TOML), e.g. configs/snake6.toml")
      ->required()
      ->type_name("FILE");
  flags.segments_option =
      command.add_option("--segments", flags.segments,
                         "Segments of a snake, " + range_text(kSnakeSegments) + ", or modules of a multiped, " +
                             range_text(kMultipedModules) +
                             ", or the count of a general body's one repeated module (overrides the file; the module "
                             "firmware drives at most " +
                             std::to_string(kMaxModules) + " modules)")
          ->type_name("N");
  flags.friction_option = command.add_option("--friction", flags.friction, "Ground friction model (overrides the file)")
                              ->check(CLI::IsMember({"anisotropic", "isotropic"}))
                              ->type_name("MODEL");
  flags.step_option = command.add_option("--step", flags.step, "Physics step in s (overrides world.step)")
                          ->check(cli_checks::finite_range(kStepRange.min, kStepRange.max))
                          ->type_name("S");
  flags.iterations_option =
      command.add_option("--solver-iterations", flags.solver_iterations, "QuickStep iterations (overrides the file)")
          ->check(cli_checks::finite_range(kSolverIterationsRange.min, kSolverIterationsRange.max))
          ->type_name("N");
  flags.period_option = command.add_option("--period", flags.period, "Control period in s (overrides control.period)")
                            ->check(cli_checks::finite_range(kPeriodRange.min, kPeriodRange.max))
                            ->type_name("S");
}

void add_run_flags(CLI::App& command, RunFlags& flags, double default_seconds, const std::string& seconds_help) {
  flags.seconds = default_seconds;
  command.add_option("--seconds", flags.seconds, seconds_help)
      ->check(cli_checks::finite_range(1e-3, 1e6))
      ->capture_default_str()
      ->type_name("T");
  // A leading '-' would wrap around to a huge unsigned seed: rejected instead.
  command.add_option("--seed", flags.seed, "Seed of the run (ODE's solver ordering), 0 .. 2^64-1")
      ->check(cli_checks::unsigned_integer())
      ->capture_default_str()
      ->type_name("S");
  command.add_option("--out", flags.out, "Output directory (created if missing)")->required()->type_name("DIR");
  command.add_flag("--overwrite", flags.overwrite,
                   "Replace the files of an earlier run in --out (without it such a directory is refused)");
}

void prepare_out(const RunFlags& flags) {
  if (auto ready = prepare_run_dir(flags.out, flags.overwrite); !ready) throw CommandError(ready.error().message);
}

void add_mission_flags(CLI::App& command, MissionFlags& flags) {
  flags.heading_option =
      command.add_option("--heading", flags.heading_deg,
                         "Goal direction: degrees counterclockwise from the initial heading (default 0: straight ahead)")
          ->check(cli_checks::finite_range(-360.0, 360.0))
          ->type_name("DEG");
  flags.goal_option =
      command.add_option("--goal", flags.goal,
                         "Goal point X,Y in metres: X ahead of the starting centre of mass along the initial heading, "
                         "Y to its left; the reward is then the speed of approach")
          ->type_name("X,Y");
  flags.goal_option->excludes(flags.heading_option);
  flags.reward_option = command.add_option("--reward", flags.reward,
                                           "goal: progress towards the goal (default); heading: speed along the "
                                           "body's own heading (the seed's, which pays circling)")
                            ->check(CLI::IsMember({"goal", "heading"}))
                            ->capture_default_str()
                            ->type_name("KIND");
  flags.turn_credit_option =
      command.add_option("--turn-credit", flags.turn_credit_m,
                         "Goal reward only: pay a change of course towards the goal when it is made, as much as "
                         "travelling L metres more along the new course would earn (0: none; default 0.25 for a "
                         "multiped, 0 for a snake; learning runs only; docs/learning.md). A multiped's course is "
                         "taken as its heading, a snake's as its centre of mass's travel")
          ->check(cli_checks::finite_range(0.0, 100.0))
          ->type_name("L");
}

Mission mission_from_flags(const MissionFlags& flags, RobotKind kind) {
  Mission m;
  if (flags.goal_option->count() > 0) {
    auto g = parse_goal_point(flags.goal);
    if (!g) throw CommandError(g.error().message);
    m.goal = *g;
  } else if (flags.heading_option->count() > 0) {
    auto g = goal_from_heading_deg(flags.heading_deg);
    if (!g) throw CommandError(g.error().message);
    m.goal = *g;
  }
  m.reward = parse_reward_kind(flags.reward).value_or(RewardKind::kGoal);
  m.turn_credit_m = flags.turn_credit_option->count() > 0 ? flags.turn_credit_m : default_turn_credit_m(kind);
  m.turn_credit_heading = default_turn_credit_heading(kind);
  return m;
}

std::vector<std::string> mission_args(const MissionFlags& flags) {
  std::vector<std::string> args;
  if (flags.goal_option->count() > 0) args.insert(args.end(), {"--goal", flags.goal});
  if (flags.heading_option->count() > 0) args.insert(args.end(), {"--heading", exact_arg(flags.heading_deg)});
  if (flags.reward_option->count() > 0) args.insert(args.end(), {"--reward", flags.reward});
  if (flags.turn_credit_option->count() > 0) args.insert(args.end(), {"--turn-credit", exact_arg(flags.turn_credit_m)});
  return args;
}

std::string exact_arg(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

LoadedConfig load_robot(const RobotFlags& flags) {
  auto loaded = load_robot_config(flags.robot);
  if (!loaded) throw CommandError(loaded.error().message);
  RobotConfig& c = loaded->robot;
  if (flags.segments_option->count() > 0) {
    if (!c.resizable()) {
      throw CommandError("--segments: " + flags.robot + " lists " + std::to_string(c.body.modules.size()) +
                         " entries in [[robot.module]]; --segments sets the count of a body made of one "
                         "repeated module");
    }
    const IntRange range = module_count_range(c.kind);
    if (flags.segments < range.min || flags.segments > range.max) {
      throw CommandError("--segments " + std::to_string(flags.segments) + " is out of range [" +
                         std::to_string(range.min) + ", " + std::to_string(range.max) + "] for a " +
                         std::string(to_string(c.kind)) + module_count_note(c.kind));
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
    const bool overridden = flags.segments_option->count() + flags.friction_option->count() +
                                flags.step_option->count() + flags.iterations_option->count() +
                                flags.period_option->count() > 0;
    throw CommandError(flags.robot + (overridden ? " with the command-line overrides: " : ": ") +
                       valid.error().message);
  }
  return std::move(*loaded);
}

}  // namespace vertebra::sim::cli
