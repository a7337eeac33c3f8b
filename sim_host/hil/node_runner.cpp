#include "sim_host/hil/node_runner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>

#include "firmware/app/module_node.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/file_storage.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "hal/host/socketcan_port.hpp"
#include "protocol/ids.hpp"
#include "sim_host/hil/provisioning_file.hpp"
#include "sim_host/hil/status_file.hpp"
#include "sim_host/lockstep/image_files.hpp"

namespace vertebra::sim::hil {
namespace {

using Port = hal::SocketCanPort;
using NodePort = hal::FaultyPort<Port, hal::SteadyClock>;
using Joint = hal::SimulatedJointIo<Port>;
using Node = app::ModuleNode<NodePort, Joint, hal::SteadyClock, hal::FileStorage>;
// Mixed into the node's seed for its frame faults, so that they do not follow its learner's draws.
constexpr std::uint64_t kFaultSeedMix = 0xB05F4A17D00Dull;

// While a cycle is open and undecided the node must notice its own timeout; otherwise it only waits for frames.
constexpr std::chrono::milliseconds kDecidingPoll{2};
constexpr std::chrono::milliseconds kIdlePoll{1000};

// The counters a status line carries (formatted without allocating: the loop runs on every wake), with what the
// frame faults did when there are any (status_file.hpp: frame_fault_text).
std::array<char, 256> status_detail(const app::NodeCounters& c, const NodePort& port) {
  std::array<char, 256> text{};
  const int n = std::snprintf(text.data(), text.size(), "decisions %u, missing rewards %u, missing samples %u",
                              c.decisions, c.missing_rewards, c.missing_samples);
  if (port.any() && n > 0 && static_cast<std::size_t>(n) < text.size()) {
    frame_fault_text(port.fault_counters(), text.data() + n, text.size() - static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

Result<NodeReport> run_node(const app::RobotProfile& robot, const NodeOptions& options, StopSignals& stop) {
  if (!stop.ok()) return Error{"node: " + stop.error()};
  // The profile, id and seed the node starts with: what a module image's provisioning record holds.
  auto provisioning = node_provisioning(robot, options.module, options.run_seed, options.cycle_timeout_us);
  if (!provisioning) return provisioning.error();
  StatusFile status;
  if (!options.status_file.empty()) {
    auto opened_status = StatusFile::open(options.status_file, "node " + std::to_string(options.module));
    if (!opened_status) return opened_status.error();
    status = std::move(opened_status.value());
  }
  auto node_port = Port::open(options.iface);
  if (!node_port) return Error{node_port.error()};
  auto joint_port = Port::open(options.iface);
  if (!joint_port) return Error{joint_port.error()};

  const app::RobotProfile& profile = provisioning->profile;
  const std::uint8_t id = provisioning->module;
  std::optional<Joint> joint;
  try {
    joint.emplace(joint_port.value(), id);
  } catch (const std::exception& e) {
    return Error{std::string("module ") + std::to_string(options.module) + ": " + e.what()};
  }
  hal::SteadyClock clock;
  const std::uint64_t seed = provisioning->node_seed;
  NodePort faulty_port(node_port.value(), clock,
                       hal::FrameFaults(options.frame_loss, options.jitter_us, options.faulty_types,
                                        seed ^ kFaultSeedMix));
  std::optional<hal::FileStorage> store;
  if (!options.image.empty()) store.emplace(options.image, app::kMaxImageSize<app::Cap>);
  Node node(faulty_port, *joint, clock, store ? &*store : nullptr);
  app::NodeInitError e = node.init(profile, id, seed);
  std::string moved_aside;
  if (e == app::NodeInitError::kOk && node.keeps_unusable_image()) {
    // An image the node could not use is never overwritten by a later save-rules.
    const std::string why = lockstep::restore_problem(node.restored(), *store);
    if (!options.fresh_image) {
      return Error{"node " + std::to_string(options.module) + ": the image " + options.image +
                   " cannot be used: " + why + "; it is kept and the node did not start. Use another --image, or "
                   "pass --fresh-image to move it aside and start with no rules"};
    }
    auto moved = lockstep::move_image_aside(options.image, lockstep::problem_suffix(node.restored()));
    if (!moved) return Error{"node " + std::to_string(options.module) + ": " + moved.error().message};
    moved_aside = *moved;
    std::fprintf(stderr, "node %d: the image %s could not be used (%s): moved to %s; starting with no rules\n",
                 options.module, options.image.c_str(), why.c_str(), moved_aside.c_str());
    e = node.init(profile, id, seed);
  }
  if (e != app::NodeInitError::kOk) {
    return Error{"module " + std::to_string(options.module) + ": " + app::to_string(e)};
  }
  if (!options.quiet) {
    std::fprintf(stderr, "node %d: module %d of %d on %s, seed %llu\n", options.module, options.module,
                 profile.modules, options.iface.c_str(), static_cast<unsigned long long>(options.run_seed));
  }
  if (store && node.restored().ok() && !options.quiet) {
    std::fprintf(stderr, "node %d: restored %u rules and %u samples from %s\n", options.module,
                 unsigned{node.restored().rules}, unsigned{node.restored().samples}, options.image.c_str());
  }

  // The node's own port hears every frame (the firmware counts what it cannot use), but only a few of them
  // can let it act or need an answer: SYNC, REWARD, a service request to it, the feeder's SENSOR when the wiring
  // reads it, and its joint's SENSOR (the joint socket). A third socket filtered to those in the kernel is what
  // the loop sleeps on, so that peers' SAMPLE and STATUS frames wait in the queue for the next wake instead of
  // waking the node one by one: inside user-mode Linux every wake costs several ~0.2 ms system calls
  // (docs/vcan.md). If a wake frame reaches this socket a moment before the node's port on another CPU, the
  // short poll while a decision is pending picks it up.
  auto wake_port = Port::open(options.iface);
  if (!wake_port) return Error{wake_port.error()};
  std::array<hal::CanFilter, 4> wake_filters{};
  std::uint8_t wake_count = 0;
  wake_filters[wake_count++] = {protocol::make_id(protocol::MessageType::kSync, protocol::kPlantNodeId),
                                protocol::kMaxStandardId};
  wake_filters[wake_count++] = {protocol::make_id(protocol::MessageType::kReward, protocol::kPlantNodeId),
                                protocol::kMaxStandardId};
  wake_filters[wake_count++] = {protocol::make_id(protocol::MessageType::kServiceRequest, id),
                                protocol::kMaxStandardId};
  const std::uint8_t neuron = static_cast<std::uint8_t>(options.module - 1);
  if (profile.needs_feeder_sensor(neuron)) {
    const auto feeder = static_cast<std::uint8_t>(app::RobotProfile::feeder(neuron) + 1);
    wake_filters[wake_count++] = {protocol::make_id(protocol::MessageType::kSensor, feeder),
                                  protocol::kMaxStandardId};
  }
  if (!wake_port.value().set_filters(wake_filters.data(), wake_count)) {
    return Error{"module " + std::to_string(options.module) + ": the CAN port refused the wake-up filters"};
  }

  const int wake_fd = wake_port.value().fd();
  const int joint_fd = joint_port.value().fd();
  unsigned ready = 1u;
  for (;;) {
    if ((ready & 1u) != 0) {
      protocol::CanFrame copy;
      while (wake_port.value().receive(copy)) {
      }
    }
    node.poll();
    const bool deciding = node.has_cycle() && !node.decided();
    if (status.enabled()) {
      status.set(node.cycle(), !node.has_cycle() ? "waiting_for_sync" : deciding ? "deciding" : "decided", {},
                 status_detail(node.counters(), faulty_port).data());
    }
    std::chrono::microseconds timeout = deciding ? kDecidingPoll : kIdlePoll;
    if (const std::optional<std::uint64_t> due = faulty_port.next_due_us()) {
      // A frame held back by the jitter: wake when it falls due (at once if it already has).
      const std::uint64_t now = clock.now_us();
      timeout = std::min(timeout, std::chrono::microseconds(*due > now ? static_cast<std::int64_t>(*due - now) : 0));
    }
    ready = wait_readable({wake_fd, joint_fd, stop.fd()}, timeout);
    if ((ready & 4u) != 0 && stop.requested()) break;
  }

  status.set(node.cycle(), "stopped", {}, status_detail(node.counters(), faulty_port).data());
  NodeReport report;
  report.counters = node.counters();
  report.frame_faults = faulty_port.fault_counters();
  report.stop_signal = stop.signal();
  if (!options.quiet) {
    const app::NodeCounters& c = report.counters;
    std::fprintf(stderr,
                 "node %d: stopped (signal %d) after %u cycles, %u decisions; malformed %u, unknown %u, late %u, "
                 "missing rewards %u, missing samples %u\n",
                 options.module, report.stop_signal, c.cycles, c.decisions, c.malformed_frames, c.unknown_frames,
                 c.late_frames, c.missing_rewards, c.missing_samples);
    if (faulty_port.any()) {
      const hal::FrameFaultCounters& f = report.frame_faults;
      std::fprintf(stderr,
                   "node %d: frame faults: %llu frames offered, %llu dropped (%.2f%%), %llu delayed (mean %.3f ms, "
                   "max %.3f ms)\n",
                   options.module, static_cast<unsigned long long>(f.offered),
                   static_cast<unsigned long long>(f.dropped),
                   f.offered > 0 ? 100.0 * static_cast<double>(f.dropped) / static_cast<double>(f.offered) : 0.0,
                   static_cast<unsigned long long>(f.delayed),
                   f.offered > f.dropped ? static_cast<double>(f.delay_sum_us) * 1e-3 /
                                               static_cast<double>(f.offered - f.dropped)
                                         : 0.0,
                   static_cast<double>(f.max_delay_us) * 1e-3);
    }
  }
  return report;
}

}  // namespace vertebra::sim::hil
