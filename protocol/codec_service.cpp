// Codecs of the service request and response frames (layouts in protocol/service.hpp).
#include "protocol/codec.hpp"
#include "protocol/codec_detail.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::protocol {

using detail::check_id;
using detail::out_of_range;
using detail::start_frame;

namespace {

constexpr std::uint8_t kSegmentIndexMask = 0x7F;
constexpr std::uint8_t kSegmentLastBit = 0x80;

constexpr bool is_last_segment(std::uint8_t segment) { return segment == kRuleRecordSegments - 1; }

}  // namespace

CodecResult encode(const ServiceRequest& message, CanFrame& out) {
  const auto op = static_cast<std::uint8_t>(message.op);
  if (!is_known_op(op)) return out_of_range(kRequestOpOffset);
  switch (message.op) {
    case ServiceOp::kReadParam:
      if (find_param(message.param) == nullptr) return out_of_range(kRequestParamOffset);
      break;
    case ServiceOp::kWriteParam:
      if (find_param(message.param) == nullptr) return out_of_range(kRequestParamOffset);
      if (!param_value_in_range(message.param, message.value)) return out_of_range(kRequestValueOffset);
      break;
    case ServiceOp::kReadRuleSegment:
      if (message.segment >= kRuleRecordSegments) return out_of_range(kRequestSegmentOffset);
      break;
    case ServiceOp::kSaveRules:
    case ServiceOp::kEraseRules: break;
  }
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kServiceRequest, message.node, request_length(message.op), frame);
  if (!started.ok()) return started;
  frame.data[kRequestOpOffset] = op;
  switch (message.op) {
    case ServiceOp::kReadParam: frame.data[kRequestParamOffset] = message.param; break;
    case ServiceOp::kWriteParam:
      frame.data[kRequestParamOffset] = message.param;
      le::put_i32(frame.data + kRequestValueOffset, message.value);
      break;
    case ServiceOp::kReadRuleSegment:
      le::put_u16(frame.data + kRequestRuleOffset, message.rule);
      frame.data[kRequestSegmentOffset] = message.segment;
      break;
    case ServiceOp::kSaveRules:
    case ServiceOp::kEraseRules: break;
  }
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, ServiceRequest& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_id(frame, MessageType::kServiceRequest, node);
  if (!checked.ok()) return checked;
  if (frame.length == 0) return CodecResult::failure(CodecStatus::kWrongLength);
  const std::uint8_t op_byte = frame.data[kRequestOpOffset];
  if (!is_known_op(op_byte)) return out_of_range(kRequestOpOffset);
  ServiceRequest request;
  request.node = node;
  request.op = static_cast<ServiceOp>(op_byte);
  if (frame.length != request_length(request.op)) return CodecResult::failure(CodecStatus::kWrongLength);
  switch (request.op) {
    case ServiceOp::kReadParam:
      request.param = frame.data[kRequestParamOffset];
      if (find_param(request.param) == nullptr) return out_of_range(kRequestParamOffset);
      break;
    case ServiceOp::kWriteParam:
      request.param = frame.data[kRequestParamOffset];
      request.value = le::get_i32(frame.data + kRequestValueOffset);
      if (find_param(request.param) == nullptr) return out_of_range(kRequestParamOffset);
      if (!param_value_in_range(request.param, request.value)) return out_of_range(kRequestValueOffset);
      break;
    case ServiceOp::kReadRuleSegment:
      request.rule = le::get_u16(frame.data + kRequestRuleOffset);
      request.segment = frame.data[kRequestSegmentOffset];
      if (request.segment >= kRuleRecordSegments) return out_of_range(kRequestSegmentOffset);
      break;
    case ServiceOp::kSaveRules:
    case ServiceOp::kEraseRules: break;
  }
  out = request;
  return CodecResult::success();
}

