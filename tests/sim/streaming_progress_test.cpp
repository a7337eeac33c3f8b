// The figures a run computes as it goes, in bounded memory (recent_track.hpp, net_speed_watch.hpp,
// first_reach.hpp, speed_series.hpp), against the same figures computed directly over the whole stored series:
// progress.hpp's functions of a ComTrack, and the loops over a stored speed series that the learning log ran
// before (written out below as the definition). Equal to the last bit, on scripted tracks and series, and at
// the edges: runs shorter than the windows, targets never reached or reached exactly, a robot that never moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "sim_host/first_reach.hpp"
#include "sim_host/net_speed_watch.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/recent_track.hpp"
#include "sim_host/recent_values.hpp"
#include "sim_host/speed_series.hpp"

namespace vertebra::sim::test {
namespace {

// Bit for bit: the streaming figures must not be merely close (summary.json must not change by a digit).
::testing::AssertionResult same_bits(double a, double b) {
  if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " != " << b;
}

::testing::AssertionResult same_time(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) {
    return ::testing::AssertionFailure() << (a ? "a time" : "none") << " against " << (b ? "a time" : "none");
  }
  return a ? same_bits(*a, *b) : ::testing::AssertionSuccess();
}

void expect_same_progress(const NetProgress& streamed, const NetProgress& direct) {
  EXPECT_TRUE(same_bits(streamed.window_s, direct.window_s));
  EXPECT_TRUE(same_bits(streamed.displacement_m, direct.displacement_m));
  EXPECT_TRUE(same_bits(streamed.path_m, direct.path_m));
  EXPECT_TRUE(same_bits(streamed.net_speed_mps, direct.net_speed_mps));
  EXPECT_TRUE(same_bits(streamed.path_speed_mps, direct.path_speed_mps));
  EXPECT_TRUE(same_bits(streamed.straightness, direct.straightness));
}

// A wandering track: a speed that rises, wobbles and stops for a while, a heading that drifts, and noise; `n`
// periods of `period` s after the start.
ComTrack wandering_track(std::size_t n, double period, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> noise(-0.002, 0.002);
  ComTrack t;
  t.period = period;
  Vec3 p{0.3, -0.1, 0.02};
  t.points.push_back(p);
  double heading = 0.4;
  for (std::size_t i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) * period;
    const bool stopped = s > 200.0 && s < 230.0;
    const double speed = stopped ? 0.0 : std::min(0.5, 0.004 * s) * (1.0 + 0.3 * std::sin(0.7 * s));
    heading += 0.02 * std::sin(0.05 * s) + noise(random);
    p = {p.x + speed * period * std::cos(heading) + noise(random),
         p.y + speed * period * std::sin(heading) + noise(random), 0.02 + noise(random)};
    t.points.push_back(p);
  }
  return t;
}

ComTrack still_track(std::size_t n, double period) {
  ComTrack t;
  t.period = period;
  t.points.assign(n + 1, Vec3{1.0, 2.0, 0.02});
  return t;
}

RecentTrack streamed(const ComTrack& whole, double window) {
  RecentTrack recent(whole.points.front(), whole.period, window);
  for (std::size_t i = 1; i < whole.points.size(); ++i) recent.add(whole.points[i], whole.period);
  return recent;
}

// The lengths to try, in periods: none, one, either side of a 10 s and a 60 s window, and long.
const std::vector<std::size_t> kLengths = {0, 1, 2, 99, 100, 101, 599, 600, 601, 602, 3000};

TEST(RecentValues, KeepsTheLastValuesOldestFirst) {
  RecentValues<int> r(3);
  EXPECT_EQ(r.size(), 0u);
  for (int v = 1; v <= 5; ++v) r.add(v);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.added(), 5u);
  EXPECT_EQ(r.from_oldest(0), 3);
  EXPECT_EQ(r.from_oldest(2), 5);
  EXPECT_EQ(r.from_newest(0), 5);
  EXPECT_EQ(r.from_newest(2), 3);
  RecentValues<int> none(0);
  none.add(1);
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(none.added(), 1u);
}

TEST(RecentTrack, TheLastMinuteGivesTheWholeTracksFiguresBitForBit) {
  for (const double period : {0.1, 0.125, 0.05}) {
    for (const std::size_t n : kLengths) {
      const ComTrack whole = wandering_track(n, period, 7 + n);
      const RecentTrack recent = streamed(whole, kNetWindowS);
      SCOPED_TRACE(testing::Message() << "period " << period << ", " << n << " periods");
      EXPECT_EQ(recent.size(), whole.points.size());
      EXPECT_LE(recent.kept(), periods_in(kNetWindowS, period) + 1);
      for (const double window : {kNetWindowS, kRunningWindowS, 1.0}) {
        expect_same_progress(recent.net_progress(window), net_progress(whole, window));
      }
      for (std::size_t i = recent.size() - recent.kept(); i < recent.size(); ++i) {
        EXPECT_EQ(recent.point(i), whole.points[i]);
      }
    }
  }
}

