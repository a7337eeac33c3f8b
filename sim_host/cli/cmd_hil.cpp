// vertebra hil: the whole robot over SocketCAN: starts the simulator (`vertebra sim`) and one `vertebra node` per
// module as child processes of this executable on the interface, waits for the simulator, stops the nodes and
// fails, naming the process, if any of them failed.
// With --nodes qemu the modules are the cross-compiled bus node image under QEMU instead (`vertebra qemu-node`,
// one per module, each told who it is by a provisioning record), and the bus is made for the run by
// tools/vcan-run, which attaches each module's UART as an slcan interface of vcan0 and runs the simulator there.
// Host nodes can be given frame loss and jitter on their ports (--frame-loss, --jitter, --faulty-frames, passed
// to every node) and be killed and started again at simulated times (--kill, --revive, carried out by the
// supervisor); what they did is added to the simulator's summary.json under "faults" (docs/robustness.md).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <unistd.h>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "hal/host/socketcan_port.hpp"
#include "protocol/ids.hpp"
#include "sim_host/cli/app.hpp"
#include "sim_host/cli/fault_flags.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/lockstep/image_files.hpp"
#include "sim_host/run_dir.hpp"
#include "sim_host/hil/status_file.hpp"
#include "sim_host/hil/supervisor.hpp"
#include "sim_host/hil/sync_listener.hpp"
#include "sim_host/lockstep/learn_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/hil/provisioning_file.hpp"

