// The first time the net speed over the preceding `running` seconds reaches each of a few target speeds,
// watched as the run goes: progress.hpp's time_to_net_speed() for targets known before the run (the learning
// run's fractions of its reference gait), keeping only the last `running` seconds of the track.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim_host/progress.hpp"
#include "sim_host/recent_track.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

class NetSpeedWatch {
 public:
  NetSpeedWatch(Vec3 start, double period, std::vector<double> targets, double running = kRunningWindowS);

  // The centre of mass at the end of the next period, `period` long.
  void add(Vec3 com, double period);

  // When the running net speed first reached targets[k] (s), or none yet.
  std::optional<double> first_time(std::size_t k) const { return reached_.at(k); }

 private:
  double running_;
  RecentTrack track_;
  std::vector<double> targets_;
  std::vector<std::optional<double>> reached_;
};

}  // namespace vertebra::sim
