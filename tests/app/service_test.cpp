// The node's services: every parameter reads back what the node uses; exploration, learning_enabled and alpha
// can be written (the response echoes the value in force); read-only and out-of-range writes are refused with
// the right ServiceError; malformed requests get an error answer; the rule table read segment by segment
// reassembles (protocol::RuleAssembler) into the node's rules; without storage, save and erase answer
// kNotPermitted (persistence_test.cpp covers a node with storage).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "node_harness.hpp"
#include "protocol/rule_record.hpp"

namespace vertebra::app::test {
namespace {

using protocol::ParamId;
using protocol::ServiceError;
using protocol::ServiceOp;
using protocol::ServiceRequest;
using protocol::ServiceResponse;

constexpr std::uint8_t kModule = 2;

std::int32_t ratio_raw(float x) { return static_cast<std::int32_t>(std::lround(x * 10000.0f)); }

// One request, one poll, exactly one response.
ServiceResponse ask(Harness& h, const ServiceRequest& r) {
  h.request(r);
  h.poll();
  const Sent s = h.take();
  EXPECT_EQ(s.responses.size(), 1u) << "op " << static_cast<int>(r.op);
  EXPECT_TRUE(s.other.empty());
  return s.responses.empty() ? ServiceResponse{} : s.responses[0];
}

ServiceResponse ask_frame(Harness& h, const protocol::CanFrame& f) {
  const std::uint32_t before = h.node().counters().malformed_frames;
  h.send_frame(f);
  h.poll();
  const Sent s = h.take();
  EXPECT_EQ(s.responses.size(), 1u);
  EXPECT_EQ(h.node().counters().malformed_frames, before + 1);
  return s.responses.empty() ? ServiceResponse{} : s.responses[0];
}

protocol::CanFrame request_frame(std::initializer_list<std::uint8_t> bytes, std::uint8_t node = kModule) {
  protocol::CanFrame f;
  f.id = protocol::make_id(protocol::MessageType::kServiceRequest, node);
  f.length = static_cast<std::uint8_t>(bytes.size());
  std::uint8_t i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

TEST(NodeService, ReadsEveryParameter) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  learn_snake_copying(h, 60);
  const Node& n = h.node();
  const core::LearnerParams& p = n.profile().learner;
  const struct {
    ParamId id;
    std::int32_t value;
  } expected[] = {
      {ParamId::kExplorationRate, ratio_raw(p.exploration)},
      {ParamId::kLearningEnabled, 1},
      {ParamId::kAlpha, ratio_raw(p.alpha)},
      {ParamId::kMinSupport, p.min_support},
      {ParamId::kBaseDepth, p.d0},
      {ParamId::kMaxDepth, p.d_max},
      {ParamId::kSliceBudget, static_cast<std::int32_t>(p.slice_budget)},
      {ParamId::kRuleCount, static_cast<std::int32_t>(n.learner().rule_count())},
      {ParamId::kCommonRuleCount, n.common_rules()},
      {ParamId::kSpecificRuleCount, n.specific_rules()},
      {ParamId::kWindowFill, static_cast<std::int32_t>(n.learner().window_size())},
      {ParamId::kProtocolVersion, protocol::kProtocolVersion},
      {ParamId::kNodeId, kModule},
      {ParamId::kDecisionRule, p.decision == core::DecisionRule::kOptimistic ? 1 : 0},
      {ParamId::kOptimism, ratio_raw(p.optimism)},
  };
  static_assert(std::size(expected) == protocol::kParams.size(), "every parameter is read");
  for (const auto& e : expected) {
    const ServiceResponse r = ask(h, ServiceRequest::read_param(kModule, e.id));
    EXPECT_EQ(r.node, kModule);
    EXPECT_EQ(r.op, ServiceOp::kReadParam);
    const protocol::ParamInfo* info = protocol::find_param(static_cast<std::uint8_t>(e.id));
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(r.status, ServiceError::kOk) << info->name;
    EXPECT_EQ(r.param, static_cast<std::uint8_t>(e.id));
    EXPECT_EQ(r.value, e.value) << info->name;
  }
  EXPECT_GT(n.learner().window_size(), 0u);
  EXPECT_GT(n.learner().rule_count(), 0u);
  EXPECT_EQ(n.counters().service_requests, std::size(expected));
  EXPECT_EQ(n.counters().service_errors, 0u);
}

TEST(NodeService, WritesExplorationLearningAndAlpha) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  ServiceResponse r = ask(h, ServiceRequest::write_param(kModule, ParamId::kExplorationRate, 2500));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.op, ServiceOp::kWriteParam);
  EXPECT_EQ(r.value, 2500);
  EXPECT_FLOAT_EQ(h.node().learner().params().exploration, 0.25f);
  EXPECT_EQ(ask(h, ServiceRequest::read_param(kModule, ParamId::kExplorationRate)).value, 2500);

  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kAlpha, 100));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.value, 100);
  EXPECT_FLOAT_EQ(h.node().learner().params().alpha, 0.01f);

  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kLearningEnabled, 0));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.value, 0);
  EXPECT_FALSE(h.node().learning());
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kLearningEnabled, 1));
  EXPECT_EQ(r.value, 1);
  EXPECT_TRUE(h.node().learning());

  // Full exploration: every decision is an exploration.
  ask(h, ServiceRequest::write_param(kModule, ParamId::kExplorationRate, 10000));
  for (std::uint32_t k = 0; k < 10; ++k) {
    const Sent s = h.cycle(kModule, k, 0.0f, 0, k == 0);
    ASSERT_EQ(s.samples.size(), 1u);
    EXPECT_TRUE(s.samples[0].exploration);
  }
  EXPECT_EQ(h.node().counters().service_errors, 0u);
}

