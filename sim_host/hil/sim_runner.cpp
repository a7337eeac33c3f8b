#include "sim_host/hil/sim_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hal/host/socketcan_port.hpp"
#include "sim_host/hil/bus_monitor.hpp"
#include "sim_host/hil/status_file.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/lockstep/run_report.hpp"
#include "sim_host/plant.hpp"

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

// Timed-out cycles whose missing reports are printed.
constexpr std::uint32_t kTimeoutsReported = 5;

// For the status file and a timed-out cycle's message: the live modules whose frames of this cycle are still
// missing, "3 (MOTOR SAMPLE STATUS)".
template <class PlantNode>
std::string missing_reports(const PlantNode& plant_node) {
  std::string out;
  for (std::size_t j = 0; j < plant_node.views().size(); ++j) {
    const lockstep::ModuleView& v = plant_node.views()[j];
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
  Result<Plant> created = lockstep::create_plant(config.robot, profile, options.seed);
  if (!created) return created.error();
  Plant plant = std::move(created.value());
  plant.set_mission(options.mission);
  hal::SocketCanOptions port_options;
  port_options.receive_buffer_bytes = kPlantReceiveBuffer;
  auto opened = Port::open(options.iface, port_options);
  if (!opened) return Error{opened.error()};
  Port& port = opened.value();

  const double period = config.robot.control.period;
  const auto cycles = static_cast<std::uint32_t>(std::llround(options.seconds / period));
  auto files =
      lockstep::RunFiles::open(options.out, config, profile, plant, options.trajectory, options.progress, cycles);
  if (!files) return files.error();

  Result<void> ready = wait_for_nodes(port, profile.modules, options, stop, status);
  if (!ready) return ready.error();
  drain(port.fd(), [&] {
    protocol::CanFrame f;
    while (port.receive(f)) {
    }
  });

  BusTally tally;
  Monitored monitored(port, tally);
  lockstep::PlantNode<Monitored> plant_node(plant, monitored);
  lockstep::PlantFaults plant_faults(options.sticks, options.sensor_noise_sd, options.seed);
  if (plant_faults.any()) plant_node.set_faults(&plant_faults);

  const auto timeout = seconds_to_ns(options.timeout_s);
  const auto wall_start = Clock::now();
  std::uint32_t cycles_run = 0;
  std::uint32_t timed_out = 0;
  std::chrono::nanoseconds longest_wait{0};
  bool interrupted = false;
  files->begin_cycles();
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
        // The first few say what was missing; a lossy run (frame faults) would otherwise print one per cycle.
        if (++timed_out <= kTimeoutsReported) {
          std::fprintf(stderr, "sim: cycle %u timed out after %.1f s, %s%s\n", k, options.timeout_s,
                       missing_reports(plant_node).c_str(),
                       timed_out == kTimeoutsReported ? " (later ones are only counted: socketcan.cycles_timed_out)"
                                                      : "");
        }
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
    const lockstep::CycleResult c = plant_node.end_cycle();
    files->cycle(c, plant_node.views());
    cycles_run = k + 1;
  }
  files->cycles_done();
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  // STATUS error pages follow the summary a node sends last in a cycle: count the final cycle's too.
  status.set(cycles_run, "draining", Clock::now() + kMaxDrain);
  drain(port.fd(), [&] { plant_node.absorb(); });
  const hal::BusStats cycle_stats = tally.stats();

  // Each module's rules, counters and image over the plant's own socket (its frames are no longer tallied).
  lockstep::ReadoutPlan plan;
  plan.save_images = options.save_images;
  const auto wait_for = [&port](int) {
    return [&port](protocol::CanFrame& f) { return port.receive_for(f, kServiceWait); };
  };
  const lockstep::ModuleReadout readout =
      lockstep::read_out_modules(port, plant_node, plan, wait_for, [&](const char* state, int j) {
        if (status.enabled()) status.set(cycles_run, state, {}, "module " + std::to_string(j));
      });

  status.set(cycles_run, "writing");
  const lockstep::RunFacts facts{"socketcan", cycles_run, options.command_line};
  Result<void> reported = files->report(facts, plant_node.failures(), cycle_stats, plan, readout);
  if (!reported) return reported.error();
  nlohmann::json& summary = files->summary();
  const hal::CanPortCounters pc = port.counters();
  const double simulated_s = static_cast<double>(cycles_run) * period;
  summary["socketcan"] = {{"iface", options.iface},
                          {"realtime", options.realtime},
                          {"timeout_s", options.timeout_s},
                          {"cycles", cycles_run},
                          {"cycles_timed_out", timed_out},
                          {"longest_cycle_wait_ms", std::chrono::duration<double, std::milli>(longest_wait).count()},
                          {"lockstep_wall_s", wall},
                          {"simulated_s_per_wall_s", wall > 0 ? simulated_s / wall : 0.0},
                          {"plant_receive_overruns", pc.receive_overruns},
                          {"plant_send_dropped", pc.send_dropped},
                          {"plant_bus_errors", pc.bus_errors}};
  summary["interrupted"] = interrupted;
  if (plant_faults.any()) summary["faults"] = plant_faults.summary();
  Result<nlohmann::json> written = files->finish();
  if (!written) return written.error();
  status.set(cycles_run, interrupted ? "interrupted" : "done");
  return written;
}

}  // namespace vertebra::sim::hil
