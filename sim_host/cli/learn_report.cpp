#include "sim_host/cli/learn_report.hpp"

#include <cstdio>
#include <string>

namespace vertebra::sim::cli {

void print_learning_summary(const nlohmann::json& s, double wall) {
  const double seconds = s.value("seconds", 0.0);
  std::printf("%s learned for %.0f s simulated (%.1f s wall, %.0fx real time)\n",
              s.value("robot", std::string("robot")).c_str(), seconds, wall, wall > 0 ? seconds / wall : 0.0);
  const double window = s.value("net_window_s", 0.0);
  std::printf("  net progress (last %.0f s): %.4f m/s = %.3f body lengths/s, straightness %.2f\n", window,
              s.value("net_speed_mps", 0.0), s.value("net_speed_body_lengths_per_s", 0.0), s.value("straightness", 0.0));
  const auto number = [&s](const char* key) -> const nlohmann::json* {
    return s.contains(key) && s[key].is_number() ? &s[key] : nullptr;
  };
  if (const nlohmann::json* ref = number("reference_net_speed_mps"); ref != nullptr && number("fraction_of_reference")) {
    std::string gait = "scripted gait";
    if (s.contains("reference") && s["reference"].is_object()) gait = s["reference"].value("gait", gait);
    std::printf("  best scripted gait (%s): %.4f m/s net -> learned gait at %.0f%% of it\n", gait.c_str(),
                ref->get<double>(), 100.0 * s["fraction_of_reference"].get<double>());
    const nlohmann::json* half = number("time_to_half_reference_s");
    const nlohmann::json* eighty = number("time_to_80pct_reference_s");
    std::printf("  time to 50%% / 80%% of it (10 s net speed): %s / %s\n",
                half ? (std::to_string(static_cast<int>(half->get<double>() + 0.5)) + " s").c_str() : "never",
                eighty ? (std::to_string(static_cast<int>(eighty->get<double>() + 0.5)) + " s").c_str() : "never");
  } else if (s.contains("no_fraction_because") && s["no_fraction_because"].is_string()) {
    std::printf("  no fraction of a reference: %s\n", s["no_fraction_because"].get<std::string>().c_str());
  }
  if (s.contains("goal") && s["goal"].is_object() && s["goal"].value("kind", std::string()) == "point") {
    std::printf("  goal point: %.2f m away at the start, %.2f m at the end\n",
                s["goal"].value("start_distance_m", 0.0), s["goal"].value("final_distance_m", 0.0));
  }
  std::printf("  along the body's heading (last %.0f s): %.4f m/s; path speed %.4f m/s\n", window,
              s.value("heading_speed_mps", 0.0), s.value("path_speed_mps", 0.0));
  std::printf("  laws: %.1f common per module, %d specific in all; random outputs in the last %.0f s: %.1f%%\n",
              s.value("common_rules", 0.0), s.value("specific_rules", 0), s.value("final_window_s", 0.0),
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
