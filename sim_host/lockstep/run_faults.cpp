#include "sim_host/lockstep/run_faults.hpp"

#include <algorithm>

#include "protocol/ids.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "sim_host/lockstep/learn_runner.hpp"

namespace vertebra::sim::lockstep {
namespace {

std::string at(int module, double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d@%g", module, t);
  return buf;
}

bool good_time(double t) { return std::isfinite(t) && t >= 0.0; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

Result<void> check_faults(const FaultOptions& faults, const std::vector<ModuleKill>& kills, int modules,
                          double period) {
  const std::string range = "the robot has modules 1.." + std::to_string(modules);
  for (const ModuleRevive& r : faults.revives) {
    if (r.module < 1 || r.module > modules) return Error{"--revive " + at(r.module, r.time_s) + ": " + range};
    if (!good_time(r.time_s)) return Error{"--revive " + at(r.module, r.time_s) + ": the time must be >= 0 s"};
    bool killed_before = false;
    for (const ModuleKill& k : kills) killed_before |= k.module == r.module && k.time_s < r.time_s;
    if (!killed_before) {
      return Error{"--revive " + at(r.module, r.time_s) + ": module " + std::to_string(r.module) +
                   " is not stopped before then (a --kill " + std::to_string(r.module) +
                   "@T with T earlier than the revive is needed)"};
    }
  }
  for (const MotorStick& s : faults.sticks) {
    if (s.module < 1 || s.module > modules) return Error{"--stick " + at(s.module, s.time_s) + ": " + range};
    if (!good_time(s.time_s)) return Error{"--stick " + at(s.module, s.time_s) + ": the time must be >= 0 s"};
    if (s.angle && !std::isfinite(*s.angle)) {
      return Error{"--stick " + at(s.module, s.time_s) + ": the angle must be a finite number of radians"};
    }
  }
  if (!std::isfinite(faults.frame_loss) || faults.frame_loss < 0.0 || faults.frame_loss >= 1.0) {
    return Error{"--frame-loss " + num(faults.frame_loss) + ": a probability in [0, 1) is needed"};
  }
  if (!std::isfinite(faults.jitter_s) || faults.jitter_s < 0.0 || faults.jitter_s >= period) {
    return Error{"--jitter " + num(faults.jitter_s) + ": seconds in [0, " + num(period) +
                 ") are needed (the delay stays within the control period)"};
  }
  if (!std::isfinite(faults.sensor_noise_sd) || faults.sensor_noise_sd < 0.0 || faults.sensor_noise_sd > 1.0) {
    return Error{"--sensor-noise " + num(faults.sensor_noise_sd) + ": a standard deviation in [0, 1] rad is needed"};
  }
  return {};
}

bool node_runs(int module, double t, const std::vector<ModuleKill>& kills, const std::vector<ModuleRevive>& revives) {
  // The latest kill or revive of this module at or before t decides; a revive wins a tie.
  double last_kill = -1.0;
  double last_revive = -1.0;
  for (const ModuleKill& k : kills) {
    if (k.module == module && k.time_s <= t && k.time_s > last_kill) last_kill = k.time_s;
  }
  for (const ModuleRevive& r : revives) {
    if (r.module == module && r.time_s <= t && r.time_s > last_revive) last_revive = r.time_s;
  }
  return last_kill < 0.0 || last_revive >= last_kill;
}

namespace {

// The names --faulty-frames takes, by MessageType.
constexpr const char* kTypeNames[protocol::kMessageTypeCount] = {
    "unknown", "sync", "reward", "sensor", "motor", "sample", "service_request", "service_response", "status"};

}  // namespace

Result<std::uint32_t> parse_frame_types(const std::string& text) {
  std::uint32_t mask = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string word = text.substr(start, comma - start);
    bool known = false;
    for (unsigned t = 1; t < protocol::kMessageTypeCount; ++t) {
      if (word == kTypeNames[t]) {
        mask |= 1u << t;
        known = true;
      }
    }
    if (!known) {
      return Error{"--faulty-frames " + text + ": \"" + word +
                   "\" is not a message type (sync, reward, sensor, motor, sample, service_request, "
                   "service_response, status)"};
    }
    start = comma + 1;
  }
  return mask;
}

std::vector<std::string> frame_type_names(std::uint32_t mask) {
  std::vector<std::string> names;
  for (unsigned t = 1; t < protocol::kMessageTypeCount; ++t) {
    if ((mask & (1u << t)) != 0) names.emplace_back(kTypeNames[t]);
  }
  return names;
}

void BusFaults::cover(std::size_t index) {
  if (covered_.size() <= index) covered_.resize(index + 1, false);
  covered_[index] = true;
}

std::optional<std::uint64_t> BusFaults::due_us(const hal::CanFrame& frame, std::size_t sender, std::size_t receiver) {
  static_cast<void>(sender);
  const std::uint64_t now = clock_.now_us();
  if (receiver >= covered_.size() || !covered_[receiver]) return now;
  const std::optional<std::uint64_t> delay = draw_.draw(frame);
  if (!delay) return std::nullopt;
  return now + *delay;
}

nlohmann::json bus_fault_summary(const FaultOptions& faults, const hal::FrameFaultCounters& c) {
  const double offered = static_cast<double>(c.offered);
  return {{"frame_loss", faults.frame_loss},
          {"jitter_s", faults.jitter_s},
          {"frame_types", frame_type_names(faults.faulty_types)},
          {"deliveries_offered", c.offered},
          {"deliveries_dropped", c.dropped},
          {"dropped_share", offered > 0 ? static_cast<double>(c.dropped) / offered : 0.0},
          {"deliveries_delayed", c.delayed},
          {"mean_delay_s", c.offered > c.dropped ? static_cast<double>(c.delay_sum_us) * 1e-6 /
                                                       static_cast<double>(c.offered - c.dropped)
                                                 : 0.0},
          {"max_delay_s", static_cast<double>(c.max_delay_us) * 1e-6}};
}

nlohmann::json faults_summary(const FaultOptions& faults, const std::vector<ModuleKill>& kills,
                              const BusFaults& bus, const PlantFaults& plant) {
  nlohmann::json j = plant.summary();
  nlohmann::json k = nlohmann::json::array();
  for (const ModuleKill& x : kills) k.push_back({{"module", x.module}, {"time_s", x.time_s}});
  j["kills"] = k;
  nlohmann::json r = nlohmann::json::array();
  for (const ModuleRevive& x : faults.revives) r.push_back({{"module", x.module}, {"time_s", x.time_s}});
  j["revives"] = r;
  if (bus.any()) j["bus"] = bus_fault_summary(faults, bus.counters());
  return j;
}

}  // namespace vertebra::sim::lockstep
