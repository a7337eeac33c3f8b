// The SocketCAN port on real (virtual) CAN interfaces: opening and its errors, send/receive between sockets,
// kernel filters, timeouts, counters. Runs under tools/vcan-run --ifaces 3 (vcan0..vcan2).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>

#include <cerrno>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tests/vcan/vcan_test_support.hpp"

namespace vertebra::vcan_test {
namespace {

using hal::CanFilter;
using hal::SendStatus;
using hal::SocketCanOptions;
using namespace std::chrono_literals;

// Everything still queued on a port, without waiting.
std::vector<CanFrame> drain(SocketCanPort& port) {
  std::vector<CanFrame> frames;
  CanFrame received;
  while (port.receive(received)) frames.push_back(received);
  return frames;
}

std::vector<std::uint32_t> ids(const std::vector<CanFrame>& frames) {
  std::vector<std::uint32_t> result;
  for (const CanFrame& f : frames) result.push_back(f.id);
  return result;
}

// ---- opening ------------------------------------------------------------------------------------------------

TEST(SocketCanOpen, MissingInterfaceIsNamedInTheError) {
  auto opened = SocketCanPort::open("vcan7");
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error(), "CAN interface 'vcan7' does not exist");
}

TEST(SocketCanOpen, InvalidNamesAreRejected) {
  for (const char* name : {"", "0123456789abcdef", "a/b", "a b"}) {
    auto opened = SocketCanPort::open(name);
    ASSERT_FALSE(opened.ok()) << name;
    EXPECT_NE(opened.error().find("is not valid"), std::string::npos) << opened.error();
  }
}

TEST(SocketCanOpen, NonCanInterfaceIsRejected) {
  auto opened = SocketCanPort::open("lo");
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error(), "interface 'lo' is not a CAN interface");
}

TEST(SocketCanOpen, DownInterfaceIsReported) {
  ASSERT_EQ(shell(std::string("ip link set dev ") + kUpDownBus + " down"), 0);
  auto opened = SocketCanPort::open(kUpDownBus);
  ASSERT_EQ(shell(std::string("ip link set dev ") + kUpDownBus + " up"), 0);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error(), "CAN interface 'vcan1' is down (ip link set dev vcan1 up)");

  auto reopened = SocketCanPort::open(kUpDownBus);
  EXPECT_TRUE(reopened.ok()) << reopened.error();
}

TEST(SocketCanOpen, PortKnowsItsInterface) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  EXPECT_EQ(port->interface_name(), kBus);
  EXPECT_GT(port->interface_index(), 0);
  EXPECT_GE(port->fd(), 0);
}

// ---- send and receive ---------------------------------------------------------------------------------------

TEST(SocketCanTraffic, FramesTravelBetweenTwoPortsInOrder) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);

  std::vector<CanFrame> sent;
  for (std::uint8_t length = 0; length <= protocol::kMaxDataLength; ++length) {
    CanFrame f;
    f.id = 0x700u - length * 0x55u;
    f.length = length;
    for (std::uint8_t i = 0; i < length; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + length * 8 + i);
    sent.push_back(f);
  }
  sent.push_back(frame(0x000, {0xFF}));
  sent.push_back(frame(0x7FF, {1, 2, 3, 4, 5, 6, 7, 8}));
  for (const CanFrame& f : sent) ASSERT_EQ(sender->send(f), SendStatus::kOk) << describe(f);

  std::vector<CanFrame> received;
  CanFrame f;
  while (received.size() < sent.size() && receiver->receive_for(f, 2s)) received.push_back(f);
  ASSERT_EQ(received.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(describe(received[i]), describe(sent[i])) << "frame " << i;
    for (std::uint8_t b = received[i].length; b < protocol::kMaxDataLength; ++b) {
      EXPECT_EQ(received[i].data[b], 0) << "bytes past the length are cleared";
    }
  }
  EXPECT_EQ(sender->counters().sent, sent.size());
  EXPECT_EQ(receiver->counters().received, sent.size());
  EXPECT_EQ(receiver->counters().receive_overruns, 0u);

  // Own frames are not looped back to the sending socket by default.
  EXPECT_FALSE(sender->receive_for(f, 50ms));
  EXPECT_EQ(sender->counters().received, 0u);
}

