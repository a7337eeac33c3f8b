#include "sim_host/hil/sim_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "hal/host/socketcan_port.hpp"
#include "sim_host/hil/bus_monitor.hpp"
#include "sim_host/hil/status_file.hpp"
#include "sim_host/learning/learning_log.hpp"
#include "sim_host/learning/learning_progress.hpp"
#include "sim_host/learning/profile_config.hpp"
#include "sim_host/learning/plant_node.hpp"
#include "sim_host/learning/rule_readout.hpp"
#include "sim_host/learning/run_report.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/recorder.hpp"

namespace vertebra::sim::hil {
namespace {

using Clock = std::chrono::steady_clock;
using Port = hal::SocketCanPort;
using Monitored = MonitoredPort<Port>;

constexpr std::chrono::milliseconds kPingInterval{200};
constexpr std::chrono::milliseconds kQuiet{50};         // no frame for this long: the nodes have said everything
constexpr std::chrono::milliseconds kMaxDrain{1000};
constexpr std::chrono::milliseconds kServiceWait{300};  // per rule-transfer request
constexpr int kPlantReceiveBuffer = 1 << 20;            // bytes: a 24-module cycle is ~100 frames

std::chrono::nanoseconds seconds_to_ns(double s) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(s * 1e9)));
}

std::string module_list(const std::vector<bool>& answered) {
  std::string out;
  for (std::size_t j = 0; j < answered.size(); ++j) {
    if (answered[j]) continue;
    if (!out.empty()) out += ", ";
    out += std::to_string(j + 1);
  }
  return out;
}

// Asks every module for its node id until each has answered (the nodes may still be starting).
Result<void> wait_for_nodes(Port& port, int modules, const SimOptions& options, StopSignals& stop,
                            StatusFile& status) {
  std::vector<bool> answered(static_cast<std::size_t>(modules), false);
  int missing = modules;
  const auto deadline = Clock::now() + seconds_to_ns(options.startup_timeout_s);
  auto next_ping = Clock::now();
  while (missing > 0) {
    const auto now = Clock::now();
    if (now >= deadline) {
      return Error{"module(s) " + module_list(answered) + " did not answer on " + options.iface + " within " +
                   std::to_string(options.startup_timeout_s) + " s: start them with `vertebra node --iface " +
                   options.iface + " --id N --robot ...` or run everything with `vertebra hil`"};
    }
    if (now >= next_ping) {
      for (int j = 1; j <= modules; ++j) {
        if (answered[static_cast<std::size_t>(j - 1)]) continue;
        protocol::CanFrame f;
        const auto request = protocol::ServiceRequest::read_param(static_cast<std::uint8_t>(j),
                                                                   protocol::ParamId::kNodeId);
        if (protocol::encode(request, f).ok()) port.send(f);
      }
      next_ping = now + kPingInterval;
    }
    if (status.enabled()) status.set(0, "starting", deadline, "waiting for module(s) " + module_list(answered));
    const unsigned ready = wait_readable_until({port.fd(), stop.fd()}, std::min(next_ping, deadline));
    if ((ready & 2u) != 0 && stop.requested()) return Error{"interrupted while waiting for the module nodes"};
    protocol::CanFrame f;
    while (port.receive(f)) {
      const protocol::Classified c = protocol::classify(f.id);
      if (c.type != protocol::MessageType::kServiceResponse || c.node < 1 || c.node > modules) continue;
      protocol::ServiceResponse r;
      if (!protocol::decode(f, r).ok() || r.op != protocol::ServiceOp::kReadParam ||
          r.param != static_cast<std::uint8_t>(protocol::ParamId::kNodeId) ||
          r.status != protocol::ServiceError::kOk || r.value != c.node) {
        continue;
      }
      if (!answered[c.node - 1u]) {
        answered[c.node - 1u] = true;
        --missing;
      }
    }
  }
  return {};
}

// Lets the frames still in flight arrive: returns after kQuiet without a frame (at most kMaxDrain).
template <class Absorb>
void drain(int fd, Absorb&& absorb) {
  const auto limit = Clock::now() + kMaxDrain;
  while (Clock::now() < limit) {
    absorb();
    if (wait_readable({fd}, kQuiet) == 0) break;
  }
  absorb();
}

