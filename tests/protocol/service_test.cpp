// Service requests and responses: layouts, round trips, range checks, and the error a node answers with.
#include <gtest/gtest.h>

#include "protocol/codec.hpp"
#include "protocol/rule_record.hpp"
#include "tests/protocol/frame_helpers.hpp"

namespace vertebra::protocol {
namespace {

using testing::make_frame;

constexpr std::uint32_t kRequestTo2 = 0x302;
constexpr std::uint32_t kResponseFrom2 = 0x342;

ServiceRequest round_trip(const ServiceRequest& request) {
  CanFrame frame;
  EXPECT_TRUE(encode(request, frame).ok());
  ServiceRequest out;
  EXPECT_TRUE(decode(frame, out).ok());
  return out;
}

ServiceResponse round_trip(const ServiceResponse& response) {
  CanFrame frame;
  const CodecResult encoded = encode(response, frame);
  EXPECT_TRUE(encoded.ok()) << to_string(encoded.status) << " at " << int{encoded.offset};
  ServiceResponse out;
  const CodecResult decoded = decode(frame, out);
  EXPECT_TRUE(decoded.ok()) << to_string(decoded.status) << " at " << int{decoded.offset};
  return out;
}

TEST(ServiceRequest, Layouts) {
  CanFrame frame;
  ASSERT_TRUE(encode(ServiceRequest::read_param(2, ParamId::kAlpha), frame).ok());
  EXPECT_EQ(frame.id, kRequestTo2);
  ASSERT_EQ(frame.length, 2);
  EXPECT_EQ(frame.data[0], 1);
  EXPECT_EQ(frame.data[1], 3);

  ASSERT_TRUE(encode(ServiceRequest::write_param(2, ParamId::kExplorationRate, 500), frame).ok());
  ASSERT_EQ(frame.length, 6);
  EXPECT_EQ(frame.data[0], 2);
  EXPECT_EQ(frame.data[1], 1);
  EXPECT_EQ(frame.data[2], 0xF4);  // 500 = 0x01F4
  EXPECT_EQ(frame.data[3], 0x01);
  EXPECT_EQ(frame.data[4], 0);
  EXPECT_EQ(frame.data[5], 0);

  ASSERT_TRUE(encode(ServiceRequest::read_rule_segment(2, 0x0203, 4), frame).ok());
  ASSERT_EQ(frame.length, 4);
  EXPECT_EQ(frame.data[0], 3);
  EXPECT_EQ(frame.data[1], 0x03);
  EXPECT_EQ(frame.data[2], 0x02);
  EXPECT_EQ(frame.data[3], 4);

  ASSERT_TRUE(encode(ServiceRequest::save_rules(2), frame).ok());
  ASSERT_EQ(frame.length, 1);
  EXPECT_EQ(frame.data[0], 4);
  ASSERT_TRUE(encode(ServiceRequest::erase_rules(2), frame).ok());
  ASSERT_EQ(frame.length, 1);
  EXPECT_EQ(frame.data[0], 5);
}

TEST(ServiceRequest, RoundTripsEveryParameterAtItsLimits) {
  for (const ParamInfo& info : kParams) {
    for (std::int32_t value : {info.min, info.max}) {
      const auto request = ServiceRequest::write_param(kMaxModuleId, info.id, value);
      EXPECT_EQ(round_trip(request), request) << info.name;
    }
    const auto read = ServiceRequest::read_param(1, info.id);
    EXPECT_EQ(round_trip(read), read);
  }
  for (std::uint8_t s = 0; s < kRuleRecordSegments; ++s) {
    const auto request = ServiceRequest::read_rule_segment(1, 65535, s);
    EXPECT_EQ(round_trip(request), request);
  }
}

TEST(ServiceRequest, EncodeRangeErrors) {
  CanFrame frame;
  EXPECT_EQ(encode(ServiceRequest::write_param(1, ParamId::kExplorationRate, 10001), frame),
            CodecResult::failure(CodecStatus::kOutOfRange, kRequestValueOffset));
  EXPECT_EQ(encode(ServiceRequest::write_param(1, ParamId::kAlpha, 0), frame),
            CodecResult::failure(CodecStatus::kOutOfRange, kRequestValueOffset));
  EXPECT_EQ(encode(ServiceRequest::read_param(1, static_cast<ParamId>(99)), frame),
            CodecResult::failure(CodecStatus::kOutOfRange, kRequestParamOffset));
  EXPECT_EQ(encode(ServiceRequest::read_rule_segment(1, 0, kRuleRecordSegments), frame),
            CodecResult::failure(CodecStatus::kOutOfRange, kRequestSegmentOffset));
  ServiceRequest bad_op = ServiceRequest::save_rules(1);
  bad_op.op = static_cast<ServiceOp>(6);
  EXPECT_EQ(encode(bad_op, frame), CodecResult::failure(CodecStatus::kOutOfRange, kRequestOpOffset));
  EXPECT_EQ(encode(ServiceRequest::save_rules(0), frame).status, CodecStatus::kOutOfRange);
  EXPECT_EQ(encode(ServiceRequest::save_rules(kPlantNodeId), frame).status, CodecStatus::kOutOfRange);
}

TEST(ServiceRequest, DecodeErrorsAndTheNodesAnswer) {
  struct Case {
    CanFrame frame;
    CodecResult expected;
    ServiceError answer;
  };
  const Case cases[] = {
      {make_frame(kRequestTo2, {}), CodecResult::failure(CodecStatus::kWrongLength), ServiceError::kUnknownOp},
      {make_frame(kRequestTo2, {0}), CodecResult::failure(CodecStatus::kOutOfRange, 0), ServiceError::kUnknownOp},
      {make_frame(kRequestTo2, {9, 1}), CodecResult::failure(CodecStatus::kOutOfRange, 0), ServiceError::kUnknownOp},
      {make_frame(kRequestTo2, {1}), CodecResult::failure(CodecStatus::kWrongLength),
       ServiceError::kMalformedRequest},
      {make_frame(kRequestTo2, {1, 1, 0}), CodecResult::failure(CodecStatus::kWrongLength),
       ServiceError::kMalformedRequest},
      {make_frame(kRequestTo2, {1, 0}), CodecResult::failure(CodecStatus::kOutOfRange, 1),
       ServiceError::kUnknownParam},
      {make_frame(kRequestTo2, {2, 16, 0, 0, 0, 0}), CodecResult::failure(CodecStatus::kOutOfRange, 1),
       ServiceError::kUnknownParam},
      {make_frame(kRequestTo2, {2, 2, 2, 0, 0, 0}), CodecResult::failure(CodecStatus::kOutOfRange, 2),
       ServiceError::kValueOutOfRange},
      {make_frame(kRequestTo2, {2, 1, 0xFF, 0xFF, 0xFF, 0xFF}), CodecResult::failure(CodecStatus::kOutOfRange, 2),
       ServiceError::kValueOutOfRange},
      {make_frame(kRequestTo2, {3, 0, 0, 5}), CodecResult::failure(CodecStatus::kOutOfRange, 3),
       ServiceError::kNoSuchSegment},
      {make_frame(kRequestTo2, {4, 0}), CodecResult::failure(CodecStatus::kWrongLength),
       ServiceError::kMalformedRequest},
  };
  for (const Case& c : cases) {
    ServiceRequest out = ServiceRequest::save_rules(9);
    const CodecResult result = decode(c.frame, out);
    EXPECT_EQ(result, c.expected) << "length " << int{c.frame.length} << " op " << int{c.frame.data[0]};
    EXPECT_EQ(request_error(c.frame, result), c.answer);
    EXPECT_EQ(out, ServiceRequest::save_rules(9));  // untouched
  }
  ServiceRequest out;
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {4}), out).status, CodecStatus::kWrongType);
  EXPECT_EQ(decode(make_frame(0x300, {4}), out).status, CodecStatus::kUnknownId);
  EXPECT_EQ(request_error(make_frame(kRequestTo2, {4}), CodecResult{}), ServiceError::kOk);
  CanFrame empty_with_stale_byte = make_frame(kRequestTo2, {});
  empty_with_stale_byte.data[0] = 1;  // not part of the frame
  EXPECT_EQ(request_error(empty_with_stale_byte, CodecResult::failure(CodecStatus::kWrongLength)),
            ServiceError::kUnknownOp);
}

