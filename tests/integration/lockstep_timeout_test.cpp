// The lockstep timeout: a module that stops answering is marked failed by the plant in the first cycle it
// misses (the plant waits plant_timeout_s for its MOTOR, then goes on without it), its joint goes limp, the run
// finishes with the other modules, and summary.json lists the failure. A module that speaks again is taken back.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "firmware/app/module_node.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/plant.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

using Port = hal::InProcessPort;
using Joint = hal::SimulatedJointIo<Port>;
using Node = app::ModuleNode<Port, Joint, hal::ManualClock>;

constexpr double kKillAt = 4.05;  // s, between two cycle starts so the first cycle missed is unambiguous

TEST(LockstepTimeout, AKilledModuleIsMarkedFailedAndTheRunFinishes) {
  const std::string dir = scratch_dir();
  const nlohmann::json summary = learn("snake6", 10.0, 3, dir, {{3, kKillAt}});
  ASSERT_TRUE(summary.contains("module_failures")) << summary.dump(2);
  const double period = summary.at("control_period_s").get<double>();

  const nlohmann::json& failures = summary["module_failures"];
  ASSERT_EQ(failures.size(), 1u) << failures.dump();
  EXPECT_EQ(failures[0]["module"], 3);
  EXPECT_EQ(failures[0]["recovered"], false);
  const double t = failures[0]["time_s"].get<double>();
  EXPECT_GE(t, kKillAt - 1e-9);
  EXPECT_LT(t, kKillAt + period) << "the plant noticed the silence only after more than a period";
  EXPECT_EQ(failures[0]["cycle"].get<long>(), std::lround(std::ceil(kKillAt / period)));

  // The file says the same.
  const nlohmann::json written = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(written["module_failures"], failures);

  // The run went on to the end with the other four modules.
  const auto rows = read_csv(dir + "/learning.csv");
  EXPECT_EQ(rows.size(), 1u + 100u);
  const nlohmann::json& stats = summary["module_stats"];
  ASSERT_EQ(stats.size(), 5u);
  for (const nlohmann::json& m : stats) {
    const int id = m["module"].get<int>();
    EXPECT_EQ(m["decisions"].get<long>(), id == 3 ? 41 : 100) << "module " << id;
  }
}

TEST(LockstepTimeout, TheFailedJointHoldsNoNewTargets) {
  const std::string dir = scratch_dir();
  learn("snake6", 8.0, 5, dir, {{2, kKillAt}});
  const auto rows = read_csv(dir + "/log.csv");
  ASSERT_GT(rows.size(), 80u);
  const auto& header = rows[0];
  const auto column = [&header](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t t = column("t");
  const std::size_t dead = column("j2_h_target");
  const std::size_t alive = column("j4_h_target");
  std::set<std::string> dead_after, alive_after;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (std::stod(rows[r][t]) <= kKillAt + 0.1) continue;
    dead_after.insert(rows[r][dead]);
    alive_after.insert(rows[r][alive]);
  }
  EXPECT_EQ(dead_after.size(), 1u) << "module 2's joint got targets after it died";
  EXPECT_GT(alive_after.size(), 1u);
}

// The plant node itself, over a bus with four of the five nodes of a snake: module 3 is silent.
struct Robot {
  explicit Robot(Plant& plant) : plant_port(bus.attach(1024)), plant_node(plant, plant_port) {}

  void add_node(const app::RobotProfile& profile, std::uint8_t id) {
    joints[id] = std::make_unique<Joint>(bus.attach(16), id);
    nodes[id] = std::make_unique<Node>(bus.attach(1024), *joints[id], clock);
    ASSERT_EQ(nodes[id]->init(profile, id, 100 + id), app::NodeInitError::kOk);
  }

  // One lockstep cycle: poll every node until all MOTORs are in or `timeout_us` of simulated time passed.
  CycleResult cycle(std::uint32_t k, std::uint64_t timeout_us, std::uint64_t* waited_us = nullptr) {
    plant_node.begin_cycle(k, k == 0, true);
    const std::uint64_t start = clock.now_us();
    for (;;) {
      for (auto& n : nodes) {
        if (n) n->poll();
      }
      if (plant_node.absorb() || clock.now_us() - start >= timeout_us) break;
      clock.advance_us(1000);
    }
    if (waited_us != nullptr) *waited_us = clock.now_us() - start;
    return plant_node.end_cycle();
  }

  hal::InProcessBus bus;
  hal::ManualClock clock;
  Port& plant_port;
  PlantNode<Port> plant_node;
  std::array<std::unique_ptr<Joint>, 6> joints;
  std::array<std::unique_ptr<Node>, 6> nodes;
};

