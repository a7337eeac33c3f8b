#include <gtest/gtest.h>

#include <cstdint>

#include "protocol/ids.hpp"

namespace vertebra::protocol {
namespace {

constexpr MessageType kTypes[] = {MessageType::kSync,   MessageType::kReward,         MessageType::kSensor,
                                  MessageType::kMotor,  MessageType::kSample,         MessageType::kServiceRequest,
                                  MessageType::kServiceResponse, MessageType::kStatus};

std::uint8_t some_valid_node(MessageType type) { return node_valid_for(type, kPlantNodeId) ? kPlantNodeId : 1; }

TEST(Ids, LayoutIsFunctionTimes64PlusNode) {
  EXPECT_EQ(make_id(MessageType::kSync, kPlantNodeId), 0x040u + 62u);
  EXPECT_EQ(make_id(MessageType::kReward, kPlantNodeId), 0x080u + 62u);
  EXPECT_EQ(make_id(MessageType::kSensor, 1), 0x0C1u);
  EXPECT_EQ(make_id(MessageType::kMotor, 24), 0x100u + 24u);
  EXPECT_EQ(make_id(MessageType::kSample, 60), 0x140u + 60u);
  EXPECT_EQ(make_id(MessageType::kServiceRequest, 3), 0x303u);
  EXPECT_EQ(make_id(MessageType::kServiceResponse, 3), 0x343u);
  EXPECT_EQ(make_id(MessageType::kStatus, 5), 0x785u);
}

TEST(Ids, ClassifyInvertsMakeIdForEveryValidPair) {
  int valid = 0;
  for (MessageType type : kTypes) {
    for (unsigned node = 0; node <= kNodeMask; ++node) {
      const auto n = static_cast<std::uint8_t>(node);
      const std::uint32_t id = make_id(type, n);
      if (!node_valid_for(type, n)) {
        EXPECT_EQ(id, kInvalidId) << to_string(type) << " node " << node;
        continue;
      }
      ++valid;
      const Classified c = classify(id);
      EXPECT_EQ(c.type, type);
      EXPECT_EQ(c.node, n);
    }
  }
  EXPECT_EQ(valid, 2 + 6 * kMaxModuleId);
}

TEST(Ids, EveryIdentifierIsClassifiedAtMostOnce) {
  int known = 0;
  for (std::uint32_t id = 0; id <= 0x7FF; ++id) {
    const Classified c = classify(id);
    if (!c.known()) continue;
    ++known;
    EXPECT_EQ(make_id(c.type, c.node), id);
  }
  EXPECT_EQ(known, 2 + 6 * kMaxModuleId);
}

TEST(Ids, UnknownIdentifiers) {
  EXPECT_FALSE(classify(0x000).known());                               // reserved function 0
  EXPECT_FALSE(classify(0x041).known());                               // SYNC from a module
  EXPECT_FALSE(classify(0x0C0).known());                               // SENSOR about node 0
  EXPECT_FALSE(classify(0x0C0 + kPlantNodeId).known());                // SENSOR about the plant
  EXPECT_FALSE(classify(0x0C0 + kMaxModuleId + 1).known());            // beyond the last module
  EXPECT_FALSE(classify(0x180 + 1).known());                           // reserved function 6
  EXPECT_FALSE(classify(0x7C1).known());                               // function 31
  EXPECT_FALSE(classify(0x800).known());                               // not 11-bit
  EXPECT_FALSE(classify(0xFFFFFFFFu).known());
}

TEST(Ids, PrioritiesFollowTheIdentifierTable) {
  // Every identifier of an earlier type is lower (wins arbitration) than every identifier of a later type.
  for (std::size_t a = 0; a + 1 < std::size(kTypes); ++a) {
    std::uint32_t max_a = 0;
    std::uint32_t min_b = 0xFFFF;
    for (unsigned node = 0; node <= kNodeMask; ++node) {
      const std::uint32_t ia = make_id(kTypes[a], static_cast<std::uint8_t>(node));
      const std::uint32_t ib = make_id(kTypes[a + 1], static_cast<std::uint8_t>(node));
      if (ia != kInvalidId && ia > max_a) max_a = ia;
      if (ib != kInvalidId && ib < min_b) min_b = ib;
    }
    EXPECT_LT(max_a, min_b) << to_string(kTypes[a]) << " vs " << to_string(kTypes[a + 1]);
  }
}

TEST(Ids, NoIdentifierInTheForbiddenRange) {
  // CAN 2.0A forbids identifiers whose seven high bits are all recessive (0x7F0..0x7FF).
  for (MessageType type : kTypes) {
    for (unsigned node = 0; node <= kNodeMask; ++node) {
      const std::uint32_t id = make_id(type, static_cast<std::uint8_t>(node));
      if (id != kInvalidId) {
        EXPECT_LT(id, 0x7F0u);
      }
    }
  }
}

TEST(Ids, TypeFilterSelectsOneTypeForAnyNode) {
  for (MessageType type : kTypes) {
    const std::uint32_t filter = type_filter_id(type);
    for (MessageType other : kTypes) {
      const std::uint32_t id = make_id(other, some_valid_node(other));
      EXPECT_EQ((id & kFunctionMask) == (filter & kFunctionMask), other == type);
    }
  }
}

TEST(Ids, Names) {
  EXPECT_STREQ(to_string(MessageType::kSample), "SAMPLE");
  EXPECT_STREQ(to_string(MessageType::kUnknown), "UNKNOWN");
  EXPECT_EQ(function_code(MessageType::kUnknown), 0);
}

}  // namespace
}  // namespace vertebra::protocol
