// The committed protocol/vertebra.dbc against the C++ code: every message's identifier and DLC, and every
// signal's start bit, length, byte order, signedness, scale, offset, range and unit. Signals are checked by
// encoding a message with distinct field values through the codec and reading each DBC signal out of the
// frame as a DBC tool would: a wrong start bit, length or scale gives a wrong value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "protocol/codec.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/units.hpp"

#ifndef VERTEBRA_DBC_PATH
#error "VERTEBRA_DBC_PATH must name protocol/vertebra.dbc"
#endif

namespace vertebra::protocol {
namespace {

constexpr int kDbcModules = 24;  // gen_dbc.py's default: modules 1..24 plus the plant

struct DbcSignal {
  std::string name;
  std::string mux;  // "", "M" (the multiplexor) or "m<N>"
  int start = 0;
  int length = 0;
  bool little_endian = true;
  bool is_signed = false;
  double scale = 1;
  double offset = 0;
  double min = 0;
  double max = 0;
  std::string unit;
  int line = 0;
};

struct DbcMessage {
  std::uint32_t id = 0;
  std::string name;
  int dlc = 0;
  std::string sender;
  std::vector<DbcSignal> signals;
  int line = 0;
};

struct Dbc {
  std::map<std::uint32_t, DbcMessage> messages;
  std::vector<std::string> errors;
};

Dbc parse_dbc(const std::string& path) {
  Dbc dbc;
  std::ifstream in(path);
  if (!in) {
    dbc.errors.push_back("cannot open " + path);
    return dbc;
  }
  const std::regex bo(R"(^BO_ (\d+) (\w+): (\d+) (\w+)$)");
  const std::regex sg(
      R"re(^ SG_ (\w+)(?: (M|m\d+))? : (\d+)\|(\d+)@([01])([+-]) \(([-0-9.eE]+),([-0-9.eE]+)\) )re"
      R"re(\[([-0-9.eE]+)\|([-0-9.eE]+)\] "([^"]*)" ([\w,]+)$)re");
  std::string line;
  int number = 0;
  DbcMessage* current = nullptr;
  while (std::getline(in, line)) {
    ++number;
    std::smatch m;
    if (line.rfind("BO_ ", 0) == 0) {
      if (!std::regex_match(line, m, bo)) {
        dbc.errors.push_back(path + ":" + std::to_string(number) + ": unparsable BO_ line");
        current = nullptr;
        continue;
      }
      DbcMessage message;
      message.id = static_cast<std::uint32_t>(std::stoul(m[1]));
      message.name = m[2];
      message.dlc = std::stoi(m[3]);
      message.sender = m[4];
      message.line = number;
      if (dbc.messages.count(message.id) != 0) {
        dbc.errors.push_back(path + ":" + std::to_string(number) + ": duplicate identifier " + m[1].str());
      }
      current = &(dbc.messages[message.id] = message);
    } else if (line.rfind(" SG_ ", 0) == 0) {
      if (current == nullptr || !std::regex_match(line, m, sg)) {
        dbc.errors.push_back(path + ":" + std::to_string(number) + ": unparsable or orphan SG_ line");
        continue;
      }
      DbcSignal s;
      s.name = m[1];
      s.mux = m[2];
      s.start = std::stoi(m[3]);
      s.length = std::stoi(m[4]);
      s.little_endian = m[5] == "1";
      s.is_signed = m[6] == "-";
      s.scale = std::stod(m[7]);
      s.offset = std::stod(m[8]);
      s.min = std::stod(m[9]);
      s.max = std::stod(m[10]);
      s.unit = m[11];
      s.line = number;
      current->signals.push_back(s);
    } else if (line.empty()) {
      current = nullptr;
    }
  }
  return dbc;
}

// A little-endian (Intel) signal's raw value, as DBC tools extract it.
std::int64_t extract(const CanFrame& frame, const DbcSignal& s) {
  std::uint64_t payload = 0;
  for (int i = 0; i < 8; ++i) payload |= std::uint64_t{frame.data[i]} << (8 * i);
  const std::uint64_t mask = s.length == 64 ? ~0ull : ((1ull << s.length) - 1);
  std::uint64_t raw = (payload >> s.start) & mask;
  if (s.is_signed && (raw >> (s.length - 1)) != 0) raw |= ~mask;
  return static_cast<std::int64_t>(raw);
}

double physical(const CanFrame& frame, const DbcSignal& s) {
  return static_cast<double>(extract(frame, s)) * s.scale + s.offset;
}

struct Expected {
  double value;
  double min;
  double max;
  const char* unit;
};

using Expectations = std::map<std::string, Expected>;

constexpr double kAngleMax = static_cast<double>(kMaxAngleRaw) / kAngleUnitsPerRadian;
constexpr double kSpeedMax = static_cast<double>(kMaxSpeedRaw) / kSpeedUnitsPerMps;
constexpr double kU16 = 65535;
constexpr double kU32 = 4294967295.0;

Expected plain(double value, double max) { return {value, 0, max, ""}; }
Expected angle_of(std::int16_t raw) { return {raw_to_angle<double>(raw), -kAngleMax, kAngleMax, "rad"}; }
Expected counter(std::uint16_t value) { return {static_cast<double>(value), 0, kU16, ""}; }
Expected flag(bool value) { return plain(value ? 1 : 0, 1); }

class DbcTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dbc_ = new Dbc(parse_dbc(VERTEBRA_DBC_PATH)); }
  static void TearDownTestSuite() {
    delete dbc_;
    dbc_ = nullptr;
  }

  const DbcMessage* message(std::uint32_t id) const {
    auto it = dbc_->messages.find(id);
    return it == dbc_->messages.end() ? nullptr : &it->second;
  }

  // Every signal of the DBC message for frame.id that belongs to the variant `mux` (-1: not multiplexed)
  // must appear in `expected` with the same value, range and unit, and vice versa.
  void check_signals(const CanFrame& frame, int mux, const Expectations& expected) {
    const DbcMessage* m = message(frame.id);
    ASSERT_NE(m, nullptr) << "no DBC message for identifier " << frame.id;
    std::set<std::string> seen;
    std::uint64_t used_bits = 0;
    for (const DbcSignal& s : m->signals) {
      if (!s.mux.empty() && s.mux != "M" && std::stoi(s.mux.substr(1)) != mux) continue;
      SCOPED_TRACE(m->name + "." + s.name + " (vertebra.dbc line " + std::to_string(s.line) + ")");
      EXPECT_TRUE(s.little_endian);
      EXPECT_LE(s.start + s.length, 8 * frame.length) << "signal beyond the frame's " << int{frame.length} << " bytes";
      const std::uint64_t bits = ((s.length == 64 ? ~0ull : ((1ull << s.length) - 1)) << s.start);
      EXPECT_EQ(used_bits & bits, 0u) << "overlaps another signal";
      used_bits |= bits;
      auto it = expected.find(s.name);
      if (it == expected.end()) {
        ADD_FAILURE() << "signal not described by the code";
        continue;
      }
      seen.insert(s.name);
      EXPECT_NEAR(physical(frame, s), it->second.value, 1e-9);
      EXPECT_NEAR(s.min, it->second.min, 1e-9);
      EXPECT_NEAR(s.max, it->second.max, 1e-9);
      EXPECT_EQ(s.unit, it->second.unit);
    }
    for (const auto& [name, unused] : expected) {
      EXPECT_EQ(seen.count(name), 1u) << m->name << " lacks signal " << name << " (mux " << mux << ")";
    }
  }

  static Dbc* dbc_;
};

Dbc* DbcTest::dbc_ = nullptr;

TEST_F(DbcTest, ParsesCleanly) {
  for (const std::string& error : dbc_->errors) ADD_FAILURE() << error;
  EXPECT_EQ(dbc_->messages.size(), 2u + 6u * kDbcModules);
}

TEST_F(DbcTest, IdentifiersNamesSendersAndDlcsMatchTheCode) {
  struct Kind {
    MessageType type;
    const char* prefix;
  };
  const Kind per_module[] = {{MessageType::kSensor, "SENSOR_M"},     {MessageType::kMotor, "MOTOR_M"},
                             {MessageType::kSample, "SAMPLE_M"},     {MessageType::kServiceRequest, "SVC_REQ_M"},
                             {MessageType::kServiceResponse, "SVC_RESP_M"}, {MessageType::kStatus, "STATUS_M"}};
  const DbcMessage* sync = message(make_id(MessageType::kSync, kPlantNodeId));
  ASSERT_NE(sync, nullptr);
  EXPECT_EQ(sync->name, "SYNC");
  EXPECT_EQ(sync->dlc, kSyncLength);
  EXPECT_EQ(sync->sender, "Plant");
  const DbcMessage* reward = message(make_id(MessageType::kReward, kPlantNodeId));
  ASSERT_NE(reward, nullptr);
  EXPECT_EQ(reward->name, "REWARD");
  EXPECT_EQ(reward->dlc, kRewardLength);
  for (int j = 1; j <= kDbcModules; ++j) {
    for (const Kind& kind : per_module) {
      const std::uint32_t id = make_id(kind.type, static_cast<std::uint8_t>(j));
      const DbcMessage* m = message(id);
      ASSERT_NE(m, nullptr) << kind.prefix << j << " missing (identifier " << id << ")";
      EXPECT_EQ(m->name, kind.prefix + std::to_string(j));
      EXPECT_EQ(m->dlc, max_length(kind.type)) << m->name;
      const bool from_module = kind.type != MessageType::kSensor && kind.type != MessageType::kServiceRequest;
      if (from_module) {
        EXPECT_EQ(m->sender, "Module" + std::to_string(j));
      }
    }
  }
  for (const auto& [id, m] : dbc_->messages) {
    const Classified c = classify(id);
    EXPECT_TRUE(c.known()) << m.name << " has an identifier outside the message set";
  }
}

TEST_F(DbcTest, CycleMessageSignals) {
  CanFrame frame;
  ASSERT_TRUE(encode(Sync{0xA1B2C3D4u, false, true}, frame).ok());
  check_signals(frame, -1,
                {{"cycle", plain(0xA1B2C3D4u, kU32)}, {"episode_start", flag(false)}, {"learning_enabled", flag(true)}});
  ASSERT_TRUE(encode(Sync{7, true, false}, frame).ok());
  check_signals(frame, -1, {{"cycle", plain(7, kU32)}, {"episode_start", flag(true)}, {"learning_enabled", flag(false)}});

  ASSERT_TRUE(encode(Reward{0x01020304u, -12345, 2000}, frame).ok());
  check_signals(frame, -1, {{"rewarded_cycle", plain(0x01020304u, kU32)},
                            {"reward", {raw_to_speed<double>(-12345), -kSpeedMax, kSpeedMax, "m/s"}},
                            {"previous_reward", {raw_to_speed<double>(2000), -kSpeedMax, kSpeedMax, "m/s"}}});

  for (std::uint8_t j = 1; j <= kDbcModules; ++j) {
    ASSERT_TRUE(encode(Sensor{j, 0xBEEF, -31416, 12345, -777}, frame).ok());
    check_signals(frame, -1,
                  {{"cycle_low", plain(0xBEEF, kU16)}, {"horizontal", angle_of(-31416)}, {"vertical", angle_of(12345)},
                   {"goal_bearing", angle_of(-777)}});
    ASSERT_TRUE(encode(Motor{j, 0x1357, 2468, -1111, true}, frame).ok());
    check_signals(frame, -1,
                  {{"cycle_low", plain(0x1357, kU16)}, {"horizontal_target", angle_of(2468)},
                   {"vertical_target", angle_of(-1111)}, {"limp", flag(true)}});
    Sample sample;
    sample.node = j;
    sample.cycle = 0x2468;
    sample.output = 5;
    sample.inputs = {1, kSampleMaxLevel, kAbsentLevel, 7};
    sample.exploration = true;
    sample.specific_rule = true;
    ASSERT_TRUE(encode(sample, frame).ok());
    const double none = kSampleNibbleNone;
    check_signals(frame, -1,
                  {{"cycle_low", plain(0x2468, kU16)}, {"output", plain(5, kSampleMaxLevel)},
                   {"previous_output", plain(none, none)}, {"input1", plain(1, none)},
                   {"input2", plain(kSampleMaxLevel, none)}, {"input3", plain(none, none)}, {"input4", plain(7, none)},
                   {"previous_input1", plain(none, none)}, {"previous_input2", plain(none, none)},
                   {"previous_input3", plain(none, none)}, {"previous_input4", plain(none, none)},
                   {"no_rule", flag(false)}, {"exploration", flag(true)}, {"specific_rule", flag(true)}});
    sample.no_rule = true;
    sample.exploration = false;
    sample.specific_rule = false;
    sample.has_previous = true;
    sample.previous_output = 2;
    sample.previous_inputs = {0, kAbsentLevel, 11, 3};
    ASSERT_TRUE(encode(sample, frame).ok());
    check_signals(frame, -1,
                  {{"cycle_low", plain(0x2468, kU16)}, {"output", plain(5, kSampleMaxLevel)},
                   {"previous_output", plain(2, none)}, {"input1", plain(1, none)},
                   {"input2", plain(kSampleMaxLevel, none)}, {"input3", plain(none, none)}, {"input4", plain(7, none)},
                   {"previous_input1", plain(0, none)}, {"previous_input2", plain(none, none)},
                   {"previous_input3", plain(11, none)}, {"previous_input4", plain(3, none)},
                   {"no_rule", flag(true)}, {"exploration", flag(false)}, {"specific_rule", flag(false)}});
  }
}

TEST_F(DbcTest, StatusPages) {
  const double page_max = kStatusPageCount - 1;
  for (std::uint8_t j = 1; j <= kDbcModules; ++j) {
    CanFrame frame;
    ASSERT_TRUE(encode(StatusSummary{j, NodeState::kError, 0x0102, 0x0304, 0x0506}, frame).ok());
    check_signals(frame, 0,
                  {{"page", plain(0, page_max)}, {"state", plain(3, kNodeStateCount - 1)},
                   {"common_rules", {0x0102, 0, kU16, "rules"}}, {"specific_rules", {0x0304, 0, kU16, "rules"}},
                   {"cycle_low", plain(0x0506, kU16)}});
    ASSERT_TRUE(encode(StatusFrameErrors{j, 11, 22, 33}, frame).ok());
    check_signals(frame, 1,
                  {{"page", plain(1, page_max)}, {"malformed_frames", counter(11)}, {"unknown_frames", counter(22)},
                   {"receive_overruns", counter(33)}});
    ASSERT_TRUE(encode(StatusLearningErrors{j, 44, 55, 66}, frame).ok());
    check_signals(frame, 2,
                  {{"page", plain(2, page_max)}, {"missing_rewards", counter(44)}, {"missing_samples", counter(55)},
                   {"table_overflows", counter(66)}});
    ASSERT_TRUE(encode(StatusIoErrors{j, 77, 88, 65535}, frame).ok());
    check_signals(frame, 3,
                  {{"page", plain(3, page_max)}, {"send_failures", counter(77)}, {"storage_errors", counter(88)},
                   {"late_frames", counter(65535)}});
    const std::uint8_t feeder = j == 1 ? 1 : static_cast<std::uint8_t>(j - 1);
    ASSERT_TRUE(encode(StatusLiveness{j, feeder, j == 1, 1, 2, 3}, frame).ok());
    check_signals(frame, 4,
                  {{"page", plain(4, page_max)}, {"feeder_module", {static_cast<double>(feeder), 1, kMaxModuleId, ""}},
                   {"plays_head", flag(j == 1)}, {"peers_lost", counter(1)}, {"peers_back", counter(2)},
                   {"rewirings", counter(3)}});
    ASSERT_TRUE(encode(StatusRoleAndJoint{j, 4, 5, 500}, frame).ok());
    check_signals(frame, 5,
                  {{"page", plain(5, page_max)}, {"role_changes", counter(4)}, {"role_refusals", counter(5)},
                   {"joint_stalls", counter(500)}});
    ASSERT_TRUE(encode(StatusLostFrames{j, 6, 7, 8}, frame).ok());
    check_signals(frame, 6,
                  {{"page", plain(6, page_max)}, {"implied_syncs", counter(6)}, {"missing_sensors", counter(7)},
                   {"estimated_phases", counter(8)}});
    ASSERT_TRUE(encode(StatusMendedFrames{j, 9, 10, 65535}, frame).ok());
    check_signals(frame, 7,
                  {{"page", plain(7, page_max)}, {"mended_samples", counter(9)}, {"mended_rewards", counter(10)},
                   {"gapped_horizons", counter(65535)}});
  }
}

TEST_F(DbcTest, ServiceFrames) {
  const Expected op_range{0, 1, 5, ""};
  auto op = [&](int value) { return Expected{static_cast<double>(value), op_range.min, op_range.max, ""}; };
  const double params = static_cast<double>(kParams.size());
  auto param = [&](ParamId id) { return Expected{static_cast<double>(id), 1, params, ""}; };
  const double i32_min = -2147483648.0;
  const double i32_max = 2147483647.0;
  auto value = [&](std::int32_t v) { return Expected{static_cast<double>(v), i32_min, i32_max, ""}; };
  const double error_max = kMaxServiceError;
  auto status = [&](ServiceError e) { return Expected{static_cast<double>(e), 0, error_max, ""}; };

  for (std::uint8_t j = 1; j <= kDbcModules; ++j) {
    CanFrame frame;
    ASSERT_TRUE(encode(ServiceRequest::read_param(j, ParamId::kWindowFill), frame).ok());
    check_signals(frame, 1, {{"op", op(1)}, {"read_param_id", param(ParamId::kWindowFill)}});
    ASSERT_TRUE(encode(ServiceRequest::write_param(j, ParamId::kSliceBudget, 987654), frame).ok());
    check_signals(frame, 2, {{"op", op(2)}, {"write_param_id", param(ParamId::kSliceBudget)}, {"write_value", value(987654)}});
    ASSERT_TRUE(encode(ServiceRequest::read_rule_segment(j, 0x4321, 3), frame).ok());
    check_signals(frame, 3, {{"op", op(3)}, {"rule_index", plain(0x4321, kU16)},
                             {"segment", plain(3, kRuleRecordSegments - 1)}});
    ASSERT_TRUE(encode(ServiceRequest::save_rules(j), frame).ok());
    check_signals(frame, 4, {{"op", op(4)}});
    ASSERT_TRUE(encode(ServiceRequest::erase_rules(j), frame).ok());
    check_signals(frame, 5, {{"op", op(5)}});

    ServiceResponse r;
    r.node = j;
    r.op = ServiceOp::kReadParam;
    r.status = ServiceError::kOk;
    r.param = static_cast<std::uint8_t>(ParamId::kAlpha);
    r.value = 500;
    ASSERT_TRUE(encode(r, frame).ok());
    check_signals(frame, 1, {{"op", op(1)}, {"status", status(ServiceError::kOk)},
                             {"read_param_id", param(ParamId::kAlpha)}, {"read_value", value(500)}});
    r.op = ServiceOp::kWriteParam;
    r.status = ServiceError::kValueOutOfRange;
    r.param = static_cast<std::uint8_t>(ParamId::kMaxDepth);
    r.value = -7;
    ASSERT_TRUE(encode(r, frame).ok());
    check_signals(frame, 2, {{"op", op(2)}, {"status", status(ServiceError::kValueOutOfRange)},
                             {"write_param_id", param(ParamId::kMaxDepth)}, {"write_value", value(-7)}});
    ASSERT_TRUE(make_rule_segment(j, 0x0A0B, RuleBytes{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0xC1, 0xD2, 0xE3}, 4, r).ok());
    ASSERT_TRUE(encode(r, frame).ok());
    check_signals(frame, 3, {{"op", op(3)}, {"status", status(ServiceError::kOk)},
                             {"rule_index", plain(0x0A0B, kU16)}, {"segment", plain(4, kRuleRecordSegments - 1)},
                             {"last_segment", flag(true)}, {"segment_data", plain(0xE3D2C1, 16777215.0)}});
    r = ServiceResponse{};
    r.node = j;
    r.op = ServiceOp::kSaveRules;
    r.rule = 123;
    ASSERT_TRUE(encode(r, frame).ok());
    check_signals(frame, 4, {{"op", op(4)}, {"status", status(ServiceError::kOk)},
                             {"saved_rules", {123, 0, kU16, "rules"}}});
    r.op = ServiceOp::kEraseRules;
    r.status = ServiceError::kStorageFailed;
    r.rule = 9;
    ASSERT_TRUE(encode(r, frame).ok());
    check_signals(frame, 5, {{"op", op(5)}, {"status", status(ServiceError::kStorageFailed)},
                             {"remaining_rules", {9, 0, kU16, "rules"}}});
  }
}

}  // namespace
}  // namespace vertebra::protocol
