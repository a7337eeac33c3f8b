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

std::string exact_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// --frame-loss, --jitter and --faulty-frames into `f`; the jitter in wall-clock seconds where `wall_clock`.
void add_frame_fault_flags(CLI::App& cmd, double& frame_loss, double& jitter_s, std::string& faulty_frames,
                           bool wall_clock) {
  cmd.add_option("--frame-loss", frame_loss,
                 wall_clock ? "Every frame the node receives on its own port is lost with this probability (seeded "
                              "by --seed and the module id)"
                            : "Every frame delivered to a module node is lost with this probability (seeded by --seed)")
      ->type_name("P");
  cmd.add_option("--jitter", jitter_s,
                 wall_clock ? "Every frame the node receives on its own port is delayed by a uniform random time in "
                              "[0, S] seconds of wall-clock time on the node, S below the control period (seeded by "
                              "--seed and the module id; without --realtime a hil run's simulated time runs faster "
                              "than wall time, so S bounds wall seconds, not simulated ones)"
                            : "Every frame delivered to a module node is delayed by a uniform random time in [0, S] "
                              "seconds, S below the control period (seeded by --seed)")
      ->type_name("S");
  cmd.add_option("--faulty-frames", faulty_frames,
                 "--frame-loss and --jitter act only on these message types: a comma-separated list of sync, reward, "
                 "sensor, motor, sample, service_request, service_response, status (default: all)")
      ->type_name("TYPES");
}

// Loss, jitter and the types they act on, with --faulty-frames checked; check_faults checks the numbers.
void frame_fault_options(double frame_loss, double jitter_s, const std::string& faulty_frames,
                         lockstep::FaultOptions& f) {
  f.frame_loss = frame_loss;
  f.jitter_s = jitter_s;
  if (!faulty_frames.empty()) {
    auto types = lockstep::parse_frame_types(faulty_frames);
    if (!types) throw CommandError(types.error().message);
    if (frame_loss == 0.0 && jitter_s == 0.0) {
      throw CommandError("--faulty-frames " + faulty_frames + ": it only narrows --frame-loss or --jitter");
    }
    f.faulty_types = *types;
  }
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
  add_frame_fault_flags(cmd, flags.frame_loss, flags.jitter_s, flags.faulty_frames, false);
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
    args.insert(args.end(), {"--sensor-noise", exact_number(flags.sensor_noise_sd)});
  }
  return args;
}

void add_node_fault_flags(CLI::App& cmd, NodeFaultFlags& flags) {
  add_frame_fault_flags(cmd, flags.frame_loss, flags.jitter_s, flags.faulty_frames, true);
}

lockstep::FaultOptions node_fault_options(const NodeFaultFlags& flags, int modules, double period) {
  lockstep::FaultOptions f;
  frame_fault_options(flags.frame_loss, flags.jitter_s, flags.faulty_frames, f);
  if (auto ok = lockstep::check_faults(f, {}, modules, period); !ok) throw CommandError(ok.error().message);
  return f;
}

std::vector<std::string> node_fault_args(const NodeFaultFlags& flags) {
  std::vector<std::string> args;
  if (flags.frame_loss != 0.0) args.insert(args.end(), {"--frame-loss", exact_number(flags.frame_loss)});
  if (flags.jitter_s != 0.0) args.insert(args.end(), {"--jitter", exact_number(flags.jitter_s)});
  if (!flags.faulty_frames.empty()) args.insert(args.end(), {"--faulty-frames", flags.faulty_frames});
  return args;
}

lockstep::ModuleKill parse_kill(const std::string& text, int modules) {
  const At a = parse_at("--kill", text, modules, false, "MODULE@SECONDS (e.g. 3@120)");
  lockstep::ModuleKill k;
  k.module = a.module;
  k.time_s = a.time_s;
  return k;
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
  f.sensor_noise_sd = flags.sensor_noise_sd;
  frame_fault_options(flags.frame_loss, flags.jitter_s, flags.faulty_frames, f);
  return f;
}

}  // namespace vertebra::sim::cli
