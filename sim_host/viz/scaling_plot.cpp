#include "sim_host/viz/scaling_plot.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace vertebra::viz {
namespace {

struct Row {
  double modules = 0.0;
  double fraction = 0.0, q1 = 0.0, q3 = 0.0;
  std::optional<double> half_s;
  double common = 0.0, specific = 0.0, bus = 0.0;
};

Panel panel(const std::string& title, const std::string& y_label) {
  Panel p;
  p.title = title;
  p.x_label = "modules";
  p.y_label = y_label;
  p.y_min = 0.0;
  return p;
}

Series line(const std::string& label, Rgba colour, bool dashed = false, double width = 2.0) {
  Series s;
  s.label = label;
  s.colour = colour;
  s.dashed = dashed;
  s.width = width;
  return s;
}

}  // namespace

sim::Result<Figure> scaling_figure(const std::string& scaling_path, int width) {
  std::ifstream in(scaling_path);
  if (!in) return sim::Error{scaling_path + ": cannot open the file"};
  const nlohmann::json scaling = nlohmann::json::parse(in, nullptr, false);
  if (scaling.is_discarded() || !scaling.is_object() || !scaling.contains("rows") || !scaling["rows"].is_array()) {
    return sim::Error{scaling_path + ": not a bench-scaling report (no \"rows\" array)"};
  }
  std::map<std::string, std::vector<Row>> kinds;
  std::size_t index = 0;
  for (const nlohmann::json& r : scaling["rows"]) {
    const auto number = [&r](const char* key) { return r.contains(key) && r[key].is_number(); };
    for (const char* key : {"modules", "net_fraction_median", "net_fraction_q1", "net_fraction_q3",
                            "common_rules_per_module", "specific_rules_per_module", "bus_load_1mbit"}) {
      if (!number(key)) {
        return sim::Error{scaling_path + ": row " + std::to_string(index) + ": \"" + key + "\" missing or not a number"};
      }
    }
    if (!r.contains("robot") || !r["robot"].is_string()) {
      return sim::Error{scaling_path + ": row " + std::to_string(index) + ": \"robot\" missing or not a string"};
    }
    Row row;
    row.modules = r["modules"].get<double>();
    row.fraction = r["net_fraction_median"].get<double>();
    row.q1 = r["net_fraction_q1"].get<double>();
    row.q3 = r["net_fraction_q3"].get<double>();
    if (number("time_to_half_median_s")) row.half_s = r["time_to_half_median_s"].get<double>();
    row.common = r["common_rules_per_module"].get<double>();
    row.specific = r["specific_rules_per_module"].get<double>();
    row.bus = r["bus_load_1mbit"].get<double>();
    kinds[r["robot"].get<std::string>()].push_back(row);
    ++index;
  }
  Figure f;
  f.width = width;
  f.title = "bench-scaling: " + std::to_string(scaling.value("seeds", 0)) + " seeds per size, " +
            std::to_string(static_cast<int>(scaling.value("seconds", 0.0))) + " s each";
  Panel fraction = panel("Net progress over the last 60 s / that size's reference: median, quartiles dashed", "fraction");
  Panel half = panel("Median time to half the reference (sizes whose median never got there are left out)", "s");
  Panel rules = panel("Rules per module: common (solid) and specific (dashed)", "rules");
  Panel bus = panel("Bus load at 1 Mbit/s (worst-case bits); the 40% line dashed", "%");
  std::size_t colour = 0;
  double most_modules = 1.0;
  for (const auto& [kind, rows] : kinds) {
    const Rgba c = palette(colour++);
    Series median = line(kind, c), q1 = line("", c, true, 1.0), q3 = line("", c, true, 1.0);
    Series t = line(kind, c), common = line(kind, c), specific = line("", c, true), load = line(kind, c);
    for (const Row& r : rows) {
      most_modules = std::max(most_modules, r.modules);
      median.x.push_back(r.modules);
      median.y.push_back(r.fraction);
      q1.x.push_back(r.modules);
      q1.y.push_back(r.q1);
      q3.x.push_back(r.modules);
      q3.y.push_back(r.q3);
      fraction.markers.push_back({"", r.modules, r.fraction, c, 3.5});
      if (r.half_s) {
        t.x.push_back(r.modules);
        t.y.push_back(*r.half_s);
        half.markers.push_back({"", r.modules, *r.half_s, c, 3.5});
      }
      common.x.push_back(r.modules);
      common.y.push_back(r.common);
      specific.x.push_back(r.modules);
      specific.y.push_back(r.specific);
      load.x.push_back(r.modules);
      load.y.push_back(100.0 * r.bus);
      bus.markers.push_back({"", r.modules, 100.0 * r.bus, c, 3.5});
    }
    fraction.series.insert(fraction.series.end(), {median, q1, q3});
    half.series.push_back(t);
    rules.series.insert(rules.series.end(), {common, specific});
    bus.series.push_back(load);
  }
  Series limit = line("40%", {120, 120, 120, 255}, true, 1.2);
  limit.x = {0.0, most_modules};
  limit.y = {40.0, 40.0};
  bus.series.push_back(limit);
  f.panels = {fraction, half, rules, bus};
  return f;
}

}  // namespace vertebra::viz