TEST(ServiceRequest, ErrorResponsesEchoWhatTheRequestHad) {
  CanFrame response_frame;
  const CanFrame unknown_param = make_frame(kRequestTo2, {2, 99, 1, 0, 0, 0});
  ServiceResponse r = error_response(2, unknown_param, ServiceError::kUnknownParam);
  EXPECT_EQ(r.op, ServiceOp::kWriteParam);
  EXPECT_EQ(r.status, ServiceError::kUnknownParam);
  EXPECT_EQ(r.param, 99);
  ASSERT_TRUE(encode(r, response_frame).ok());
  EXPECT_EQ(response_frame.length, 7);

  r = error_response(2, make_frame(kRequestTo2, {3, 0x34, 0x12, 9}), ServiceError::kNoSuchSegment);
  EXPECT_EQ(r.rule, 0x1234);
  EXPECT_EQ(r.segment, 9);
  ASSERT_TRUE(encode(r, response_frame).ok());
  EXPECT_EQ(response_frame.length, 8);

  r = error_response(2, make_frame(kRequestTo2, {0x42, 1, 2}), ServiceError::kMalformedRequest);
  EXPECT_EQ(r.status, ServiceError::kUnknownOp);  // an unknown op can only be answered as such
  ASSERT_TRUE(encode(r, response_frame).ok());
  EXPECT_EQ(response_frame.length, kUnknownOpResponseLength);
  EXPECT_EQ(response_frame.data[0], 0x42);

  r = error_response(2, make_frame(kRequestTo2, {}), ServiceError::kUnknownOp);
  ASSERT_TRUE(encode(r, response_frame).ok());
  EXPECT_EQ(response_frame.length, kUnknownOpResponseLength);

  r = error_response(2, make_frame(kRequestTo2, {1}), ServiceError::kMalformedRequest);  // too short for a param
  EXPECT_EQ(r.param, 0);
  ASSERT_TRUE(encode(r, response_frame).ok());
  EXPECT_EQ(response_frame.data[1], static_cast<std::uint8_t>(ServiceError::kMalformedRequest));
}

