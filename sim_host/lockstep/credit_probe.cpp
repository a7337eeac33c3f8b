#include "sim_host/lockstep/credit_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "firmware/core/rng.hpp"
#include "firmware/core/stats.hpp"
#include "sim_host/lockstep/profile_config.hpp"

namespace vertebra::sim::lockstep {

namespace {

struct Accumulator {
  double sum[2] = {0.0, 0.0};
  double sum_sq = 0.0;
  std::uint64_t n[2] = {0, 0};

  void add(bool wave, double r) {
    sum[wave ? 1 : 0] += r;
    sum_sq += r * r;
    ++n[wave ? 1 : 0];
  }

  CreditGroup finish(double z) const {
    CreditGroup g;
    g.wave_n = n[1];
    g.other_n = n[0];
    g.wave_mean = n[1] > 0 ? sum[1] / static_cast<double>(n[1]) : 0.0;
    g.other_mean = n[0] > 0 ? sum[0] / static_cast<double>(n[0]) : 0.0;
    const double total = static_cast<double>(n[0] + n[1]);
    if (total > 1.0) {
      const double mean = (sum[0] + sum[1]) / total;
      g.sd = std::sqrt(std::max(0.0, (sum_sq - total * mean * mean) / (total - 1.0)));
    }
    if (n[0] > 0 && n[1] > 0 && g.sd > 0.0) g.d = (g.wave_mean - g.other_mean) / g.sd;
    if (n[0] == 0 || n[1] == 0) {
      g.samples_needed = std::numeric_limits<double>::quiet_NaN();
    } else {
      g.samples_needed = g.d > 0.0 ? 2.0 * (z / g.d) * (z / g.d) : std::numeric_limits<double>::infinity();
    }
    return g;
  }
};

}  // namespace

Result<CreditResult> run_credit_probe(const LoadedConfig& config, const app::RobotProfile& profile,
                                      const CreditOptions& options) {
  if (profile.alphabet_kind != app::AlphabetKind::kCycle) {
    return Error{config.path + ": the credit probe needs a cycle alphabet ([neurons] alphabet = \"cycle\"): its "
                 "scripted wave advances the output index by one phase per period"};
  }
  if (!(options.head >= 0.0 && options.head <= 1.0) || !(options.follow >= 0.0 && options.follow <= 1.0)) {
    return Error{"the wave probabilities must be in [0, 1]"};
  }
  const int horizon = options.horizon > 0 ? options.horizon : profile.reward_horizon;
  auto plant = create_plant(config.robot, profile, options.seed);
  if (!plant) return plant.error();
  plant->set_mission(options.mission);
  const double period = config.robot.control.period;
  const int warmup = static_cast<int>(std::lround(options.warmup / period));
  const int measured = static_cast<int>(std::lround(options.seconds / period));
  if (measured < horizon) return Error{"--seconds must cover at least one reward horizon"};
  const int total = warmup + measured + horizon - 1;

  const int modules = profile.modules;
  const auto phases = static_cast<std::uint32_t>(profile.outputs);
  core::Rng rng(options.seed ^ 0x9E3779B97F4A7C15ull);
  const auto chance = [&](double p) { return static_cast<double>(rng.next()) / 4294967296.0 < p; };
  std::vector<int> last(static_cast<std::size_t>(modules), 0);
  std::vector<int> output(static_cast<std::size_t>(modules), 0);
  std::vector<std::vector<bool>> wave(static_cast<std::size_t>(total), std::vector<bool>(last.size(), false));
  std::vector<double> reward(static_cast<std::size_t>(total), 0.0);
  for (int k = 0; k < total; ++k) {
    for (int j = 0; j < modules; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const int wanted = j == 0 ? (last[0] + 1) % static_cast<int>(phases) : last[jj - 1];
      const bool follows = chance(j == 0 ? options.head : options.follow);
      const int y = follows ? wanted : static_cast<int>(rng.below(phases));
      output[jj] = y;
      wave[static_cast<std::size_t>(k)][jj] = y == wanted;
      const hal::JointTargets& t = profile.alphabet[static_cast<std::size_t>(y)];
      plant->set_targets(j, t.horizontal, t.vertical);
    }
    reward[static_cast<std::size_t>(k)] = plant->advance().reward_mps;
    last = output;
  }

  Accumulator head;
  Accumulator followers;
  double speed = 0.0;
  for (int k = warmup; k < warmup + measured; ++k) {
    double credited = 0.0;
    for (int h = 0; h < horizon; ++h) credited += reward[static_cast<std::size_t>(k + h)];
    credited /= horizon;
    speed += reward[static_cast<std::size_t>(k)];
    for (int j = 0; j < modules; ++j) {
      (j == 0 ? head : followers).add(wave[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)], credited);
    }
  }
  CreditResult result;
  result.speed_mps = speed / measured;
  result.periods = measured;
  result.horizon = horizon;
  result.alpha = profile.learner.alpha;
  const double z = core::normal_upper_quantile(result.alpha);
  result.head = head.finish(z);
  result.followers = followers.finish(z);
  return result;
}

namespace {

nlohmann::json group_json(const CreditGroup& g) {
  nlohmann::json j;
  j["wave_n"] = g.wave_n;
  j["wave_mean_mps"] = g.wave_mean;
  j["other_n"] = g.other_n;
  j["other_mean_mps"] = g.other_mean;
  j["sd_mps"] = g.sd;
  j["d"] = g.d;
  if (std::isfinite(g.samples_needed)) {
    j["samples_needed_per_side"] = g.samples_needed;
  } else if (std::isinf(g.samples_needed)) {
    j["samples_needed_per_side"] = "never";
  } else {
    j["samples_needed_per_side"] = nullptr;
  }
  return j;
}

}  // namespace

nlohmann::json to_json(const CreditResult& r) {
  nlohmann::json j;
  j["speed_mps"] = r.speed_mps;
  j["periods"] = r.periods;
  j["horizon"] = r.horizon;
  j["alpha"] = r.alpha;
  j["head"] = group_json(r.head);
  j["followers"] = group_json(r.followers);
  return j;
}

}  // namespace vertebra::sim::lockstep
