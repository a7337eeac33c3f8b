// Encoders and decoders of every message, freestanding (no heap, no exceptions).
//
//   CodecResult encode(const M& message, CanFrame& out);  // checks every field; writes id, DLC and payload
//   CodecResult decode(const CanFrame& frame, M& out);    // checks, in this order: well-formed frame,
//                                                         // known identifier, type, length, every field
// On failure the output is untouched and the result says why (and, for kOutOfRange, at which payload byte).
// A successful decode followed by encode gives back the identical frame: every payload has exactly one
// encoding (reserved bits must be zero), which the fuzz test checks.
#pragma once

#include <cstdint>

#include "protocol/can_frame.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"
#include "protocol/result.hpp"
#include "protocol/service.hpp"

namespace vertebra::protocol {

CodecResult encode(const Sync& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, Sync& out);

CodecResult encode(const Reward& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, Reward& out);

CodecResult encode(const Sensor& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, Sensor& out);

CodecResult encode(const Motor& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, Motor& out);

CodecResult encode(const Sample& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, Sample& out);

// STATUS is paged: status_page() tells which page a STATUS frame carries (kWrongType, kWrongLength or
// kOutOfRange at offset 0 for a page index >= kStatusPageCount); each page has its own decoder, which fails
// with kOutOfRange at offset 0 when given another page.
CodecResult status_page(const CanFrame& frame, StatusPage& out);
CodecResult encode(const StatusSummary& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusSummary& out);
CodecResult encode(const StatusFrameErrors& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusFrameErrors& out);
CodecResult encode(const StatusLearningErrors& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusLearningErrors& out);
CodecResult encode(const StatusIoErrors& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusIoErrors& out);
CodecResult encode(const StatusLiveness& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusLiveness& out);
CodecResult encode(const StatusRoleAndJoint& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusRoleAndJoint& out);
CodecResult encode(const StatusLostFrames& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusLostFrames& out);
CodecResult encode(const StatusMendedFrames& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, StatusMendedFrames& out);

CodecResult encode(const ServiceRequest& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, ServiceRequest& out);
CodecResult encode(const ServiceResponse& message, CanFrame& out);
CodecResult decode(const CanFrame& frame, ServiceResponse& out);

// The DLC a message type always has (SYNC 5, REWARD 6, SENSOR 6, MOTOR 7, SAMPLE 8, STATUS 8); for the
// service frames, whose length depends on the op, the longest (6 and 8); 0 for kUnknown.
constexpr std::uint8_t max_length(MessageType type) {
  switch (type) {
    case MessageType::kSync: return kSyncLength;
    case MessageType::kReward: return kRewardLength;
    case MessageType::kSensor: return kSensorLength;
    case MessageType::kMotor: return kMotorLength;
    case MessageType::kSample: return kSampleLength;
    case MessageType::kServiceRequest: return 6;
    case MessageType::kServiceResponse: return 8;
    case MessageType::kStatus: return kStatusLength;
    case MessageType::kUnknown: break;
  }
  return 0;
}

}  // namespace vertebra::protocol
