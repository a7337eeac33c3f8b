#include "sim_host/net_speed_watch.hpp"

#include <utility>

namespace vertebra::sim {

NetSpeedWatch::NetSpeedWatch(Vec3 start, double period, std::vector<double> targets, double running)
    : running_(running), track_(start, period, running), targets_(std::move(targets)), reached_(targets_.size()) {}

void NetSpeedWatch::add(Vec3 com, double period) {
  track_.add(com, period);
  // running_net_speed()'s value at the new point, by the same arithmetic, so that the times are the same.
  const std::size_t i = track_.size() - 1;
  const std::size_t span = periods_in(running_, track_.period());
  if (i < span) return;
  const double seconds = static_cast<double>(span) * track_.period();
  const double speed = planar_distance(track_.point(i), track_.point(i - span)) / seconds;
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    if (!reached_[k] && speed >= targets_[k]) reached_[k] = static_cast<double>(i) * track_.period();
  }
}

}  // namespace vertebra::sim
