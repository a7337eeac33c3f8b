// Bus-load arithmetic against values worked out by hand (the formula is in protocol/bus_load.hpp).
#include <gtest/gtest.h>

#include "protocol/bus_load.hpp"

namespace vertebra::protocol {
namespace {

TEST(BusLoad, UnstuffedBitsAre47Plus8PerByte) {
  EXPECT_EQ(unstuffed_frame_bits(0), 47u);
  EXPECT_EQ(unstuffed_frame_bits(5), 87u);
  EXPECT_EQ(unstuffed_frame_bits(8), 111u);  // 111 bits unstuffed (47 + 8n with n = 8)
}

TEST(BusLoad, WorstCaseStuffBitsPerDlc) {
  // floor((34 + 8n - 1) / 4) for n = 0..8, worked by hand:
  // n=0: 33/4 -> 8;  n=1: 41/4 -> 10; n=2: 49/4 -> 12; n=3: 57/4 -> 14; n=4: 65/4 -> 16;
  // n=5: 73/4 -> 18; n=6: 81/4 -> 20; n=7: 89/4 -> 22; n=8: 97/4 -> 24.
  const std::uint32_t stuff[9] = {8, 10, 12, 14, 16, 18, 20, 22, 24};
  const std::uint32_t total[9] = {55, 65, 75, 85, 95, 105, 115, 125, 135};
  for (std::uint8_t n = 0; n <= 8; ++n) {
    EXPECT_EQ(worst_case_stuff_bits(n), stuff[n]) << "DLC " << int{n};
    EXPECT_EQ(worst_case_frame_bits(n), total[n]) << "DLC " << int{n};
  }
  EXPECT_EQ(worst_case_frame_bits(8), 135u);   // 135 bits worst case (55 + 10n with n = 8)
  EXPECT_EQ(worst_case_frame_bits(15), 135u);  // DLC 9..15 still means 8 bytes
}

TEST(BusLoad, FramesPerSecond) {
  // ~7,400 frames/s at 1 Mbit/s and ~3,700 at 500 kbit/s for 8-byte frames (135 bits each, worst case).
  EXPECT_EQ(max_frames_per_second(8, 1'000'000), 7407u);  // 1e6 / 135 = 7407.4
  EXPECT_EQ(max_frames_per_second(8, 500'000), 3703u);
  EXPECT_EQ(max_frames_per_second(0, 500'000), 9090u);    // 5e5 / 55 = 9090.9
}

TEST(BusLoad, OneControlCycle) {
  // SYNC 5 bytes = 105, REWARD 8 = 135, per module SENSOR 8 = 135 + MOTOR 7 = 125 + SAMPLE 8 = 135 (395).
  EXPECT_EQ(cycle_bits_worst_case(0), 240u);
  EXPECT_EQ(cycle_bits_worst_case(5), 240u + 5u * 395u);    // 2215: the seed's snake
  EXPECT_EQ(cycle_bits_worst_case(24), 240u + 24u * 395u);  // 9720
  // At a 0.1 s period on 1 Mbit/s: 2215 bits * 10 / 1e6 = 2.215 %.
  EXPECT_NEAR(bus_load(cycle_bits_worst_case(5) * 10, 1.0, 1'000'000), 0.02215, 1e-12);
  EXPECT_NEAR(bus_load(cycle_bits_worst_case(24) * 10, 1.0, 500'000), 0.1944, 1e-12);
}

TEST(BusLoad, FromCountsPerType) {
  TypeCounts counts{};
  counts[static_cast<std::size_t>(MessageType::kSync)] = 10;    // 10 * 105 = 1050
  counts[static_cast<std::size_t>(MessageType::kSample)] = 50;  // 50 * 135 = 6750
  counts[static_cast<std::size_t>(MessageType::kServiceRequest)] = 2;  // at 6 bytes: 2 * 115 = 230
  counts[static_cast<std::size_t>(MessageType::kUnknown)] = 1;  // at 8 bytes: 135
  EXPECT_EQ(worst_case_bits(counts), 1050u + 6750u + 230u + 135u);
  EXPECT_DOUBLE_EQ(bus_load(8165, 2.0, 500'000), 8165.0 / 1e6);
  EXPECT_EQ(bus_load(100, 0.0, 500'000), 0.0);
  EXPECT_EQ(bus_load(100, 1.0, 0), 0.0);
}

}  // namespace
}  // namespace vertebra::protocol
