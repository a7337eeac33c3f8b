#include "sim_host/cli/learn_report.hpp"

#include <cstdio>
#include <string>

namespace vertebra::sim::cli {

void print_learning_summary(const nlohmann::json& s, double wall) {
  const double seconds = s.value("seconds", 0.0);
  std::printf("%s learned for %.0f s simulated (%.1f s wall, %.0fx real time)\n",
              s.value("robot", std::string("robot")).c_str(), seconds, wall, wall > 0 ? seconds / wall : 0.0);
  std::printf("  final speed (last %.0f s): %.4f m/s = %.3f body lengths/s\n", s.value("final_speed_window_s", 0.0),
              s.value("final_speed_mps", 0.0), s.value("final_speed_body_lengths_per_s", 0.0));
  if (s.contains("reference_speed_mps") && s["reference_speed_mps"].is_number()) {
    std::printf("  best scripted gait (sweep): %.4f m/s -> learned gait at %.0f%% of it\n",
                s["reference_speed_mps"].get<double>(), 100.0 * s.value("fraction_of_reference", 0.0));
  }
  if (s.contains("time_to_80pct_s") && s["time_to_80pct_s"].is_number()) {
    std::printf("  time to 80%% of final speed: %.1f s\n", s["time_to_80pct_s"].get<double>());
  }
  std::printf("  laws: %.1f common per module, %d specific in all; random outputs in the last %.0f s: %.1f%%\n",
              s.value("common_rules", 0.0), s.value("specific_rules", 0), s.value("final_speed_window_s", 0.0),
              100.0 * s.value("random_share_last_60s", 0.0));
  if (s.contains("bus") && s["bus"].is_object()) {
    const nlohmann::json& b = s["bus"];
    std::printf("  bus: %.0f frames/s, worst-case load %.2f%% at 1 Mbit/s, %.2f%% at 500 kbit/s\n",
                b.value("frames_per_s", 0.0), 100.0 * b.value("load_1mbit", 0.0), 100.0 * b.value("load_500kbit", 0.0));
  }
  if (s.contains("module_failures") && s["module_failures"].is_array()) {
    for (const nlohmann::json& f : s["module_failures"]) {
      std::printf("  module %d %s at cycle %u (t=%.2f s)\n", f.value("module", 0),
                  f.value("recovered", false) ? "came back" : "failed (silent past the timeout)",
                  f.value("cycle", 0u), f.value("time_s", 0.0));
    }
  }
}

}  // namespace vertebra::sim::cli
