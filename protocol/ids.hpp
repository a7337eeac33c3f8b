// CAN identifiers of the Vertebra message set (classic CAN 2.0A, 11-bit identifiers).
//
// Layout of the 11-bit identifier:
//
//     bit  10 9 8 7 6 | 5 4 3 2 1 0
//          function   | node id
//
// The function code (5 bits) says what the message is and, being the high bits, sets its priority: a lower
// identifier wins arbitration, so SYNC (function 1) beats REWARD (2), SENSOR (3), MOTOR (4), SAMPLE (5), the
// service frames (12, 13) and STATUS (30). The node id (6 bits) is the module the message is from or about, so
// no two nodes ever transmit the same identifier (CAN requires that: two transmitters of one identifier with
// different data would both win arbitration and then collide in the data field).
//
// Node ids: 0 is never used on the wire; modules are 1..kMaxModuleId (module j runs neuron N_j); the plant
// (the simulator, or on a real robot the node that measures the reward) is kPlantNodeId. Functions 0, 6..11,
// 14..29 are reserved for later message types; function 31 is never used because identifiers 0x7F0..0x7FF
// (the seven high bits all recessive) are forbidden by the original CAN 2.0A specification.
#pragma once

#include <cstdint>

namespace vertebra::protocol {

enum class MessageType : std::uint8_t {
  kUnknown = 0,
  kSync,             // plant -> all: start of control cycle k
  kReward,           // plant -> all: reward of cycle k-1
  kSensor,           // about module j: its joint angles at cycle k (plant in simulation, module j on a robot)
  kMotor,            // module j -> plant / servo: joint targets of cycle k
  kSample,           // module j -> all: its output and quantized inputs of cycle k
  kServiceRequest,   // service client -> module j
  kServiceResponse,  // module j -> service client
  kStatus,           // module j -> all: heartbeat, state, rule counts, error counters (paged)
};
inline constexpr std::uint8_t kMessageTypeCount = 9;  // including kUnknown

// Function codes (identifier bits 10..6).
inline constexpr std::uint8_t kFunctionSync = 0x01;
inline constexpr std::uint8_t kFunctionReward = 0x02;
inline constexpr std::uint8_t kFunctionSensor = 0x03;
inline constexpr std::uint8_t kFunctionMotor = 0x04;
inline constexpr std::uint8_t kFunctionSample = 0x05;
inline constexpr std::uint8_t kFunctionServiceRequest = 0x0C;
inline constexpr std::uint8_t kFunctionServiceResponse = 0x0D;
inline constexpr std::uint8_t kFunctionStatus = 0x1E;

inline constexpr unsigned kNodeBits = 6;
inline constexpr std::uint32_t kNodeMask = (1u << kNodeBits) - 1u;  // 0x3F

inline constexpr std::uint8_t kFirstModuleId = 1;
inline constexpr std::uint8_t kMaxModuleId = 60;  // room for robots far larger than the paper's 5-6 modules
inline constexpr std::uint8_t kPlantNodeId = 62;

constexpr bool is_module_id(std::uint8_t node) { return node >= kFirstModuleId && node <= kMaxModuleId; }

// The function code of a message type (0 for kUnknown).
constexpr std::uint8_t function_code(MessageType type) {
  switch (type) {
    case MessageType::kSync: return kFunctionSync;
    case MessageType::kReward: return kFunctionReward;
    case MessageType::kSensor: return kFunctionSensor;
    case MessageType::kMotor: return kFunctionMotor;
    case MessageType::kSample: return kFunctionSample;
    case MessageType::kServiceRequest: return kFunctionServiceRequest;
    case MessageType::kServiceResponse: return kFunctionServiceResponse;
    case MessageType::kStatus: return kFunctionStatus;
    case MessageType::kUnknown: break;
  }
  return 0;
}

// True when `node` may appear in the identifier of a message of this type: SYNC and REWARD come only from
// the plant, every other type names a module.
constexpr bool node_valid_for(MessageType type, std::uint8_t node) {
  switch (type) {
    case MessageType::kSync:
    case MessageType::kReward: return node == kPlantNodeId;
    case MessageType::kSensor:
    case MessageType::kMotor:
    case MessageType::kSample:
    case MessageType::kServiceRequest:
    case MessageType::kServiceResponse:
    case MessageType::kStatus: return is_module_id(node);
    case MessageType::kUnknown: break;
  }
  return false;
}

// The identifier of (type, node). Returns kInvalidId when the pair is not part of the message set.
inline constexpr std::uint32_t kInvalidId = 0xFFFFFFFFu;
constexpr std::uint32_t make_id(MessageType type, std::uint8_t node) {
  if (!node_valid_for(type, node)) return kInvalidId;
  return (std::uint32_t{function_code(type)} << kNodeBits) | node;
}

struct Classified {
  MessageType type = MessageType::kUnknown;
  std::uint8_t node = 0;  // meaningful only when type != kUnknown
  constexpr bool known() const { return type != MessageType::kUnknown; }
};

// What an identifier is: its message type and node, or kUnknown for any identifier outside the message set
// (reserved function, wrong node for the type, or not an 11-bit identifier).
constexpr Classified classify(std::uint32_t id) {
  if (id > 0x7FFu) return {};
  const auto function = static_cast<std::uint8_t>(id >> kNodeBits);
  const auto node = static_cast<std::uint8_t>(id & kNodeMask);
  MessageType type = MessageType::kUnknown;
  switch (function) {
    case kFunctionSync: type = MessageType::kSync; break;
    case kFunctionReward: type = MessageType::kReward; break;
    case kFunctionSensor: type = MessageType::kSensor; break;
    case kFunctionMotor: type = MessageType::kMotor; break;
    case kFunctionSample: type = MessageType::kSample; break;
    case kFunctionServiceRequest: type = MessageType::kServiceRequest; break;
    case kFunctionServiceResponse: type = MessageType::kServiceResponse; break;
    case kFunctionStatus: type = MessageType::kStatus; break;
    default: return {};
  }
  if (!node_valid_for(type, node)) return {};
  return {type, node};
}

// Acceptance filter (id, mask) for every frame of one type, whatever the node; use with hal::CanFilter.
inline constexpr std::uint32_t kFunctionMask = 0x7FFu & ~kNodeMask;  // 0x7C0
constexpr std::uint32_t type_filter_id(MessageType type) {
  return std::uint32_t{function_code(type)} << kNodeBits;
}

constexpr const char* to_string(MessageType type) {
  switch (type) {
    case MessageType::kSync: return "SYNC";
    case MessageType::kReward: return "REWARD";
    case MessageType::kSensor: return "SENSOR";
    case MessageType::kMotor: return "MOTOR";
    case MessageType::kSample: return "SAMPLE";
    case MessageType::kServiceRequest: return "SERVICE_REQUEST";
    case MessageType::kServiceResponse: return "SERVICE_RESPONSE";
    case MessageType::kStatus: return "STATUS";
    case MessageType::kUnknown: break;
  }
  return "UNKNOWN";
}

}  // namespace vertebra::protocol
