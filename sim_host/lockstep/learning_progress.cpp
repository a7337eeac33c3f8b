#include "sim_host/lockstep/learning_progress.hpp"

#include <cstdio>

namespace vertebra::sim::lockstep {
namespace {
constexpr double kProgressEveryS = 10.0;  // simulated seconds between plain progress lines
}  // namespace

RuleTotals rule_totals(const std::vector<ModuleView>& views) {
  RuleTotals totals;
  int common_sum = 0;
  for (const ModuleView& v : views) {
    common_sum += v.common_rules;
    totals.specific += v.specific_rules;
  }
  totals.modules = static_cast<int>(views.size());
  totals.common_per_module = common_sum / (views.empty() ? 1.0 : static_cast<double>(views.size()));
  return totals;
}

ProgressSnapshot learning_progress(double t, double total_s, double wall_s, const NetProgress& net,
                                   const std::vector<ModuleView>& views) {
  ProgressSnapshot s;
  s.done = total_s > 0.0 ? t / total_s : 1.0;
  s.wall_s = wall_s;
  char position[64];
  std::snprintf(position, sizeof position, "t=%.1f s of %g s", t, total_s);
  s.position = position;
  if (net.window_s >= kRunningWindowS - 1e-9) s.net_mps = net.net_speed_mps;
  s.rules = rule_totals(views);
  return s;
}

LearningProgress::LearningProgress(double total_s, double period)
    : total_s_(total_s), period_(period), next_line_s_(kProgressEveryS), start_(std::chrono::steady_clock::now()),
      report_(stderr) {}

void LearningProgress::cycle(double t, const NetProgress& net, const std::vector<ModuleView>& views) {
  // Period ends accumulate rounding (99 x 0.1 may be 9.9999...): a line is due within 1e-9 s of its time.
  const bool end = t >= total_s_ - period_ / 2.0;
  const bool line = end || t >= next_line_s_ - 1e-9;
  while (next_line_s_ <= t + 1e-9) next_line_s_ += kProgressEveryS;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  report_.update(learning_progress(t, total_s_, wall_s, net, views), line);
}

}  // namespace vertebra::sim::lockstep
