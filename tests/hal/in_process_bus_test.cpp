// The in-process bus: delivery order, filters, no loopback, bounded queues with counted overruns, bus
// statistics, disconnection.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "hal/host/in_process_bus.hpp"
#include "protocol/codec.hpp"

namespace vertebra::hal {
namespace {

CanFrame frame_with(std::uint32_t id, std::uint8_t length, std::uint8_t first_byte = 0) {
  CanFrame frame;
  frame.id = id;
  frame.length = length;
  if (length > 0) frame.data[0] = first_byte;
  return frame;
}

std::vector<CanFrame> drain(InProcessPort& port) {
  std::vector<CanFrame> frames;
  CanFrame frame;
  while (port.receive(frame)) frames.push_back(frame);
  return frames;
}

TEST(InProcessBus, DeliversToEveryOtherEndpointInSendOrder) {
  InProcessBus bus;
  InProcessPort& a = bus.attach();
  InProcessPort& b = bus.attach();
  InProcessPort& c = bus.attach();
  ASSERT_EQ(bus.endpoint_count(), 3u);
  EXPECT_EQ(a.send(frame_with(0x101, 1, 1)), SendStatus::kOk);
  EXPECT_EQ(b.send(frame_with(0x102, 1, 2)), SendStatus::kOk);
  EXPECT_EQ(a.send(frame_with(0x103, 1, 3)), SendStatus::kOk);

  const auto at_a = drain(a);
  ASSERT_EQ(at_a.size(), 1u);  // own frames are not looped back
  EXPECT_EQ(at_a[0].id, 0x102u);
  const auto at_b = drain(b);
  ASSERT_EQ(at_b.size(), 2u);
  EXPECT_EQ(at_b[0].data[0], 1);
  EXPECT_EQ(at_b[1].data[0], 3);
  const auto at_c = drain(c);
  ASSERT_EQ(at_c.size(), 3u);
  EXPECT_EQ(at_c[0].id, 0x101u);
  EXPECT_EQ(at_c[1].id, 0x102u);
  EXPECT_EQ(at_c[2].id, 0x103u);
  EXPECT_EQ(a.counters().sent, 2u);
  EXPECT_EQ(c.counters().received, 3u);
  CanFrame none;
  EXPECT_FALSE(c.receive(none));
}

TEST(InProcessBus, FiltersSelectFrames) {
  InProcessBus bus;
  InProcessPort& sender = bus.attach();
  InProcessPort& samples_only = bus.attach();
  InProcessPort& two_ids = bus.attach();
  const CanFilter samples{protocol::type_filter_id(protocol::MessageType::kSample), protocol::kFunctionMask};
  ASSERT_TRUE(samples_only.set_filters(&samples, 1));
  const CanFilter exact[2] = {{0x0C3, 0x7FF}, {0x07E, 0x7FF}};
  ASSERT_TRUE(two_ids.set_filters(exact, 2));

  for (std::uint32_t id : {0x07Eu, 0x0C3u, 0x0C4u, 0x141u, 0x17Fu, 0x301u}) sender.send(frame_with(id, 0));
  std::vector<std::uint32_t> got;
  for (const CanFrame& f : drain(samples_only)) got.push_back(f.id);
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0x141, 0x17F}));
  got.clear();
  for (const CanFrame& f : drain(two_ids)) got.push_back(f.id);
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0x07E, 0x0C3}));

  // Zero filters accept everything again; too many are refused and leave the old ones in force.
  std::vector<CanFilter> many(InProcessPort::kMaxFilters + 1, CanFilter{0x100, 0x7FF});
  EXPECT_FALSE(two_ids.set_filters(many.data(), static_cast<std::uint8_t>(many.size())));
  EXPECT_TRUE(two_ids.accepts(0x0C3));
  EXPECT_FALSE(two_ids.accepts(0x100));
  EXPECT_TRUE(two_ids.set_filters(many.data(), InProcessPort::kMaxFilters));
  EXPECT_TRUE(two_ids.accepts(0x100));
  EXPECT_FALSE(two_ids.accepts(0x0C3));
  EXPECT_TRUE(two_ids.set_filters(nullptr, 0));
  EXPECT_TRUE(two_ids.accepts(0x0C3));
  EXPECT_FALSE(two_ids.set_filters(nullptr, 1));
}

TEST(InProcessBus, FullQueuesDropAndCountNewFrames) {
  InProcessBus bus;
  InProcessPort& sender = bus.attach();
  InProcessPort& small = bus.attach(3);
  InProcessPort& large = bus.attach(100);
  EXPECT_EQ(small.queue_capacity(), 3u);
  for (std::uint8_t i = 0; i < 10; ++i) sender.send(frame_with(0x140 + 1u, 1, i));
  EXPECT_EQ(small.pending(), 3u);
  EXPECT_EQ(small.counters().receive_overruns, 7u);
  EXPECT_EQ(large.counters().receive_overruns, 0u);
  const auto kept = drain(small);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].data[0], 0);  // the oldest stay; later arrivals were lost
  EXPECT_EQ(kept[2].data[0], 2);
  EXPECT_EQ(bus.stats().overruns, 7u);
  EXPECT_EQ(bus.stats().deliveries, 13u);
  // The ring wraps correctly after draining.
  for (std::uint8_t i = 0; i < 3; ++i) sender.send(frame_with(0x141, 1, static_cast<std::uint8_t>(20 + i)));
  const auto again = drain(small);
  ASSERT_EQ(again.size(), 3u);
  EXPECT_EQ(again[0].data[0], 20);
  EXPECT_EQ(again[2].data[0], 22);
  EXPECT_THROW(bus.attach(0), std::invalid_argument);
}

