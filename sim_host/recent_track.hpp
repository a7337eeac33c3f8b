// The end of the centre of mass's track, kept as a run goes: enough of it for the figures of progress.hpp over
// the last `window` seconds, in memory that does not grow with the run (a day of 0.1 s periods would otherwise be
// 864,000 points). track() is a ComTrack of the last kept() points only; progress.hpp's figures over it equal
// those over the whole track for every window up to `window`, computed by the same code on the same points.
//
// The window's size in periods is fixed by the first period added: every period of a run has the same length
// (the plant's control period, as its physics steps make it), which is also what the ComTrack figures assume.
#pragma once

#include <cstddef>

#include "sim_host/progress.hpp"
#include "sim_host/recent_values.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

class RecentTrack {
 public:
  // `start`: the centre of mass at t = 0; `period`: the period until the first add() says otherwise.
  RecentTrack(Vec3 start, double period, double window = kNetWindowS);

  // The centre of mass at the end of the next period, `period` long.
  void add(Vec3 com, double period);

  std::size_t size() const { return points_.added() + 1; }  // the whole track's points, the start's included
  double period() const { return period_; }
  // The points kept: the window's span and one more, or the whole track while it is shorter.
  std::size_t kept() const { return points_.size() + (points_.size() < points_.capacity() ? 1 : 0); }
  // Point i of the whole track (ComTrack::points[i]), for one of the kept: size() - kept() <= i < size().
  Vec3 point(std::size_t i) const;

  // The kept points as a ComTrack (points[0] is point size() - kept()).
  ComTrack track() const;
  // net_progress() of the whole track over the last `window` seconds (at most the window given at construction).
  NetProgress net_progress(double window = kNetWindowS) const { return sim::net_progress(track(), window); }

 private:
  Vec3 start_;
  double window_;
  double period_;
  RecentValues<Vec3> points_;  // the last period ends; the start, kept apart, counts until they fill the ring
};

}  // namespace vertebra::sim
