// SPSA over the coupled-oscillator CPG, online: the robot never stops or resets. Every iteration runs a plus
// trial and a minus trial of trial_s each; a trial's reward is the mean of what the modules are paid over it,
// after its first transient_s (the oscillators re-lock onto the new parameters). The parameters start at
// random, each module drawing its own.
#include <cmath>
#include <numbers>
#include <vector>

#include "sim_host/baselines/cpg.hpp"
#include "sim_host/baselines/methods.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/plant.hpp"

namespace vertebra::sim::baselines {
namespace {

constexpr int kAmplitude = 0;
constexpr int kFrequency = 1;
constexpr int kLag = 2;

// Normalised parameters -> oscillator parameters. The head has no head-side neighbour, so no lag.
OscillatorParams decode(const std::vector<double>& u, const SpsaSettings& s) {
  OscillatorParams p;
  p.amplitude = u[kAmplitude] * s.max_amplitude;
  p.frequency_hz = s.min_frequency_hz + u[kFrequency] * (s.max_frequency_hz - s.min_frequency_hz);
  p.phase_lag = u.size() > kLag ? 2.0 * std::numbers::pi * u[kLag] - std::numbers::pi : 0.0;
  return p;
}

}  // namespace

Result<MethodOutcome> run_spsa(const MethodRun& run) {
  const SpsaSettings& s = run.settings.spsa;
  if (!(s.min_frequency_hz < s.max_frequency_hz)) {
    return Error{"--set min_frequency_hz must be below max_frequency_hz"};
  }
  auto created = lockstep::create_plant(run.config.robot, run.profile, run.options.seed);
  if (!created) return created.error();
  Plant plant = std::move(created.value());
  plant.set_mission(run.options.mission);
  const int modules = plant.joint_count();
  const double period = run.config.robot.control.period;

  std::vector<ModuleSpsa> learners;
  for (int i = 0; i < modules; ++i) {
    const int dims = i == 0 ? 2 : 3;
    Random start(stream_seed(run.options.seed, 100 + i));
    std::vector<double> u(static_cast<std::size_t>(dims));
    for (double& v : u) v = start.uniform();
    std::vector<bool> circular(static_cast<std::size_t>(dims), false);
    if (dims > kLag) circular[kLag] = true;
    learners.emplace_back(std::move(u), std::move(circular), s.gains, stream_seed(run.options.seed, i));
  }

  std::vector<std::string> columns = {"iteration", "trial"};
  for (int i = 1; i <= modules; ++i) {
    for (const char* c : {"_amplitude", "_frequency_hz", "_phase_lag"}) columns.push_back("m" + std::to_string(i) + c);
  }
  auto started = start_outcome(run.dir, plant, columns, period);
  if (!started) return started.error();
  MethodOutcome out = std::move(started.value());
  BaselineLog& log = out.log;

  CoupledOscillators cpg(modules, s.coupling);
  const long trial_periods = std::max(1L, std::lround(s.trial_s / period));
  const long transient_periods = std::min(trial_periods - 1, std::lround(s.transient_s / period));
  std::vector<OscillatorParams> params(static_cast<std::size_t>(modules));
  std::vector<double> values(columns.size());
  long k = 0;
  int iterations = 0;
  double next_progress = 60.0;
  while (k < run.periods) {
    for (ModuleSpsa& m : learners) m.perturb();
    double reward[2] = {0.0, 0.0};
    bool complete = true;
    for (int half = 0; half < 2; ++half) {
      const bool plus = half == 0;
      for (int i = 0; i < modules; ++i) params[static_cast<std::size_t>(i)] = decode(learners[static_cast<std::size_t>(i)].trial(plus), s);
      values[0] = iterations;
      values[1] = plus ? 1.0 : -1.0;
      for (int i = 0; i < modules; ++i) {
        const OscillatorParams& p = params[static_cast<std::size_t>(i)];
        values[2 + 3 * static_cast<std::size_t>(i)] = p.amplitude;
        values[3 + 3 * static_cast<std::size_t>(i)] = p.frequency_hz;
        values[4 + 3 * static_cast<std::size_t>(i)] = p.phase_lag;
      }
      double sum = 0.0;
      long counted = 0;
      long t = 0;
      for (; t < trial_periods && k < run.periods; ++t, ++k) {
        for (int i = 0; i < modules; ++i) {
          const JointAngles target = cpg.targets(i, params[static_cast<std::size_t>(i)], plant.kind());
          plant.set_targets(i, target.h, target.v);
        }
        const StepResult step = plant.advance();
        cpg.advance(params, step.period);
        log.record(plant, step, values);
        if (t >= transient_periods) {
          sum += step.paid_mps;
          ++counted;
        }
        report_progress(run, log, next_progress);
      }
      complete = complete && t == trial_periods;
      reward[half] = counted > 0 ? sum / static_cast<double>(counted) : 0.0;
    }
    if (!complete) break;  // the budget ended inside the iteration
    for (ModuleSpsa& m : learners) m.update(reward[0], reward[1]);
    ++iterations;
  }
  nlohmann::json final_params = nlohmann::json::array();
  for (int i = 0; i < modules; ++i) {
    const OscillatorParams p = decode(learners[static_cast<std::size_t>(i)].theta(), s);
    final_params.push_back({{"module", i + 1}, {"amplitude", p.amplitude}, {"frequency_hz", p.frequency_hz},
                            {"phase_lag", p.phase_lag}});
  }
  out.keys = {{"iterations", iterations}, {"final_parameters", final_params}};
  return out;
}

}  // namespace vertebra::sim::baselines