TEST(SocketCanTraffic, EveryOtherSocketHearsAFrame) {
  auto a = open_port(kBus);
  auto b = open_port(kBus);
  auto c = open_port(kBus);
  ASSERT_TRUE(a && b && c);
  ASSERT_EQ(a->send(frame(0x321, {9})), SendStatus::kOk);
  CanFrame f;
  ASSERT_TRUE(b->receive_for(f, 2s));
  EXPECT_EQ(describe(f), "321#09");
  ASSERT_TRUE(c->receive_for(f, 2s));
  EXPECT_EQ(describe(f), "321#09");
}

TEST(SocketCanTraffic, OwnFramesComeBackWhenAsked) {
  SocketCanOptions options;
  options.receive_own_frames = true;
  auto port = open_port(kBus, options);
  ASSERT_TRUE(port);
  ASSERT_EQ(port->send(frame(0x042, {1, 2})), SendStatus::kOk);
  CanFrame f;
  ASSERT_TRUE(port->receive_for(f, 2s));
  EXPECT_EQ(describe(f), "042#0102");
}

TEST(SocketCanTraffic, InterfacesAreSeparateBuses) {
  auto on_first = open_port(kBus);
  auto on_other = open_port(kQdiscBus);
  ASSERT_TRUE(on_first && on_other);
  ASSERT_EQ(on_first->send(frame(0x111, {})), SendStatus::kOk);
  CanFrame f;
  EXPECT_FALSE(on_other->receive_for(f, 100ms));
}

TEST(SocketCanTraffic, MalformedFramesAreRefusedAndCounted) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);
  CanFrame too_long_id = frame(0x800, {1});
  CanFrame too_long_data = frame(0x100, {1});
  too_long_data.length = 9;
  EXPECT_EQ(sender->send(too_long_id), SendStatus::kInvalid);
  EXPECT_EQ(sender->send(too_long_data), SendStatus::kInvalid);
  EXPECT_EQ(sender->counters().send_dropped, 2u);
  EXPECT_EQ(sender->counters().sent, 0u);
  CanFrame f;
  EXPECT_FALSE(receiver->receive_for(f, 100ms));
}

// ---- filters ------------------------------------------------------------------------------------------------

TEST(SocketCanFilters, KernelDropsFramesThatDoNotPass) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);
  const CanFilter filters[] = {{0x100, 0x700}, {0x7FF, 0x7FF}};  // 0x100..0x1FF, and 0x7FF
  ASSERT_TRUE(receiver->set_filters(filters, 2));

  for (std::uint32_t id : {0x0FFu, 0x100u, 0x1FFu, 0x200u, 0x7FEu, 0x7FFu, 0x180u}) {
    ASSERT_EQ(sender->send(frame(id, {static_cast<std::uint8_t>(id)})), SendStatus::kOk);
  }
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(ids(drain(*receiver)), (std::vector<std::uint32_t>{0x100, 0x1FF, 0x7FF, 0x180}));
  // The port's own check never had to drop anything: the non-matching frames never reached the socket.
  EXPECT_EQ(receiver->diagnostics().filtered_in_port, 0u);
}

TEST(SocketCanFilters, FramesQueuedBeforeAFilterChangeAreDroppedToo) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);
  ASSERT_EQ(sender->send(frame(0x200, {})), SendStatus::kOk);
  ASSERT_EQ(sender->send(frame(0x100, {})), SendStatus::kOk);
  std::this_thread::sleep_for(50ms);
  const CanFilter only_0x100 = {0x100, 0x7FF};
  ASSERT_TRUE(receiver->set_filters(&only_0x100, 1));
  EXPECT_EQ(ids(drain(*receiver)), (std::vector<std::uint32_t>{0x100}));
  EXPECT_EQ(receiver->diagnostics().filtered_in_port, 1u);
}

