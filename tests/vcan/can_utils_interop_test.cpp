// The SocketCAN port against can-utils: what cansend puts on the bus arrives in the port as the same frame,
// what the port sends shows in candump's log format, frames the port does not deliver (extended, remote, FD)
// are kept out by the kernel, and error frames are counted. Runs under tools/vcan-run (vcan0).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tests/vcan/vcan_test_support.hpp"

namespace vertebra::vcan_test {
namespace {

using hal::SendStatus;
using namespace std::chrono_literals;

void cansend(const std::string& text) {
  ASSERT_EQ(shell(std::string("cansend ") + kBus + " " + text), 0) << "cansend " << text;
}

TEST(CanUtilsInterop, FramesFromCansendArriveInThePort) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  for (const char* text : {"1A5#0102030405060708", "7FF#", "000#AA", "123#DEADBEEF"}) {
    cansend(text);
    CanFrame f;
    ASSERT_TRUE(port->receive_for(f, 5s)) << text;
    EXPECT_EQ(describe(f), text);
  }
  EXPECT_EQ(port->counters().received, 4u);
}

TEST(CanUtilsInterop, FramesFromThePortShowInCandumpLog) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  Child candump({"candump", "-L", kBus});
  ASSERT_TRUE(candump.running());

  // candump has no "ready" signal: send a marker frame until it shows up, then the frames under test.
  const CanFrame marker = frame(0x7AA, {0x55});
  std::optional<std::string> line;
  for (int attempt = 0; attempt < 100 && !line; ++attempt) {
    ASSERT_EQ(port->send(marker), SendStatus::kOk);
    line = candump.read_line(100ms);
  }
  ASSERT_TRUE(line) << "candump printed nothing";
  // Skip the markers sent before candump printed its first line.
  const std::vector<CanFrame> sent = {frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF}), frame(0x001, {}),
                                      frame(0x7FF, {1, 2, 3, 4, 5, 6, 7, 8})};
  for (const CanFrame& f : sent) ASSERT_EQ(port->send(f), SendStatus::kOk);

  std::vector<std::string> logged;
  while (logged.size() < sent.size()) {
    line = candump.read_line(5s);
    ASSERT_TRUE(line) << "candump stopped after " << logged.size() << " frames";
    if (line->find(describe(marker)) != std::string::npos) continue;
    logged.push_back(*line);
  }
  for (std::size_t i = 0; i < sent.size(); ++i) {
    // Log format: "(seconds.micros) vcan0 123#DEADBEEF"
    const std::string expected = std::string(") ") + kBus + " " + describe(sent[i]);
    EXPECT_NE(logged[i].find(expected), std::string::npos) << logged[i] << " should contain " << expected;
    EXPECT_EQ(logged[i].front(), '(');
  }
}

TEST(CanUtilsInterop, ExtendedRemoteAndFdFramesAreKeptOutByTheKernel) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  cansend("12345678#11");  // 29-bit identifier
  cansend("123#R");        // remote frame
  cansend("123##1");       // CAN FD frame (vcan's MTU allows it)
  cansend("456#00");       // the sentinel: the first frame the port may deliver
  CanFrame f;
  ASSERT_TRUE(port->receive_for(f, 5s));
  EXPECT_EQ(describe(f), "456#00");
  EXPECT_FALSE(port->receive(f));
  EXPECT_EQ(port->diagnostics().ignored_frames, 0u) << "the kernel filter should have dropped them";
}

TEST(CanUtilsInterop, ErrorFramesAreCountedNotDelivered) {
  auto port = open_port(kBus);
  ASSERT_TRUE(port);
  // An error frame as a controller reports one: CAN_ERR_FLAG | CAN_ERR_CRTL, data[1] = RX overflow.
  cansend("20000004#0001000000000000");
  // And one of class CAN_ERR_BUSERROR.
  cansend("20000080#0000000000000000");
  cansend("321#01");
  CanFrame f;
  ASSERT_TRUE(port->receive_for(f, 5s));
  EXPECT_EQ(describe(f), "321#01");
  EXPECT_EQ(port->counters().bus_errors, 2u);
  EXPECT_EQ(port->counters().received, 1u);
  EXPECT_EQ(port->diagnostics().last_error_class, 0x80u);
}

}  // namespace
}  // namespace vertebra::vcan_test