namespace vertebra::sim::cli {
namespace {

inline constexpr const char* kSelf = "/proc/self/exe";

struct HilCommand {
  RobotFlags robot;
  RunFlags run;
  MissionFlags mission;
  std::string iface;
  bool realtime = false;
  double timeout_ms = 1000.0;
  double node_cycle_timeout_ms = 1000.0;
  double grace_s = 2.0;
  bool no_trajectory = false;
  bool progress = false;
  std::string images;
  bool fresh_images = false;
  std::string status_dir;
  PlantFaultFlags faults;
  NodeFaultFlags node_faults;
  std::vector<std::string> kills;
  std::vector<std::string> revives;
  std::string nodes = "host";
  std::string node_image = std::string(VERTEBRA_SOURCE_DIR) +
                           "/build/cortex-m4/firmware/boards/mps2_an386/bus_node_image/vertebra_bus_node_image.elf";
  std::string qemu = "qemu-system-arm";
  std::string vcan_run = std::string(VERTEBRA_SOURCE_DIR) + "/tools/vcan-run";
  bool icount = false;
};

// The path of this executable, for children that start where /proc/self/exe means another program (inside
// user-mode Linux, through tools/vcan-run).
std::string self_path() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink(kSelf, ec);
  if (ec) throw CommandError(std::string("cannot find this executable's path (") + kSelf + "): " + ec.message());
  return p.string();
}

// The frames module `module` reads, as cangw filters (vcan-run --slcan TTY=FILTERS): what the acceptance filters
// of its CAN controller would pass. The firmware reads SYNC and REWARD, its own SENSOR (its joint's), every
// peer's SAMPLE and STATUS (experience and liveness) and service requests to it; the feeder's SENSOR only where
// the wiring reads another module's angles, and then every SENSOR (after a death the feeder changes). It
// throws away other modules' MOTOR frames, other SENSORs and service responses (module_node.hpp, handle()):
// leaving them off its UART spares it about half the bytes, and nothing it does changes.
std::string acceptance_filters(const app::RobotProfile& profile, int module) {
  bool reads_angles = false;
  for (std::uint8_t n = 0; n < profile.modules; ++n) reads_angles = reads_angles || profile.needs_feeder_sensor(n);
  const auto id = static_cast<std::uint8_t>(module);
  const auto exact = [](std::uint32_t can_id) {
    char text[24];
    std::snprintf(text, sizeof text, "%03X:%03X", static_cast<unsigned>(can_id),
                  static_cast<unsigned>(protocol::kMaxStandardId));
    return std::string(text);
  };
  const auto function = [](protocol::MessageType type) {
    char text[24];
    std::snprintf(text, sizeof text, "%03X:%03X", static_cast<unsigned>(protocol::make_id(type, 1) & ~protocol::kNodeMask),
                  static_cast<unsigned>(protocol::kMaxStandardId & ~protocol::kNodeMask));
    return std::string(text);
  };
  std::string f = exact(protocol::make_id(protocol::MessageType::kSync, protocol::kPlantNodeId)) + "," +
                  exact(protocol::make_id(protocol::MessageType::kReward, protocol::kPlantNodeId)) + "," +
                  (reads_angles ? function(protocol::MessageType::kSensor)
                                : exact(protocol::make_id(protocol::MessageType::kSensor, id))) +
                  "," + function(protocol::MessageType::kSample) + "," + function(protocol::MessageType::kStatus) + "," +
                  exact(protocol::make_id(protocol::MessageType::kServiceRequest, id));
  return f;
}

// True when `program` is an executable file: a path as given, a bare name in one of PATH's directories.
bool on_path(const std::string& program) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (program.find('/') != std::string::npos) return fs::is_regular_file(program, ec) && ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

// --nodes qemu: one `vertebra qemu-node` per module, each with its provisioning record in OUT/qemu/; their
// pseudo-terminals become the simulator's --slcan lines.
std::vector<hil::ChildSpec> qemu_nodes(const HilCommand& cmd, const app::RobotProfile& profile,
                                       std::vector<std::string>& ttys) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(cmd.node_image, ec)) {
    throw CommandError("--node-image " + cmd.node_image + ": no such file. Build it: cmake --preset cortex-m4 && "
                       "cmake --build build/cortex-m4 --target vertebra_bus_node_image");
  }
  if (!fs::is_regular_file(cmd.vcan_run, ec)) throw CommandError("--vcan-run " + cmd.vcan_run + ": no such file");
  if (!on_path(cmd.qemu)) {
    throw CommandError("--qemu " + cmd.qemu + ": not found (install it: tools/install-deps --cross)");
  }
  const fs::path dir = fs::path(cmd.run.out) / "qemu";
  fs::create_directories(dir, ec);
  if (ec) throw CommandError(dir.string() + ": cannot create the directory: " + ec.message());
  const std::string self = self_path();
  const auto timeout_us = static_cast<std::uint32_t>(cmd.node_cycle_timeout_ms * 1000.0 + 0.5);
  std::vector<hil::ChildSpec> nodes;
  for (int j = 1; j <= profile.modules; ++j) {
    const std::string base = (dir / ("module_" + std::to_string(j))).string();
    auto provisioning = hil::node_provisioning(profile, j, cmd.run.seed, timeout_us);
    if (!provisioning) throw CommandError(provisioning.error().message);
    if (auto w = hil::write_provisioning_file(base + ".provisioning", *provisioning); !w) {
      throw CommandError(w.error().message);
    }
    fs::remove(base + ".tty", ec);
    hil::ChildSpec node{"node " + std::to_string(j),
                        {self, "qemu-node", "--image", cmd.node_image, "--provisioning", base + ".provisioning",
                         "--tty-link", base + ".tty", "--log", base + ".log", "--qemu", cmd.qemu}};
    if (cmd.icount) node.argv.emplace_back("--icount");
    nodes.push_back(std::move(node));
    ttys.push_back(base + ".tty");
  }
  return nodes;
}

// --robot and exactly the overrides given here, so every child loads the same robot.
std::vector<std::string> robot_args(const RobotFlags& f) {
  std::vector<std::string> args = {"--robot", f.robot};
  if (f.segments_option->count() > 0) args.insert(args.end(), {"--segments", std::to_string(f.segments)});
  if (f.friction_option->count() > 0) args.insert(args.end(), {"--friction", f.friction});
  if (f.step_option->count() > 0) args.insert(args.end(), {"--step", exact_arg(f.step)});
  if (f.iterations_option->count() > 0) {
    args.insert(args.end(), {"--solver-iterations", std::to_string(f.solver_iterations)});
  }
  if (f.period_option->count() > 0) args.insert(args.end(), {"--period", exact_arg(f.period)});
  return args;
}