TEST(InProcessBus, RefusesMalformedFramesAndCountsThem) {
  InProcessBus bus;
  InProcessPort& a = bus.attach();
  InProcessPort& b = bus.attach();
  EXPECT_EQ(a.send(frame_with(0x800, 0)), SendStatus::kInvalid);
  CanFrame long_frame = frame_with(0x100, 0);
  long_frame.length = 9;
  EXPECT_EQ(a.send(long_frame), SendStatus::kInvalid);
  EXPECT_EQ(b.pending(), 0u);
  EXPECT_EQ(a.counters().send_dropped, 2u);
  EXPECT_EQ(bus.stats().rejected, 2u);
  EXPECT_EQ(bus.stats().frames, 0u);
}

TEST(InProcessBus, BytesBeyondTheLengthDoNotTravel) {
  InProcessBus bus;
  InProcessPort& a = bus.attach();
  InProcessPort& b = bus.attach();
  CanFrame frame = frame_with(0x100, 2, 0xAA);
  for (std::uint8_t i = 1; i < 8; ++i) frame.data[i] = 0xEE;
  a.send(frame);
  CanFrame got;
  ASSERT_TRUE(b.receive(got));
  EXPECT_EQ(got.data[1], 0xEE);
  EXPECT_EQ(got.data[2], 0);
  EXPECT_EQ(got.data[7], 0);
}

TEST(InProcessBus, CountsFramesPerTypeAndBits) {
  InProcessBus bus;
  InProcessPort& plant = bus.attach();
  InProcessPort& module = bus.attach();
  CanFrame frame;
  ASSERT_TRUE(protocol::encode(protocol::Sync{1, false, true}, frame).ok());
  plant.send(frame);  // 5 bytes: 105 bits worst case, 87 unstuffed
  ASSERT_TRUE(protocol::encode(protocol::Sensor{1, 1, 0, 0}, frame).ok());
  plant.send(frame);  // 8 bytes: 135, 111
  EXPECT_FALSE(protocol::encode(protocol::Sample{}, frame).ok());  // node 0 is refused
  protocol::Sample sample;
  sample.node = 1;
  ASSERT_TRUE(protocol::encode(sample, frame).ok());
  module.send(frame);  // 8 bytes: 135, 111
  module.send(frame_with(0x7C1, 0));  // unknown identifier, 0 bytes: 55, 47
  const BusStats& stats = bus.stats();
  EXPECT_EQ(stats.frames, 4u);
  EXPECT_EQ(stats.frames_of(protocol::MessageType::kSync), 1u);
  EXPECT_EQ(stats.frames_of(protocol::MessageType::kSensor), 1u);
  EXPECT_EQ(stats.frames_of(protocol::MessageType::kSample), 1u);
  EXPECT_EQ(stats.frames_of(protocol::MessageType::kUnknown), 1u);
  EXPECT_EQ(stats.frames_of(protocol::MessageType::kMotor), 0u);
  EXPECT_EQ(stats.bits, 105u + 135u + 135u + 55u);
  EXPECT_EQ(stats.unstuffed_bits, 87u + 111u + 111u + 47u);
  EXPECT_DOUBLE_EQ(stats.load(0.001, 1'000'000), 430.0 / 1000.0);
  bus.reset_stats();
  EXPECT_EQ(bus.stats().frames, 0u);
}

TEST(InProcessBus, DisconnectedEndpointsNeitherSendNorReceive) {
  InProcessBus bus;
  InProcessPort& a = bus.attach();
  InProcessPort& b = bus.attach();
  a.send(frame_with(0x100, 0));
  b.set_connected(false);
  EXPECT_FALSE(b.connected());
  EXPECT_EQ(b.send(frame_with(0x101, 0)), SendStatus::kBusOff);
  EXPECT_EQ(b.counters().send_dropped, 1u);
  a.send(frame_with(0x102, 0));
  EXPECT_EQ(b.pending(), 1u);  // the frame queued before the cut is still there
  EXPECT_EQ(a.pending(), 0u);
  b.set_connected(true);
  a.send(frame_with(0x103, 0));
  EXPECT_EQ(b.pending(), 2u);
}

TEST(InProcessBus, MonitorSeesEveryFrameWithItsSender) {
  InProcessBus bus;
  std::vector<std::pair<std::uint32_t, std::size_t>> seen;
  bus.set_monitor([&](const CanFrame& f, std::size_t sender) { seen.emplace_back(f.id, sender); });
  InProcessPort& a = bus.attach();
  InProcessPort& b = bus.attach();
  b.send(frame_with(0x200, 0));
  a.send(frame_with(0x100, 0));
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], (std::pair<std::uint32_t, std::size_t>{0x200, 1}));
  EXPECT_EQ(seen[1], (std::pair<std::uint32_t, std::size_t>{0x100, 0}));
  EXPECT_EQ(&bus.endpoint(1), &b);
}

TEST(InProcessBus, SameTrafficSameDeliveriesEveryRun) {
  // Deterministic: two buses fed the same sends deliver identical sequences.
  auto run = [] {
    InProcessBus bus;
    std::vector<InProcessPort*> ports;
    for (int i = 0; i < 6; ++i) ports.push_back(&bus.attach(8));
    std::uint32_t x = 12345;
    std::vector<std::uint32_t> trace;
    for (int step = 0; step < 500; ++step) {
      x = x * 1103515245u + 12345u;
      const std::size_t from = (x >> 16) % ports.size();
      ports[from]->send(frame_with(0x100 + ((x >> 8) & 0xFF), 1, static_cast<std::uint8_t>(step)));
      if (step % 7 == 0) {
        for (InProcessPort* p : ports) {
          CanFrame f;
          while (p->receive(f)) trace.push_back((f.id << 8) | f.data[0]);
        }
      }
    }
    return trace;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace vertebra::hal