TEST(SocketCanFilters, RefusedFilterSetsKeepThePreviousFilters) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);
  const CanFilter only_0x123 = {0x123, 0x7FF};
  ASSERT_TRUE(receiver->set_filters(&only_0x123, 1));

  std::vector<CanFilter> too_many(SocketCanPort::kMaxFilters + 1u, CanFilter{0x001, 0x7FF});
  EXPECT_FALSE(receiver->set_filters(too_many.data(), static_cast<std::uint8_t>(too_many.size())));
  const CanFilter never_matches = {0x800, 0xFFF};
  EXPECT_FALSE(receiver->set_filters(&never_matches, 1));
  EXPECT_FALSE(receiver->set_filters(nullptr, 1));

  ASSERT_EQ(sender->send(frame(0x001, {})), SendStatus::kOk);
  ASSERT_EQ(sender->send(frame(0x123, {})), SendStatus::kOk);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(ids(drain(*receiver)), (std::vector<std::uint32_t>{0x123}));

  // As many as the capacity is fine; none at all accepts everything again.
  std::vector<CanFilter> full(SocketCanPort::kMaxFilters, CanFilter{0x001, 0x7FF});
  EXPECT_TRUE(receiver->set_filters(full.data(), SocketCanPort::kMaxFilters));
  EXPECT_TRUE(receiver->set_filters(nullptr, 0));
  ASSERT_EQ(sender->send(frame(0x555, {})), SendStatus::kOk);
  CanFrame f;
  ASSERT_TRUE(receiver->receive_for(f, 2s));
  EXPECT_EQ(f.id, 0x555u);
}

TEST(SocketCanFilters, MaskBitsAboveElevenBitsDoNotMatter) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);
  const CanFilter exact = {0x2AA, 0xFFFFFFFF};
  ASSERT_TRUE(receiver->set_filters(&exact, 1));
  ASSERT_EQ(sender->send(frame(0x2AB, {})), SendStatus::kOk);
  ASSERT_EQ(sender->send(frame(0x2AA, {})), SendStatus::kOk);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(ids(drain(*receiver)), (std::vector<std::uint32_t>{0x2AA}));
}

// ---- waiting ------------------------------------------------------------------------------------------------

TEST(SocketCanWaiting, ReceiveDoesNotBlockOnAnEmptyQueue) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  CanFrame f;
  EXPECT_FALSE(port->receive(f));
}

TEST(SocketCanWaiting, ReceiveForTimesOut) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  CanFrame f;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(port->receive_for(f, 150ms));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 150ms);
  EXPECT_FALSE(port->receive_for(f, 0ms));
  EXPECT_FALSE(port->receive_for(f, -5ms));
}

TEST(SocketCanWaiting, ReceiveForReturnsWhenAFrameArrives) {
  auto receiver = open_port(kBus);
  ASSERT_TRUE(receiver);
  std::thread sender_thread([] {
    auto sender = SocketCanPort::open(kBus);
    if (!sender) return;
    std::this_thread::sleep_for(100ms);
    sender.value().send(frame(0x0AB, {0xCD}));
  });
  CanFrame f;
  const bool got = receiver->receive_for(f, 30s);
  sender_thread.join();
  ASSERT_TRUE(got);
  EXPECT_EQ(describe(f), "0AB#CD");
}

TEST(SocketCanWaiting, DescriptorJoinsAPollLoop) {
  auto sender = open_port(kBus);
  auto receiver = open_port(kBus);
  ASSERT_TRUE(sender && receiver);
  pollfd watched{receiver->fd(), POLLIN, 0};
  EXPECT_EQ(::poll(&watched, 1, 0), 0);
  ASSERT_EQ(sender->send(frame(0x010, {})), SendStatus::kOk);
  EXPECT_EQ(::poll(&watched, 1, 2000), 1);
  EXPECT_NE(watched.revents & POLLIN, 0);
  CanFrame f;
  EXPECT_TRUE(receiver->receive(f));
}

// ---- counters -----------------------------------------------------------------------------------------------