TEST(NodeService, WritesTheDecisionRuleAndItsOptimism) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  ASSERT_EQ(h.node().learner().params().decision, core::DecisionRule::kOptimistic);
  ServiceResponse r = ask(h, ServiceRequest::write_param(kModule, ParamId::kOptimism, 25000));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.value, 25000);
  EXPECT_FLOAT_EQ(h.node().learner().params().optimism, 2.5f);
  EXPECT_EQ(ask(h, ServiceRequest::read_param(kModule, ParamId::kOptimism)).value, 25000);
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kDecisionRule, 0));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(h.node().learner().params().decision, core::DecisionRule::kBestLaw);
  EXPECT_EQ(ask(h, ServiceRequest::read_param(kModule, ParamId::kDecisionRule)).value, 0);
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kDecisionRule, 1));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(h.node().learner().params().decision, core::DecisionRule::kOptimistic);
  EXPECT_EQ(h.node().counters().service_errors, 0u);
}

// The wire's ranges are the learner's (protocol/learner_limits.hpp): its largest slice budget can be written and
// read back, one more is refused by the decoder; the same for alpha's 0.5.
TEST(NodeService, WireRangesAreTheLearnersRanges) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  const auto budget = static_cast<std::int32_t>(core::LearnerParams::kMaxSliceBudget);
  ServiceResponse r = ask(h, ServiceRequest::write_param(kModule, ParamId::kSliceBudget, budget));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.value, budget);
  EXPECT_EQ(h.node().learner().params().slice_budget, core::LearnerParams::kMaxSliceBudget);
  EXPECT_EQ(ask(h, ServiceRequest::read_param(kModule, ParamId::kSliceBudget)).value, budget);
  const protocol::ParamInfo* slice = protocol::find_param(static_cast<std::uint8_t>(ParamId::kSliceBudget));
  ASSERT_NE(slice, nullptr);
  EXPECT_EQ(slice->max, budget);
  const protocol::ParamInfo* alpha = protocol::find_param(static_cast<std::uint8_t>(ParamId::kAlpha));
  ASSERT_NE(alpha, nullptr);
  EXPECT_EQ(alpha->max, ratio_raw(protocol::LearnerLimits::kMaxAlpha));
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kAlpha, alpha->max));
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_FLOAT_EQ(h.node().learner().params().alpha, 0.5f);
  EXPECT_EQ(ask_frame(h, request_frame({2, 7, 0x01, 0x00, 0x00, 0x01})).status,  // slice budget 2^24 + 1
            ServiceError::kValueOutOfRange);
}

