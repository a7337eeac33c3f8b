#include "sim_host/viz/compare_figure.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sim_host/viz/run_data.hpp"

namespace vertebra::viz {
namespace {

// A curve is drawn at about this many points, so that a 1,800 s budget's SVG stays small.
constexpr std::size_t kPointsPerCurve = 600;

}  // namespace

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double at = p * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

sim::Result<Figure> compare_figure(const std::string& compare_path, int width) {
  std::ifstream in(compare_path);
  if (!in) return sim::Error{compare_path + ": cannot open the file"};
  // Ordered, so that the methods keep the colours and the order bench-compare gave them.
  const nlohmann::ordered_json report = nlohmann::ordered_json::parse(in, nullptr, false);
  if (report.is_discarded() || !report.is_object() || !report.contains("groups") || !report["groups"].is_array()) {
    return sim::Error{compare_path + ": not a bench-compare report (no \"groups\" list)"};
  }
  const std::filesystem::path base = std::filesystem::path(compare_path).parent_path();
  Figure f;
  f.width = width;
  f.title = "bench-compare: net progress (10 s windows), median and quartiles over seeds";
  for (const nlohmann::ordered_json& group : report["groups"]) {
    if (!group.is_object() || !group.contains("methods") || !group["methods"].is_object() || !group.contains("dir")) {
      return sim::Error{compare_path + ": a group without \"dir\" and \"methods\""};
    }
    const std::string group_dir = group.value("dir", std::string());
    Panel p;
    p.title = group.value("robot", std::string("?")) + ", " +
              std::to_string(static_cast<long>(std::lround(group.value("seconds", 0.0)))) + " s";
    p.x_label = "simulated time (s)";
    p.y_label = "m/s";
    p.height = 300;
    std::size_t colour = 0;
    double t_end = 1.0;
    for (const auto& [method, entry] : group["methods"].items()) {
      if (!entry.contains("runs") || !entry["runs"].is_object()) {
        return sim::Error{compare_path + ": method '" + method + "' has no \"runs\""};
      }
      std::vector<std::vector<std::pair<double, double>>> curves;
      for (const auto& [seed, summary] : entry["runs"].items()) {
        const std::string dir = (base / group_dir / method / ("seed" + seed)).string();
        auto run = load_run(dir, {.trajectory = false, .log = true});
        if (!run) return run.error();
        curves.push_back(net_progress_series(*run));
      }
      std::size_t shortest = curves.empty() ? 0 : curves[0].size();
      for (const auto& c : curves) shortest = std::min(shortest, c.size());
      const std::size_t stride = std::max<std::size_t>(1, shortest / kPointsPerCurve);
      Series median;
      median.label = method;
      median.colour = palette(colour);
      median.width = 2.0;
      Band band;
      band.colour = palette(colour);
      band.colour.a = 45;
      for (std::size_t i = 0; i < shortest; i += stride) {
        std::vector<double> at;
        for (const auto& c : curves) at.push_back(c[i].second);
        std::sort(at.begin(), at.end());
        const double t = curves[0][i].first;
        median.x.push_back(t);
        median.y.push_back(quantile(at, 0.5));
        band.x.push_back(t);
        band.lo.push_back(quantile(at, 0.25));
        band.hi.push_back(quantile(at, 0.75));
      }
      if (!median.x.empty()) t_end = std::max(t_end, median.x.back());
      p.bands.push_back(std::move(band));
      p.series.push_back(std::move(median));
      ++colour;
    }
    const double reference = group.value("reference_net_speed_mps", 0.0);
    if (reference > 0.0) {
      Series r;
      r.label = "reference net speed";
      r.x = {0.0, t_end};
      r.y = {reference, reference};
      r.colour = {120, 120, 120, 255};
      r.dashed = true;
      r.width = 1.2;
      p.series.push_back(std::move(r));
    }
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace vertebra::viz
