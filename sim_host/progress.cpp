#include "sim_host/progress.hpp"

#include <algorithm>
#include <cmath>

namespace vertebra::sim {

double planar_distance(Vec3 a, Vec3 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::size_t periods_in(double seconds, double period) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds / period)));
}

NetProgress net_progress(const ComTrack& track, double window) {
  NetProgress p;
  const std::size_t n = track.points.size();
  if (n < 2 || !(track.period > 0.0)) return p;
  const std::size_t span = std::min(n - 1, periods_in(window, track.period));
  const std::size_t first = n - 1 - span;
  p.window_s = static_cast<double>(span) * track.period;
  p.displacement_m = planar_distance(track.points[n - 1], track.points[first]);
  for (std::size_t i = first + 1; i < n; ++i) p.path_m += planar_distance(track.points[i], track.points[i - 1]);
  p.net_speed_mps = p.displacement_m / p.window_s;
  p.path_speed_mps = p.path_m / p.window_s;
  p.straightness = p.path_m > 0.0 ? p.displacement_m / p.path_m : 0.0;
  return p;
}

std::vector<std::pair<double, double>> running_net_speed(const ComTrack& track, double running) {
  std::vector<std::pair<double, double>> out;
  if (!(track.period > 0.0)) return out;
  const std::size_t span = periods_in(running, track.period);
  const double seconds = static_cast<double>(span) * track.period;
  for (std::size_t i = span; i < track.points.size(); ++i) {
    out.emplace_back(static_cast<double>(i) * track.period,
                     planar_distance(track.points[i], track.points[i - span]) / seconds);
  }
  return out;
}

std::optional<double> time_to_net_speed(const ComTrack& track, double target, double running) {
  for (const auto& [t, speed] : running_net_speed(track, running)) {
    if (speed >= target) return t;
  }
  return std::nullopt;
}

}  // namespace vertebra::sim
