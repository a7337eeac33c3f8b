// Fault injection in the in-process run (docs/robustness.md): each fault is injected as stated, counted and
// reported, and the nodes re-wire around a dead module and take a revived one back. Seeded and deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/host/clocks.hpp"
#include "hal/host/in_process_bus.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/lockstep/run_faults.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

const nlohmann::json& module(const nlohmann::json& summary, int id) { return summary["module_stats"][id - 1]; }

// The column `name` of a CSV file's rows, as numbers.
std::vector<double> column(const std::string& path, const std::string& name) {
  const auto rows = read_csv(path);
  std::vector<double> out;
  if (rows.empty()) return out;
  std::size_t c = 0;
  while (c < rows[0].size() && rows[0][c] != name) ++c;
  if (c == rows[0].size()) return out;
  for (std::size_t r = 1; r < rows.size(); ++r) out.push_back(std::stod(rows[r][c]));
  return out;
}

TEST(Faults, AMiddleModuleDiesItsFollowerRewiresAndTakesItBackWhenRevived) {
  const std::string out = scratch_dir() + "/run";
  FaultOptions f;
  f.revives.push_back({3, 20.0});
  const nlohmann::json s = learn("snake6", 30.0, 4, out, {{3, 10.0}}, "", {}, f);
  ASSERT_FALSE(s.empty());
  // Module 4 lost module 3, wired to module 2, and back to module 3: two re-wirings, its role its own.
  EXPECT_EQ(module(s, 4)["peers_lost"], 1);
  EXPECT_EQ(module(s, 4)["peers_back"], 1);
  EXPECT_EQ(module(s, 4)["rewirings"], 2);
  EXPECT_EQ(module(s, 4)["role_changes"], 0);
  EXPECT_EQ(module(s, 4)["feeder_module"], 3);
  // Module 5 still follows module 4 throughout; module 2 never re-wires.
  EXPECT_EQ(module(s, 5)["rewirings"], 0);
  EXPECT_EQ(module(s, 2)["rewirings"], 0);
  // The revived module decides again: `decisions` counts the SAMPLE frames the plant heard from it, 10 s of
  // cycles before the kill and 10 s since it booted afresh (without the revival, 100).
  EXPECT_EQ(module(s, 3)["decisions"], 200);
  ASSERT_TRUE(s.contains("faults"));
  EXPECT_EQ(s["faults"]["kills"][0]["module"], 3);
  EXPECT_EQ(s["faults"]["revives"][0]["time_s"], 20.0);
  // The plant let the dead joint go limp: it logged the failure and the return.
  ASSERT_EQ(s["module_failures"].size(), 2u);
  EXPECT_EQ(s["module_failures"][0]["module"], 3);
}

TEST(Faults, WithoutARevivalTheFollowerStaysOnTheLivePredecessor) {
  const std::string out = scratch_dir() + "/run";
  const nlohmann::json s = learn("snake6", 15.0, 4, out, {{3, 5.0}}, "", {}, {});
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(module(s, 4)["feeder_module"], 2);
  EXPECT_EQ(module(s, 4)["rewirings"], 1);
  // While module 3 is dead, its joint is limp: the plant no longer drives it, so its target column stops
  // following the alphabet while module 2's goes on.
  const auto t = column(out + "/log.csv", "t");
  const auto target3 = column(out + "/log.csv", "j3_h_target");
  const auto target2 = column(out + "/log.csv", "j2_h_target");
  ASSERT_EQ(t.size(), target3.size());
  double moves3 = 0.0;
  double moves2 = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] < 6.0) continue;
    moves3 += std::fabs(target3[i] - target3[i - 1]);
    moves2 += std::fabs(target2[i] - target2[i - 1]);
  }
  EXPECT_EQ(moves3, 0.0);
  EXPECT_GT(moves2, 1.0);
}