// The node faults of a run (--frame-loss, --jitter, --faulty-frames, --kill, --revive), checked as `vertebra learn`
// checks them, and what hil needs to carry them out and report them.
struct NodeFaults {
  lockstep::FaultOptions frames;  // loss, jitter and their types (every node's port)
  std::vector<lockstep::ModuleKill> kills;
  std::vector<lockstep::ModuleRevive> revives;
  bool frame_faults() const { return frames.frame_loss > 0.0 || frames.jitter_s > 0.0; }
  bool any() const { return frame_faults() || !kills.empty() || !revives.empty(); }
};

NodeFaults node_faults(const HilCommand& cmd, int modules, double period) {
  NodeFaults f;
  f.frames = node_fault_options(cmd.node_faults, modules, period);
  for (const std::string& k : cmd.kills) f.kills.push_back(parse_kill(k, modules));
  lockstep::FaultOptions revives;
  for (const std::string& r : cmd.revives) revives.revives.push_back(parse_revive(r, modules));
  if (auto ok = lockstep::check_faults(revives, f.kills, modules, period); !ok) throw CommandError(ok.error().message);
  f.revives = revives.revives;
  return f;
}

// The first cycle that begins at or after `time_s`.
std::uint32_t cycle_at(double time_s, double period) {
  const double c = std::ceil(time_s / period - 1e-9);
  return c <= 0.0 ? 0u : c >= 4e9 ? 4000000000u : static_cast<std::uint32_t>(c);
}

// Kills and revives as the supervisor's events, by cycle; in one cycle a kill comes before a revive.
std::vector<hil::NodeEvent> node_events(const NodeFaults& f, double period) {
  std::vector<hil::NodeEvent> events;
  for (const lockstep::ModuleKill& k : f.kills) {
    events.push_back({static_cast<std::size_t>(k.module - 1), cycle_at(k.time_s, period), false});
  }
  for (const lockstep::ModuleRevive& r : f.revives) {
    events.push_back({static_cast<std::size_t>(r.module - 1), cycle_at(r.time_s, period), true});
  }
  std::stable_sort(events.begin(), events.end(), [](const hil::NodeEvent& a, const hil::NodeEvent& b) {
    return a.cycle != b.cycle ? a.cycle < b.cycle : (!a.start && b.start);
  });
  return events;
}

