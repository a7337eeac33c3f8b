// The evolution strategy over the scripted gait's parameters, episodic. Every evaluation resets the robot (a new
// plant, standing at the start pose, counted as its settling time), walks the genome's gait for episode_s and
// scores it by the mean of what the modules would be paid after warmup_s. The last deploy_s of the budget (and
// the reset before it) walk the best genome found: that is the product a user of the method would keep, and
// the net-progress window of the figures sees it.
//
// The search space has no prior from the sweep: amplitudes from 0 to 1.2 rad (the vertical one to 0.4, the
// lift to 0.5), frequencies from 0.25 to 2.5 Hz (four control periods a cycle), phase lags and phases over
// the whole circle, so a wave may run either way.
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "sim_host/baselines/es.hpp"
#include "sim_host/baselines/methods.hpp"
#include "sim_host/gaits.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/plant.hpp"

namespace vertebra::sim::baselines {
namespace {

struct Gene {
  double lo;
  double hi;
  bool circular;
};

constexpr double kPi = std::numbers::pi;
// In gait_parameters() order: serpenoid A, f, beta, Av, phi_v; metachronal As, Al, f, beta, phi_l.
constexpr std::array<Gene, 5> kSerpenoidGenes = {{{0.0, 1.2, false}, {0.25, 2.5, false}, {-kPi, kPi, true},
                                                  {0.0, 0.4, false}, {-kPi, kPi, true}}};
constexpr std::array<Gene, 5> kMetachronalGenes = {{{0.0, 1.2, false}, {0.0, 0.5, false}, {0.25, 2.5, false},
                                                    {-kPi, kPi, true}, {-kPi, kPi, true}}};

const std::array<Gene, 5>& genes(GaitKind kind) {
  return kind == GaitKind::kMetachronal ? kMetachronalGenes : kSerpenoidGenes;
}

Gait decode(GaitKind kind, const std::vector<double>& genome) {
  Gait g = Gait::defaults(kind);
  const auto& gs = genes(kind);
  for (std::size_t k = 0; k < gs.size(); ++k) g.values[k] = gs[k].lo + genome[k] * (gs[k].hi - gs[k].lo);
  return g;
}

}  // namespace

Result<MethodOutcome> run_es(const MethodRun& run) {
  const EsSettings& s = run.settings.es;
  if (run.options.mission.goal.kind == Goal::Kind::kPoint) {
    return Error{"--goal: es resets the robot to its start between episodes, so a goal point would be approached "
                 "afresh every time; give a direction (--heading) instead"};
  }
  const double period = run.config.robot.control.period;
  const long episode = std::max(1L, std::lround(s.episode_s / period));
  const long warmup = std::min(episode - 1, std::lround(s.warmup_s / period));
  const long deploy = std::lround(s.deploy_s / period);
  const long settle = std::lround(run.config.robot.world.settle_time / period);
  if (episode + (deploy > 0 ? settle + deploy : 0) > run.periods) {
    return Error{"--seconds: the budget holds no evaluation: one episode (episode_s " + std::to_string(s.episode_s) +
                 " s) and the final walk of the best gait (a reset and deploy_s " + std::to_string(s.deploy_s) +
                 " s) need more"};
  }
  const GaitKind kind = gait_for(run.config.robot.kind);
  std::vector<bool> circular;
  for (const Gene& g : genes(kind)) circular.push_back(g.circular);
  PlusEs es(circular, s.shape, stream_seed(run.options.seed, 0));

  std::vector<std::string> columns = {"episode", "generation", "best_so_far"};
  for (const GaitParameterInfo& p : gait_parameters(kind)) columns.emplace_back(p.name);
  std::vector<double> values(columns.size());

  auto created = lockstep::create_plant(run.config.robot, run.profile, run.options.seed);
  if (!created) return created.error();
  Plant plant = std::move(created.value());
  plant.set_mission(run.options.mission);
  auto started = start_outcome(run.dir, plant, columns, period);
  if (!started) return started.error();
  MethodOutcome out = std::move(started.value());
  BaselineLog& log = out.log;

  double next_progress = 60.0;
  long k = 0;
  int episodes = 0;
  // Walks `gait` on the current plant for `periods` periods (at most to the budget's end); returns the mean paid
  // reward after the warm-up.
  const auto walk = [&](const Gait& gait, long periods) {
    double sum = 0.0;
    long counted = 0;
    for (long t = 0; t < periods && k < run.periods; ++t, ++k) {
      for (int j = 0; j < plant.joint_count(); ++j) {
        const JointAngles target = gait.target(j, plant.time());
        plant.set_targets(j, target.h, target.v);
      }
      const StepResult step = plant.advance();
      log.record(plant, step, values);
      if (t >= warmup) {
        sum += step.paid_mps;
        ++counted;
      }
      report_progress(run, log, next_progress);
    }
    return counted > 0 ? sum / static_cast<double>(counted) : 0.0;
  };
  // A new robot at the start pose; the first episode uses the plant every method starts with.
  const auto reset = [&]() -> Result<void> {
    auto fresh = lockstep::create_plant(run.config.robot, run.profile, stream_seed(run.options.seed, 1000 + episodes));
    if (!fresh) return fresh.error();
    plant = std::move(fresh.value());
    plant.set_mission(run.options.mission);
    log.reset(plant, static_cast<double>(settle) * period, values);
    k += settle;
    return {};
  };
  const auto show = [&](const Individual& x, bool deploying) {
    values[0] = deploying ? -1.0 : episodes;
    values[1] = es.generation();
    values[2] = es.best() ? es.best()->fitness : 0.0;
    const Gait g = decode(kind, x.genome);
    for (std::size_t i = 0; i < 5; ++i) values[3 + i] = g.values[i];
  };
  const long final_cost = deploy > 0 ? settle + deploy : 0;
  for (;;) {
    const long cost = (episodes == 0 ? 0 : settle) + episode;
    if (k + cost + final_cost > run.periods) break;
    const Individual x = es.ask();
    show(x, false);
    if (episodes > 0) {
      if (auto r = reset(); !r) return r.error();
    }
    es.tell(walk(decode(kind, x.genome), episode));
    ++episodes;
  }
  const Individual best = *es.best();
  if (deploy > 0) {
    show(best, true);
    if (auto r = reset(); !r) return r.error();
    walk(decode(kind, best.genome), run.periods - k);
  } else if (k < run.periods) {
    // No deployment: the rest of the budget, too short for an episode, walks the best genome on the last robot.
    show(best, true);
    walk(decode(kind, best.genome), run.periods - k);
  }
  const Gait g = decode(kind, best.genome);
  nlohmann::json best_params = nlohmann::json::object();
  const auto names = gait_parameters(kind);
  for (std::size_t i = 0; i < names.size(); ++i) best_params[std::string(names[i].name)] = g.values[i];
  out.keys = {{"episodes", episodes},
              {"generations", es.generation()},
              {"gait", std::string(to_string(kind))},
              {"best_parameters", best_params},
              {"best_fitness_mps", best.fitness}};
  return out;
}

}  // namespace vertebra::sim::baselines
