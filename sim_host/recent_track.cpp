#include "sim_host/recent_track.hpp"

namespace vertebra::sim {
namespace {

// Period ends to keep: the window's span and one more, so that a full ring no longer needs the start.
std::size_t ends_to_keep(double window, double period) {
  return period > 0.0 ? periods_in(window, period) + 1 : 1;
}

}  // namespace

RecentTrack::RecentTrack(Vec3 start, double period, double window)
    : start_(start), window_(window), period_(period), points_(ends_to_keep(window, period)) {}

void RecentTrack::add(Vec3 com, double period) {
  if (points_.added() == 0 && ends_to_keep(window_, period) != points_.capacity()) {
    points_ = RecentValues<Vec3>(ends_to_keep(window_, period));  // the first period sets the span
  }
  period_ = period;
  points_.add(com);
}

Vec3 RecentTrack::point(std::size_t i) const {
  if (i == 0 && points_.size() < points_.capacity()) return start_;
  return points_.from_newest(size() - 1 - i);
}

ComTrack RecentTrack::track() const {
  ComTrack t;
  t.period = period_;
  const std::size_t n = kept();
  t.points.reserve(n);
  for (std::size_t i = size() - n; i < size(); ++i) t.points.push_back(point(i));
  return t;
}

}  // namespace vertebra::sim
