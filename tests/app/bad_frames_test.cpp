// Frames the node cannot use: malformed ones (a known identifier whose payload does not decode: wrong DLC,
// out-of-range field, reserved bits) are counted in malformed_frames and ignored; identifiers outside the message
// set in unknown_frames; frames of a cycle that is not open in late_frames. The node keeps working through a
// burst of seeded random frames, and its STATUS error pages carry the counters.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

protocol::CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  protocol::CanFrame f;
  f.id = id;
  f.length = static_cast<std::uint8_t>(bytes.size());
  std::uint8_t i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

std::uint32_t id_of(protocol::MessageType type, std::uint8_t node) { return protocol::make_id(type, node); }

const std::uint32_t kSyncId = id_of(protocol::MessageType::kSync, protocol::kPlantNodeId);
const std::uint32_t kRewardId = id_of(protocol::MessageType::kReward, protocol::kPlantNodeId);

// Cycle 0 and cycle 1 of module 3 of a snake, so that a cycle is open and one is waiting for its reward.
void open_cycles(Harness& h) {
  h.start(test_snake(), 3);
  h.cycle(3, 0, 0.0f, 0, true);
  h.sync(1);
  h.sensor(3, 1, 0.0f);
  h.poll();
  h.take();
}

TEST(NodeBadFrames, MalformedFramesAreCountedAndIgnored) {
  Harness h(3);
  open_cycles(h);
  const protocol::CanFrame malformed[] = {
      frame(kSyncId, {2, 0, 0, 0}),                                      // SYNC, DLC 4
      frame(kSyncId, {2, 0, 0, 0, 0x04}),                                // SYNC, reserved flag bit
      frame(kSyncId, {2, 0, 0, 0, 0x01, 0}),                             // SYNC, DLC 6
      frame(kRewardId, {0, 0, 0, 0, 0x00, 0x80}),                        // REWARD of -32768 (not a speed)
      frame(kRewardId, {0, 0, 0, 0, 5}),                                 // REWARD, DLC 5
      frame(id_of(protocol::MessageType::kSample, 2), {1, 0, 0xFF, 0xF1, 0xFF, 0xFF, 0xFF, 0}),  // no output
      frame(id_of(protocol::MessageType::kSample, 2), {1, 0, 0xF1, 0xF1, 0xFF, 0x0F, 0xFF, 0}),  // previous inputs
                                                                                                  // with no previous
      frame(id_of(protocol::MessageType::kSample, 2), {1, 0, 0xF1, 0xF1, 0xFF, 0xFF, 0xFF, 0x05}),  // no rule + specific
      frame(id_of(protocol::MessageType::kSample, 2), {1, 0, 0xF1, 0xF1, 0xFF, 0xFF, 0xFF}),        // DLC 7
      frame(id_of(protocol::MessageType::kSample, 4), {}),                                     // DLC 0
  };
  for (const protocol::CanFrame& f : malformed) h.send_frame(f);
  h.poll();
  EXPECT_EQ(h.node().counters().malformed_frames, std::size(malformed));
  EXPECT_EQ(h.node().counters().unknown_frames, 0u);
  EXPECT_EQ(h.node().counters().late_frames, 0u);
  // None of them changed the cycle: the node still waits for REWARD(0), then acts on cycle 1.
  EXPECT_EQ(h.node().cycle(), 1u);
  EXPECT_TRUE(h.take().motors.empty());
  h.reward(0, 10);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
  EXPECT_EQ(h.node().learner().window_size(), 1u);  // only its own sample of cycle 0: the bad SAMPLEs are not in
}