TEST(Faults, ADeadHeadHandsTheHeadsRoleToTheNextModule) {
  const std::string out = scratch_dir() + "/run";
  FaultOptions f;
  f.revives.push_back({1, 20.0});
  const nlohmann::json s = learn("snake6", 30.0, 4, out, {{1, 10.0}}, "", {}, f);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(module(s, 2)["role_changes"], 2);  // took the role, gave it back
  EXPECT_EQ(module(s, 2)["plays_head"], false);
  EXPECT_EQ(module(s, 1)["plays_head"], true);
  EXPECT_EQ(module(s, 3)["rewirings"], 0) << "module 3 follows module 2 whatever role it plays";
  // While it played the head, module 2 kept the snake moving: the targets of joints 2..5 kept changing.
  const auto t = column(out + "/log.csv", "t");
  const auto target2 = column(out + "/log.csv", "j2_h_target");
  double moves = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] > 11.0 && t[i] < 19.0) moves += std::fabs(target2[i] - target2[i - 1]);
  }
  EXPECT_GT(moves, 5.0);
  // Without a revival it keeps the role.
  const nlohmann::json k = learn("snake6", 15.0, 4, scratch_dir("kept") + "/run", {{1, 5.0}}, "", {}, {});
  EXPECT_EQ(module(k, 2)["plays_head"], true);
  EXPECT_EQ(module(k, 2)["role_changes"], 1);
}

TEST(Faults, AStuckMotorHoldsItsAngleWhileItsNodeRuns) {
  const std::string out = scratch_dir() + "/run";
  FaultOptions f;
  f.sticks.push_back({3, 5.0, 0.4});
  const nlohmann::json s = learn("snake6", 15.0, 2, out, {}, "", {}, f);
  ASSERT_FALSE(s.empty());
  const auto t = column(out + "/log.csv", "t");
  const auto angle3 = column(out + "/log.csv", "j3_h");
  const auto angle2 = column(out + "/log.csv", "j2_h");
  double worst = 0.0;
  double lo2 = 1e9;
  double hi2 = -1e9;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 6.0) continue;
    worst = std::max(worst, std::fabs(angle3[i] - 0.4));
    lo2 = std::min(lo2, angle2[i]);
    hi2 = std::max(hi2, angle2[i]);
  }
  EXPECT_LT(worst, 0.1) << "the stuck joint stays at 0.4 rad";
  EXPECT_GT(hi2 - lo2, 1.0) << "its neighbour still swings";
  EXPECT_EQ(module(s, 3)["decisions"], 150) << "the node keeps deciding";
  // Its node notices, though: most of its decisions after the stick were not followed (joint_stall.hpp); the
  // other joints follow theirs.
  EXPECT_GT(module(s, 3)["joint_stalls"].get<int>(), 50) << module(s, 3);
  for (int m : {1, 2, 4, 5}) EXPECT_LE(module(s, m)["joint_stalls"].get<int>(), 2) << module(s, m);
  EXPECT_EQ(s["faults"]["stuck_cycles"], 100);
  // Without an angle it holds the one it had when it stuck.
  const std::string out2 = scratch_dir("here") + "/run";
  FaultOptions g;
  g.sticks.push_back({2, 5.0, std::nullopt});
  const nlohmann::json h = learn("snake6", 10.0, 2, out2, {}, "", {}, g);
  const double held = h["faults"]["motor_sticks"][0]["held_rad"][0];
  const auto a2 = column(out2 + "/log.csv", "j2_h");
  const auto t2 = column(out2 + "/log.csv", "t");
  for (std::size_t i = 0; i < t2.size(); ++i) {
    if (t2[i] > 6.0) {
      EXPECT_NEAR(a2[i], held, 0.1) << "t = " << t2[i];
    }
  }
}

TEST(Faults, SensorNoiseHasTheStatedStandardDeviation) {
  const LoadedConfig config = shipped("snake6");
  auto plant = create_plant(config.robot, profile_of(config), 1);
  ASSERT_TRUE(plant.ok());
  hal::InProcessBus bus;
  hal::InProcessPort& plant_port = bus.attach(4096);
  hal::InProcessPort& listener = bus.attach(4096);
  PlantNode<hal::InProcessPort> node(plant.value(), plant_port);
  PlantFaults faults({}, 0.05, 9);
  node.set_faults(&faults);
  double sum = 0.0;
  double sum_sq = 0.0;
  int n = 0;
  for (std::uint32_t k = 0; k < 400; ++k) {
    node.begin_cycle(k, k == 0, true);
    protocol::CanFrame f;
    while (listener.receive(f)) {
      protocol::Sensor s;
      if (protocol::classify(f.id).type != protocol::MessageType::kSensor || !protocol::decode(f, s).ok()) continue;
      const JointAngles a = plant.value().angles(s.node - 1);
      for (const double d : {protocol::raw_to_angle<double>(s.horizontal) - a.h,
                             protocol::raw_to_angle<double>(s.vertical) - a.v}) {
        sum += d;
        sum_sq += d * d;
        ++n;
      }
    }
  }
  ASSERT_EQ(n, 400 * 5 * 2);
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.004);
  EXPECT_NEAR(sd, 0.05, 0.0025);
  EXPECT_EQ(faults.summary()["sensor_noise"]["readings"], 4000);
  // Without noise the readings are the angles (to the wire's resolution).
  PlantFaults none({}, 0.0, 9);
  EXPECT_FALSE(none.any());
}

