// Frame loss and jitter on a node's port (hal/host/frame_faults.hpp), on the in-process bus with a manual clock:
// without faults every frame passes through unchanged; loss drops at the given rate (fixed seed), only frames
// of the covered types; delays stay within the bound and delayed frames come out in due order, each when the
// clock reaches its due time; the same seed gives the same pattern and another seed another one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "hal/host/clocks.hpp"
#include "hal/host/frame_faults.hpp"
#include "hal/host/in_process_bus.hpp"
#include "protocol/ids.hpp"

namespace vertebra::hal {
namespace {

using Faulty = FaultyPort<InProcessPort, ManualClock>;
static_assert(CanPort<Faulty>);

constexpr std::uint32_t type_bit(protocol::MessageType t) { return 1u << static_cast<unsigned>(t); }

// Frame `index` (its first two bytes) of a type, from the plant (SYNC, REWARD) or node 2.
CanFrame numbered(std::uint16_t index, protocol::MessageType type = protocol::MessageType::kSample) {
  CanFrame f;
  const bool plant = type == protocol::MessageType::kSync || type == protocol::MessageType::kReward;
  f.id = protocol::make_id(type, plant ? protocol::kPlantNodeId : std::uint8_t{2});
  f.length = 8;
  f.data[0] = static_cast<std::uint8_t>(index & 0xFFu);
  f.data[1] = static_cast<std::uint8_t>(index >> 8);
  for (std::uint8_t b = 2; b < 8; ++b) f.data[b] = static_cast<std::uint8_t>(index * 7u + b);
  return f;
}

std::uint16_t index_of(const CanFrame& f) {
  return static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8));
}

struct Rig {
  InProcessBus bus;
  InProcessPort& sender = bus.attach();
  InProcessPort& receiver = bus.attach(40000);
  ManualClock clock;
};

// Sends `count` frames (types alternating as `type_of` says) and takes every one the faulty port passes at once.
std::vector<std::uint16_t> pass(Rig& rig, Faulty& port, std::uint16_t count,
                                protocol::MessageType (*type_of)(std::uint16_t) = nullptr) {
  for (std::uint16_t i = 0; i < count; ++i) {
    EXPECT_EQ(rig.sender.send(numbered(i, type_of ? type_of(i) : protocol::MessageType::kSample)), SendStatus::kOk);
  }
  std::vector<std::uint16_t> got;
  CanFrame f;
  while (port.receive(f)) got.push_back(index_of(f));
  return got;
}

TEST(FaultyPort, WithoutFaultsEveryFramePassesThroughUnchanged) {
  Rig rig;
  Faulty port(rig.receiver, rig.clock, FrameFaults(0.0, 0, FrameFaults::kAllTypes, 1));
  EXPECT_FALSE(port.any());
  for (std::uint16_t i = 0; i < 200; ++i) {
    const CanFrame sent = numbered(i, i % 2 == 0 ? protocol::MessageType::kSync : protocol::MessageType::kStatus);
    ASSERT_EQ(rig.sender.send(sent), SendStatus::kOk);
    CanFrame got;
    ASSERT_TRUE(port.receive(got)) << i;
    EXPECT_EQ(got.id, sent.id);
    EXPECT_EQ(got.length, sent.length);
    EXPECT_EQ(std::memcmp(got.data, sent.data, sizeof got.data), 0) << i;
    EXPECT_FALSE(port.receive(got));
  }
  EXPECT_EQ(port.fault_counters().offered, 0u);
  EXPECT_EQ(port.held(), 0u);
  EXPECT_FALSE(port.next_due_us().has_value());
  EXPECT_EQ(port.counters().received, 200u);  // the port's own counters pass through
}

TEST(FaultyPort, DropsAtTheGivenRateAndTheSameSeedGivesTheSamePattern) {
  constexpr std::uint16_t kFrames = 20000;
  std::vector<std::uint16_t> runs[3];
  const std::uint64_t seeds[3] = {7, 7, 8};
  for (int r = 0; r < 3; ++r) {
    Rig rig;
    Faulty port(rig.receiver, rig.clock, FrameFaults(0.05, 0, FrameFaults::kAllTypes, seeds[r]));
    runs[r] = pass(rig, port, kFrames);
    const FrameFaultCounters& c = port.fault_counters();
    EXPECT_EQ(c.offered, kFrames);
    EXPECT_EQ(c.dropped + runs[r].size(), kFrames);
    EXPECT_NEAR(static_cast<double>(c.dropped) / kFrames, 0.05, 0.005) << "seed " << seeds[r];
    EXPECT_EQ(c.delayed, 0u);
    EXPECT_EQ(c.max_delay_us, 0u);
    EXPECT_TRUE(std::is_sorted(runs[r].begin(), runs[r].end())) << "without jitter the order is kept";
  }
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_NE(runs[0], runs[2]);
}