TEST(ServiceRequest, WritesToReadOnlyParametersAreTheNodesCall) {
  // The codec checks only the value's range; the node answers kReadOnly.
  const auto request = ServiceRequest::write_param(1, ParamId::kRuleCount, 3);
  EXPECT_EQ(round_trip(request), request);
  ASSERT_NE(find_param(8), nullptr);
  EXPECT_FALSE(find_param(8)->writable);
}

TEST(ServiceResponse, ParamLayoutAndRoundTrip) {
  ServiceResponse response;
  response.node = 2;
  response.op = ServiceOp::kReadParam;
  response.param = static_cast<std::uint8_t>(ParamId::kMinSupport);
  response.value = 0x1234;
  CanFrame frame;
  ASSERT_TRUE(encode(response, frame).ok());
  EXPECT_EQ(frame.id, kResponseFrom2);
  ASSERT_EQ(frame.length, 7);
  const std::uint8_t expected[7] = {1, 0, 4, 0x34, 0x12, 0, 0};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(frame.data[i], expected[i]) << "byte " << i;
  EXPECT_EQ(round_trip(response), response);
  response.op = ServiceOp::kWriteParam;
  EXPECT_EQ(round_trip(response), response);
}

TEST(ServiceResponse, ErrorResponsesEchoTheRequest) {
  ServiceResponse response;
  response.node = 1;
  response.op = ServiceOp::kReadParam;
  response.status = ServiceError::kUnknownParam;
  response.param = 200;  // not a parameter: fine in an error response
  EXPECT_EQ(round_trip(response), response);

  ServiceResponse unknown_op;
  unknown_op.node = 1;
  unknown_op.op = static_cast<ServiceOp>(0x77);
  unknown_op.status = ServiceError::kUnknownOp;
  CanFrame frame;
  ASSERT_TRUE(encode(unknown_op, frame).ok());
  ASSERT_EQ(frame.length, kUnknownOpResponseLength);
  EXPECT_EQ(frame.data[0], 0x77);
  EXPECT_EQ(frame.data[1], 1);
  EXPECT_EQ(round_trip(unknown_op), unknown_op);

  for (std::uint8_t s = 0; s <= kMaxServiceError; ++s) {
    ServiceResponse r;
    r.node = 3;
    r.op = ServiceOp::kSaveRules;
    r.status = static_cast<ServiceError>(s);
    r.rule = 17;
    EXPECT_EQ(round_trip(r), r);
  }
}