TEST(NodeBadFrames, AMalformedSensorOfTheFeederIsCounted) {
  // A multiped follower decodes its predecessor's SENSOR; an angle beyond pi rad is refused.
  Harness h(2);
  h.start(test_multiped(), 2);
  h.sync(0, true);
  h.sensor(2, 0, 0.0f);
  const std::uint32_t sensor1 = id_of(protocol::MessageType::kSensor, 1);
  h.send_frame(frame(sensor1, {0, 0, 0xB9, 0x7A, 0, 0}));  // horizontal 31417 (pi rad is 31416)
  h.send_frame(frame(sensor1, {0, 0, 0, 0, 0x00, 0x80}));  // vertical -32768
  h.send_frame(frame(sensor1, {0, 0, 0, 0, 0}));           // DLC 5
  h.poll();
  EXPECT_EQ(h.node().counters().malformed_frames, 3u);
  EXPECT_TRUE(h.take().motors.empty()) << "a bad SENSOR stood in for the good one";
  h.sensor(1, 0, 0.3f, 0.3f);
  h.poll();
  const Sent s = h.take();
  ASSERT_EQ(s.samples.size(), 1u);
  EXPECT_EQ(s.samples[0].inputs[0], 2);
  EXPECT_EQ(h.node().counters().missing_sensors, 0u);
}

TEST(NodeBadFrames, UnknownIdentifiersAreCountedAndIgnored) {
  Harness h(3);
  open_cycles(h);
  const std::uint32_t unknown[] = {
      0x000,                                      // function 0 (reserved)
      0x03E,                                      // function 0 with the plant's node id
      (6u << 6) | 3u,                             // function 6 (reserved) for this module
      (11u << 6) | 3u,                            // function 11
      (1u << 6) | 3u,                             // SYNC from a module, not the plant
      (2u << 6) | 1u,                             // REWARD from a module
      (5u << 6) | 0u,                             // SAMPLE from node 0
      (5u << 6) | 61u,                            // SAMPLE from node 61 (beyond the module ids)
      (5u << 6) | protocol::kPlantNodeId,         // SAMPLE from the plant
      (0x1Fu << 6) | 3u,                          // function 31 (never used)
      0x7FF,
  };
  for (const std::uint32_t id : unknown) h.send_frame(frame(id, {2, 0, 0, 0, 1}));
  h.poll();
  EXPECT_EQ(h.node().counters().unknown_frames, std::size(unknown));
  EXPECT_EQ(h.node().counters().malformed_frames, 0u);
  EXPECT_EQ(h.node().cycle(), 1u);
  h.reward(0, 10);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
}

TEST(NodeBadFrames, OtherNodesTrafficIsNeitherUsedNorCounted) {
  Harness h(3);
  open_cycles(h);
  h.send(protocol::Motor{2, 1, 100, 0, false});
  h.send(protocol::StatusSummary{4, protocol::NodeState::kRunning, 1, 0, 1});
  h.send(protocol::ServiceRequest::read_param(4, protocol::ParamId::kNodeId));
  h.send(protocol::Sensor{5, 1, 100, 0});
  h.send_frame(frame(id_of(protocol::MessageType::kMotor, 2), {1}));  // malformed, but not for this node
  h.poll();
  const NodeCounters& c = h.node().counters();
  EXPECT_EQ(c.unknown_frames, 0u);
  EXPECT_EQ(c.malformed_frames, 0u);
  EXPECT_EQ(c.late_frames, 0u);
  EXPECT_EQ(c.service_requests, 0u);
  EXPECT_TRUE(h.take().responses.empty());
}

TEST(NodeBadFrames, FramesOfAnotherCycleAreLate) {
  Harness h(3);
  open_cycles(h);  // cycle 1 open, cycle 0 waiting for its reward
  // (REWARD(1) now would mean that SYNC(2) was lost: it opens cycle 2, liveness_test.cpp.)
  h.reward(5, 10);
  h.sample(2, 3, 1, snake_follower_levels(1));
  h.sample(4, 2, 1, snake_follower_levels(1));
  h.poll();
  EXPECT_EQ(h.node().counters().late_frames, 3u);
  EXPECT_TRUE(h.take().motors.empty());
  h.reward(0, 10);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
  EXPECT_EQ(h.node().learner().window_size(), 1u);
  EXPECT_EQ(h.node().counters().late_frames, 3u);
}

TEST(NodeBadFrames, ALateFeederSensorIsCounted) {
  Harness h(2);
  h.start(test_multiped(), 2);
  h.sync(4, true);
  h.sensor(2, 4, 0.0f);
  h.sensor(1, 3, 0.3f, 0.3f);
  h.poll();
  EXPECT_EQ(h.node().counters().late_frames, 1u);
  EXPECT_TRUE(h.take().motors.empty());
}