TEST(SocketCanCounters, ReceiveOverrunsCountFramesTheKernelDropped) {
  auto sender = open_port(kBus);
  SocketCanOptions small_queue;
  small_queue.receive_buffer_bytes = 4096;
  auto receiver = open_port(kBus, small_queue);
  ASSERT_TRUE(sender && receiver);

  constexpr std::uint32_t kFrames = 1000;
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    ASSERT_EQ(sender->send(frame(i & 0x7FF, {static_cast<std::uint8_t>(i)})), SendStatus::kOk);
  }
  std::this_thread::sleep_for(50ms);
  drain(*receiver);
  const auto counters = receiver->counters();
  EXPECT_GT(counters.receive_overruns, 0u);
  EXPECT_GT(counters.received, 0u);
  EXPECT_EQ(counters.received + counters.receive_overruns, kFrames);
}

TEST(SocketCanCounters, SendOnADownInterfaceIsBusOffAndCounted) {
  auto port = open_port(kUpDownBus);
  ASSERT_TRUE(port);
  ASSERT_EQ(shell(std::string("ip link set dev ") + kUpDownBus + " down"), 0);
  const SendStatus while_down = port->send(frame(0x100, {1}));
  const int error_while_down = port->diagnostics().last_errno;
  CanFrame f;
  const bool received_while_down = port->receive(f);
  ASSERT_EQ(shell(std::string("ip link set dev ") + kUpDownBus + " up"), 0);

  EXPECT_EQ(while_down, SendStatus::kBusOff);
  EXPECT_EQ(error_while_down, ENETDOWN);
  EXPECT_FALSE(received_while_down);
  EXPECT_EQ(port->counters().send_dropped, 1u);
  EXPECT_EQ(port->send(frame(0x100, {2})), SendStatus::kOk);
  EXPECT_EQ(port->counters().sent, 1u);
}

TEST(SocketCanCounters, QueueFullWhenTheTransmitQueueHasNoRoom) {
  // The plug qdisc holds every frame until released; with room for two 16-byte frames the third cannot be
  // queued and the kernel says ENOBUFS, as a real controller's full transmit queue would.
  const std::string dev = kQdiscBus;
  if (shell("tc qdisc replace dev " + dev + " root plug limit 32") != 0) {
    GTEST_SKIP() << "this kernel has no plug qdisc (sch_plug)";
  }
  auto port = open_port(kQdiscBus);
  ASSERT_TRUE(port);
  std::vector<SendStatus> statuses;
  for (std::uint8_t i = 0; i < 5; ++i) statuses.push_back(port->send(frame(0x300, {i})));
  ASSERT_EQ(shell("tc qdisc del dev " + dev + " root"), 0);

  EXPECT_EQ(statuses, (std::vector<SendStatus>{SendStatus::kOk, SendStatus::kOk, SendStatus::kQueueFull,
                                                SendStatus::kQueueFull, SendStatus::kQueueFull}));
  EXPECT_EQ(port->counters().sent, 2u);
  EXPECT_EQ(port->counters().send_dropped, 3u);
  EXPECT_EQ(port->diagnostics().last_errno, ENOBUFS);
  EXPECT_EQ(port->send(frame(0x300, {9})), SendStatus::kOk);
}

// ---- ownership ----------------------------------------------------------------------------------------------

TEST(SocketCanOwnership, MoveTransfersTheSocketAndDestructionClosesIt) {
  int fd = -1;
  {
    auto first = open_port(kBus);
    ASSERT_TRUE(first);
    fd = first->fd();
    SocketCanPort moved(std::move(*first));
    EXPECT_EQ(first->fd(), -1);
    EXPECT_EQ(moved.fd(), fd);
    EXPECT_EQ(moved.interface_name(), kBus);
    EXPECT_EQ(moved.send(frame(0x1, {})), SendStatus::kOk);

    auto other = open_port(kBus);
    ASSERT_TRUE(other);
    const int other_fd = other->fd();
    moved = std::move(*other);  // closes the first socket, takes the other one
    EXPECT_EQ(moved.fd(), other_fd);
    EXPECT_EQ(::fcntl(fd, F_GETFD), -1);
    fd = other_fd;
  }
  EXPECT_EQ(::fcntl(fd, F_GETFD), -1);
  EXPECT_EQ(errno, EBADF);
}

}  // namespace
}  // namespace vertebra::vcan_test
