#include <gtest/gtest.h>

namespace vertebra::hal {
int run_firmware_interface_probe();  // firmware_interfaces_probe.cpp, compiled with the firmware flags
}

TEST(FirmwareInterfaces, ANodeTemplateRunsOnMcuStyleImplementations) {
  EXPECT_EQ(vertebra::hal::run_firmware_interface_probe(), 0);
}