// Per frame the counter the node must have moved, worked out from the message set alone: identifiers outside
// it are unknown; SYNC, REWARD, SAMPLE and this node's service requests are decoded, so a payload that does not
// decode is malformed; anything else (other nodes' MOTOR, STATUS, SENSOR, service traffic) is left alone.
struct Expected {
  std::uint32_t unknown = 0;
  std::uint32_t malformed = 0;
  std::uint32_t own_requests = 0;
};

void expect_counted(const protocol::CanFrame& f, std::uint8_t own, Expected& e) {
  const protocol::Classified c = protocol::classify(f.id);
  if (!c.known()) {
    ++e.unknown;
    return;
  }
  bool ok = true;
  switch (c.type) {
    case protocol::MessageType::kSync: {
      protocol::Sync m;
      ok = protocol::decode(f, m).ok();
      break;
    }
    case protocol::MessageType::kReward: {
      protocol::Reward m;
      ok = protocol::decode(f, m).ok();
      break;
    }
    case protocol::MessageType::kSample: {
      protocol::Sample m;
      ok = protocol::decode(f, m).ok();
      break;
    }
    case protocol::MessageType::kServiceRequest: {
      if (c.node != own) return;
      ++e.own_requests;
      protocol::ServiceRequest m;
      ok = protocol::decode(f, m).ok();
      break;
    }
    default: return;
  }
  if (!ok) ++e.malformed;
}

TEST(NodeBadFrames, KeepsWorkingThroughARandomBurst) {
  Harness h(3);
  h.start(test_snake(), 3);
  std::mt19937 rng(20240613);
  const std::uint8_t functions[] = {1, 2, 3, 4, 5, 12, 13, 30};
  Expected expected;
  std::size_t responses = 0;
  std::uint32_t k = 0;
  for (int round = 0; round < 40; ++round) {
    // A normal cycle...
    const Sent s = h.cycle(3, k, 0.0f, 10, true);
    ASSERT_EQ(s.motors.size(), 1u) << "round " << round;
    ASSERT_EQ(s.samples.size(), 1u) << "round " << round;
    // ...then noise: half with identifiers of the message set (so the decoders see them), half anywhere.
    for (int i = 0; i < 100; ++i) {
      protocol::CanFrame f;
      if (rng() % 2 == 0) {
        f.id = (std::uint32_t{functions[rng() % std::size(functions)]} << 6) | (rng() % 64);
      } else {
        f.id = rng() % 0x800;
      }
      f.length = static_cast<std::uint8_t>(rng() % 9);
      for (auto& b : f.data) b = static_cast<std::uint8_t>(rng());
      expect_counted(f, 3, expected);
      h.send_frame(f);
    }
    h.poll();
    responses += h.take().responses.size();
    k += 10;
  }
  EXPECT_EQ(h.node().counters().unknown_frames, expected.unknown);
  EXPECT_EQ(h.node().counters().malformed_frames, expected.malformed);
  // Every request addressed to this node, well-formed or not, got exactly one answer.
  EXPECT_EQ(responses, expected.own_requests);
  EXPECT_GT(expected.own_requests, 0u);
  EXPECT_GT(expected.unknown, 100u);
  EXPECT_GT(expected.malformed, 100u);
  EXPECT_EQ(h.node_port().counters().receive_overruns, 0u);
  EXPECT_EQ(h.node().state(), protocol::NodeState::kRunning);
  // After the noise, an ordinary run of cycles: one decision each, the pooled window filling as it should.
  const std::size_t window = h.node().learner().window_size();
  h.cycle(3, 1000, 0.0f, 0, true);
  for (std::uint32_t c = 1001; c < 1011; ++c) {
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) h.sample(m, c - 1, 1, m == 1 ? snake_head_levels(kAbsent, 4) : snake_follower_levels(kAbsent));
    const Sent s = h.cycle(3, c, 0.0f, 25);
    ASSERT_EQ(s.motors.size(), 1u);
    ASSERT_EQ(s.samples.size(), 1u);
  }
  EXPECT_EQ(h.node().learner().window_size(), window + 50);
}