// A directory of the nodes' status files for a run with frame faults and no --status-dir: hil reads the nodes'
// counters from them. Removed with its files when the run is over.
class PrivateStatusDir {
 public:
  PrivateStatusDir() {
    std::error_code ec;
    std::string pattern = (std::filesystem::temp_directory_path(ec) / "vertebra-hil-XXXXXX").string();
    if (ec) pattern = "/tmp/vertebra-hil-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw CommandError("cannot create a directory for the nodes' status files (" + pattern + "): " +
                         std::strerror(errno));
    }
    path_ = pattern;
  }
  ~PrivateStatusDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  PrivateStatusDir(const PrivateStatusDir&) = delete;
  PrivateStatusDir& operator=(const PrivateStatusDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void add_counters(hal::FrameFaultCounters& sum, const hal::FrameFaultCounters& c) {
  sum.offered += c.offered;
  sum.dropped += c.dropped;
  sum.delayed += c.delayed;
  sum.delay_sum_us += c.delay_sum_us;
  sum.max_delay_us = std::max(sum.max_delay_us, c.max_delay_us);
}

// summary.json's "faults" gets what the nodes' faults did: "bus" (summed over the nodes, from their status files)
// and the kills and revives with the cycle each was carried out at. Written in place (a new file renamed over it).
void report_node_faults(const std::string& out, const NodeFaults& faults, const hal::FrameFaultCounters& frames,
                        const std::vector<hil::NodeEventOutcome>& events, double period) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(out) / "summary.json";
  std::ifstream in(path);
  if (!in) return;  // the simulator wrote none (it failed); it said why
  nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  in.close();
  if (!summary.is_object()) return;
  nlohmann::json& j = summary["faults"];
  if (!j.is_object()) j = nlohmann::json::object();
  if (faults.frame_faults()) j["bus"] = lockstep::bus_fault_summary(faults.frames, frames);
  nlohmann::json kills = nlohmann::json::array();
  nlohmann::json revives = nlohmann::json::array();
  const auto done = [&events, period](int module, std::uint32_t cycle, bool start) {
    for (const hil::NodeEventOutcome& e : events) {
      if (e.event.node + 1 == static_cast<std::size_t>(module) && e.event.cycle == cycle && e.event.start == start) {
        return e.done ? nlohmann::json(static_cast<double>(e.at_cycle) * period) : nlohmann::json(nullptr);
      }
    }
    return nlohmann::json(nullptr);
  };
  for (const lockstep::ModuleKill& k : faults.kills) {
    kills.push_back({{"module", k.module},
                     {"time_s", k.time_s},
                     {"done_at_s", done(k.module, cycle_at(k.time_s, period), false)}});
  }
  for (const lockstep::ModuleRevive& r : faults.revives) {
    revives.push_back({{"module", r.module},
                       {"time_s", r.time_s},
                       {"done_at_s", done(r.module, cycle_at(r.time_s, period), true)}});
  }
  j["kills"] = kills;
  j["revives"] = revives;
  const fs::path staged = fs::path(out) / "summary.json.hil";
  {
    std::ofstream w(staged);
    w << summary.dump(2) << '\n';
    if (!w) throw CommandError(staged.string() + ": cannot write it");
  }
  std::error_code ec;
  fs::rename(staged, path, ec);
  if (ec) throw CommandError(path.string() + ": cannot replace it: " + ec.message());
  if (faults.frame_faults()) {
    const double share =
        frames.offered > 0 ? static_cast<double>(frames.dropped) / static_cast<double>(frames.offered) : 0.0;
    std::printf("hil: frame faults on the nodes' ports: %llu of %llu frames dropped (%.2f%%), %llu delayed (max %.3f "
                "ms)\n",
                static_cast<unsigned long long>(frames.dropped), static_cast<unsigned long long>(frames.offered),
                100.0 * share,
                static_cast<unsigned long long>(frames.delayed), static_cast<double>(frames.max_delay_us) * 1e-3);
  }
}