TEST(FaultyPort, OnlyFramesOfTheGivenTypesAreLost) {
  Rig rig;
  const std::uint32_t types = type_bit(protocol::MessageType::kSync) | type_bit(protocol::MessageType::kReward);
  Faulty port(rig.receiver, rig.clock, FrameFaults(0.5, 0, types, 3));
  const auto type_of = [](std::uint16_t i) {
    constexpr protocol::MessageType kCycle[4] = {protocol::MessageType::kSync, protocol::MessageType::kReward,
                                                 protocol::MessageType::kSample, protocol::MessageType::kStatus};
    return kCycle[i % 4];
  };
  const std::vector<std::uint16_t> got = pass(rig, port, 4000, type_of);
  int covered = 0;
  int other = 0;
  for (std::uint16_t i : got) (i % 4 < 2 ? covered : other)++;
  EXPECT_EQ(other, 2000) << "every SAMPLE and STATUS passes";
  EXPECT_EQ(port.fault_counters().offered, 2000u) << "only SYNC and REWARD are offered to the draw";
  EXPECT_EQ(static_cast<std::uint64_t>(covered) + port.fault_counters().dropped, 2000u);
  EXPECT_NEAR(covered, 1000, 80);
}

TEST(FaultyPort, DelaysStayWithinTheBoundAndComeOutInDueOrder) {
  constexpr std::uint64_t kJitterUs = 5000;
  constexpr std::uint16_t kFrames = 600;
  constexpr std::uint64_t kSeed = 11;
  // The delays the port will draw, frame by frame (the same draw, the same seed).
  FrameFaults draw(0.1, kJitterUs, FrameFaults::kAllTypes, kSeed);
  struct Due {
    std::uint64_t due_us;
    std::uint16_t index;
  };
  std::vector<Due> expected;
  constexpr std::uint64_t kStart = 1000;
  for (std::uint16_t i = 0; i < kFrames; ++i) {
    if (const std::optional<std::uint64_t> d = draw.draw(numbered(i))) expected.push_back({kStart + *d, i});
  }
  std::stable_sort(expected.begin(), expected.end(), [](const Due& a, const Due& b) { return a.due_us < b.due_us; });

  Rig rig;
  rig.clock.set_us(kStart);
  Faulty port(rig.receiver, rig.clock, FrameFaults(0.1, kJitterUs, FrameFaults::kAllTypes, kSeed));
  for (std::uint16_t i = 0; i < kFrames; ++i) ASSERT_EQ(rig.sender.send(numbered(i)), SendStatus::kOk);
  std::vector<Due> got;
  CanFrame f;
  for (std::uint64_t t = kStart; t <= kStart + kJitterUs + 1; ++t) {
    rig.clock.set_us(t);
    while (port.receive(f)) {
      EXPECT_EQ(std::memcmp(f.data, numbered(index_of(f)).data, sizeof f.data), 0) << "the frame is unchanged";
      got.push_back({t, index_of(f)});
    }
    if (const auto due = port.next_due_us()) {
      EXPECT_GT(*due, t) << "a frame due now would have come out";
      EXPECT_LE(*due, kStart + kJitterUs);
    }
  }
  EXPECT_EQ(port.held(), 0u);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].index, expected[k].index) << k;
    EXPECT_EQ(got[k].due_us, expected[k].due_us) << "frame " << got[k].index << " came out when it fell due";
  }
  const FrameFaultCounters& c = port.fault_counters();
  EXPECT_EQ(c.offered, kFrames);
  EXPECT_EQ(c.offered - c.dropped, got.size());
  EXPECT_LE(c.max_delay_us, kJitterUs);
  EXPECT_GT(c.max_delay_us, kJitterUs * 9 / 10);
  const double mean = static_cast<double>(c.delay_sum_us) / static_cast<double>(got.size());
  EXPECT_NEAR(mean, kJitterUs / 2.0, kJitterUs * 0.06);
  EXPECT_GT(c.delayed, got.size() * 99 / 100);
}

// Two draws with the same seed, loss and jitter lose and delay the same frames by the same times.
TEST(FrameFaults, TheSameSeedDrawsTheSameLossesAndDelays) {
  FrameFaults a(0.2, 3000, FrameFaults::kAllTypes, 99);
  FrameFaults b(0.2, 3000, FrameFaults::kAllTypes, 99);
  for (std::uint16_t i = 0; i < 1000; ++i) EXPECT_EQ(a.draw(numbered(i)), b.draw(numbered(i))) << i;
  EXPECT_EQ(a.counters().dropped, b.counters().dropped);
  EXPECT_EQ(a.counters().delay_sum_us, b.counters().delay_sum_us);
}

}  // namespace
}  // namespace vertebra::hal