TEST(LockstepTimeout, ASilentModuleGoesLimpAndIsTakenBackWhenItSpeaks) {
  const LoadedConfig config = shipped("snake6");
  const app::RobotProfile profile = profile_of(config);
  auto created = Plant::create(config.robot, 1);
  ASSERT_TRUE(created.ok());
  Plant plant = std::move(created.value());
  Robot robot(plant);
  for (std::uint8_t id : {1, 2, 4, 5}) robot.add_node(profile, id);
  const std::uint64_t timeout = 50000;

  std::uint64_t waited = 0;
  CycleResult c = robot.cycle(0, timeout, &waited);
  EXPECT_EQ(waited, timeout) << "the plant must wait the whole timeout for the silent module, and no longer";
  EXPECT_EQ(c.motors, 4);
  ASSERT_EQ(robot.plant_node.failures().size(), 1u);
  EXPECT_EQ(robot.plant_node.failures()[0].module, 3);
  EXPECT_EQ(robot.plant_node.failures()[0].cycle, 0u);
  EXPECT_FALSE(robot.plant_node.failures()[0].recovered);
  EXPECT_TRUE(robot.plant_node.views()[2].failed);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(plant.limp(j), j == 2) << "joint " << j;

  // A failed module is not waited for again: the next cycles close as soon as the live ones answered.
  for (std::uint32_t k = 1; k < 5; ++k) {
    c = robot.cycle(k, timeout, &waited);
    EXPECT_LT(waited, timeout) << "cycle " << k;
    EXPECT_EQ(c.motors, 4);
    EXPECT_TRUE(plant.limp(2));
  }
  EXPECT_EQ(robot.plant_node.failures().size(), 1u);

  // Module 3 boots and answers: taken back, its joint driven again.
  robot.add_node(profile, 3);
  c = robot.cycle(5, timeout, &waited);
  EXPECT_EQ(c.motors, 5);
  ASSERT_EQ(robot.plant_node.failures().size(), 2u);
  EXPECT_EQ(robot.plant_node.failures()[1].module, 3);
  EXPECT_TRUE(robot.plant_node.failures()[1].recovered);
  EXPECT_FALSE(robot.plant_node.views()[2].failed);
  EXPECT_FALSE(plant.limp(2));
}

TEST(LockstepTimeout, ALimpMotorFrameMakesTheJointLimp) {
  const LoadedConfig config = shipped("snake6");
  auto created = Plant::create(config.robot, 1);
  ASSERT_TRUE(created.ok());
  Plant plant = std::move(created.value());
  hal::InProcessBus bus;
  Port& plant_port = bus.attach(256);
  PlantNode<Port> node(plant, plant_port);
  Port& modules = bus.attach(256);
  node.begin_cycle(0, true, true);
  for (std::uint8_t id = 1; id <= 5; ++id) {
    protocol::CanFrame f;
    ASSERT_TRUE(protocol::encode(protocol::Motor{id, 0, 1000, 0, id == 4}, f).ok());
    modules.send(f);
  }
  // A MOTOR of another cycle is late and does not count.
  protocol::CanFrame late;
  ASSERT_TRUE(protocol::encode(protocol::Motor{2, 7, 1000, 0, false}, late).ok());
  modules.send(late);
  EXPECT_TRUE(node.absorb());
  const CycleResult c = node.end_cycle();
  EXPECT_EQ(c.motors, 5);
  EXPECT_EQ(node.counters().late_frames, 1u);
  EXPECT_TRUE(node.failures().empty());
  for (int j = 0; j < 5; ++j) EXPECT_EQ(plant.limp(j), j == 3) << "joint " << j;
  EXPECT_NEAR(plant.targets(0).h, 0.1, 1e-9);
}

TEST(LockstepTimeout, AKillOfNoModuleIsRefused) {
  const LoadedConfig config = shipped("snake6");
  for (const ModuleKill kill : {ModuleKill{0, 1.0}, ModuleKill{6, 1.0}, ModuleKill{2, -1.0}}) {
    LearnOptions options;
    options.seconds = 1.0;
    options.out = scratch_dir();
    options.kills = {kill};
    auto summary = run_learn(config, profile_of(config), options);
    ASSERT_FALSE(summary.ok()) << "kill " << kill.module << "@" << kill.time_s;
    EXPECT_NE(summary.error().message.find("kill " + std::to_string(kill.module)), std::string::npos)
        << summary.error().message;
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
