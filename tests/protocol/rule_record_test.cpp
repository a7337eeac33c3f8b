// The 15-byte rule record and its segmented transfer.
#include <gtest/gtest.h>

#include "protocol/codec.hpp"
#include "protocol/rule_record.hpp"

namespace vertebra::protocol {
namespace {

RuleRecord example_rule() {
  RuleRecord rule;
  rule.neuron = 1;
  rule.output = 4;
  rule.inputs = {2, kAbsentLevel, 7, kAbsentLevel};
  rule.estimate = 1730;
  rule.support = 57;
  rule.spread = 412;
  rule.p_value = 328;
  rule.law = true;
  return rule;
}

TEST(RuleRecord, Layout) {
  RuleBytes bytes{};
  ASSERT_TRUE(encode_rule_record(example_rule(), bytes).ok());
  const RuleBytes expected = {1, 4, 2, 0xFF, 7, 0xFF, 0xC2, 0x06, 57, 0, 0x9C, 0x01, 0x48, 0x01, 0x01};
  EXPECT_EQ(bytes, expected);
  RuleRecord out;
  ASSERT_TRUE(decode_rule_record(bytes, out).ok());
  EXPECT_EQ(out, example_rule());
}

TEST(RuleRecord, Boundaries) {
  RuleRecord rule;
  rule.neuron = kRuleCommon;
  rule.output = kAbsentLevel;
  rule.estimate = -32767;
  rule.support = 65535;
  rule.spread = 65535;
  rule.p_value = 65535;
  RuleBytes bytes{};
  ASSERT_TRUE(encode_rule_record(rule, bytes).ok());
  RuleRecord out;
  ASSERT_TRUE(decode_rule_record(bytes, out).ok());
  EXPECT_EQ(out, rule);
  rule.neuron = kMaxModuleId;
  rule.output = kMaxLevel;
  rule.inputs = {kMaxLevel, 0, kMaxLevel, 0};
  ASSERT_TRUE(encode_rule_record(rule, bytes).ok());
  ASSERT_TRUE(decode_rule_record(bytes, out).ok());
  EXPECT_EQ(out, rule);
}

TEST(RuleRecord, RangeErrors) {
  RuleBytes bytes{};
  RuleRecord rule = example_rule();
  rule.neuron = kPlantNodeId;
  EXPECT_EQ(encode_rule_record(rule, bytes), CodecResult::failure(CodecStatus::kOutOfRange, 0));
  rule = example_rule();
  rule.output = 64;
  EXPECT_EQ(encode_rule_record(rule, bytes), CodecResult::failure(CodecStatus::kOutOfRange, 1));
  rule = example_rule();
  rule.inputs[3] = 100;
  EXPECT_EQ(encode_rule_record(rule, bytes), CodecResult::failure(CodecStatus::kOutOfRange, 5));
  rule = example_rule();
  rule.estimate = -32768;
  EXPECT_EQ(encode_rule_record(rule, bytes), CodecResult::failure(CodecStatus::kOutOfRange, 6));
  EXPECT_EQ(bytes, RuleBytes{});  // untouched by every failure

  RuleBytes good{};
  ASSERT_TRUE(encode_rule_record(example_rule(), good).ok());
  RuleBytes bad = good;
  bad[14] = 0x02;
  RuleRecord out;
  EXPECT_EQ(decode_rule_record(bad, out), CodecResult::failure(CodecStatus::kOutOfRange, 14));
  bad = good;
  bad[0] = 61;
  EXPECT_EQ(decode_rule_record(bad, out), CodecResult::failure(CodecStatus::kOutOfRange, 0));
  bad = good;
  bad[7] = 0x80;
  bad[6] = 0x00;
  EXPECT_EQ(decode_rule_record(bad, out), CodecResult::failure(CodecStatus::kOutOfRange, 6));
}

TEST(RuleTransfer, SegmentsOverCanReassembleTheRecord) {
  RuleBytes bytes{};
  ASSERT_TRUE(encode_rule_record(example_rule(), bytes).ok());
  RuleAssembler assembler;
  assembler.start(12);
  for (std::uint8_t s = 0; s < kRuleRecordSegments; ++s) {
    ASSERT_EQ(assembler.next_segment(), s);
    ServiceResponse response;
    ASSERT_TRUE(make_rule_segment(3, 12, bytes, s, response).ok());
    CanFrame frame;
    ASSERT_TRUE(encode(response, frame).ok());
    ServiceResponse received;
    ASSERT_TRUE(decode(frame, received).ok());
    const AssemblyStatus status = assembler.add(received);
    EXPECT_EQ(status, s + 1 == kRuleRecordSegments ? AssemblyStatus::kComplete : AssemblyStatus::kIncomplete);
  }
  ASSERT_TRUE(assembler.complete());
  RuleRecord out;
  ASSERT_TRUE(decode_rule_record(assembler.bytes(), out).ok());
  EXPECT_EQ(out, example_rule());
}

TEST(RuleTransfer, AssemblerRejectsWhatDoesNotFit) {
  RuleBytes bytes{};
  ASSERT_TRUE(encode_rule_record(example_rule(), bytes).ok());
  RuleAssembler assembler;
  assembler.start(5);
  ServiceResponse s0;
  ServiceResponse s1;
  ASSERT_TRUE(make_rule_segment(1, 5, bytes, 0, s0).ok());
  ASSERT_TRUE(make_rule_segment(1, 5, bytes, 1, s1).ok());
  EXPECT_EQ(assembler.add(s1), AssemblyStatus::kOutOfOrder);
  ServiceResponse other_rule;
  ASSERT_TRUE(make_rule_segment(1, 6, bytes, 0, other_rule).ok());
  EXPECT_EQ(assembler.add(other_rule), AssemblyStatus::kWrongResponse);
  ServiceResponse failed = s0;
  failed.status = ServiceError::kNoSuchRule;
  EXPECT_EQ(assembler.add(failed), AssemblyStatus::kWrongResponse);
  ServiceResponse early_end = s0;
  early_end.last = true;
  EXPECT_EQ(assembler.add(early_end), AssemblyStatus::kBadLastFlag);
  EXPECT_EQ(assembler.next_segment(), 0);
  EXPECT_EQ(assembler.add(s0), AssemblyStatus::kIncomplete);
  EXPECT_EQ(assembler.add(s0), AssemblyStatus::kOutOfOrder);  // a duplicate
  EXPECT_EQ(assembler.next_segment(), 1);
  ServiceResponse seg;
  EXPECT_EQ(make_rule_segment(1, 5, bytes, kRuleRecordSegments, seg).status, CodecStatus::kOutOfRange);
  EXPECT_EQ(make_rule_segment(0, 5, bytes, 0, seg).status, CodecStatus::kOutOfRange);
}

}  // namespace
}  // namespace vertebra::protocol