TEST(NodeBadFrames, StatusErrorPagesCarryTheCounters) {
  RobotProfile profile = test_snake();
  // The page of cycle k is k % 7: frame errors, learning errors, I/O errors, liveness, role and joint, lost frames,
  // mended frames.
  profile.error_page_every = 1;
  Harness h(3, 64);
  h.start(profile, 3);
  const Sent s0 = h.cycle(3, 0, 0.0f, 0, true);
  ASSERT_EQ(s0.frame_errors.size(), 1u);
  EXPECT_EQ(s0.frame_errors[0], (protocol::StatusFrameErrors{3, 0, 0, 0}));
  // 2 unknown, 3 malformed, 1 late, then a flood of other nodes' STATUS the 64-frame queue cannot hold.
  h.send_frame(frame(0x000, {}));
  h.send_frame(frame(0x7FF, {}));
  h.send_frame(frame(kSyncId, {1}));
  h.send_frame(frame(kRewardId, {1}));
  h.send_frame(frame(kSyncId, {1, 2, 3, 4, 5, 6, 7, 8}));
  h.reward(7, 0);
  h.poll();
  for (int i = 0; i < 100; ++i) h.send(protocol::StatusSummary{4, protocol::NodeState::kRunning, 0, 0, 0});
  h.poll();
  const std::uint32_t overruns = h.node_port().counters().receive_overruns;
  EXPECT_EQ(overruns, 36u);
  // Modules 1 and 2 speak once, then fall silent as module 4 does.
  h.send(protocol::StatusSummary{1, protocol::NodeState::kRunning, 0, 0, 0});
  h.send(protocol::StatusSummary{2, protocol::NodeState::kRunning, 0, 0, 0});
  h.poll();

  // Cycle 1 gets no reward: the node acts at the timeout and the learning errors page says so.
  h.sync(1);
  h.sensor(3, 1, 0.0f);
  h.poll();
  h.advance_us(h.node().profile().cycle_timeout_us);
  h.poll();
  const Sent s1 = h.take();
  ASSERT_EQ(s1.learning_errors.size(), 1u);
  EXPECT_TRUE(s1.frame_errors.empty());
  EXPECT_TRUE(s1.io_errors.empty());
  EXPECT_EQ(s1.learning_errors[0], (protocol::StatusLearningErrors{3, 1, 0, 0}));
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);

  // Cycle 2: REWARD(1) closes cycle 1 without the 4 peers' SAMPLEs; the I/O page carries the late frame.
  const Sent s2 = h.cycle(3, 2, 0.0f, 0);
  ASSERT_EQ(s2.io_errors.size(), 1u);
  EXPECT_EQ(s2.io_errors[0], (protocol::StatusIoErrors{3, 0, 0, 1}));
  EXPECT_EQ(h.node().counters().missing_samples, 4u);

  // Cycles 3 to 6: the liveness, role and joint, lost and mended frames pages. Modules 1, 2 and 4 were heard once
  // and then silent for two cycles, so the node took them for dead (module 5, never heard, is presumed alive): with
  // no live module before it, module 3 plays the head and follows its own phase.
  const Sent s3 = h.cycle(3, 3, 0.0f, 0);
  ASSERT_EQ(s3.liveness.size(), 1u);
  EXPECT_TRUE(s3.frame_errors.empty());
  const NodeCounters& c = h.node().counters();
  EXPECT_EQ(s3.liveness[0], (protocol::StatusLiveness{3, 3, true, 3, 0, 1}));
  EXPECT_EQ(c.peers_lost, 3u);
  EXPECT_EQ(c.rewirings, 1u);
  const Sent s4 = h.cycle(3, 4, 0.0f, 0);
  ASSERT_EQ(s4.role_and_joint.size(), 1u);
  EXPECT_EQ(s4.role_and_joint[0],
            (protocol::StatusRoleAndJoint{3, 1, 0, static_cast<std::uint16_t>(c.joint_stalls)}));
  EXPECT_GT(c.joint_stalls, 0u) << "the test's SENSOR frames say 0 rad whatever the targets: the joint stalls";
  EXPECT_EQ(c.role_changes, 1u);
  const Sent s5 = h.cycle(3, 5, 0.0f, 0);
  ASSERT_EQ(s5.lost_frames.size(), 1u);
  EXPECT_EQ(s5.lost_frames[0], (protocol::StatusLostFrames{3, static_cast<std::uint16_t>(c.implied_syncs),
                                                           static_cast<std::uint16_t>(c.missing_sensors),
                                                           static_cast<std::uint16_t>(c.estimated_phases)}));
  EXPECT_EQ(c.missing_sensors, 0u) << "every cycle had its SENSOR";
  const Sent s6 = h.cycle(3, 6, 0.0f, 0);
  ASSERT_EQ(s6.mended_frames.size(), 1u);
  EXPECT_EQ(s6.mended_frames[0],
            (protocol::StatusMendedFrames{3, 0, 0, static_cast<std::uint16_t>(c.gapped_horizons)}));

  // Cycle 7: the frame errors page.
  const Sent s7 = h.cycle(3, 7, 0.0f, 0);
  ASSERT_EQ(s7.frame_errors.size(), 1u);
  EXPECT_EQ(s7.frame_errors[0], (protocol::StatusFrameErrors{3, 3, 2, static_cast<std::uint16_t>(overruns)}));
  EXPECT_EQ(c.unknown_frames, 2u);
  EXPECT_EQ(c.malformed_frames, 3u);

  // Cycle 8: the learning page again, now with the missing samples of cycles 1 to 7.
  const Sent s8 = h.cycle(3, 8, 0.0f, 0);
  ASSERT_EQ(s8.learning_errors.size(), 1u);
  EXPECT_EQ(s8.learning_errors[0],
            (protocol::StatusLearningErrors{3, 1, static_cast<std::uint16_t>(c.missing_samples), 0}));
  EXPECT_GE(c.missing_samples, 12u);
}

