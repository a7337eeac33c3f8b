// The figures of a per-period speed series (the learning run's reward and its speed along the heading), computed
// as the series arrives, in memory that does not grow with the run:
//   final_speed_mps   the mean over the last 60 s (the whole series when it is shorter), over final_window_s;
//   time_to_80pct_s   the end of the first 10 s window whose mean reaches 80% of final_speed_mps: none when
//                     final_speed_mps is not positive or the series is shorter than 10 s (or when not wanted).
// Value i covers [i x period, (i + 1) x period]. The 10 s mean is kept as a running sum (plus the new value, less
// the one leaving the window), the figures as the loop over a stored series computed them, to the last bit.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim_host/first_reach.hpp"
#include "sim_host/recent_values.hpp"

namespace vertebra::sim {

struct SpeedFigures {
  double final_speed_mps = 0.0;
  double final_window_s = 0.0;
  std::optional<double> time_to_80pct_s;
};

// Whether time_to_80pct_s is wanted: it alone keeps more than a window (first_reach.hpp).
enum class TimeTo80pct { kWanted, kNotWanted };

class SpeedSeries {
 public:
  explicit SpeedSeries(double period, TimeTo80pct wanted = TimeTo80pct::kWanted);

  void add(double speed_mps);
  SpeedFigures figures() const;

  // The 10 s means that beat every earlier one, kept for time_to_80pct_s (first_reach.hpp): for a report.
  std::size_t record_highs() const { return running_highs_.records(); }

 private:
  double period_;
  std::size_t final_periods_ = 0;    // values in the last 60 s
  std::size_t running_periods_ = 0;  // values in a 10 s window
  RecentValues<double> recent_;      // the last max(final, running) values
  bool time_to_80pct_wanted_;
  double running_sum_ = 0.0;
  FirstReach running_highs_;         // the 10 s means, at the ends of their windows
};

// The figures of a whole stored series (a SpeedSeries fed with it).
SpeedFigures speed_figures(const std::vector<double>& speeds, double period);

}  // namespace vertebra::sim
