// What every learning run writes after its last cycle, whichever bus carried it (the in-process runner and the
// SocketCAN simulator share this): the learning metrics (LearningLog::finish), the module failures the plant
// detected, the bus statistics, and per module its rules (DIR/rules/module_<i>.txt, formatted from the records
// read over the bus) and its counters, all into summary.json's keys.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "hal/host/in_process_bus.hpp"
#include "protocol/rule_record.hpp"
#include "sim_host/learning/learning_log.hpp"
#include "sim_host/learning/plant_node.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/reference_speeds.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::learning {

struct ModuleReport {
  int module = 0;
  // The module's rule table as the service transfer gave it; empty with `rules_error` set when it could not be
  // read (a dead node): then no rule file is written for it.
  std::vector<protocol::RuleRecord> rules;
  std::optional<std::string> rules_error;
  nlohmann::json stats = nlohmann::json::object();  // the counters the runner could see, by name
};

struct RunFacts {
  std::string mode;        // "in-process" or "socketcan"
  double seconds = 0.0;    // simulated seconds of the cycles run
  double period = 0.0;     // control period, s
  double body_length = 0.0;
  NetProgress net;         // over the last minute of the run (the recorder's)
  std::string command_line;
};

// The reference gait for the run's body (configs/reference_speeds.toml), loaded before the run so the learning
// metrics can watch for fractions of its speed as the run goes; none, said on stderr, when it cannot be loaded.
ReferenceLookup load_run_reference(const LoadedConfig& config);

// `seconds` of bus traffic: frames (in all and per message type), frames/s, worst-case bits (with stuffing) and
// the load they make at 500 kbit/s and 1 Mbit/s (protocol/bus_load.hpp).
nlohmann::json bus_summary(const hal::BusStats& stats, double seconds);

// Adds the run's keys to `summary` (mode, robot, modules, control period, learning metrics, reference speed,
// module_failures, bus, module_stats) and writes the rule files into `out_dir`.
Result<void> report_run(nlohmann::json& summary, LearningLog& log, const LoadedConfig& config,
                        const app::RobotProfile& profile, const RunFacts& facts,
                        const std::vector<FailureEvent>& failures, const hal::BusStats& bus,
                        const std::vector<ModuleReport>& modules, const std::string& out_dir);

}  // namespace vertebra::sim::learning
