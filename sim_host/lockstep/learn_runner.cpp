#include "sim_host/lockstep/learn_runner.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>

#include "firmware/app/module_node.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/file_storage.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "sim_host/lockstep/decision_log.hpp"
#include "sim_host/lockstep/image_files.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/lockstep/run_report.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/run_dir.hpp"

namespace vertebra::sim::lockstep {

std::uint64_t module_seed(std::uint64_t seed, int module) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(module + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string image_path(const std::string& dir, int module) {
  return (std::filesystem::path(dir) / ("module_" + std::to_string(module) + ".image")).string();
}

namespace {

using Port = hal::InProcessPort;
using Joint = hal::SimulatedJointIo<Port>;
using Node = app::ModuleNode<Port, Joint, hal::ManualClock, hal::FileStorage>;

constexpr std::size_t kNodeQueue = 512;

struct Module {
  std::unique_ptr<hal::FileStorage> store;  // the learner image's file, with LearnOptions::images
  Port* joint_port = nullptr;
  Port* port = nullptr;
  std::unique_ptr<Joint> joint;
  std::unique_ptr<Node> node;
  bool running = true;  // false while stopped (--kill, until a revive: run_faults.hpp)
  std::string restore_error;  // why the image in the folder could not be used ("" when it could, or was none)
  std::string moved_aside;    // where that image went (LearnOptions::fresh_images)
};

std::uint64_t to_us(double s) { return static_cast<std::uint64_t>(std::llround(s * 1e6)); }

// What a node made of its image at start (its init() result: exactly what is in its learner), and what the
// runner did with an unusable file. No frame carries it (run_report.hpp, ImageStart).
ImageStart image_start(const Module& m) {
  const app::ImageResult& r = m.node->restored();
  ImageStart s;
  s.file = m.store->path();
  s.restored = r.ok();
  s.restored_rules = r.ok() ? r.rules : 0;
  s.restored_samples = r.ok() ? r.samples : 0;
  s.restore_error = m.restore_error;
  s.moved_aside = m.moved_aside;
  return s;
}
}  // namespace

Result<nlohmann::json> run_learn(const LoadedConfig& config, const app::RobotProfile& profile,
                                 const LearnOptions& options) {
  // A kill that names no module of this robot would silently inject nothing.
  for (const ModuleKill& k : options.kills) {
    if (k.module < 1 || k.module > profile.modules || !std::isfinite(k.time_s) || k.time_s < 0.0) {
      return Error{"kill " + std::to_string(k.module) + "@" + std::to_string(k.time_s) + ": the robot has modules 1.." +
                   std::to_string(profile.modules) + " and the time must be a non-negative number of seconds"};
    }
  }
  if (auto f = check_faults(options.faults, options.kills, profile.modules, config.robot.control.period); !f) {
    return f.error();
  }
  Result<Plant> created = create_plant(config.robot, profile, options.seed);
  if (!created) return created.error();
  Plant plant = std::move(created.value());
  plant.set_mission(options.mission);

  hal::InProcessBus bus;
  hal::ManualClock clock;
  Port& plant_port = bus.attach(kNodeQueue);
  PlantNode<Port> plant_node(plant, plant_port);
  PlantFaults plant_faults(options.faults.sticks, options.faults.sensor_noise_sd, options.seed);
  BusFaults bus_faults(options.faults.frame_loss, options.faults.jitter_s, options.seed, clock,
                       options.faults.faulty_types);
  if (plant_faults.any()) plant_node.set_faults(&plant_faults);
  if (!options.images.empty()) {
    // Checked now, so that images that could not be saved fail the run before it starts.
    if (auto w = check_writable_dir(options.images, "--images"); !w) return w.error();
  }
  std::vector<Module> modules(profile.modules);
  std::string refused;  // the images the run will not touch, one line each
  for (int j = 0; j < profile.modules; ++j) {
    const auto id = static_cast<std::uint8_t>(j + 1);
    Module& m = modules[static_cast<std::size_t>(j)];
    if (!options.images.empty()) {
      m.store = std::make_unique<hal::FileStorage>(image_path(options.images, id), app::kMaxImageSize<app::Cap>);
    }
    m.joint_port = &bus.attach(16);
    m.joint = std::make_unique<Joint>(*m.joint_port, id);
    m.port = &bus.attach(kNodeQueue);
    bus_faults.cover(m.port->index());
    m.node = std::make_unique<Node>(*m.port, *m.joint, clock, m.store.get());
    app::NodeInitError e = m.node->init(profile, id, module_seed(options.seed, id));
    if (e == app::NodeInitError::kOk && m.node->keeps_unusable_image()) {
      // An image the module could not use is never overwritten: refuse, or move it aside and start afresh.
      m.restore_error = restore_problem(m.node->restored(), *m.store);
      if (!options.fresh_images) {
        refused += "\n  module " + std::to_string(id) + ": " + m.store->path() + ": " + m.restore_error;
      } else {
        auto moved = move_image_aside(m.store->path(), problem_suffix(m.node->restored()));
        if (!moved) return moved.error();
        m.moved_aside = *moved;
        std::fprintf(stderr, "module %d: its image %s could not be used (%s): moved to %s; it starts with no rules\n",
                     id, m.store->path().c_str(), m.restore_error.c_str(), m.moved_aside.c_str());
        e = m.node->init(profile, id, module_seed(options.seed, id));  // now with no image
      }
    }
    if (e != app::NodeInitError::kOk) {
      return Error{"module " + std::to_string(id) + " refused its profile (error " +
                   std::to_string(static_cast<int>(e)) + ": " + app::to_string(e) + ")"};
    }
  }
  if (bus_faults.any()) bus.set_delivery_fault(&bus_faults);
  if (!refused.empty()) {
    return Error{"--images " + options.images + ": these learner images cannot be used, and are kept:" + refused +
                 "\nNothing was run or written. Use another --images folder, or pass --fresh-images to move them "
                 "aside (module_<i>.image.<why>) and start those modules with no rules"};
  }

  if (options.before_writing) {
    if (auto ready = options.before_writing(); !ready) return ready.error();
  }
  auto staged = StagedRun::begin(options.out);
  if (!staged) return staged.error();
  const std::string& out = staged->dir();
  const double period = config.robot.control.period;
  const auto cycles = static_cast<std::uint32_t>(std::llround(options.seconds / period));
  auto files = RunFiles::open(out, config, profile, plant, options.trajectory, options.progress, cycles);
  if (!files) return files.error();
  auto decisions = DecisionLog::open(out, profile.modules);
  if (!decisions) return decisions.error();

  const std::uint64_t timeout_us = to_us(options.plant_timeout_s);
  const std::uint64_t poll_us = std::max<std::uint64_t>(1, to_us(options.poll_step_s));
  const auto alive = [](const Module& m) { return m.running; };
  std::vector<std::string> deciding(modules.size());
  files->begin_cycles();
  if (options.observer != nullptr) options.observer->started(plant, options.mission);
  for (std::uint32_t k = 0; k < cycles; ++k) {
    clock.set_us(to_us(plant.time()));
    for (std::size_t j = 0; j < modules.size(); ++j) {
      Module& m = modules[j];
      const bool runs = node_runs(static_cast<int>(j + 1), plant.time(), options.kills, options.faults.revives);
      if (runs && !m.running) {
        // Revived: it boots afresh, its receive queues empty (what queued while it was stopped is gone).
        hal::CanFrame stale;
        while (m.port->receive(stale) || m.joint_port->receive(stale)) {
        }
        const auto id = static_cast<std::uint8_t>(j + 1);
        m.joint = std::make_unique<Joint>(*m.joint_port, id);
        m.node = std::make_unique<Node>(*m.port, *m.joint, clock, m.store.get());
        if (m.node->init(profile, id, module_seed(options.seed, id)) != app::NodeInitError::kOk) {
          return Error{"module " + std::to_string(id) + " refused its profile when it was revived"};
        }
      }
      m.running = runs;
    }
    plant_node.begin_cycle(k, k == 0, true);
    const std::uint64_t start = clock.now_us();
    for (;;) {
      bus.release(clock.now_us());
      for (Module& m : modules) {
        if (alive(m)) m.node->poll();
      }
      if (plant_node.absorb()) break;
      if (clock.now_us() - start >= timeout_us) break;
      clock.advance_us(poll_us);
    }
    const CycleResult c = plant_node.end_cycle();
    files->cycle(c, plant_node.views());
    // The rule that decided each module's output in this period, read from the node (no frame carries it): only
    // where the node acted in cycle k and the plant heard its SAMPLE, so "random" matches learning.csv.
    for (std::size_t j = 0; j < modules.size(); ++j) {
      const Node& n = *modules[j].node;
      const bool heard = plant_node.views()[j].sample_in && n.decided() && n.cycle() == k;
      deciding[j] = heard ? decision_text(n.last_decision(), n.learner().reward_scale()) : std::string(kNoDecision);
    }
    decisions->row(c.step.time, deciding);
    if (options.observer != nullptr) {
      options.observer->decisions(deciding);
      options.observer->cycle(plant, c, plant_node.views());
    }
  }
  files->cycles_done();

  // The cycles' traffic only: the rule transfer below adds its own frames.
  const hal::BusStats cycle_stats = bus.stats();

  // Each module's rules, counters and image come over the bus, through a service client of its own, as in the
  // SocketCAN run; a node stopped by --kill is no longer polled, so it answers nothing.
  Port& client = bus.attach(kNodeQueue);
  const hal::CanFilter responses{protocol::type_filter_id(protocol::MessageType::kServiceResponse),
                                 protocol::kFunctionMask};
  if (!client.set_filters(&responses, 1)) return Error{"the service client's CAN port refused its filter"};
  ReadoutPlan plan;
  if (!options.images.empty()) {
    plan.save_images = true;
    plan.images_dir = options.images;
    for (const Module& m : modules) plan.image_starts.push_back(image_start(m));
    plan.save_skipped = [&](int id) {
      return alive(modules[static_cast<std::size_t>(id - 1)])
                 ? std::string()
                 : std::string("the module's node was stopped (--kill); its image is left as it was");
    };
    plan.storage_error = [&](int id) { return modules[static_cast<std::size_t>(id - 1)].store->last_error(); };
  }
  const auto wait_for = [&](int id) {
    Module& m = modules[static_cast<std::size_t>(id - 1)];
    return [&m, &client, polled = alive(m)](protocol::CanFrame& frame) {
      if (polled) m.node->poll();
      return client.receive(frame);
    };
  };
  ModuleReadout readout = read_out_modules(client, plant_node, plan, wait_for, [](const char*, int) {});
  // The liveness and lost-frame counters are read off the nodes, exact at the run's end, in place of the
  // STATUS pages' values (run_report.hpp, kNodeReadCounters).
  for (ModuleReport& report : readout.modules) {
    const Node& n = *modules[static_cast<std::size_t>(report.module - 1)].node;
    const app::NodeCounters& nc = n.counters();
    for (const NodeReadCounter& c : kNodeReadCounters) report.stats[c.key] = nc.*c.counter;
    report.stats[kNodeReadWiring[0]] = n.feeder() + 1;
    report.stats[kNodeReadWiring[1]] = n.role() == 0;
  }

  const RunFacts facts{"in-process", cycles, options.command_line};
  Result<void> reported = files->report(facts, plant_node.failures(), cycle_stats, plan, readout);
  if (!reported) return reported.error();
  Result<void> decided = decisions->finish();
  if (!decided) return decided.error();
  if (!options.kills.empty() || options.faults.any()) {
    files->summary()["faults"] = faults_summary(options.faults, options.kills, bus_faults, plant_faults);
  }
  Result<nlohmann::json> summary = files->finish();
  if (!summary) return summary.error();
  if (auto committed = staged->commit(); !committed) return committed.error();
  return summary;
}

}  // namespace vertebra::sim::lockstep
