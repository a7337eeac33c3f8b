#include "sim_host/cli/fault_flags.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim_host/cli/app.hpp"
#include "sim_host/lockstep/learn_runner.hpp"

namespace vertebra::sim::cli {
namespace {

struct At {
  int module = 0;
  double time_s = 0.0;
  bool has_value = false;
  double value = 0.0;
};

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno != ERANGE;
}

// MODULE@SECONDS[=VALUE] (the value only where `value_allowed`).
At parse_at(const std::string& flag, const std::string& text, int modules, bool value_allowed, const char* form) {
  At a;
  const auto at = text.find('@');
  bool syntax = at != std::string::npos && at > 0;
  std::string module;
  std::string time;
  if (syntax) {
    module = text.substr(0, at);
    time = text.substr(at + 1);
    const auto eq = time.find('=');
    if (eq != std::string::npos) {
      syntax = value_allowed && parse_number(time.substr(eq + 1), a.value);
      a.has_value = true;
      time = time.substr(0, eq);
    }
    syntax = syntax && module.find_first_not_of("0123456789") == std::string::npos && parse_number(time, a.time_s);
  }
  if (!syntax) throw CommandError(flag + ": '" + text + "' is not " + form);
  errno = 0;
  const unsigned long m = std::strtoul(module.c_str(), nullptr, 10);
  a.module = errno == ERANGE || m > 1000000ul ? 1000000 : static_cast<int>(m);
  if (a.module < 1 || a.module > modules) {
    throw CommandError(flag + " " + text + ": module " + std::to_string(a.module) + " is not one of the robot's (1.." +
                       std::to_string(modules) + ")");
  }
  if (!std::isfinite(a.time_s) || a.time_s < 0.0) {
    throw CommandError(flag + " " + text + ": the time must be a finite number of seconds >= 0");
  }
  if (a.has_value && !std::isfinite(a.value)) {
    throw CommandError(flag + " " + text + ": the angle must be a finite number of radians");
  }
  return a;
}

}  // namespace

void add_fault_flags(CLI::App& cmd, FaultFlags& flags) {
  cmd.add_option("--revive", flags.revives,
                 "Start a stopped module's node again at a simulated time, as after a power cycle: MODULE@SECONDS, "
                 "after a --kill of that module (repeatable)");
  cmd.add_option("--stick", flags.sticks,
                 "A module's motor sticks from a simulated time on: its joint holds ANGLE (rad, horizontal) or the "
                 "angles it had then, whatever MOTOR says; the node keeps running. MODULE@SECONDS[=ANGLE] "
                 "(repeatable)");
  cmd.add_option("--frame-loss", flags.frame_loss,
                 "Every frame delivered to a module node is lost with this probability (seeded by --seed)")
      ->type_name("P");
  cmd.add_option("--jitter", flags.jitter_s,
                 "Every frame delivered to a module node is delayed by a uniform random time in [0, S] seconds, "
                 "S below the control period (seeded by --seed)")
      ->type_name("S");
  cmd.add_option("--faulty-frames", flags.faulty_frames,
                 "--frame-loss and --jitter act only on these message types: a comma-separated list of sync, reward, "
                 "sensor, motor, sample, service_request, service_response, status (default: all)")
      ->type_name("TYPES");
  cmd.add_option("--sensor-noise", flags.sensor_noise_sd,
                 "Gaussian noise of this SD (rad) on every joint angle the SENSOR frames carry (seeded by --seed)")
      ->type_name("SD");
}

void add_plant_fault_flags(CLI::App& cmd, PlantFaultFlags& flags) {
  cmd.add_option("--stick", flags.sticks,
                 "A module's motor sticks from a simulated time on: its joint holds ANGLE (rad, horizontal) or the "
                 "angles it had then, whatever MOTOR says. MODULE@SECONDS[=ANGLE] (repeatable)");
  cmd.add_option("--sensor-noise", flags.sensor_noise_sd,
                 "Gaussian noise of this SD (rad) on every joint angle the SENSOR frames carry (seeded by --seed)")
      ->type_name("SD");
}

lockstep::FaultOptions plant_fault_options(const PlantFaultFlags& flags, int modules, double period) {
  lockstep::FaultOptions f;
  for (const std::string& s : flags.sticks) f.sticks.push_back(parse_stick(s, modules));
  f.sensor_noise_sd = flags.sensor_noise_sd;
  if (auto ok = lockstep::check_faults(f, {}, modules, period); !ok) throw CommandError(ok.error().message);
  return f;
}

std::vector<std::string> plant_fault_args(const PlantFaultFlags& flags) {
  std::vector<std::string> args;
  for (const std::string& s : flags.sticks) args.insert(args.end(), {"--stick", s});
  if (flags.sensor_noise_sd != 0.0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", flags.sensor_noise_sd);
    args.insert(args.end(), {"--sensor-noise", buf});
  }
  return args;
}

lockstep::ModuleRevive parse_revive(const std::string& text, int modules) {
  const At a = parse_at("--revive", text, modules, false, "MODULE@SECONDS (e.g. 3@420)");
  return {a.module, a.time_s};
}

lockstep::MotorStick parse_stick(const std::string& text, int modules) {
  const At a = parse_at("--stick", text, modules, true, "MODULE@SECONDS or MODULE@SECONDS=ANGLE (e.g. 3@300=0.5)");
  lockstep::MotorStick s;
  s.module = a.module;
  s.time_s = a.time_s;
  if (a.has_value) s.angle = a.value;
  return s;
}

lockstep::FaultOptions fault_options(const FaultFlags& flags, int modules) {
  lockstep::FaultOptions f;
  for (const std::string& r : flags.revives) f.revives.push_back(parse_revive(r, modules));
  for (const std::string& s : flags.sticks) f.sticks.push_back(parse_stick(s, modules));
  f.frame_loss = flags.frame_loss;
  f.jitter_s = flags.jitter_s;
  f.sensor_noise_sd = flags.sensor_noise_sd;
  if (!flags.faulty_frames.empty()) {
    auto types = lockstep::parse_frame_types(flags.faulty_frames);
    if (!types) throw CommandError(types.error().message);
    if (flags.frame_loss == 0.0 && flags.jitter_s == 0.0) {
      throw CommandError("--faulty-frames " + flags.faulty_frames + ": it only narrows --frame-loss or --jitter");
    }
    f.faulty_types = *types;
  }
  return f;
}

}  // namespace vertebra::sim::cli