TEST(RecentTrack, ARobotThatNeverMovesHasNoPathAndNoStraightness) {
  for (const std::size_t n : kLengths) {
    const ComTrack whole = still_track(n, 0.1);
    const NetProgress p = streamed(whole, kNetWindowS).net_progress();
    expect_same_progress(p, net_progress(whole));
    EXPECT_EQ(p.path_m, 0.0);
    EXPECT_EQ(p.straightness, 0.0);
  }
}

TEST(RecentTrack, ARunShorterThanTheWindowUsesItsWholeLength) {
  const ComTrack whole = wandering_track(300, 0.1, 3);  // 30 s
  const NetProgress p = streamed(whole, kNetWindowS).net_progress();
  EXPECT_NEAR(p.window_s, 30.0, 1e-9);
  expect_same_progress(p, net_progress(whole));
}

TEST(RecentTrack, ThePeriodOfTheRunsStepsSetsTheWindow) {
  // Constructed with the configured period, fed the slightly different period its physics steps make (33 steps of
  // 3 ms for 0.1 s): the window follows the steps', as the whole track's figures do.
  ComTrack whole = wandering_track(1000, 0.099, 11);
  RecentTrack recent(whole.points.front(), 0.1, kNetWindowS);
  for (std::size_t i = 1; i < whole.points.size(); ++i) recent.add(whole.points[i], 0.099);
  expect_same_progress(recent.net_progress(), net_progress(whole));
}

// The running net speeds of a track, for targets that are reached exactly, just missed and never.
std::vector<double> targets_for(const ComTrack& whole) {
  std::vector<double> targets = {0.0, 0.05, 0.1, 0.2, 0.25, 0.35, 0.5, 10.0, std::nan("")};
  const auto running = running_net_speed(whole);
  if (!running.empty()) {
    double best = 0.0;
    for (const auto& [t, v] : running) best = std::max(best, v);
    targets.push_back(best);                                                     // reached once, exactly
    targets.push_back(std::nextafter(best, std::numeric_limits<double>::infinity()));  // never
    targets.push_back(running[running.size() / 2].second);
  }
  return targets;
}

TEST(NetSpeedWatch, FirstTimesAreThoseOfTheWholeTrack) {
  for (const double period : {0.1, 0.125}) {
    for (const std::size_t n : kLengths) {
      const ComTrack whole = wandering_track(n, period, 100 + n);
      const std::vector<double> targets = targets_for(whole);
      NetSpeedWatch watch(whole.points.front(), period, targets);
      for (std::size_t i = 1; i < whole.points.size(); ++i) watch.add(whole.points[i], period);
      for (std::size_t k = 0; k < targets.size(); ++k) {
        SCOPED_TRACE(testing::Message() << "period " << period << ", " << n << " periods, target " << targets[k]);
        EXPECT_TRUE(same_time(watch.first_time(k), time_to_net_speed(whole, targets[k])));
      }
    }
  }
}

TEST(NetSpeedWatch, NeverReachedShorterThanTenSecondsOrStandingStill) {
  const ComTrack short_run = wandering_track(99, 0.1, 5);  // 9.9 s: no 10 s window yet
  NetSpeedWatch watch(short_run.points.front(), 0.1, {0.0});
  for (std::size_t i = 1; i < short_run.points.size(); ++i) watch.add(short_run.points[i], 0.1);
  EXPECT_FALSE(watch.first_time(0).has_value());

  const ComTrack still = still_track(200, 0.1);
  NetSpeedWatch still_watch(still.points.front(), 0.1, {0.0, 0.01});
  for (std::size_t i = 1; i < still.points.size(); ++i) still_watch.add(still.points[i], 0.1);
  EXPECT_TRUE(same_time(still_watch.first_time(0), time_to_net_speed(still, 0.0)));  // standing still is 0 m/s
  EXPECT_NEAR(*still_watch.first_time(0), 10.0, 1e-9);
  EXPECT_FALSE(still_watch.first_time(1).has_value());
}

// The first time a series reached x, by a scan over the stored series: the definition.
std::optional<double> first_time_scanned(const std::vector<double>& values, double x) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] >= x) return static_cast<double>(i);
  }
  return std::nullopt;
}

