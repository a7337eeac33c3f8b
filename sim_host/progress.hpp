// Net progress: how far the robot actually gets. The figures that judge a gait (docs/learning.md) come from the
// centre of mass's track alone, so a robot that goes round in circles, or wanders, cannot score on them:
//   net speed     the straight-line displacement over the last `window` seconds, divided by the window;
//   straightness  that displacement divided by the path length over the same window (1: a straight line);
//   path speed    the path length over the window, divided by it (what a wandering robot has plenty of);
//   time to X of a reference net speed: the first time the net speed over the preceding 10 s reaches X times it.
// Horizontal (x, y) only: bobbing up and down is not progress.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim_host/vec3.hpp"

namespace vertebra::sim {

inline constexpr double kNetWindowS = 60.0;      // the headline window: the last minute of a run
inline constexpr double kRunningWindowS = 10.0;  // the running figure that the time-to-X figures watch

// The horizontal distance between two points.
double planar_distance(Vec3 a, Vec3 b);

// The whole periods in `seconds`, at least 1: the span of a window in periods.
std::size_t periods_in(double seconds, double period);

// The centre of mass at t = 0 and at the end of every control period, `period` apart: a whole run's track, as a
// finished run's log.csv gives it (a running run keeps only its end: recent_track.hpp).
struct ComTrack {
  double period = 0.1;
  std::vector<Vec3> points;  // points[0] at t = 0, points[i] at t = i x period
};

struct NetProgress {
  double window_s = 0.0;        // the window actually used (shorter when the run is)
  double displacement_m = 0.0;  // straight-line, over the window
  double path_m = 0.0;          // path length over the window
  double net_speed_mps = 0.0;
  double path_speed_mps = 0.0;
  double straightness = 0.0;    // 0 when the robot did not move
};

// Net progress over the last `window` seconds of the track (the whole track if it is shorter).
NetProgress net_progress(const ComTrack& track, double window = kNetWindowS);

// The first time (s) at which the net speed over the preceding `running` seconds reaches `target` m/s, or none.
std::optional<double> time_to_net_speed(const ComTrack& track, double target, double running = kRunningWindowS);

// The running net speed at every period end from `running` seconds on: (time, speed) pairs.
std::vector<std::pair<double, double>> running_net_speed(const ComTrack& track, double running = kRunningWindowS);

}  // namespace vertebra::sim
