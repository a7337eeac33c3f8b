#include "sim_host/learning/run_report.hpp"

#include <cstdio>
#include <string>

#include "sim_host/learning/profile_config.hpp"
#include "sim_host/learning/rule_text.hpp"

namespace vertebra::sim::learning {

ReferenceLookup load_run_reference(const LoadedConfig& config) {
  auto ref = load_reference_speed(default_reference_speeds_path(config.robot), config.robot);
  if (!ref) {
    std::fprintf(stderr, "no reference speed: %s\n", ref.error().message.c_str());
    return {std::nullopt, ref.error().message};
  }
  return ref.value();
}

nlohmann::json bus_summary(const hal::BusStats& stats, double seconds) {
  nlohmann::json by_type = nlohmann::json::object();
  for (std::uint8_t t = 0; t < protocol::kMessageTypeCount; ++t) {
    const auto type = static_cast<protocol::MessageType>(t);
    by_type[protocol::to_string(type)] = stats.frames_of(type);
  }
  return {{"seconds", seconds},
          {"frames", stats.frames},
          {"frames_by_type", by_type},
          {"frames_per_s", seconds > 0 ? static_cast<double>(stats.frames) / seconds : 0.0},
          {"bits_worst_case", stats.bits},
          {"load_500kbit", stats.load(seconds, 500000)},
          {"load_1mbit", stats.load(seconds, 1000000)}};
}

Result<void> report_run(nlohmann::json& summary, LearningLog& log, const LoadedConfig& config,
                        const app::RobotProfile& profile, const RunFacts& facts,
                        const std::vector<FailureEvent>& failures, const hal::BusStats& bus,
                        const std::vector<ModuleReport>& modules, const std::string& out_dir) {
  summary["mode"] = facts.mode;
  summary["robot"] = config.robot.name();
  summary["modules"] = profile.modules;
  summary["control_period_s"] = facts.period;
  summary["command_line"] = facts.command_line;
  summary["profile"] = profile_summary(profile);
  Result<void> finished = log.finish(summary, facts.body_length, facts.net);
  if (!finished) return finished.error();

  nlohmann::json failed = nlohmann::json::array();
  for (const FailureEvent& f : failures) {
    failed.push_back({{"module", f.module}, {"cycle", f.cycle}, {"time_s", f.time}, {"recovered", f.recovered}});
  }
  summary["module_failures"] = failed;
  summary["bus"] = bus_summary(bus, facts.seconds);

  const float scale = app::RobotProfile::reward_scale();
  nlohmann::json per_module = nlohmann::json::array();
  for (const ModuleReport& m : modules) {
    nlohmann::json entry = {{"module", m.module}};
    entry.update(m.stats);
    if (m.rules_error) {
      std::fprintf(stderr, "no rule file for module %d: %s\n", m.module, m.rules_error->c_str());
      entry["rules_error"] = *m.rules_error;
    } else {
      const std::vector<std::string> lines = format_rule_records(m.rules, scale);
      auto written = write_rule_file(out_dir, m.module, lines);
      if (!written) return written.error();
      entry["rule_table_size"] = m.rules.size();
      entry["laws"] = lines.size();
    }
    per_module.push_back(std::move(entry));
  }
  summary["module_stats"] = per_module;
  return {};
}

}  // namespace vertebra::sim::learning