CodecResult encode(const ServiceResponse& message, CanFrame& out) {
  const auto op = static_cast<std::uint8_t>(message.op);
  const auto status = static_cast<std::uint8_t>(message.status);
  if (status > kMaxServiceError) return out_of_range(1);
  const bool ok = message.status == ServiceError::kOk;
  if (!is_known_op(op)) {
    if (message.status != ServiceError::kUnknownOp) return out_of_range(0);
  } else {
    switch (message.op) {
      case ServiceOp::kReadParam:
      case ServiceOp::kWriteParam:
        if (ok && !param_value_in_range(message.param, message.value)) {
          return out_of_range(find_param(message.param) == nullptr ? 2 : 3);
        }
        break;
      case ServiceOp::kReadRuleSegment:
        if (message.segment > kSegmentIndexMask) return out_of_range(4);
        if (ok && (message.segment >= kRuleRecordSegments || message.last != is_last_segment(message.segment))) {
          return out_of_range(4);
        }
        break;
      case ServiceOp::kSaveRules:
      case ServiceOp::kEraseRules: break;
    }
  }
  CanFrame frame;
  const CodecResult started =
      start_frame(MessageType::kServiceResponse, message.node, response_length(message.op), frame);
  if (!started.ok()) return started;
  frame.data[0] = op;
  frame.data[1] = status;
  if (is_known_op(op)) {
    switch (message.op) {
      case ServiceOp::kReadParam:
      case ServiceOp::kWriteParam:
        frame.data[2] = message.param;
        le::put_i32(frame.data + 3, message.value);
        break;
      case ServiceOp::kReadRuleSegment:
        le::put_u16(frame.data + 2, message.rule);
        frame.data[4] = static_cast<std::uint8_t>(message.segment | (message.last ? kSegmentLastBit : 0u));
        for (std::uint8_t i = 0; i < kRuleSegmentDataBytes; ++i) frame.data[5 + i] = message.data[i];
        break;
      case ServiceOp::kSaveRules:
      case ServiceOp::kEraseRules: le::put_u16(frame.data + 2, message.rule); break;
    }
  }
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, ServiceResponse& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_id(frame, MessageType::kServiceResponse, node);
  if (!checked.ok()) return checked;
  if (frame.length < kUnknownOpResponseLength) return CodecResult::failure(CodecStatus::kWrongLength);
  const std::uint8_t op = frame.data[0];
  const std::uint8_t status = frame.data[1];
  if (status > kMaxServiceError) return out_of_range(1);
  ServiceResponse response;
  response.node = node;
  response.op = static_cast<ServiceOp>(op);
  response.status = static_cast<ServiceError>(status);
  const bool ok = response.status == ServiceError::kOk;
  if (!is_known_op(op) && response.status != ServiceError::kUnknownOp) return out_of_range(0);
  if (frame.length != response_length(response.op)) return CodecResult::failure(CodecStatus::kWrongLength);
  if (is_known_op(op)) {
    switch (response.op) {
      case ServiceOp::kReadParam:
      case ServiceOp::kWriteParam:
        response.param = frame.data[2];
        response.value = le::get_i32(frame.data + 3);
        if (ok && find_param(response.param) == nullptr) return out_of_range(2);
        if (ok && !param_value_in_range(response.param, response.value)) return out_of_range(3);
        break;
      case ServiceOp::kReadRuleSegment:
        response.rule = le::get_u16(frame.data + 2);
        response.segment = static_cast<std::uint8_t>(frame.data[4] & kSegmentIndexMask);
        response.last = (frame.data[4] & kSegmentLastBit) != 0;
        for (std::uint8_t i = 0; i < kRuleSegmentDataBytes; ++i) response.data[i] = frame.data[5 + i];
        if (ok && (response.segment >= kRuleRecordSegments || response.last != is_last_segment(response.segment))) {
          return out_of_range(4);
        }
        break;
      case ServiceOp::kSaveRules:
      case ServiceOp::kEraseRules: response.rule = le::get_u16(frame.data + 2); break;
    }
  }
  out = response;
  return CodecResult::success();
}

}  // namespace vertebra::protocol
