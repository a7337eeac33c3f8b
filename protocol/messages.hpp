// The messages of one control cycle and the STATUS heartbeat, as plain structs holding wire units.
// Byte layouts (little-endian; offsets in bytes) are given per message; docs/protocol.md has the full tables
// and protocol/vertebra.dbc the same in DBC form.
#pragma once

#include <array>
#include <cstdint>

#include "protocol/ids.hpp"
#include "protocol/units.hpp"

namespace vertebra::protocol {

// Quantized levels and output indices travel as uint8: 0..kMaxLevel, or kAbsentLevel for an input the neuron
// does not have.
inline constexpr std::uint8_t kMaxLevel = 63;
inline constexpr std::uint8_t kAbsentLevel = 0xFF;
inline constexpr std::uint8_t kMaxInputs = 4;  // inputs per neuron carried by SAMPLE

constexpr bool is_level_or_absent(std::uint8_t level) { return level <= kMaxLevel || level == kAbsentLevel; }

// SYNC, plant -> all, DLC 5: [0..3] cycle uint32, [4] flags.
inline constexpr std::uint8_t kSyncLength = 5;
inline constexpr std::uint8_t kSyncEpisodeStart = 0x01;    // first cycle of an episode: forget cycle k-1
inline constexpr std::uint8_t kSyncLearningEnabled = 0x02; // modules learn (else they act on the rules they have)
inline constexpr std::uint8_t kSyncFlagsMask = kSyncEpisodeStart | kSyncLearningEnabled;
struct Sync {
  std::uint32_t cycle = 0;
  bool episode_start = false;
  bool learning_enabled = false;
  friend constexpr bool operator==(const Sync&, const Sync&) = default;
};

// REWARD, plant -> all, DLC 8: [0..3] rewarded cycle uint32, [4..5] reward int16 (1e-4 m/s, |raw| <= 32767),
// [6..7] the reward of the cycle before it, as the REWARD before this one carried it, or kNoPreviousReward (the
// first cycle of an episode). The repeat is for a node that lost that REWARD: at 5% independent loss, two in a
// row are lost 0.25% of the time, and a node that mends a lost reward keeps the same window as its peers
// (docs/robustness.md).
inline constexpr std::uint8_t kRewardLength = 8;
inline constexpr std::int16_t kNoPreviousReward = -32768;
struct Reward {
  std::uint32_t cycle = 0;    // the cycle whose outputs earned this reward (k-1 when sent after SYNC(k))
  std::int16_t reward = 0;    // forward speed of the centre of mass over that period, 1e-4 m/s
  std::int16_t previous = kNoPreviousReward;  // cycle - 1's reward, or kNoPreviousReward
  friend constexpr bool operator==(const Reward&, const Reward&) = default;
};

// SENSOR about module j, DLC 8: [0..1] cycle low 16 bits, [2..3] horizontal, [4..5] vertical angle
// (int16, 1e-4 rad, |raw| <= 31416), [6..7] goal bearing (int16, 1e-4 rad, |raw| <= 31416, or kNoBearing).
// In simulation the plant sends it; on a real robot module j broadcasts its own. The identifier carries j either
// way, so a neighbour that needs j's leg position hears it. The goal bearing is where the robot's goal lies,
// seen from the body's heading (positive: to the left), as a module with an IMU or compass and the goal's
// direction (or a position fix, for a goal point) would measure it; kNoBearing where the module has none.
inline constexpr std::uint8_t kSensorLength = 8;
inline constexpr std::int16_t kNoBearing = -32768;
struct Sensor {
  std::uint8_t node = 0;        // module j the angles belong to
  std::uint16_t cycle = 0;      // low 16 bits of the cycle the measurement belongs to
  std::int16_t horizontal = 0;  // 1e-4 rad
  std::int16_t vertical = 0;    // 1e-4 rad
  std::int16_t bearing = kNoBearing;  // 1e-4 rad, counterclockwise from the body's heading to the goal
  friend constexpr bool operator==(const Sensor&, const Sensor&) = default;
};

// MOTOR from module j, DLC 7: [0..1] cycle low, [2..3] horizontal, [4..5] vertical target (int16, 1e-4 rad,
// |raw| <= 31416), [6] flags: bit 0 limp (motors off; targets ignored).
inline constexpr std::uint8_t kMotorLength = 7;
inline constexpr std::uint8_t kMotorLimp = 0x01;
inline constexpr std::uint8_t kMotorFlagsMask = kMotorLimp;
struct Motor {
  std::uint8_t node = 0;
  std::uint16_t cycle = 0;
  std::int16_t horizontal = 0;
  std::int16_t vertical = 0;
  bool limp = false;
  friend constexpr bool operator==(const Motor&, const Motor&) = default;
};

// SAMPLE from module j, DLC 8: [0..1] cycle low, [2] output index (low nibble) and the previous cycle's (high
// nibble), [3..4] input levels, a nibble each (input 1 in the low nibble of [3]), [5..6] the previous cycle's
// input levels, [7] flags. What peers take as delayed input and as pooled experience. Each SAMPLE repeats the
// module's SAMPLE of cycle k-1, so a peer that lost that one can still stage it (docs/protocol.md). A nibble
// holds a level 0..kSampleMaxLevel, or kSampleNibbleNone: an absent input, or no previous sample (previous
// output nibble, with all four previous input nibbles none too) when the module did not decide in cycle k-1.
inline constexpr std::uint8_t kSampleLength = 8;
inline constexpr std::uint8_t kSampleMaxLevel = 14;
inline constexpr std::uint8_t kSampleNibbleNone = 0x0F;
inline constexpr std::uint8_t kSampleNoRule = 0x01;        // no rule applied: the output was drawn at random
inline constexpr std::uint8_t kSampleExploration = 0x02;   // exploration: random output despite a rule
inline constexpr std::uint8_t kSampleSpecificRule = 0x04;  // the deciding rule was specific to this module
inline constexpr std::uint8_t kSampleFlagsMask = kSampleNoRule | kSampleExploration | kSampleSpecificRule;
struct Sample {
  std::uint8_t node = 0;
  std::uint16_t cycle = 0;
  std::uint8_t output = 0;
  std::array<std::uint8_t, kMaxInputs> inputs = {kAbsentLevel, kAbsentLevel, kAbsentLevel, kAbsentLevel};
  bool no_rule = false;        // kSampleNoRule
  bool exploration = false;    // kSampleExploration
  bool specific_rule = false;  // kSampleSpecificRule; never together with no_rule
  // The module's SAMPLE of cycle `cycle - 1` (its output and inputs; the flags are not repeated), if it sent one.
  bool has_previous = false;
  std::uint8_t previous_output = 0;
  std::array<std::uint8_t, kMaxInputs> previous_inputs = {kAbsentLevel, kAbsentLevel, kAbsentLevel, kAbsentLevel};
  friend constexpr bool operator==(const Sample&, const Sample&) = default;
};

// STATUS from module j, DLC 8, paged: [0] page, then per page. Counters are 32-bit in the node and saturate at
// 65535 on the wire (see saturate_counter).
inline constexpr std::uint8_t kStatusLength = 8;
enum class StatusPage : std::uint8_t {
  kSummary = 0,         // [1] state, [2..3] common rules, [4..5] specific rules, [6..7] cycle low
  kFrameErrors = 1,     // [1] 0, [2..3] malformed frames, [4..5] unknown frames, [6..7] receive overruns
  kLearningErrors = 2,  // [1] 0, [2..3] missing rewards, [4..5] missing samples, [6..7] rule table overflows
  kIoErrors = 3,        // [1] 0, [2..3] send failures, [4..5] storage errors, [6..7] late frames
  kLiveness = 4,        // [1] wiring, [2..3] peers lost, [4..5] peers back, [6..7] rewirings
  kRoleAndJoint = 5,    // [1] 0, [2..3] role changes, [4..5] role refusals, [6..7] joint stalls
  kLostFrames = 6,      // [1] 0, [2..3] implied SYNCs, [4..5] missing SENSORs, [6..7] estimated phases
  kMendedFrames = 7,    // [1] 0, [2..3] mended SAMPLEs, [4..5] mended REWARDs, [6..7] gapped horizons
};
inline constexpr std::uint8_t kStatusPageCount = 8;
inline constexpr std::uint8_t kStatusErrorPageCount = kStatusPageCount - 1;  // every page but the summary

enum class NodeState : std::uint8_t {
  kBooting = 0,
  kRunning = 1,      // acting and learning
  kLearningOff = 2,  // acting on its rules, not learning
  kError = 3,        // a fault stopped it (joint limp)
  kStartingUp = 4,   // acting, its samples not learned from: the body's start-up (RobotProfile::warmup_cycles)
};
inline constexpr std::uint8_t kNodeStateCount = 5;

struct StatusSummary {
  std::uint8_t node = 0;
  NodeState state = NodeState::kBooting;
  std::uint16_t common_rules = 0;
  std::uint16_t specific_rules = 0;
  std::uint16_t cycle = 0;  // low 16 bits of the last SYNC seen
  friend constexpr bool operator==(const StatusSummary&, const StatusSummary&) = default;
};

struct StatusFrameErrors {
  std::uint8_t node = 0;
  std::uint16_t malformed_frames = 0;  // known identifier, bad length or field
  std::uint16_t unknown_frames = 0;    // identifier outside the message set
  std::uint16_t receive_overruns = 0;  // frames lost in the port's receive queue
  friend constexpr bool operator==(const StatusFrameErrors&, const StatusFrameErrors&) = default;
};

struct StatusLearningErrors {
  std::uint8_t node = 0;
  std::uint16_t missing_rewards = 0;   // cycles closed without their REWARD
  std::uint16_t missing_samples = 0;   // peers' SAMPLEs not heard for a closed cycle
  std::uint16_t table_overflows = 0;   // rules dropped because the rule table was full
  friend constexpr bool operator==(const StatusLearningErrors&, const StatusLearningErrors&) = default;
};

struct StatusIoErrors {
  std::uint8_t node = 0;
  std::uint16_t send_failures = 0;   // frames the port refused (queue full, bus off)
  std::uint16_t storage_errors = 0;  // failed save/load/erase of the rule table
  std::uint16_t late_frames = 0;     // frames for a cycle already closed
  friend constexpr bool operator==(const StatusIoErrors&, const StatusIoErrors&) = default;
};

// The liveness page's [1], the node's wiring now: bits 0..5 the module whose phase it follows (its feeder; its
// own id while it plays the head), bit 6 reserved (0), bit 7 set while it plays the head.
inline constexpr std::uint8_t kWiringFeederMask = 0x3F;
inline constexpr std::uint8_t kWiringPlaysHead = 0x80;
static_assert(kMaxModuleId <= kWiringFeederMask, "a module id must fit the wiring byte's feeder bits");

struct StatusLiveness {
  std::uint8_t node = 0;
  std::uint8_t feeder_module = 0;  // 1..kMaxModuleId
  bool plays_head = false;
  std::uint16_t peers_lost = 0;    // peers taken for dead after two silent cycles
  std::uint16_t peers_back = 0;    // of those, heard again
  std::uint16_t rewirings = 0;     // changes of the feeder or of the role
  friend constexpr bool operator==(const StatusLiveness&, const StatusLiveness&) = default;
};

struct StatusRoleAndJoint {
  std::uint8_t node = 0;
  std::uint16_t role_changes = 0;   // took the head's role, or gave it back
  std::uint16_t role_refusals = 0;  // role changes whose rules the learner could not take
  std::uint16_t joint_stalls = 0;   // decisions whose previous targets the joint did not follow
  friend constexpr bool operator==(const StatusRoleAndJoint&, const StatusRoleAndJoint&) = default;
};

struct StatusLostFrames {
  std::uint8_t node = 0;
  std::uint16_t implied_syncs = 0;     // cycles opened without their SYNC (by REWARD, or the joint's reading)
  std::uint16_t missing_sensors = 0;   // decisions taken at the timeout without the cycle's SENSOR
  std::uint16_t estimated_phases = 0;  // phase inputs estimated because the feeder's SAMPLE was not heard
  friend constexpr bool operator==(const StatusLostFrames&, const StatusLostFrames&) = default;
};

struct StatusMendedFrames {
  std::uint8_t node = 0;
  std::uint16_t mended_samples = 0;   // lost peer SAMPLEs taken from the next SAMPLE's repeat
  std::uint16_t mended_rewards = 0;   // lost REWARDs taken from the next REWARD's repeat
  std::uint16_t gapped_horizons = 0;  // cycles credited with fewer rewards than the horizon
  friend constexpr bool operator==(const StatusMendedFrames&, const StatusMendedFrames&) = default;
};

}  // namespace vertebra::protocol
