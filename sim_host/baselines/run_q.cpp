// Tabular Q-learning, one learner per module, on the robot profile's neurons: each module's state is what its
// neuron reads (its present inputs, through the profile's quantizers; a phase input is the phase its feeder, or
// the head itself, stepped to in the last period, as the feeder's SAMPLE tells the module node), its actions are
// the profile's outputs, and the profile maps an output to the joint's targets (RobotProfile::target_index and
// alphabet), exactly as the module node does. The reward is what the modules are paid in the period after the
// action, the same for every module.
#include <algorithm>
#include <deque>
#include <vector>

#include "firmware/core/sample.hpp"
#include "sim_host/baselines/methods.hpp"
#include "sim_host/baselines/qlearning.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/plant.hpp"

namespace vertebra::sim::baselines {
namespace {

using Levels = core::Levels<app::Cap>;

// What neuron `j` reads now; `phases[i]` is the phase module i stepped to in the last period (kAbsent before
// the first).
Levels read_inputs(const app::RobotProfile& profile, std::uint8_t j, const Plant& plant,
                   const std::vector<std::uint8_t>& phases) {
  Levels levels = core::absent_levels<app::Cap>();
  const std::uint8_t feeder = app::RobotProfile::feeder(j);
  for (std::size_t k = 0; k < app::Cap::kInputs; ++k) {
    if (!profile.input_present(j, k)) continue;
    const app::InputSpec& in = profile.inputs[k];
    switch (in.source) {
      case app::InputSource::kNone: break;
      case app::InputSource::kFeederOutput: levels[k] = phases[feeder]; break;
      case app::InputSource::kOwnOutput: levels[k] = phases[j]; break;
      case app::InputSource::kOwnAngleH: levels[k] = in.quantizer.quantize(static_cast<float>(plant.angles(j).h)); break;
      case app::InputSource::kOwnAngleV: levels[k] = in.quantizer.quantize(static_cast<float>(plant.angles(j).v)); break;
      case app::InputSource::kFeederAngleH:
        levels[k] = in.quantizer.quantize(static_cast<float>(plant.angles(feeder).h));
        break;
      case app::InputSource::kFeederAngleV:
        levels[k] = in.quantizer.quantize(static_cast<float>(plant.angles(feeder).v));
        break;
      case app::InputSource::kGoalBearing:
        levels[k] = in.quantizer.quantize(static_cast<float>(plant.goal_bearing()));
        break;
    }
  }
  return levels;
}

// The table row of `levels`: mixed radix over the neuron's present inputs, each with one more digit for
// "absent" (the first period's phase input, a NaN).
struct StateCode {
  std::vector<std::size_t> slots;
  std::vector<int> radix;
  int states = 1;

  StateCode(const app::RobotProfile& profile, std::uint8_t j) {
    for (std::size_t k = 0; k < app::Cap::kInputs; ++k) {
      if (!profile.input_present(j, k)) continue;
      slots.push_back(k);
      radix.push_back(profile.input_quantizer(j, k).levels() + 1);
      states *= radix.back();
    }
  }
  int operator()(const Levels& levels) const {
    int s = 0;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const int r = radix[i];
      const std::uint8_t v = levels[slots[i]];
      s = s * r + (v == core::kAbsent || v >= r - 1 ? r - 1 : v);
    }
    return s;
  }
};

}  // namespace

Result<MethodOutcome> run_q(const MethodRun& run) {
  const app::RobotProfile& profile = run.profile;
  auto created = lockstep::create_plant(run.config.robot, profile, run.options.seed);
  if (!created) return created.error();
  Plant plant = std::move(created.value());
  plant.set_mission(run.options.mission);
  const int modules = profile.modules;
  const double period = run.config.robot.control.period;

  std::vector<StateCode> codes;
  std::vector<ModuleQ> learners;
  for (int j = 0; j < modules; ++j) {
    codes.emplace_back(profile, static_cast<std::uint8_t>(j));
    learners.emplace_back(codes.back().states, profile.outputs, run.settings.q, stream_seed(run.options.seed, j));
  }
  std::vector<std::string> columns = {"random_share"};
  for (int i = 1; i <= modules; ++i) {
    columns.push_back("m" + std::to_string(i) + "_random");
    columns.push_back("m" + std::to_string(i) + "_output");
  }
  auto started = start_outcome(run.dir, plant, columns, period);
  if (!started) return started.error();
  MethodOutcome out = std::move(started.value());
  BaselineLog& log = out.log;

  // The last n periods' states, actions and rewards (oldest first): the n-step return of the oldest action
  // is known once n rewards have followed it.
  const auto n = static_cast<std::size_t>(std::max(1, run.settings.q.steps));
  struct Step {
    std::vector<int> state, action;
    double reward = 0.0;
  };
  std::deque<Step> history;
  const double gamma = run.settings.q.gamma;
  std::vector<std::uint8_t> phases(static_cast<std::size_t>(modules), core::kAbsent);
  std::vector<std::uint8_t> next_phases(phases.size());
  std::vector<Levels> levels(phases.size());
  std::vector<int> state(phases.size(), 0);
  std::vector<int> action(phases.size(), 0);
  std::vector<double> values(columns.size());
  long random_actions = 0;
  double next_progress = 60.0;
  const QParams& q = run.settings.q;
  for (long k = 0; k < run.periods; ++k) {
    int randoms = 0;
    const double t = static_cast<double>(k) * period;
    const double epsilon = t < q.explore_s ? 1.0 - (1.0 - q.epsilon) * t / q.explore_s : q.epsilon;
    for (int j = 0; j < modules; ++j) {
      const auto u = static_cast<std::size_t>(j);
      levels[u] = read_inputs(profile, static_cast<std::uint8_t>(j), plant, phases);
      state[u] = codes[u](levels[u]);
    }
    if (history.size() == n) {
      double g = 0.0;
      double discount = 1.0;
      for (const Step& h : history) {
        g += discount * h.reward;
        discount *= gamma;
      }
      for (std::size_t u = 0; u < learners.size(); ++u) {
        learners[u].learn(history.front().state[u], history.front().action[u], g, state[u], discount);
      }
      history.pop_front();
    }
    for (int j = 0; j < modules; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const auto neuron = static_cast<std::uint8_t>(j);
      action[u] = learners[u].act(state[u], epsilon);
      randoms += learners[u].last_random() ? 1 : 0;
      next_phases[u] = profile.target_index(neuron, static_cast<std::uint8_t>(action[u]), levels[u]);
      const hal::JointTargets& target = profile.alphabet[next_phases[u]];
      plant.set_targets(j, target.horizontal, target.vertical);
      values[1 + 2 * u] = learners[u].last_random() ? 1.0 : 0.0;
      values[2 + 2 * u] = action[u];
    }
    phases = next_phases;
    random_actions += randoms;
    values[0] = static_cast<double>(randoms) / modules;
    const StepResult step = plant.advance();
    history.push_back({state, action, step.paid_mps});
    log.record(plant, step, values);
    report_progress(run, log, next_progress);
  }
  nlohmann::json states = nlohmann::json::array();
  for (const ModuleQ& learner : learners) states.push_back(learner.states());
  out.keys = {{"table_states", states},
              {"actions", profile.outputs},
              {"random_share", run.periods > 0 ? static_cast<double>(random_actions) / (run.periods * modules) : 0.0}};
  return out;
}

}  // namespace vertebra::sim::baselines