// For the status file: the live modules whose frames of this cycle are still missing, "3 (MOTOR SAMPLE STATUS)".
template <class PlantNode>
std::string missing_reports(const PlantNode& plant_node) {
  std::string out;
  for (std::size_t j = 0; j < plant_node.views().size(); ++j) {
    const learning::ModuleView& v = plant_node.views()[j];
    if (v.failed || (v.motor_in && v.sample_in && v.status_in)) continue;
    out += (out.empty() ? "waiting for " : ", ") + std::to_string(j + 1) + " (";
    if (!v.motor_in) out += "MOTOR ";
    if (!v.sample_in) out += "SAMPLE ";
    if (!v.status_in) out += "STATUS ";
    out.back() = ')';
  }
  return out.empty() ? "every report in" : out;
}

}  // namespace

Result<nlohmann::json> run_sim(const LoadedConfig& config, const app::RobotProfile& profile, const SimOptions& options,
                               StopSignals& stop) {
  if (!stop.ok()) return Error{"sim: " + stop.error()};
  StatusFile status;
  if (!options.status_file.empty()) {
    auto opened_status = StatusFile::open(options.status_file, "sim");
    if (!opened_status) return opened_status.error();
    status = std::move(opened_status.value());
  }
  Result<Plant> created = learning::create_plant(config.robot, profile, options.seed);
  if (!created) return created.error();
  Plant plant = std::move(created.value());
  plant.set_mission(options.mission);
  hal::SocketCanOptions port_options;
  port_options.receive_buffer_bytes = kPlantReceiveBuffer;
  auto opened = Port::open(options.iface, port_options);
  if (!opened) return Error{opened.error()};
  Port& port = opened.value();

  RecorderOptions rec_options;
  rec_options.trajectory = options.trajectory;
  auto recorder = RunRecorder::open(options.out, plant, rec_options);
  if (!recorder) return recorder.error();
  learning::LearningStart learning_start;
  learning_start.period = config.robot.control.period;
  learning_start.com = plant.com();
  const ReferenceLookup reference = learning::load_run_reference(config);
  learning_start.reference = reference.reference;
  learning_start.no_reference_because = reference.why_none;
  auto log = learning::LearningLog::open(options.out, profile.modules, learning_start);
  if (!log) return log.error();

  Result<void> ready = wait_for_nodes(port, profile.modules, options, stop, status);
  if (!ready) return ready.error();
  drain(port.fd(), [&] {
    protocol::CanFrame f;
    while (port.receive(f)) {
    }
  });

  BusTally tally;
  StatusBoard board(profile.modules);
  Monitored monitored(port, tally, board);
  learning::PlantNode<Monitored> plant_node(plant, monitored);
  learning::PlantFaults plant_faults(options.sticks, options.sensor_noise_sd, options.seed);
  if (plant_faults.any()) plant_node.set_faults(&plant_faults);

  const double period = config.robot.control.period;
  const auto cycles = static_cast<std::uint32_t>(std::llround(options.seconds / period));
  const auto timeout = seconds_to_ns(options.timeout_s);
  const auto wall_start = Clock::now();
  std::uint32_t cycles_run = 0;
  std::uint32_t timed_out = 0;
  std::chrono::nanoseconds longest_wait{0};
  bool interrupted = false;
  std::optional<learning::LearningProgress> progress;
  if (options.progress) progress.emplace(static_cast<double>(cycles) * period, period);
  for (std::uint32_t k = 0; k < cycles && !interrupted; ++k) {
    if (options.realtime) {
      const auto due = wall_start + seconds_to_ns(static_cast<double>(k) * period);
      if (status.enabled()) {
        status.set(k, "pacing", due, "cycle " + std::to_string(k) + " of " + std::to_string(cycles) + " is due");
      }
      while (!interrupted && Clock::now() < due) {
        if ((wait_readable_until({stop.fd()}, due) & 1u) != 0) interrupted = stop.requested();
      }
      if (interrupted) break;
    }
    plant_node.begin_cycle(k, k == 0, true);
    const auto started = Clock::now();
    const auto deadline = started + timeout;
    for (;;) {
      plant_node.absorb();
      if (plant_node.all_reported()) break;
      if (status.enabled()) status.set(k, "collecting", deadline, missing_reports(plant_node));
      const auto now = Clock::now();
      if (now >= deadline) {
        ++timed_out;
        break;
      }
      const unsigned woke = wait_readable({port.fd(), stop.fd()}, deadline - now);
      if ((woke & 2u) != 0 && stop.requested()) {
        interrupted = true;
        break;
      }
    }
    if (interrupted) break;
    longest_wait = std::max<std::chrono::nanoseconds>(longest_wait, Clock::now() - started);
    status.set(k, "stepping");
    const learning::CycleResult c = plant_node.end_cycle();
    recorder.value()->record(c.step);
    log->row(c.step.time, c, plant_node.views());
    cycles_run = k + 1;
    if (progress) progress->cycle(c.step.time, recorder.value()->net_progress(kRunningWindowS), plant_node.views());
  }
  if (progress) progress->finish();
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  // STATUS error pages follow the summary a node sends last in a cycle: count the final cycle's too.
  status.set(cycles_run, "draining", Clock::now() + kMaxDrain);
  drain(port.fd(), [&] { plant_node.absorb(); });
  const hal::BusStats cycle_stats = tally.stats();

  std::vector<learning::ModuleReport> reports;
  int images_saved = 0;
  int save_failures = 0;
  for (int j = 1; j <= profile.modules; ++j) {
    const learning::ModuleView& view = plant_node.views()[static_cast<std::size_t>(j - 1)];
    learning::ReadoutOptions readout;
    if (view.failed) readout.attempts = 1;  // most likely gone: do not wait long for it
    auto wait = [&](protocol::CanFrame& f) { return port.receive_for(f, kServiceWait); };
    learning::ModuleReport report;
    report.module = j;
    if (status.enabled()) status.set(cycles_run, "reading_rules", {}, "module " + std::to_string(j));
    auto rules = learning::read_rule_table(port, static_cast<std::uint8_t>(j), wait, readout);
    if (rules) {
      report.rules = std::move(rules.value());
    } else {
      report.rules_error = rules.error().message;
    }
    report.stats = {{"common_rules", view.common_rules}, {"specific_rules", view.specific_rules},
                    {"failed", view.failed}};
    if (options.save_images) {
      if (status.enabled()) status.set(cycles_run, "saving_image", {}, "module " + std::to_string(j));
      auto saved = learning::service_call(port, protocol::ServiceRequest::save_rules(static_cast<std::uint8_t>(j)),
                                          wait, readout);
      if (saved && saved->status == protocol::ServiceError::kOk) {
        report.stats["image"] = {{"saved_rules", saved->rule}};
        ++images_saved;
      } else {
        const std::string why = saved ? std::string(protocol::to_string(saved->status)) : saved.error().message;
        report.stats["image"] = {{"save_error", why}};
        ++save_failures;
        std::fprintf(stderr, "module %d: image not saved: %s\n", j, why.c_str());
      }
    }
    report.stats.update(board.counters(j));
    reports.push_back(std::move(report));
  }

  status.set(cycles_run, "writing");
  learning::RunFacts facts;
  facts.mode = "socketcan";
  facts.seconds = static_cast<double>(cycles_run) * period;
  facts.period = period;
  facts.body_length = plant.body_length();
  facts.net = recorder.value()->net_progress();
  facts.command_line = options.command_line;
  nlohmann::json& summary = recorder.value()->summary();
  Result<void> reported = learning::report_run(summary, *log, config, profile, facts, plant_node.failures(),
                                               cycle_stats, reports, options.out);
  if (!reported) return reported.error();
  const hal::CanPortCounters pc = port.counters();
  summary["socketcan"] = {{"iface", options.iface},
                          {"realtime", options.realtime},
                          {"timeout_s", options.timeout_s},
                          {"cycles", cycles_run},
                          {"cycles_timed_out", timed_out},
                          {"longest_cycle_wait_ms", std::chrono::duration<double, std::milli>(longest_wait).count()},
                          {"lockstep_wall_s", wall},
                          {"simulated_s_per_wall_s", wall > 0 ? facts.seconds / wall : 0.0},
                          {"plant_receive_overruns", pc.receive_overruns},
                          {"plant_send_dropped", pc.send_dropped},
                          {"plant_bus_errors", pc.bus_errors}};
  summary["interrupted"] = interrupted;
  if (plant_faults.any()) summary["faults"] = plant_faults.summary();
  if (options.save_images) summary["images"] = {{"saved", images_saved}, {"save_failures", save_failures}};
  Result<void> closed = recorder.value()->finish();
  if (!closed) return closed.error();
  status.set(cycles_run, interrupted ? "interrupted" : "done");
  return recorder.value()->summary_now();
}

}  // namespace vertebra::sim::hil
