// The paged STATUS heartbeat.
#include <gtest/gtest.h>

#include "protocol/codec.hpp"
#include "tests/protocol/frame_helpers.hpp"

namespace vertebra::protocol {
namespace {

using testing::make_frame;

TEST(Status, SummaryLayoutAndRoundTrip) {
  const StatusSummary summary{7, NodeState::kLearningOff, 0x0102, 0x0304, 0xFFFF};
  CanFrame frame;
  ASSERT_TRUE(encode(summary, frame).ok());
  EXPECT_EQ(frame.id, 0x787u);
  ASSERT_EQ(frame.length, kStatusLength);
  const std::uint8_t expected[8] = {0, 2, 0x02, 0x01, 0x04, 0x03, 0xFF, 0xFF};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(frame.data[i], expected[i]) << "byte " << i;
  StatusSummary out;
  ASSERT_TRUE(decode(frame, out).ok());
  EXPECT_EQ(out, summary);
  StatusPage page = StatusPage::kIoErrors;
  ASSERT_TRUE(status_page(frame, page).ok());
  EXPECT_EQ(page, StatusPage::kSummary);
}

TEST(Status, EveryStateRoundTrips) {
  for (std::uint8_t s = 0; s < kNodeStateCount; ++s) {
    const StatusSummary summary{kMaxModuleId, static_cast<NodeState>(s), 0, 65535, 0};
    CanFrame frame;
    ASSERT_TRUE(encode(summary, frame).ok());
    StatusSummary out;
    ASSERT_TRUE(decode(frame, out).ok());
    EXPECT_EQ(out, summary);
  }
  CanFrame frame;
  EXPECT_EQ(encode(StatusSummary{1, static_cast<NodeState>(kNodeStateCount), 0, 0, 0}, frame),
            CodecResult::failure(CodecStatus::kOutOfRange, 1));
}

TEST(Status, CounterPagesRoundTrip) {
  CanFrame frame;
  const StatusFrameErrors frame_errors{3, 1, 2, 65535};
  ASSERT_TRUE(encode(frame_errors, frame).ok());
  EXPECT_EQ(frame.data[0], 1);
  EXPECT_EQ(frame.data[1], 0);
  StatusFrameErrors fe;
  ASSERT_TRUE(decode(frame, fe).ok());
  EXPECT_EQ(fe, frame_errors);

  const StatusLearningErrors learning{3, 10, 20, 30};
  ASSERT_TRUE(encode(learning, frame).ok());
  EXPECT_EQ(frame.data[0], 2);
  StatusLearningErrors le;
  ASSERT_TRUE(decode(frame, le).ok());
  EXPECT_EQ(le, learning);

  const StatusIoErrors io{3, 4, 5, 6};
  ASSERT_TRUE(encode(io, frame).ok());
  EXPECT_EQ(frame.data[0], 3);
  StatusIoErrors ie;
  ASSERT_TRUE(decode(frame, ie).ok());
  EXPECT_EQ(ie, io);
  StatusPage page = StatusPage::kSummary;
  ASSERT_TRUE(status_page(frame, page).ok());
  EXPECT_EQ(page, StatusPage::kIoErrors);
}

TEST(Status, LivenessPageLayoutAndRoundTrip) {
  // Module 5 follows module 3 (4 is dead), and does not play the head.
  const StatusLiveness live{5, 3, false, 0x0102, 7, 0xFFFF};
  CanFrame frame;
  ASSERT_TRUE(encode(live, frame).ok());
  EXPECT_EQ(frame.id, 0x785u);
  const std::uint8_t expected[8] = {4, 3, 0x02, 0x01, 7, 0, 0xFF, 0xFF};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(frame.data[i], expected[i]) << "byte " << i;
  StatusLiveness out;
  ASSERT_TRUE(decode(frame, out).ok());
  EXPECT_EQ(out, live);
  // A stand-in head follows its own phase: bit 7 set, its own id in the feeder bits.
  const StatusLiveness head{kMaxModuleId, kMaxModuleId, true, 1, 0, 2};
  ASSERT_TRUE(encode(head, frame).ok());
  EXPECT_EQ(frame.data[1], 0x80 | kMaxModuleId);
  ASSERT_TRUE(decode(frame, out).ok());
  EXPECT_EQ(out, head);
  // The feeder must be a module id.
  EXPECT_EQ(encode(StatusLiveness{5, 0, false, 0, 0, 0}, frame), CodecResult::failure(CodecStatus::kOutOfRange, 1));
  EXPECT_EQ(encode(StatusLiveness{5, kMaxModuleId + 1, false, 0, 0, 0}, frame),
            CodecResult::failure(CodecStatus::kOutOfRange, 1));
}

TEST(Status, RoleAndJointAndLostFramePagesRoundTrip) {
  CanFrame frame;
  const StatusRoleAndJoint role{2, 3, 1, 0x0201};
  ASSERT_TRUE(encode(role, frame).ok());
  const std::uint8_t role_bytes[8] = {5, 0, 3, 0, 1, 0, 0x01, 0x02};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(frame.data[i], role_bytes[i]) << "byte " << i;
  StatusRoleAndJoint r;
  ASSERT_TRUE(decode(frame, r).ok());
  EXPECT_EQ(r, role);

  const StatusLostFrames lost{2, 10, 11, 65535};
  ASSERT_TRUE(encode(lost, frame).ok());
  EXPECT_EQ(frame.data[0], 6);
  StatusLostFrames l;
  ASSERT_TRUE(decode(frame, l).ok());
  EXPECT_EQ(l, lost);

  const StatusMendedFrames mended{2, 12, 13, 14};
  ASSERT_TRUE(encode(mended, frame).ok());
  const std::uint8_t mended_bytes[8] = {7, 0, 12, 0, 13, 0, 14, 0};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(frame.data[i], mended_bytes[i]) << "byte " << i;
  StatusMendedFrames m;
  ASSERT_TRUE(decode(frame, m).ok());
  EXPECT_EQ(m, mended);
  StatusPage page = StatusPage::kSummary;
  ASSERT_TRUE(status_page(frame, page).ok());
  EXPECT_EQ(page, StatusPage::kMendedFrames);
}

TEST(Status, NewPagesDecodeErrors) {
  const std::uint32_t id = 0x781;
  StatusLiveness live;
  const CodecResult wiring_error = CodecResult::failure(CodecStatus::kOutOfRange, 1);
  // Feeder 0, feeder above kMaxModuleId, the reserved bit 6.
  EXPECT_EQ(decode(make_frame(id, {4, 0x80, 0, 0, 0, 0, 0, 0}), live), wiring_error);
  EXPECT_EQ(decode(make_frame(id, {4, 61, 0, 0, 0, 0, 0, 0}), live), wiring_error);
  EXPECT_EQ(decode(make_frame(id, {4, 0x41, 0, 0, 0, 0, 0, 0}), live), wiring_error);
  EXPECT_EQ(decode(make_frame(id, {5, 1, 0, 0, 0, 0, 0, 0}), live), CodecResult::failure(CodecStatus::kOutOfRange, 0));
  // The role and joint page's reserved byte 1.
  StatusRoleAndJoint role;
  EXPECT_EQ(decode(make_frame(id, {5, 1, 0, 0, 0, 0, 0, 0}), role), CodecResult::failure(CodecStatus::kOutOfRange, 1));
  StatusLostFrames lost;
  EXPECT_EQ(decode(make_frame(id, {6, 2, 0, 0, 0, 0, 0, 0}), lost), CodecResult::failure(CodecStatus::kOutOfRange, 1));
  StatusMendedFrames mended;
  EXPECT_EQ(decode(make_frame(id, {6, 0, 0, 0, 0, 0, 0, 0}), mended),
            CodecResult::failure(CodecStatus::kOutOfRange, 0));
  EXPECT_EQ(decode(make_frame(id, {7, 0, 0, 0, 0, 0, 0}), mended).status, CodecStatus::kWrongLength);
}

TEST(Status, DecodeErrors) {
  const std::uint32_t id = 0x781;
  // A page decoder given another page.
  StatusFrameErrors fe;
  EXPECT_EQ(decode(make_frame(id, {2, 0, 0, 0, 0, 0, 0, 0}), fe), CodecResult::failure(CodecStatus::kOutOfRange, 0));
  // The reserved byte of a counter page.
  EXPECT_EQ(decode(make_frame(id, {1, 1, 0, 0, 0, 0, 0, 0}), fe), CodecResult::failure(CodecStatus::kOutOfRange, 1));
  // An unknown state.
  StatusSummary summary;
  EXPECT_EQ(decode(make_frame(id, {0, kNodeStateCount, 0, 0, 0, 0, 0, 0}), summary),
            CodecResult::failure(CodecStatus::kOutOfRange, 1));
  // An unknown page.
  StatusPage page;
  EXPECT_EQ(status_page(make_frame(id, {8, 0, 0, 0, 0, 0, 0, 0}), page),
            CodecResult::failure(CodecStatus::kOutOfRange, 0));
  EXPECT_EQ(status_page(make_frame(id, {0, 0, 0, 0, 0, 0, 0}), page).status, CodecStatus::kWrongLength);
  EXPECT_EQ(status_page(make_frame(0x141, {0, 0, 0, 0, 0, 0, 0, 0}), page).status, CodecStatus::kWrongType);
  EXPECT_EQ(status_page(make_frame(0x780, {0, 0, 0, 0, 0, 0, 0, 0}), page).status, CodecStatus::kUnknownId);
  StatusIoErrors io;
  EXPECT_EQ(decode(make_frame(id, {3, 0, 0, 0, 0, 0, 0}), io).status, CodecStatus::kWrongLength);
  CanFrame frame;
  EXPECT_EQ(encode(StatusIoErrors{0, 0, 0, 0}, frame).status, CodecStatus::kOutOfRange);
}

}  // namespace
}  // namespace vertebra::protocol
