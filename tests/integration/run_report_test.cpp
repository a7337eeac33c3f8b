// The one report path of both runners (sim_host/lockstep/run_report.hpp): every module's counters in
// summary.json come from the frames the plant node hears (the STATUS summaries and error pages, the SAMPLEs),
// not from the firmware objects. Here a lockstep run over the in-process bus, with frames that the nodes must
// count (unknown identifiers, malformed frames, a module silent for three cycles), checks that those figures
// are the nodes' own counters once they have stopped changing for a rotation of the error pages; and a run
// through run_learn checks that every module entry has the same keys whatever the run's length (the same
// keys the SocketCAN run writes: tests/hil checks the two modes against each other).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "firmware/app/module_node.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/lockstep/run_report.hpp"
#include "sim_host/plant.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

using Port = hal::InProcessPort;
using Joint = hal::SimulatedJointIo<Port>;
using Node = app::ModuleNode<Port, Joint, hal::ManualClock>;

// The counter keys of every module_stats entry (with `module`, and `rule_table_size` and `laws` or
// `rules_error`, which the rule readout adds).
const std::set<std::string> kCounterKeys = {
    "common_rules",   "specific_rules",  "failed",           "decisions",       "random_decisions",
    "malformed_frames", "unknown_frames", "receive_overruns", "missing_rewards", "missing_samples",
    "table_overflows", "send_failures",  "storage_errors",   "late_frames",     "peers_lost",
    "peers_back",      "rewirings",      "feeder_module",    "plays_head",      "role_changes",
    "role_refusals",   "joint_stalls",   "implied_syncs",  "missing_sensors",  "estimated_phases", "mended_samples",
    "mended_rewards",  "gapped_horizons"};

std::set<std::string> keys_of(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (auto it = object.begin(); it != object.end(); ++it) keys.insert(it.key());
  return keys;
}

