// The inside half of QemuHil.NodeCountsMalformedFramesInItsStatus (hil_qemu_test.cpp): runs under
// `tools/vcan-run --slcan TTY`, where TTY is the UART of a bus node image under QEMU playing module kNode of
// snake6, and drives that node as the plant: the same checks as for a host node (driven_node.hpp).
#include <gtest/gtest.h>

#include "hal/host/socketcan_port.hpp"
#include "tests/hil/driven_node.hpp"

namespace vertebra::hil_test {
namespace {

TEST(QemuNodeOnTheBus, CountsMalformedFramesInItsStatus) {
  auto opened = hal::SocketCanPort::open(kBus);
  ASSERT_TRUE(opened.ok()) << opened.error();
  hal::SocketCanPort& plant = opened.value();
  ASSERT_TRUE(ping(plant)) << "the QEMU node never answered";
  for (std::uint32_t k = 0; k < 5; ++k) ASSERT_TRUE(drive_cycle(plant, k, k == 0, k > 0).motor) << "cycle " << k;
  check_counts_malformed_frames(plant);
  // The simulator restarts (a new episode from cycle 0): the node follows.
  EXPECT_TRUE(drive_cycle(plant, 0, true, false).motor) << "no MOTOR after a restart";
  EXPECT_TRUE(drive_cycle(plant, 1, false, true).motor);
}

}  // namespace
}  // namespace vertebra::hil_test