void run_hil_command(const HilCommand& cmd) {
  hil::StopSignals stop;
  // Everything the children would refuse is refused here first, before any process starts.
  const LoadedConfig loaded = load_robot(cmd.robot);
  auto profile = lockstep::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  const bool qemu = cmd.nodes == "qemu";
  const double period = loaded.robot.control.period;
  const NodeFaults faults = node_faults(cmd, profile->modules, period);
  if (qemu && faults.any()) {
    throw CommandError("--frame-loss, --jitter, --kill and --revive are for host nodes: with --nodes qemu the bus is "
                       "inside the machine tools/vcan-run makes, out of the supervisor's reach");
  }
  if (!qemu) {
    if (cmd.iface.empty()) throw CommandError("--iface is required (the SocketCAN interface, e.g. vcan0)");
    auto probe = hal::SocketCanPort::open(cmd.iface);
    if (!probe) throw CommandError(probe.error());
  } else {
    if (!cmd.iface.empty() && cmd.iface != "vcan0") {
      throw CommandError("--iface " + cmd.iface + ": with --nodes qemu the bus is the vcan0 that tools/vcan-run makes");
    }
    if (!cmd.images.empty() || !cmd.status_dir.empty()) {
      throw CommandError("--images and --status-dir are for host nodes: with --nodes qemu a module's storage lasts "
                         "as long as its emulator, and its state is its console log (OUT/qemu/module_<j>.log)");
    }
  }
  const std::string iface = qemu ? std::string("vcan0") : cmd.iface;
  const std::vector<std::string> robot = robot_args(cmd.robot);
  const std::string seed = std::to_string(cmd.run.seed);
  if (!cmd.images.empty()) {
    if (auto w = check_writable_dir(cmd.images, "--images"); !w) throw CommandError(w.error().message);
    // An image a node could not use is never overwritten: refused here, before any process starts, or moved
    // aside with --fresh-images (the node then finds none).
    std::string refused;
    for (int j = 1; j <= profile->modules; ++j) {
      const std::string path = lockstep::image_path(cmd.images, j);
      const lockstep::ImageCheck check = lockstep::check_image(*profile, j, path);
      if (check.usable()) continue;
      if (!cmd.fresh_images) {
        refused += "\n  module " + std::to_string(j) + ": " + path + ": " + check.problem;
        continue;
      }
      auto moved = lockstep::move_image_aside(path, lockstep::problem_suffix(check.result));
      if (!moved) throw CommandError(moved.error().message);
      std::fprintf(stderr, "module %d: its image %s could not be used (%s): moved to %s; it starts with no rules\n", j,
                   path.c_str(), check.problem.c_str(), moved->c_str());
    }
    if (!refused.empty()) {
      throw CommandError("--images " + cmd.images + ": these learner images cannot be used, and are kept:" + refused +
                         "\nNothing was run. Use another --images folder, or pass --fresh-images to move them aside "
                         "(module_<i>.image.<why>) and start those modules with no rules");
    }
  }
  if (!cmd.status_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(cmd.status_dir, ec);
    if (ec) throw CommandError("--status-dir " + cmd.status_dir + ": cannot create the directory: " + ec.message());
  }

  (void)mission_from_flags(cmd.mission, loaded.robot.kind);  // refused here, before any process starts
  prepare_out(cmd.run);  // the simulator then finds --out clear
  std::optional<PrivateStatusDir> private_status;
  if (faults.frame_faults() && cmd.status_dir.empty()) private_status.emplace();
  const std::string node_status_dir = private_status ? private_status->path() : cmd.status_dir;
  const auto node_status = [&node_status_dir](std::size_t j) {
    return node_status_dir + "/node" + std::to_string(j) + ".status";
  };
  const std::vector<std::string> frame_fault_args = node_fault_args(cmd.node_faults);
  std::vector<hil::ChildSpec> nodes;
  std::vector<std::string> ttys;
  if (qemu) nodes = qemu_nodes(cmd, *profile, ttys);
  for (int j = 1; !qemu && j <= profile->modules; ++j) {
    hil::ChildSpec node{"node " + std::to_string(j),
                        {kSelf, "node", "--iface", cmd.iface, "--id", std::to_string(j), "--seed", seed,
                         "--cycle-timeout-ms", exact_arg(cmd.node_cycle_timeout_ms), "--quiet"}};
    node.argv.insert(node.argv.end(), robot.begin(), robot.end());
    if (!cmd.images.empty()) {
      node.argv.insert(node.argv.end(), {"--image", lockstep::image_path(cmd.images, j)});
    }
    if (!node_status_dir.empty()) {
      node.argv.insert(node.argv.end(), {"--status-file", node_status(static_cast<std::size_t>(j))});
    }
    node.argv.insert(node.argv.end(), frame_fault_args.begin(), frame_fault_args.end());
    nodes.push_back(std::move(node));
  }
  hil::ChildSpec sim{"sim", {}};
  if (qemu) {
    // The bus for the run: vcan-run waits for nothing, so every link must exist first (qemu-node makes its link
    // before QEMU has booted the image; sim's wait_for_nodes then pings until every module answers).
    sim.argv = {cmd.vcan_run, "--timeout", "0"};
    for (std::size_t j = 0; j < ttys.size(); ++j) {
      sim.argv.insert(sim.argv.end(), {"--slcan", ttys[j] + "=" + acceptance_filters(*profile, static_cast<int>(j) + 1)});
    }
    sim.argv.insert(sim.argv.end(), {"--", self_path()});
  } else {
    sim.argv = {kSelf};
  }
  sim.argv.insert(sim.argv.end(), {"sim", "--iface", iface, "--seconds", exact_arg(cmd.run.seconds), "--seed", seed,
                                   "--out", cmd.run.out, "--timeout-ms", exact_arg(cmd.timeout_ms)});
  sim.argv.insert(sim.argv.end(), robot.begin(), robot.end());
  const std::vector<std::string> mission = mission_args(cmd.mission);
  sim.argv.insert(sim.argv.end(), mission.begin(), mission.end());
  if (cmd.realtime) sim.argv.emplace_back("--realtime");
  if (cmd.no_trajectory) sim.argv.emplace_back("--no-trajectory");
  if (cmd.progress) sim.argv.emplace_back("--progress");
  if (!cmd.images.empty()) sim.argv.emplace_back("--save-images");
  static_cast<void>(plant_fault_options(cmd.faults, profile->modules, period));  // refused here
  const std::vector<std::string> plant_faults = plant_fault_args(cmd.faults);
  sim.argv.insert(sim.argv.end(), plant_faults.begin(), plant_faults.end());

  hil::SupervisorOptions options;
  options.grace_s = cmd.grace_s;
  hil::StatusFile status;
  if (!cmd.status_dir.empty()) {
    sim.argv.insert(sim.argv.end(), {"--status-file", cmd.status_dir + "/sim.status"});
    auto opened = hil::StatusFile::open(cmd.status_dir + "/hil.status", "hil");
    if (!opened) throw CommandError(opened.error().message);
    status = std::move(opened.value());
    options.status = &status;
  }
  // --kill and --revive: the supervisor follows the simulated time by the simulator's SYNC frames.
  std::optional<hil::SyncListener> sync;
  hal::FrameFaultCounters frame_counts;  // of the nodes' earlier processes (before a revive)
  if (!faults.kills.empty()) {
    auto port = hal::SocketCanPort::open(iface);
    if (!port) throw CommandError(port.error());
    sync.emplace(std::move(port).value());
    if (!sync->filtered()) throw CommandError(iface + ": the supervisor's socket refused its SYNC filter");
    options.events = node_events(faults, period);
    options.cycles = &*sync;
    options.before_restart = [&](std::size_t node) {
      if (!faults.frame_faults()) return;
      if (auto c = hil::read_frame_fault_counters(node_status(node + 1))) add_counters(frame_counts, *c);
    };
  }
  const hil::SupervisorOutcome outcome = hil::supervise(nodes, sim, options, stop);
  if (faults.any()) {
    for (int j = 1; faults.frame_faults() && j <= profile->modules; ++j) {
      if (auto c = hil::read_frame_fault_counters(node_status(static_cast<std::size_t>(j)))) {
        add_counters(frame_counts, *c);
      }
    }
    report_node_faults(cmd.run.out, faults, frame_counts, outcome.events, period);
  }
  if (outcome.ok) {
    std::printf("hil: the simulator and %d nodes finished cleanly\n", profile->modules);
    return;
  }
  std::fflush(stdout);
  std::string failed;
  for (const hil::ChildOutcome& c : outcome.children) {
    if (c.ok) continue;
    std::fprintf(stderr, "vertebra hil: %s (pid %d) failed: %s\n", c.name.c_str(), static_cast<int>(c.pid),
                 c.what.c_str());
    failed += failed.empty() ? c.name : ", " + c.name;
  }
  if (outcome.stop_signal != 0) {
    std::fprintf(stderr, "vertebra hil: interrupted by signal %d; the simulator wrote the cycles run\n",
                 outcome.stop_signal);
    throw ExitStatus{128 + outcome.stop_signal};
  }
  std::fprintf(stderr, "vertebra hil: failed: %s\n", failed.c_str());
  throw ExitStatus{1};
}

}  // namespace

