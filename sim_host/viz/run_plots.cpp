#include "sim_host/viz/run_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

namespace vertebra::viz {
namespace {

std::string run_title(const RunData& run) {
  std::string title = std::filesystem::path(run.dir).filename().string();
  if (title.empty()) title = run.dir;
  const auto& s = run.summary;
  if (s.contains("robot") && s["robot"].is_string()) title += ": " + s["robot"].get<std::string>();
  if (s.contains("seed") && s["seed"].is_number()) title += ", seed " + std::to_string(s["seed"].get<long long>());
  if (s.contains("seconds") && s["seconds"].is_number()) {
    title += ", " + std::to_string(static_cast<long long>(std::lround(s["seconds"].get<double>()))) + " s";
  }
  return title;
}

std::size_t samples_in(double seconds, double period) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds / std::max(period, 1e-6))));
}

Series reference_line(double speed, double t0, double t1) {
  Series s;
  s.label = "reference net speed";
  s.x = {t0, t1};
  s.y = {speed, speed};
  s.colour = {120, 120, 120, 255};
  s.dashed = true;
  s.width = 1.2;
  return s;
}

}  // namespace

std::vector<double> running_mean(const std::vector<double>& values, std::size_t window) {
  std::vector<double> out;
  out.reserve(values.size());
  double sum = 0.0;
  window = std::max<std::size_t>(1, window);
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= window) sum -= values[i - window];
    out.push_back(sum / static_cast<double>(std::min(i + 1, window)));
  }
  return out;
}

Figure learning_curves_figure(const RunData& run, int width) {
  Figure f;
  f.width = width;
  f.title = run_title(run);
  const std::vector<double> t = run.log.values("t");
  const std::size_t window = samples_in(sim::kRunningWindowS, run.period);

  Panel speed;
  speed.title = "Progress (10 s windows)";
  speed.x_label = "simulated time (s)";
  speed.y_label = "m/s";
  if (run.log.has("heading_speed_mps")) {
    speed.series.push_back(
        Series{"heading speed", t, running_mean(run.log.values("heading_speed_mps"), window), palette(1), 1.2});
  }
  {
    // Drawn after the heading speed so that it stays on top where the two agree: net progress is the figure
    // that judges a gait.
    Series net;
    net.label = "net progress";
    for (const auto& [time, v] : net_progress_series(run)) {
      net.x.push_back(time);
      net.y.push_back(v);
    }
    net.colour = palette(0);
    net.width = 2.0;
    speed.series.push_back(std::move(net));
  }
  if (run.reference_net_speed_mps && !t.empty()) {
    speed.series.push_back(reference_line(*run.reference_net_speed_mps, 0.0, t.back()));
  }
  f.panels.push_back(std::move(speed));

  if (!run.learning.rows.empty()) {
    const std::vector<double> lt = run.learning.values("t");
    Panel rules;
    rules.title = "Rules (laws per module)";
    rules.x_label = "simulated time (s)";
    rules.y_label = "rules";
    rules.y_min = 0.0;
    rules.series = {Series{"common (mean over modules)", lt, run.learning.values("common_rules"), palette(2), 2.0},
                    Series{"specific (sum over modules)", lt, run.learning.values("specific_rules"), palette(3), 2.0}};
    f.panels.push_back(std::move(rules));

    Panel random;
    random.title = "Random outputs (share of modules, 10 s mean)";
    random.x_label = "simulated time (s)";
    random.y_label = "share";
    random.y_min = 0.0;
    random.y_max = 1.0;
    random.height = 200;
    random.series.push_back(
        Series{"random share", lt, running_mean(run.learning.values("random_share"), window), palette(4), 2.0});
    f.panels.push_back(std::move(random));
  }
  return f;
}

Figure path_figure(const RunData& run, int width) {
  Figure f;
  f.width = width;
  f.title = run_title(run);
  Panel p;
  p.title = "Centre of mass seen from above";
  p.x_label = "x (m)";
  p.y_label = "y (m)";
  p.equal_aspect = true;
  p.height = width * 3 / 4;
  const sim::ComTrack track = com_track(run);
  Series path;
  path.label = "path";
  for (const sim::Vec3& v : track.points) {
    path.x.push_back(v.x);
    path.y.push_back(v.y);
  }
  path.colour = palette(0);
  path.width = 2.0;
  if (!track.points.empty()) {
    const sim::Vec3 start = track.points.front(), end = track.points.back();
    double extent = 0.5;
    for (const sim::Vec3& v : track.points) extent = std::max(extent, std::hypot(v.x - start.x, v.y - start.y));
    if (run.goal.kind == GoalMark::Kind::kDirection) {
      Series arrow;
      arrow.label = "goal direction";
      const sim::Vec3 d = run.goal.direction;
      const double len = extent * 1.1;
      const double tip_x = start.x + d.x * len, tip_y = start.y + d.y * len;
      arrow.x = {start.x, tip_x, tip_x - 0.08 * len * (d.x + d.y * 0.6), tip_x, tip_x - 0.08 * len * (d.x - d.y * 0.6)};
      arrow.y = {start.y, tip_y, tip_y - 0.08 * len * (d.y - d.x * 0.6), tip_y, tip_y - 0.08 * len * (d.y + d.x * 0.6)};
      arrow.colour = {200, 60, 60, 255};
      arrow.dashed = true;
      arrow.width = 1.5;
      p.series.push_back(std::move(arrow));
    } else if (run.goal.kind == GoalMark::Kind::kPoint) {
      Series ring;
      ring.label = "goal reached radius";
      for (int i = 0; i <= 64; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 64.0;
        ring.x.push_back(run.goal.point.x + run.goal.radius_m * std::cos(a));
        ring.y.push_back(run.goal.point.y + run.goal.radius_m * std::sin(a));
      }
      ring.colour = {200, 60, 60, 255};
      ring.dashed = true;
      p.series.push_back(std::move(ring));
      p.markers.push_back({"goal", run.goal.point.x, run.goal.point.y, {200, 60, 60, 255}, 5.0});
    }
    p.series.push_back(std::move(path));
    p.markers.push_back({"start", start.x, start.y, {0, 0, 0, 255}, 4.0});
    p.markers.push_back({"end", end.x, end.y, palette(1), 4.0});
  }
  f.panels.push_back(std::move(p));
  return f;
}