TEST(Faults, FrameLossDropsAboutTheStatedShareAndIsSeeded) {
  hal::ManualClock clock;
  auto share = [&](std::uint64_t seed, std::vector<bool>* pattern) {
    hal::InProcessBus bus;
    hal::InProcessPort& a = bus.attach(64);
    hal::InProcessPort& b = bus.attach(64);
    hal::InProcessPort& c = bus.attach(64);
    BusFaults faults(0.1, 0.0, seed, clock);
    faults.cover(b.index());
    bus.set_delivery_fault(&faults);
    hal::CanFrame f;
    f.id = 0x101;
    f.length = 1;
    int at_b = 0;
    int at_c = 0;
    for (int i = 0; i < 20000; ++i) {
      EXPECT_EQ(a.send(f), hal::SendStatus::kOk);
      hal::CanFrame got;
      const bool heard = b.receive(got);
      at_b += heard ? 1 : 0;
      if (pattern != nullptr && i < 200) pattern->push_back(heard);
      while (c.receive(got)) ++at_c;
    }
    EXPECT_EQ(at_c, 20000) << "an endpoint not covered loses nothing";
    EXPECT_EQ(faults.offered(), 20000u);
    EXPECT_EQ(faults.dropped(), static_cast<std::uint64_t>(20000 - at_b));
    EXPECT_EQ(bus.stats().fault_drops, faults.dropped());
    return 1.0 - at_b / 20000.0;
  };
  std::vector<bool> one;
  std::vector<bool> again;
  std::vector<bool> other;
  EXPECT_NEAR(share(1, &one), 0.1, 0.01);
  share(1, &again);
  share(2, &other);
  EXPECT_EQ(one, again);
  EXPECT_NE(one, other);
}

TEST(Faults, JitterDelaysEachCopyWithinItsBound) {
  hal::ManualClock clock;
  hal::InProcessBus bus;
  hal::InProcessPort& a = bus.attach(4096);
  hal::InProcessPort& b = bus.attach(4096);
  BusFaults faults(0.0, 0.01, 3, clock);
  faults.cover(b.index());
  bus.set_delivery_fault(&faults);
  std::vector<std::uint64_t> sent_at;
  hal::CanFrame f;
  f.id = 0x101;
  f.length = 2;
  std::vector<std::uint64_t> delays;
  for (std::uint16_t i = 0; i < 1000; ++i) {
    f.data[0] = static_cast<std::uint8_t>(i & 0xFF);
    f.data[1] = static_cast<std::uint8_t>(i >> 8);
    sent_at.push_back(clock.now_us());
    ASSERT_EQ(a.send(f), hal::SendStatus::kOk);
    for (int step = 0; step < 20; ++step) {
      clock.advance_us(1000);
      bus.release(clock.now_us());
      hal::CanFrame got;
      while (b.receive(got)) {
        const std::size_t j = got.data[0] | (static_cast<std::size_t>(got.data[1]) << 8);
        delays.push_back(clock.now_us() - sent_at.at(j));
      }
    }
  }
  ASSERT_EQ(delays.size(), 1000u) << "every copy arrives";
  double mean = 0.0;
  for (const std::uint64_t d : delays) {
    EXPECT_LE(d, 11000u);  // at most the jitter, plus the 1 ms the test's clock steps by
    mean += static_cast<double>(d);
  }
  mean /= 1000.0;
  EXPECT_NEAR(mean, 5500.0, 600.0);  // uniform in [0, 10 ms], seen at the next whole millisecond
  EXPECT_LE(faults.max_delay_us(), 10000u);
  EXPECT_EQ(bus.delayed(), 0u);
}

