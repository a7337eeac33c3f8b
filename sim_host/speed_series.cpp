#include "sim_host/speed_series.hpp"

#include <algorithm>
#include <cmath>

#include "sim_host/progress.hpp"

namespace vertebra::sim {
namespace {

constexpr double kFinalWindowS = 60.0;
constexpr double kOwnFraction = 0.8;

}  // namespace

// Only positive 10 s means are kept: time_to_80pct_s is asked only of a positive final speed.
SpeedSeries::SpeedSeries(double period, TimeTo80pct wanted)
    : period_(period), time_to_80pct_wanted_(wanted == TimeTo80pct::kWanted), running_highs_(0.0) {
  if (!(period > 0.0)) return;  // no figures without a period
  final_periods_ = static_cast<std::size_t>(std::llround(kFinalWindowS / period));
  running_periods_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(kRunningWindowS / period)));
  recent_ = RecentValues<double>(std::max(final_periods_, running_periods_));
}

void SpeedSeries::add(double speed_mps) {
  if (recent_.capacity() == 0) return;
  const std::size_t i = recent_.added();
  running_sum_ += speed_mps;
  if (i >= running_periods_) running_sum_ -= recent_.from_newest(running_periods_ - 1);  // value i - window
  recent_.add(speed_mps);
  if (time_to_80pct_wanted_ && i + 1 >= running_periods_) {
    running_highs_.add(static_cast<double>(i + 1) * period_, running_sum_ / static_cast<double>(running_periods_));
  }
}

SpeedFigures SpeedSeries::figures() const {
  SpeedFigures f;
  if (recent_.added() == 0) return f;
  const std::size_t last = std::min(recent_.added(), final_periods_);
  double sum = 0.0;
  for (std::size_t k = recent_.size() - last; k < recent_.size(); ++k) sum += recent_.from_oldest(k);
  f.final_speed_mps = sum / static_cast<double>(last);
  f.final_window_s = static_cast<double>(last) * period_;
  if (time_to_80pct_wanted_ && f.final_speed_mps > 0.0) {
    f.time_to_80pct_s = running_highs_.first_time_at_least(kOwnFraction * f.final_speed_mps);
  }
  return f;
}

SpeedFigures speed_figures(const std::vector<double>& speeds, double period) {
  SpeedSeries series(period);
  for (double s : speeds) series.add(s);
  return series.figures();
}

}  // namespace vertebra::sim