sim::Result<Figure> bench_figure(const std::string& bench_path, int width) {
  std::ifstream in(bench_path);
  if (!in) return sim::Error{bench_path + ": cannot open the file"};
  const nlohmann::json bench = nlohmann::json::parse(in, nullptr, false);
  if (bench.is_discarded()) return sim::Error{bench_path + ": not valid JSON"};
  if (!bench.is_object() || !bench.contains("variants") || !bench["variants"].is_object()) {
    return sim::Error{bench_path + ": not a bench-learning report (no \"variants\" object)"};
  }
  const std::filesystem::path base = std::filesystem::path(bench_path).parent_path();
  Figure f;
  f.width = width;
  f.title = "bench-learning: " + bench.value("robot", std::string("?"));
  Panel fractions;
  fractions.title = "Net progress over the last 60 s / reference, seeds sorted";
  fractions.x_label = "runs, worst to best";
  fractions.y_label = "fraction";
  fractions.y_min = 0.0;
  std::size_t colour = 0;
  for (const auto& [name, variant] : bench["variants"].items()) {
    if (!variant.contains("runs") || !variant["runs"].is_object()) {
      return sim::Error{bench_path + ": variant '" + name + "' has no \"runs\""};
    }
    Panel p;
    p.title = "Variant " + name + ": net progress (10 s windows), every seed and the median";
    p.x_label = "simulated time (s)";
    p.y_label = "m/s";
    std::vector<std::vector<std::pair<double, double>>> curves;
    std::vector<double> fraction;
    std::optional<double> reference;
    for (const auto& [seed, summary] : variant["runs"].items()) {
      const std::string dir = (base / name / ("seed" + seed)).string();
      auto run = load_run(dir, {.trajectory = false, .log = true});
      if (!run) return run.error();
      curves.push_back(net_progress_series(*run));
      Series s;
      for (const auto& [t, v] : curves.back()) {
        s.x.push_back(t);
        s.y.push_back(v);
      }
      s.colour = palette(colour);
      s.colour.a = 70;
      s.width = 1.0;
      p.series.push_back(std::move(s));
      if (summary.contains("fraction_of_reference") && summary["fraction_of_reference"].is_number()) {
        fraction.push_back(summary["fraction_of_reference"].get<double>());
      }
      if (summary.contains("reference_net_speed_mps") && summary["reference_net_speed_mps"].is_number()) {
        reference = summary["reference_net_speed_mps"].get<double>();
      }
    }
    // The median over seeds at each time the curves share.
    std::size_t shortest = curves.empty() ? 0 : curves[0].size();
    for (const auto& c : curves) shortest = std::min(shortest, c.size());
    Series median;
    median.label = "median of " + std::to_string(curves.size()) + " seeds";
    median.colour = palette(colour);
    median.width = 2.5;
    for (std::size_t i = 0; i < shortest; ++i) {
      std::vector<double> at;
      for (const auto& c : curves) at.push_back(c[i].second);
      std::sort(at.begin(), at.end());
      const std::size_t n = at.size();
      median.x.push_back(curves[0][i].first);
      median.y.push_back(n % 2 == 1 ? at[n / 2] : (at[n / 2 - 1] + at[n / 2]) / 2.0);
    }
    const double t_end = median.x.empty() ? 1.0 : median.x.back();
    p.series.push_back(std::move(median));
    if (reference) p.series.push_back(reference_line(*reference, 0.0, t_end));
    f.panels.push_back(std::move(p));
    std::sort(fraction.begin(), fraction.end());
    Series sorted;
    sorted.label = name;
    for (std::size_t i = 0; i < fraction.size(); ++i) {
      sorted.x.push_back(static_cast<double>(i + 1));
      sorted.y.push_back(fraction[i]);
      fractions.markers.push_back({"", static_cast<double>(i + 1), fraction[i], palette(colour), 3.0});
    }
    sorted.colour = palette(colour);
    fractions.series.push_back(std::move(sorted));
    ++colour;
  }
  f.panels.push_back(std::move(fractions));
  return f;
}

}  // namespace vertebra::viz