TEST(NodeService, RefusedWritesSayWhyAndChangeNothing) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  const core::LearnerParams before = h.node().learner().params();
  // Read-only parameters (the value is within the parameter's wire range, so the request decodes).
  for (const ParamId id : {ParamId::kRuleCount, ParamId::kCommonRuleCount, ParamId::kSpecificRuleCount,
                           ParamId::kWindowFill, ParamId::kProtocolVersion, ParamId::kNodeId}) {
    const protocol::ParamInfo* info = protocol::find_param(static_cast<std::uint8_t>(id));
    ASSERT_NE(info, nullptr);
    const ServiceResponse r = ask(h, ServiceRequest::write_param(kModule, id, info->min == 0 ? 3 : info->min));
    EXPECT_EQ(r.status, ServiceError::kReadOnly) << info->name;
    EXPECT_EQ(r.param, static_cast<std::uint8_t>(id));
  }
  EXPECT_EQ(ask(h, ServiceRequest::read_param(kModule, ParamId::kNodeId)).value, kModule);

  // Outside the parameter's range: refused by the decoder, answered with the parameter echoed.
  ServiceResponse r = ask_frame(h, request_frame({2, 1, 0x11, 0x27, 0, 0}));  // exploration 10001
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);
  EXPECT_EQ(r.op, ServiceOp::kWriteParam);
  EXPECT_EQ(r.param, 1);
  r = ask_frame(h, request_frame({2, 3, 0, 0, 0, 0}));  // alpha 0
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);
  r = ask_frame(h, request_frame({2, 2, 2, 0, 0, 0}));  // learning_enabled 2
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);
  EXPECT_TRUE(h.node().learning());
  r = ask_frame(h, request_frame({2, 3, 0xFF, 0xFF, 0xFF, 0xFF}));  // alpha -1
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);

  // Within the wire range but not a valid learner setting: refused by the node, the value in force echoed.
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kMaxDepth, 8));  // longer than the premise capacity
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);
  EXPECT_EQ(r.value, before.d_max);
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kBaseDepth, before.d_max + 1));  // d0 > d_max
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);
  EXPECT_EQ(r.value, before.d0);
  r = ask(h, ServiceRequest::write_param(kModule, ParamId::kMinSupport, 60000));  // more than the window holds
  EXPECT_EQ(r.status, ServiceError::kValueOutOfRange);
  EXPECT_EQ(r.value, before.min_support);

  const core::LearnerParams after = h.node().learner().params();
  EXPECT_EQ(after.exploration, before.exploration);
  EXPECT_EQ(after.alpha, before.alpha);
  EXPECT_EQ(after.d0, before.d0);
  EXPECT_EQ(after.d_max, before.d_max);
  EXPECT_EQ(after.min_support, before.min_support);
  EXPECT_EQ(h.node().counters().service_errors, 13u);
}

TEST(NodeService, UnknownParametersAreRefused) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  ServiceResponse r = ask_frame(h, request_frame({1, 99}));
  EXPECT_EQ(r.status, ServiceError::kUnknownParam);
  EXPECT_EQ(r.op, ServiceOp::kReadParam);
  EXPECT_EQ(r.param, 99);
  r = ask_frame(h, request_frame({2, 0, 1, 0, 0, 0}));
  EXPECT_EQ(r.status, ServiceError::kUnknownParam);
  EXPECT_EQ(r.op, ServiceOp::kWriteParam);
  EXPECT_EQ(r.param, 0);
}

TEST(NodeService, MalformedRequestsAreAnsweredWithAnError) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  struct Case {
    const char* what;
    protocol::CanFrame frame;
    ServiceError status;
    std::uint8_t op;
  };
  const Case cases[] = {
      {"empty request", request_frame({}), ServiceError::kUnknownOp, 0},
      {"op 0", request_frame({0, 1}), ServiceError::kUnknownOp, 0},
      {"op 9", request_frame({9, 1, 2}), ServiceError::kUnknownOp, 9},
      {"op 255", request_frame({255}), ServiceError::kUnknownOp, 255},
      {"read param, DLC 1", request_frame({1}), ServiceError::kMalformedRequest, 1},
      {"read param, DLC 3", request_frame({1, 1, 0}), ServiceError::kMalformedRequest, 1},
      {"write param, DLC 5", request_frame({2, 1, 0, 0, 0}), ServiceError::kMalformedRequest, 2},
      {"read rule segment, DLC 3", request_frame({3, 0, 0}), ServiceError::kMalformedRequest, 3},
      {"save, DLC 2", request_frame({4, 0}), ServiceError::kMalformedRequest, 4},
      {"erase, DLC 8", request_frame({5, 0, 0, 0, 0, 0, 0, 0}), ServiceError::kMalformedRequest, 5},
  };
  for (const Case& c : cases) {
    const ServiceResponse r = ask_frame(h, c.frame);
    EXPECT_EQ(r.status, c.status) << c.what;
    EXPECT_EQ(static_cast<std::uint8_t>(r.op), c.op) << c.what;
    EXPECT_EQ(r.node, kModule) << c.what;
  }
  EXPECT_EQ(h.node().counters().service_errors, std::size(cases));
  EXPECT_EQ(h.node().counters().service_requests, 0u);
  // Still serving.
  EXPECT_EQ(ask(h, ServiceRequest::read_param(kModule, ParamId::kNodeId)).status, ServiceError::kOk);
}