TEST(FirstReach, RecordHighsAnswerEveryThresholdAsAScanWould) {
  std::mt19937_64 random(42);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> values;
  for (int i = 0; i < 5000; ++i) values.push_back(0.0002 * i + noise(random));
  values[100] = std::nan("");  // reaches nothing, beats nothing
  FirstReach reach(0.0);
  for (std::size_t i = 0; i < values.size(); ++i) reach.add(static_cast<double>(i), values[i]);
  std::vector<double> thresholds = {0.0, 1e-9, 0.5, 1.0, 1.5, 100.0};
  for (std::size_t i = 0; i < values.size(); i += 37) {
    if (values[i] >= 0.0) thresholds.push_back(values[i]);
  }
  for (const double x : thresholds) EXPECT_TRUE(same_time(reach.first_time_at_least(x), first_time_scanned(values, x)));
}

// The learning log's figures of a stored speed series, as it computed them before they were streamed.
SpeedFigures figures_of_stored(const std::vector<double>& speeds, double period) {
  SpeedFigures m;
  if (speeds.empty() || !(period > 0.0)) return m;
  const auto n = speeds.size();
  const auto last = std::min<std::size_t>(n, static_cast<std::size_t>(std::llround(60.0 / period)));
  double sum = 0.0;
  for (std::size_t i = n - last; i < n; ++i) sum += speeds[i];
  m.final_speed_mps = sum / static_cast<double>(last);
  m.final_window_s = static_cast<double>(last) * period;
  if (m.final_speed_mps > 0.0) {
    const auto w = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(10.0 / period)));
    double running = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      running += speeds[i];
      if (i >= w) running -= speeds[i - w];
      if (i + 1 >= w && running / static_cast<double>(w) >= 0.8 * m.final_speed_mps) {
        m.time_to_80pct_s = static_cast<double>(i + 1) * period;
        break;
      }
    }
  }
  return m;
}

void expect_same_figures(const SpeedFigures& streamed, const SpeedFigures& direct) {
  EXPECT_TRUE(same_bits(streamed.final_speed_mps, direct.final_speed_mps));
  EXPECT_TRUE(same_bits(streamed.final_window_s, direct.final_window_s));
  EXPECT_TRUE(same_time(streamed.time_to_80pct_s, direct.time_to_80pct_s));
}

// A noisy learning curve: slow for a while, then faster, with a slump near the end when `slump`.
std::vector<double> learning_curve(std::size_t n, double period, std::uint64_t seed, bool slump) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * period;
    double v = std::min(0.4, 0.002 * t) + noise(random);
    if (slump && i + 400 > n) v *= 0.3;
    s.push_back(v);
  }
  return s;
}

TEST(SpeedSeries, FiguresAreThoseOfTheStoredSeriesBitForBit) {
  for (const double period : {0.1, 0.125, 0.05, 0.3}) {
    for (const std::size_t n : kLengths) {
      for (const bool slump : {false, true}) {
        SCOPED_TRACE(testing::Message() << "period " << period << ", " << n << " values, slump " << slump);
        const std::vector<double> s = learning_curve(n, period, 9 + n, slump);
        expect_same_figures(speed_figures(s, period), figures_of_stored(s, period));
      }
    }
  }
}

TEST(SpeedSeries, NeverPositiveTooShortOrWithoutAPeriod) {
  for (const std::vector<double>& s : {std::vector<double>(1000, 0.0), std::vector<double>(1000, -0.1),
                                       std::vector<double>(50, 0.3), std::vector<double>{}}) {
    expect_same_figures(speed_figures(s, 0.1), figures_of_stored(s, 0.1));
  }
  const SpeedFigures no_period = speed_figures(std::vector<double>(100, 0.3), 0.0);
  EXPECT_EQ(no_period.final_speed_mps, 0.0);
  EXPECT_FALSE(no_period.time_to_80pct_s.has_value());
}

TEST(SpeedSeries, ARunningMeanThatReachesEightyPercentExactly) {
  // 0.1 for 20 s, then 0.5: the final mean is 0.5 and 80% of it, 0.4, is a 10 s mean that exactly 75 of 100
  // values of 0.5 make, if the running sum's rounding lets it; either way the two computations must agree.
  std::vector<double> s(200, 0.1);
  s.resize(1200, 0.5);
  expect_same_figures(speed_figures(s, 0.1), figures_of_stored(s, 0.1));
  ASSERT_TRUE(speed_figures(s, 0.1).time_to_80pct_s.has_value());
  EXPECT_NEAR(*speed_figures(s, 0.1).time_to_80pct_s, 27.5, 0.11);
}

}  // namespace
}  // namespace vertebra::sim::test