TEST(NodeBadFrames, ErrorPagesEveryNCycles) {
  RobotProfile profile = test_snake();
  profile.error_page_every = 4;
  Harness h(2);
  h.start(profile, 2);
  std::vector<std::uint32_t> frame_pages, learning_pages, io_pages, liveness_pages, role_pages, lost_pages,
      mended_pages;
  for (std::uint32_t k = 0; k < 40; ++k) {
    const Sent s = h.cycle(2, k, 0.0f, 0, k == 0);
    ASSERT_EQ(s.summaries.size(), 1u);
    const std::size_t pages = s.frame_errors.size() + s.learning_errors.size() + s.io_errors.size() +
                              s.liveness.size() + s.role_and_joint.size() + s.lost_frames.size() +
                              s.mended_frames.size();
    EXPECT_EQ(pages, k % 4 == 0 ? 1u : 0u) << "cycle " << k;
    if (!s.frame_errors.empty()) frame_pages.push_back(k);
    if (!s.learning_errors.empty()) learning_pages.push_back(k);
    if (!s.io_errors.empty()) io_pages.push_back(k);
    if (!s.liveness.empty()) liveness_pages.push_back(k);
    if (!s.role_and_joint.empty()) role_pages.push_back(k);
    if (!s.lost_frames.empty()) lost_pages.push_back(k);
    if (!s.mended_frames.empty()) mended_pages.push_back(k);
  }
  EXPECT_EQ(frame_pages, (std::vector<std::uint32_t>{0, 28}));
  EXPECT_EQ(learning_pages, (std::vector<std::uint32_t>{4, 32}));
  EXPECT_EQ(io_pages, (std::vector<std::uint32_t>{8, 36}));
  EXPECT_EQ(liveness_pages, (std::vector<std::uint32_t>{12}));
  EXPECT_EQ(role_pages, (std::vector<std::uint32_t>{16}));
  EXPECT_EQ(lost_pages, (std::vector<std::uint32_t>{20}));
  EXPECT_EQ(mended_pages, (std::vector<std::uint32_t>{24}));
}

}  // namespace
}  // namespace vertebra::app::test
