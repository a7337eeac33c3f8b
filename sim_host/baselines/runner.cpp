#include "sim_host/baselines/runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sim_host/baselines/methods.hpp"
#include "sim_host/lockstep/learn_runner.hpp"
#include "sim_host/run_dir.hpp"
#include "sim_host/version.hpp"

namespace vertebra::sim::baselines {

std::uint64_t stream_seed(std::uint64_t seed, int index) { return lockstep::module_seed(seed, index); }

void report_progress(const MethodRun& run, const BaselineLog& log, double& next) {
  if (!run.options.progress || log.time() + 1e-9 < next) return;
  std::fprintf(stderr, "%s t=%6.1f s  resets %d\n", std::string(to_string(run.settings.method)).c_str(), log.time(),
               log.resets());
  next += 60.0;
}

Result<MethodOutcome> start_outcome(const std::string& dir, const Plant& plant, std::vector<std::string> columns,
                                    double period) {
  auto opened = BaselineLog::open(dir, plant.joint_count(), std::move(columns), period);
  if (!opened) return opened.error();
  MethodOutcome out{std::move(opened.value())};
  out.body_length = plant.body_length();
  out.log.start(plant);
  return out;
}

namespace {
Result<MethodOutcome> run_method(const MethodRun& run) {
  switch (run.settings.method) {
    case Method::kSpsa: return run_spsa(run);
    case Method::kEs: return run_es(run);
    case Method::kQ: return run_q(run);
  }
  return Error{"unknown method"};
}
}  // namespace

Result<nlohmann::json> run_baseline(const LoadedConfig& config, const app::RobotProfile& profile,
                                    const BaselineSettings& settings, const BaselineOptions& options) {
  if (!(options.seconds > 0.0) || !std::isfinite(options.seconds)) {
    return Error{"--seconds must be a positive number of simulated seconds"};
  }
  if (options.before_writing) {
    if (auto ready = options.before_writing(); !ready) return ready.error();
  }
  auto staged = StagedRun::begin(options.out);
  if (!staged) return staged.error();
  const auto wall_start = std::chrono::steady_clock::now();
  const double period = config.robot.control.period;
  MethodRun run{config, profile, settings, options, staged->dir(), std::lround(options.seconds / period)};
  Result<MethodOutcome> outcome = run_method(run);
  if (!outcome) return outcome.error();
  MethodOutcome& done = outcome.value();

  nlohmann::json summary = {{"mode", "baseline"},
                            {"method", std::string(to_string(settings.method))},
                            {"settings", settings_json(settings)},
                            {"seed", options.seed},
                            {"robot", config.robot.name()},
                            {"robot_kind", std::string(to_string(config.robot.kind))},
                            {"modules", profile.modules},
                            {"friction", std::string(to_string(config.robot.friction.model))},
                            {"physics_step_s", config.robot.world.step},
                            {"solver_iterations", config.robot.world.solver_iterations},
                            {"control_period_s", period},
                            {"config", config.robot.source},
                            {"reward", std::string(reward_name(options.mission))},
                            {"turn_credit_m", options.mission.reward == RewardKind::kGoal ? options.mission.turn_credit_m : 0.0},
                            {"turn_credit_heading", options.mission.turn_credit_heading},
                            {"command_line", options.command_line},
                            {"version", kVersion}};
  if (options.mission.custom_reward && !options.mission.custom_reward_name.empty()) {
    summary["custom_reward_name"] = options.mission.custom_reward_name;
  }
  summary.update(done.keys);
  if (auto figures = done.log.finish(summary, config.robot, done.body_length); !figures) return figures.error();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary["wall_seconds"] = wall;
  summary["real_time_factor"] = wall > 0.0 ? summary["seconds"].get<double>() / wall : 0.0;
  const std::string path = staged->dir() + "/summary.json";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return Error{path + ": cannot create the file"};
  const std::string text = summary.dump(2) + "\n";
  const bool written = std::fputs(text.c_str(), f) >= 0;
  if (std::fclose(f) != 0 || !written) return Error{path + ": writing failed"};
  if (auto committed = staged->commit(); !committed) return committed.error();
  return summary;
}

}  // namespace vertebra::sim::baselines