void add_hil_command(CLI::App& app) {
  auto state = std::make_shared<HilCommand>();
  CLI::App* cmd = app.add_subcommand("hil", "Host-in-the-loop: the simulator and one node process per module on a "
                                            "SocketCAN interface");
  cmd->add_option("--iface", state->iface, "SocketCAN interface, e.g. vcan0 (required with host nodes)")
      ->type_name("IFACE");
  cmd->add_option("--nodes", state->nodes,
                  "host: one `vertebra node` process per module; qemu: the bus node image under QEMU per module, "
                  "attached over its UART (SLCAN) to a bus tools/vcan-run makes (docs/hil.md)")
      ->check(CLI::IsMember({"host", "qemu"}))
      ->capture_default_str()
      ->type_name("KIND");
  cmd->add_option("--node-image", state->node_image, "--nodes qemu: the bus node image")
      ->capture_default_str()
      ->type_name("ELF");
  cmd->add_option("--qemu", state->qemu, "--nodes qemu: the emulator")->capture_default_str()->type_name("PROGRAM");
  cmd->add_option("--vcan-run", state->vcan_run, "--nodes qemu: the script that makes the bus")
      ->capture_default_str()
      ->type_name("PATH");
  cmd->add_flag("--icount", state->icount,
                "--nodes qemu: QEMU counts instructions (-icount shift=0), so the images' reports of busy ticks per "
                "cycle are instruction counts / 40 (slower)");
  add_robot_flags(*cmd, state->robot);
  add_run_flags(*cmd, state->run, 20.0, "Simulated seconds of learning");
  add_mission_flags(*cmd, state->mission);
  cmd->add_flag("--realtime", state->realtime, "Pace the simulator at wall-clock speed");
  cmd->add_option("--timeout-ms", state->timeout_ms, "Simulator: wall time a cycle waits for the modules")
      ->check(cli_checks::finite_range(1.0, 600000.0))
      ->capture_default_str()
      ->type_name("MS");
  cmd->add_option("--node-cycle-timeout-ms", state->node_cycle_timeout_ms,
                  "Nodes: wait this long after SYNC for REWARD and SENSOR")
      ->check(cli_checks::finite_range(1.0, 60000.0))
      ->capture_default_str()
      ->type_name("MS");
  cmd->add_option("--grace", state->grace_s, "Seconds between SIGTERM and SIGKILL when stopping the nodes")
      ->check(cli_checks::finite_range(0.0, 60.0))
      ->capture_default_str()
      ->type_name("S");
  cmd->add_flag("--no-trajectory", state->no_trajectory, "Do not write trajectory.bin");
  cmd->add_flag("--progress", state->progress,
                "On stderr: percentage done, time left, the 10 s mean of net progress and the rule counts over all "
                "modules (a bar on a terminal, a line every 10 simulated seconds otherwise)");
  cmd->add_option("--images", state->images,
                  "Directory of the modules' learner images: node j runs with --image DIR/module_<j>.image (restored "
                  "at start) and the simulator asks every module to save it after the run")
      ->type_name("DIR");
  cmd->add_flag("--fresh-images", state->fresh_images,
                "Move an image in --images that cannot be used (another robot profile, another module's, corrupt) "
                "aside to module_<i>.image.<why>; that module starts with no rules (without this flag such a run "
                "is refused before it starts)");
  cmd->add_option("--status-dir", state->status_dir,
                  "Every process keeps its cycle and state in DIR/{hil,sim,node<j>}.status, one line rewritten as "
                  "they change: where each one is if the run seems stuck (docs/hil.md)")
      ->type_name("DIR");
  add_plant_fault_flags(*cmd, state->faults);
  add_node_fault_flags(*cmd, state->node_faults);
  cmd->add_option("--kill", state->kills,
                  "Stop a module's node (SIGKILL) at a simulated time, MODULE@SECONDS: at the first SYNC of a cycle at "
                  "or after it that the supervisor hears (repeatable)");
  cmd->add_option("--revive", state->revives,
                  "Start a killed module's node again, with the same arguments, at a simulated time: MODULE@SECONDS, "
                  "after a --kill of that module (repeatable)");
  cmd->callback([state] { run_hil_command(*state); });
}

}  // namespace vertebra::sim::cli