TEST(RunReport, TheCountersFromTheFramesAreTheNodesOwn) {
  const LoadedConfig config = shipped("snake6");
  const app::RobotProfile profile = profile_of(config);
  auto created = Plant::create(config.robot, 3);
  ASSERT_TRUE(created.ok());
  Plant plant = std::move(created.value());
  hal::InProcessBus bus;
  hal::ManualClock clock;
  PlantNode<Port> plant_node(plant, bus.attach(1024));
  std::array<Port*, 5> ports{};
  std::array<std::unique_ptr<Joint>, 5> joints;
  std::array<std::unique_ptr<Node>, 5> nodes;
  for (std::uint8_t id = 1; id <= 5; ++id) {
    const std::size_t j = id - 1u;
    joints[j] = std::make_unique<Joint>(bus.attach(16), id);
    ports[j] = &bus.attach(1024);
    nodes[j] = std::make_unique<Node>(*ports[j], *joints[j], clock);
    ASSERT_EQ(nodes[j]->init(profile, id, module_seed(3, id)), app::NodeInitError::kOk);
  }
  Port& noise = bus.attach(16);
  protocol::CanFrame unknown;
  unknown.id = 0x03F;  // function code 0: outside the message set
  unknown.length = 1;
  protocol::CanFrame short_reward;
  short_reward.id = protocol::make_id(protocol::MessageType::kReward, protocol::kPlantNodeId);  // too short to decode
  short_reward.length = 1;

  // 140 cycles: every disturbance is over by cycle 16, and the seven error pages go out twice, the second time
  // at cycles 70 (frames) to 130 (mended frames).
  constexpr std::uint32_t kCycles = 140;
  for (std::uint32_t k = 0; k < kCycles; ++k) {
    clock.set_us(static_cast<std::uint64_t>(std::llround(plant.time() * 1e6)));
    plant_node.begin_cycle(k, k == 0, true);
    if (k >= 5 && k < 8) {
      ASSERT_EQ(noise.send(unknown), hal::SendStatus::kOk);
      ASSERT_EQ(noise.send(short_reward), hal::SendStatus::kOk);
    }
    const std::uint64_t start = clock.now_us();
    for (;;) {
      for (std::size_t j = 0; j < nodes.size(); ++j) {
        if (j != 2 || k < 12 || k > 14) nodes[j]->poll();  // module 3 is silent in cycles 12 to 14
      }
      if (plant_node.absorb() || clock.now_us() - start >= 50000) break;
      clock.advance_us(1000);
    }
    plant_node.end_cycle();
  }
  ASSERT_EQ(plant_node.failures().size(), 2u) << "module 3 should have failed once and come back";

  long unknown_sum = 0;
  long malformed_sum = 0;
  long missing_samples_sum = 0;
  long peers_lost_sum = 0;
  long rewirings_sum = 0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const Node& n = *nodes[j];
    const app::NodeCounters& nc = n.counters();
    const nlohmann::json c = module_counters(plant_node.views()[j], plant_node.heard()[j]);
    SCOPED_TRACE("module " + std::to_string(j + 1) + ": " + c.dump());
    EXPECT_EQ(keys_of(c), kCounterKeys);
    EXPECT_EQ(c["common_rules"], n.common_rules());
    EXPECT_EQ(c["specific_rules"], n.specific_rules());
    EXPECT_EQ(c["failed"], false);
    EXPECT_EQ(c["decisions"], nc.decisions);
    EXPECT_EQ(c["random_decisions"], nc.random_decisions);
    EXPECT_EQ(c["malformed_frames"], nc.malformed_frames);
    EXPECT_EQ(c["unknown_frames"], nc.unknown_frames);
    EXPECT_EQ(c["receive_overruns"], ports[j]->counters().receive_overruns);
    EXPECT_EQ(c["missing_rewards"], nc.missing_rewards);
    EXPECT_EQ(c["missing_samples"], nc.missing_samples);
    EXPECT_EQ(c["table_overflows"],
              n.learner().counters().table_full_evictions + n.learner().counters().table_full_rejections);
    EXPECT_EQ(c["send_failures"], nc.send_failures);
    EXPECT_EQ(c["storage_errors"], nc.storage_errors);
    EXPECT_EQ(c["late_frames"], nc.late_frames);
    EXPECT_EQ(c["peers_lost"], nc.peers_lost);
    EXPECT_EQ(c["peers_back"], nc.peers_back);
    EXPECT_EQ(c["rewirings"], nc.rewirings);
    EXPECT_EQ(c["feeder_module"], n.feeder() + 1);
    EXPECT_EQ(c["plays_head"], n.role() == 0);
    EXPECT_EQ(c["role_changes"], nc.role_changes);
    EXPECT_EQ(c["role_refusals"], nc.role_refusals);
    EXPECT_EQ(c["joint_stalls"], nc.joint_stalls);
    EXPECT_EQ(c["implied_syncs"], nc.implied_syncs);
    EXPECT_EQ(c["missing_sensors"], nc.missing_sensors);
    EXPECT_EQ(c["estimated_phases"], nc.estimated_phases);
    EXPECT_EQ(c["mended_samples"], nc.mended_samples);
    EXPECT_EQ(c["mended_rewards"], nc.mended_rewards);
    EXPECT_EQ(c["gapped_horizons"], nc.gapped_horizons);
    peers_lost_sum += c["peers_lost"].get<long>();
    rewirings_sum += c["rewirings"].get<long>();
    unknown_sum += c["unknown_frames"].get<long>();
    malformed_sum += c["malformed_frames"].get<long>();
    missing_samples_sum += c["missing_samples"].get<long>();
  }
  // The disturbances were counted, so the comparison above compared something.
  EXPECT_EQ(unknown_sum, 5 * 3);
  EXPECT_EQ(malformed_sum, 5 * 3);
  EXPECT_GT(missing_samples_sum, 0);
  EXPECT_EQ(peers_lost_sum, 4) << "every other module took module 3 for dead once";
  EXPECT_GT(rewirings_sum, 0) << "module 4 followed module 2 while module 3 was silent";
  EXPECT_EQ(plant_node.heard()[2].samples, kCycles - 3) << "module 3 was silent in three cycles";
}

TEST(RunReport, EveryModuleEntryHasTheSameKeysWhateverTheRunsLength) {
  // 1 s: only the frame-errors page of cycle 0 was heard, so the other pages' counters are null; 7 s: all.
  for (const double seconds : {1.0, 7.0}) {
    SCOPED_TRACE(std::to_string(seconds) + " s");
    const nlohmann::json s = learn("snake6", seconds, 2, scratch_dir(std::to_string(static_cast<int>(seconds))));
    ASSERT_EQ(s.value("module_stats", nlohmann::json::array()).size(), 5u) << s.dump(2);
    for (const nlohmann::json& m : s["module_stats"]) {
      std::set<std::string> expected = kCounterKeys;
      expected.insert({"module", "rule_table_size", "laws"});
      EXPECT_EQ(keys_of(m), expected) << m.dump();
      // The counters the in-process runner reads off its nodes are there whatever the pages said.
      for (const auto& c : kNodeReadCounters) EXPECT_FALSE(m[c.key].is_null()) << c.key;
      for (const char* key : kNodeReadWiring) EXPECT_FALSE(m[key].is_null()) << key;
      EXPECT_EQ(m["decisions"].get<long>(), std::lround(seconds * 10)) << m.dump();
      EXPECT_TRUE(m["unknown_frames"].is_number()) << m.dump();
      EXPECT_EQ(m["missing_samples"].is_null(), seconds < 2.0) << m.dump();
      EXPECT_EQ(m["late_frames"].is_null(), seconds < 3.0) << m.dump();
      EXPECT_EQ(m["missing_sensors"].is_null(), seconds < 6.0) << m.dump();
    }
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