TEST(NodeService, RequestsForAnotherModuleAreNotAnswered) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  h.request(ServiceRequest::read_param(3, ParamId::kNodeId));
  h.send_frame(request_frame({9}, 4));
  h.poll();
  EXPECT_TRUE(h.take().responses.empty());
  EXPECT_EQ(h.node().counters().malformed_frames, 0u);
}

// Reads rule `index` segment by segment, as a service client would.
protocol::AssemblyStatus read_rule(Harness& h, std::uint16_t index, protocol::RuleRecord& out) {
  protocol::RuleAssembler assembler;
  assembler.start(index);
  protocol::AssemblyStatus status = protocol::AssemblyStatus::kIncomplete;
  while (status == protocol::AssemblyStatus::kIncomplete) {
    const ServiceResponse r = ask(h, ServiceRequest::read_rule_segment(kModule, index, assembler.next_segment()));
    if (r.status != ServiceError::kOk) return protocol::AssemblyStatus::kWrongResponse;
    status = assembler.add(r);
  }
  if (status == protocol::AssemblyStatus::kComplete && !protocol::decode_rule_record(assembler.bytes(), out).ok()) {
    return protocol::AssemblyStatus::kWrongResponse;
  }
  return status;
}

TEST(NodeService, TheRuleTableReadsBackSegmentBySegment) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  learn_snake_copying(h, 400);
  const Node& n = h.node();
  const std::size_t count = n.learner().rule_count();
  ASSERT_GT(n.common_rules() + n.specific_rules(), 0) << "the scenario produced no laws to read";
  std::size_t laws = 0;
  std::size_t with_inputs = 0;
  for (std::uint16_t i = 0; i < count; ++i) {
    protocol::RuleRecord rec;
    ASSERT_EQ(read_rule(h, i, rec), protocol::AssemblyStatus::kComplete) << "rule " << i;
    const core::RuleInfo<Cap> info = n.learner().rule(i);
    EXPECT_EQ(rec.neuron, info.premise.specific() ? info.premise.neuron + 1 : protocol::kRuleCommon) << i;
    EXPECT_EQ(rec.output, info.premise.output) << i;
    bool inputs = false;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      EXPECT_EQ(rec.inputs[k], info.premise.levels[k]) << "rule " << i << " input " << k;
      inputs = inputs || info.premise.levels[k] != core::kNone;
    }
    with_inputs += inputs ? 1 : 0;
    EXPECT_EQ(rec.support, std::min<std::uint32_t>(info.stats.n, 65535u)) << i;
    const std::int64_t mean = info.stats.n == 0 ? 0 : info.stats.sum / static_cast<std::int64_t>(info.stats.n);
    EXPECT_EQ(rec.estimate, mean) << i;
    EXPECT_EQ(rec.law, info.law) << i;
    EXPECT_NEAR(rec.p_value / 65535.0, n.learner().p_value(i), 1.0 / 65535.0) << i;
    laws += info.law ? 1 : 0;
  }
  EXPECT_EQ(laws, static_cast<std::size_t>(n.common_rules() + n.specific_rules()));
  EXPECT_GT(with_inputs, 0u);
}

TEST(NodeService, RuleReadsOutsideTheTableAreRefused) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  const auto count = static_cast<std::uint16_t>(h.node().learner().rule_count());
  ServiceResponse r = ask(h, ServiceRequest::read_rule_segment(kModule, count, 0));
  EXPECT_EQ(r.status, ServiceError::kNoSuchRule);
  EXPECT_EQ(r.rule, count);
  r = ask(h, ServiceRequest::read_rule_segment(kModule, 0xFFFF, 2));
  EXPECT_EQ(r.status, ServiceError::kNoSuchRule);
  EXPECT_EQ(r.rule, 0xFFFF);
  EXPECT_EQ(r.segment, 2);
  // Segment 7 of rule 1 does not exist (a record has 5): the refusal names the rule and segment asked for.
  r = ask_frame(h, request_frame({3, 1, 0, 7}));
  EXPECT_EQ(r.status, ServiceError::kNoSuchSegment);
  EXPECT_EQ(r.op, ServiceOp::kReadRuleSegment);
  EXPECT_EQ(r.rule, 1);
  EXPECT_EQ(r.segment, 7);
}

}  // namespace
}  // namespace vertebra::app::test