TEST(Faults, ALossyJitteryRunFinishesAndReportsWhatWasInjected) {
  const std::string out = scratch_dir() + "/run";
  FaultOptions f;
  f.frame_loss = 0.05;
  f.jitter_s = 0.01;
  f.sensor_noise_sd = 0.02;
  const nlohmann::json s = learn("snake6", 20.0, 3, out, {}, "", {}, f);
  ASSERT_FALSE(s.empty());
  const nlohmann::json& bus = s["faults"]["bus"];
  EXPECT_NEAR(bus["dropped_share"].get<double>(), 0.05, 0.01);
  EXPECT_LE(bus["max_delay_s"].get<double>(), 0.01);
  EXPECT_GT(bus["deliveries_delayed"].get<int>(), 0);
  EXPECT_NEAR(s["faults"]["sensor_noise"]["measured_sd_rad"].get<double>(), 0.02, 0.002);
  int implied = 0;
  int missing = 0;
  for (const auto& m : s["module_stats"]) {
    implied += m["implied_syncs"].get<int>();
    missing += m["missing_samples"].get<int>();
  }
  EXPECT_GT(implied, 0) << "some SYNCs were lost and opened by their REWARD";
  EXPECT_GT(missing, 0);
  // The same seed gives the same run.
  const std::string again = scratch_dir("again") + "/run";
  learn("snake6", 20.0, 3, again, {}, "", {}, f);
  EXPECT_EQ(read_file(out + "/learning.csv"), read_file(again + "/learning.csv"));
}

// --faulty-frames narrows the loss to some message types: with only REWARD frames lost, no SYNC is implied and
// no sample goes missing, but horizons are gapped; the summary names the types.
TEST(Faults, LossCanBeNarrowedToSomeMessageTypes) {
  auto types = parse_frame_types("reward");
  ASSERT_TRUE(types.ok()) << types.error().message;
  EXPECT_EQ(frame_type_names(*types), (std::vector<std::string>{"reward"}));
  auto two = parse_frame_types("sample,status");
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(frame_type_names(*two), (std::vector<std::string>{"sample", "status"}));
  auto bad = parse_frame_types("reward,samples");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("\"samples\" is not a message type"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(parse_frame_types("").ok());

  const std::string out = scratch_dir() + "/run";
  FaultOptions f;
  f.frame_loss = 0.2;
  f.faulty_types = *types;
  const nlohmann::json s = learn("snake6", 20.0, 3, out, {}, "", {}, f);
  ASSERT_FALSE(s.empty());
  const nlohmann::json& bus = s["faults"]["bus"];
  EXPECT_EQ(bus["frame_types"], nlohmann::json::array({"reward"}));
  EXPECT_NEAR(bus["dropped_share"].get<double>(), 0.2, 0.03);  // of the REWARD deliveries
  int implied = 0;
  int missing = 0;
  int gapped = 0;
  for (const auto& m : s["module_stats"]) {
    implied += m["implied_syncs"].get<int>();
    missing += m["missing_samples"].get<int>();
    gapped += m["gapped_horizons"].get<int>();
  }
  EXPECT_EQ(implied, 0);
  EXPECT_EQ(missing, 0);
  EXPECT_GT(gapped, 0);
}

TEST(Faults, BadFaultsAreRefusedNamingTheProblem) {
  const LoadedConfig config = shipped("snake6");
  const app::RobotProfile profile = profile_of(config);
  const struct {
    FaultOptions faults;
    std::vector<ModuleKill> kills;
    std::string mention;
  } cases[] = {
      {{{{3, 5.0}}, {}, 0.0, 0.0, 0.0}, {}, "--revive 3@5: module 3 is not stopped before then"},
      {{{{3, 5.0}}, {}, 0.0, 0.0, 0.0}, {{3, 6.0}}, "--revive 3@5"},
      {{{{7, 5.0}}, {}, 0.0, 0.0, 0.0}, {{3, 1.0}}, "the robot has modules 1..5"},
      {{{}, {{9, 1.0, std::nullopt}}, 0.0, 0.0, 0.0}, {}, "--stick 9@1"},
      {{{}, {}, 1.0, 0.0, 0.0}, {}, "--frame-loss 1: a probability in [0, 1)"},
      {{{}, {}, 0.0, 0.2, 0.0}, {}, "--jitter 0.2: seconds in [0, 0.1)"},
      {{{}, {}, 0.0, 0.0, -0.1}, {}, "--sensor-noise -0.1"},
  };
  for (const auto& c : cases) {
    LearnOptions options;
    options.seconds = 1.0;
    options.out = scratch_dir("bad") + "/run";
    options.kills = c.kills;
    options.faults = c.faults;
    auto r = run_learn(config, profile, options);
    ASSERT_FALSE(r.ok()) << c.mention;
    EXPECT_NE(r.error().message.find(c.mention), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