TEST(ServiceResponse, SegmentLayout) {
  ServiceResponse response;
  ASSERT_TRUE(make_rule_segment(2, 0x0105, RuleBytes{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14}, 4, response)
                  .ok());
  CanFrame frame;
  ASSERT_TRUE(encode(response, frame).ok());
  ASSERT_EQ(frame.length, 8);
  const std::uint8_t expected[8] = {3, 0, 0x05, 0x01, 0x84, 12, 13, 14};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(frame.data[i], expected[i]) << "byte " << i;
  EXPECT_EQ(round_trip(response), response);
}

TEST(ServiceResponse, RangeErrors) {
  CanFrame frame;
  ServiceResponse r;
  r.node = 1;
  r.op = ServiceOp::kReadParam;
  r.param = 1;
  r.value = 10001;
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 3));
  r.param = 0;
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 2));
  r.status = static_cast<ServiceError>(kMaxServiceError + 1);
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 1));
  r = ServiceResponse{};
  r.node = 1;
  r.op = static_cast<ServiceOp>(0);
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 0));  // unknown op needs kUnknownOp
  r.op = ServiceOp::kReadRuleSegment;
  r.segment = 2;
  r.last = true;  // the last bit on a middle segment
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 4));
  r.segment = 4;
  r.last = false;
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 4));
  r.status = ServiceError::kNoSuchSegment;
  r.segment = 128;  // does not fit the 7-bit field
  EXPECT_EQ(encode(r, frame), CodecResult::failure(CodecStatus::kOutOfRange, 4));

  ServiceResponse out;
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {1}), out).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {1, 0, 1, 0, 0, 0}), out).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {1, 11, 1, 0, 0, 0, 0}), out),
            CodecResult::failure(CodecStatus::kOutOfRange, 1));
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {1, 0, 0, 0, 0, 0, 0}), out),
            CodecResult::failure(CodecStatus::kOutOfRange, 2));
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {1, 0, 2, 2, 0, 0, 0}), out),
            CodecResult::failure(CodecStatus::kOutOfRange, 3));
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {9, 0}), out), CodecResult::failure(CodecStatus::kOutOfRange, 0));
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {9, 1, 0}), out).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {3, 0, 0, 0, 0x05, 0, 0, 0}), out),
            CodecResult::failure(CodecStatus::kOutOfRange, 4));
  EXPECT_EQ(decode(make_frame(kResponseFrom2, {3, 0, 0, 0, 0x04, 0, 0, 0}), out),
            CodecResult::failure(CodecStatus::kOutOfRange, 4));  // last segment without its end marker
  EXPECT_EQ(decode(make_frame(kRequestTo2, {4}), out).status, CodecStatus::kWrongType);
}

TEST(ServiceResponse, Names) {
  EXPECT_STREQ(to_string(ServiceError::kReadOnly), "parameter is read-only");
  for (std::uint8_t s = 0; s <= kMaxServiceError; ++s) {
    EXPECT_STRNE(to_string(static_cast<ServiceError>(s)), "invalid service error");
  }
}

}  // namespace
}  // namespace vertebra::protocol
