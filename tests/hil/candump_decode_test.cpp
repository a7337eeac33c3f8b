// tools/candump-decode against the project's codecs (no CAN interface needed): frames encoded by protocol/ are
// written as a candump -L log; the decoder, reading the log with python3-can and protocol/vertebra.dbc with its
// own parser, must give back every field in physical units; frames outside the protocol are flagged; a bad log
// and a bad DBC are errors naming the file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "protocol/codec.hpp"
#include "protocol/messages.hpp"
#include "protocol/service.hpp"
#include "tests/hil/hil_support.hpp"

namespace vertebra::hil_test {
namespace {

using protocol::CanFrame;

std::string log_line(double t, const CanFrame& f) {
  char head[64];
  std::snprintf(head, sizeof head, "(%.6f) vcan0 %03X#", t, static_cast<unsigned>(f.id));
  std::string line = head;
  for (std::uint8_t i = 0; i < f.length; ++i) {
    char byte[4];
    std::snprintf(byte, sizeof byte, "%02X", static_cast<unsigned>(f.data[i]));
    line += byte;
  }
  return line;
}

template <class M>
CanFrame encoded(const M& m) {
  CanFrame f;
  EXPECT_TRUE(protocol::encode(m, f).ok());
  return f;
}

std::vector<nlohmann::json> decode_log(const std::string& dir, const std::vector<std::string>& lines,
                                       int* exit_code = nullptr, std::vector<std::string> extra = {}) {
  const std::string log = dir + "/in.log";
  {
    std::FILE* f = std::fopen(log.c_str(), "w");
    for (const std::string& l : lines) std::fprintf(f, "%s\n", l.c_str());
    std::fclose(f);
  }
  std::vector<std::string> argv = {kDecoder, "--json"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back(log);
  const int code = run(argv, dir, "decode", 60s);
  if (exit_code != nullptr) *exit_code = code;
  std::vector<nlohmann::json> out;
  std::stringstream s(read_file(dir + "/decode.out"));
  std::string line;
  while (std::getline(s, line)) out.push_back(nlohmann::json::parse(line, nullptr, false));
  return out;
}

TEST(CandumpDecode, EveryMessageDecodesToTheCodecsFields) {
  const std::string dir = work_dir("decode_fields");
  protocol::Sample sample;
  sample.node = 4;
  sample.cycle = 513;
  sample.output = 3;
  sample.inputs = {2, protocol::kAbsentLevel, 7, protocol::kAbsentLevel};
  sample.exploration = true;
  protocol::StatusSummary summary{5, protocol::NodeState::kRunning, 17, 3, 999};
  protocol::StatusFrameErrors frame_errors{5, 6, 3, 1};
  protocol::ServiceResponse segment;
  segment.node = 2;
  segment.op = protocol::ServiceOp::kReadRuleSegment;
  segment.rule = 12;
  segment.segment = 4;
  segment.last = true;
  segment.data = {0x11, 0x22, 0x33};
  protocol::ServiceResponse saved;
  saved.node = 2;
  saved.op = protocol::ServiceOp::kSaveRules;
  saved.rule = 7;
  const std::vector<CanFrame> frames = {
      encoded(protocol::Sync{70000, true, true}),
      encoded(protocol::Reward{69999, -1234}),
      encoded(protocol::Sensor{3, static_cast<std::uint16_t>(70000 & 0xFFFF), 5236, -10472}),
      encoded(protocol::Motor{3, 4464, -31416, 31416, false}),
      encoded(sample),
      encoded(summary),
      encoded(frame_errors),
      encoded(protocol::ServiceRequest::write_param(2, protocol::ParamId::kExplorationRate, 250)),
      encoded(segment),
      // Save and erase requests are the op byte alone: a multiplexor value with no signals of its own.
      encoded(protocol::ServiceRequest::save_rules(2)),
      encoded(protocol::ServiceRequest::erase_rules(2)),
      encoded(saved),
  };
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < frames.size(); ++i) lines.push_back(log_line(1000.0 + 0.001 * i, frames[i]));
  int code = -1;
  const std::vector<nlohmann::json> out = decode_log(dir, lines, &code, {"--strict"});
  ASSERT_EQ(code, 0) << read_file(dir + "/decode.err");
  ASSERT_EQ(out.size(), frames.size());
  for (const nlohmann::json& f : out) {
    ASSERT_TRUE(f.is_object());
    EXPECT_TRUE(f["problems"].empty()) << f.dump();
  }
  auto sig = [&](std::size_t i, const char* name) { return out[i]["signals"][name]; };
  EXPECT_EQ(out[0]["message"], "SYNC");
  EXPECT_EQ(sig(0, "cycle"), 70000);
  EXPECT_EQ(sig(0, "episode_start"), 1);
  EXPECT_EQ(sig(0, "learning_enabled"), 1);
  EXPECT_EQ(out[1]["message"], "REWARD");
  EXPECT_EQ(sig(1, "rewarded_cycle"), 69999);
  EXPECT_NEAR(sig(1, "reward").get<double>(), -0.1234, 1e-9);
  EXPECT_EQ(out[2]["message"], "SENSOR_M3");
  EXPECT_EQ(sig(2, "cycle_low"), 70000 & 0xFFFF);
  EXPECT_NEAR(sig(2, "horizontal").get<double>(), 0.5236, 1e-9);
  EXPECT_NEAR(sig(2, "vertical").get<double>(), -1.0472, 1e-9);
  EXPECT_EQ(out[3]["message"], "MOTOR_M3");
  EXPECT_NEAR(sig(3, "horizontal_target").get<double>(), -3.1416, 1e-9);
  EXPECT_NEAR(sig(3, "vertical_target").get<double>(), 3.1416, 1e-9);
  EXPECT_EQ(sig(3, "limp"), 0);
  EXPECT_EQ(out[4]["message"], "SAMPLE_M4");
  EXPECT_EQ(sig(4, "cycle_low"), 513);
  EXPECT_EQ(sig(4, "output"), 3);
  EXPECT_EQ(sig(4, "input1"), 2);
  EXPECT_EQ(sig(4, "input2"), 15);  // absent
  EXPECT_EQ(sig(4, "input3"), 7);
  EXPECT_EQ(sig(4, "exploration"), 1);
  EXPECT_EQ(sig(4, "no_rule"), 0);
  EXPECT_EQ(out[5]["family"], "STATUS");
  EXPECT_EQ(sig(5, "page"), 0);
  EXPECT_EQ(sig(5, "state"), 1);
  EXPECT_EQ(sig(5, "common_rules"), 17);
  EXPECT_EQ(sig(5, "specific_rules"), 3);
  EXPECT_EQ(sig(5, "cycle_low"), 999);
  EXPECT_FALSE(out[5]["signals"].contains("malformed_frames")) << "page 1's signals on page 0";
  EXPECT_EQ(sig(6, "page"), 1);
  EXPECT_EQ(sig(6, "malformed_frames"), 6);
  EXPECT_EQ(sig(6, "unknown_frames"), 3);
  EXPECT_EQ(sig(6, "receive_overruns"), 1);
  EXPECT_FALSE(out[6]["signals"].contains("common_rules"));
  EXPECT_EQ(out[7]["family"], "SVC_REQ");
  EXPECT_EQ(sig(7, "op"), 2);
  EXPECT_EQ(sig(7, "write_param_id"), 1);
  EXPECT_EQ(sig(7, "write_value"), 250);
  EXPECT_EQ(out[8]["family"], "SVC_RESP");
  EXPECT_EQ(sig(8, "rule_index"), 12);
  EXPECT_EQ(sig(8, "segment"), 4);
  EXPECT_EQ(sig(8, "last_segment"), 1);
  EXPECT_EQ(sig(8, "segment_data"), 0x332211);
  EXPECT_EQ(out[9]["message"], "SVC_REQ_M2");
  EXPECT_EQ(sig(9, "op"), 4);
  EXPECT_EQ(sig(10, "op"), 5);
  EXPECT_EQ(out[11]["message"], "SVC_RESP_M2");
  EXPECT_EQ(sig(11, "op"), 4);
  EXPECT_EQ(sig(11, "status"), 0);
  EXPECT_EQ(sig(11, "saved_rules"), 7);
}

TEST(CandumpDecode, FramesOutsideTheProtocolAreFlagged) {
  const std::string dir = work_dir("decode_flags");
  const std::vector<std::string> lines = {
      "(1.000000) vcan0 07E#010203",          // SYNC, wrong length
      "(1.000100) vcan0 1C1#00",              // reserved function: unknown identifier
      "(1.000200) vcan0 144#0500FFFFFFFFFF00",// SAMPLE with output 15 (no output)
      "(1.000300) vcan0 12345678#11",         // extended identifier
  };
  int code = -1;
  const std::vector<nlohmann::json> out = decode_log(dir, lines, &code, {"--strict"});
  EXPECT_EQ(code, 1) << "--strict must fail when frames do not decode";
  ASSERT_EQ(out.size(), lines.size());
  EXPECT_NE(out[0]["problems"].dump().find("length 3"), std::string::npos) << out[0].dump();
  EXPECT_NE(out[1]["problems"].dump().find("unknown identifier"), std::string::npos) << out[1].dump();
  EXPECT_NE(out[2]["problems"].dump().find("output=15 outside"), std::string::npos) << out[2].dump();
  EXPECT_NE(out[3]["problems"].dump().find("extended"), std::string::npos) << out[3].dump();
  // Without --strict the same log is decoded with status 0.
  decode_log(dir, lines, &code);
  EXPECT_EQ(code, 0);
}

TEST(CandumpDecode, BadLogAndBadDbcNameTheFileAndLine) {
  const std::string dir = work_dir("decode_errors");
  int code = -1;
  decode_log(dir, {"(1.000000) vcan0 07E#0C00000002", "this is not a candump line"}, &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(read_file(dir + "/decode.err").find("in.log:2:"), std::string::npos) << read_file(dir + "/decode.err");

  const std::string dbc = dir + "/bad.dbc";
  {
    std::FILE* f = std::fopen(dbc.c_str(), "w");
    std::fprintf(f, "VERSION \"x\"\n\nBO_ 126 SYNC: 5 Plant\n SG_ cycle : 0|32@1+ (1,0) [0|4294967295] \"\" M1\n"
                    " SG_ broken : nonsense\n");
    std::fclose(f);
  }
  decode_log(dir, {"(1.000000) vcan0 07E#0C00000002"}, &code, {"--dbc", dbc});
  EXPECT_EQ(code, 2);
  EXPECT_NE(read_file(dir + "/decode.err").find("bad.dbc:5: malformed SG_"), std::string::npos)
      << read_file(dir + "/decode.err");
}

}  // namespace
}  // namespace vertebra::hil_test
