// Writes the seed corpora of the fuzz targets whose inputs are binary (tests/fuzz/corpus/<target>/), from the
// codecs and the node themselves, so that every seed is a well-formed input the fuzzer mutates from:
//   fuzz_codecs: one frame of every message type; fuzz_rule_record: a rule served as its five segments;
//   fuzz_learner_image: a learned image as stored (mode 0) and its body behind a made header (mode 1);
//   fuzz_provisioning: records of the step profiles as a page holds them (mode 0), their bodies (mode 1);
//   fuzz_node: cycles, a save, a restart, a flipped flash bit, an erase, a power cut mid-save;
//   fuzz_slcan: SLCAN streams, their frame lines written by the codec: what the kernel sends when the interface
//   goes up (commands, then frames), lower-case and CRLF lines, extended and remote frames, replies, an
//   over-long line and each kind of bad line.
// The text targets' seeds (robot files, sample CSVs) are copies of the shipped files. Run by hand:
//   build/fuzz/tests/fuzz/fuzz_make_corpus tests/fuzz/corpus
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/module_node.hpp"
#include "firmware/app/provisioning_record.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/host/memory_storage.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "protocol/codec.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/slcan.hpp"

namespace {

using namespace vertebra;
using Bytes = std::vector<std::uint8_t>;

std::filesystem::path g_root;

void write(const std::string& target, const std::string& name, const Bytes& bytes) {
  const std::filesystem::path dir = g_root / target;
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// A frame in the fuzzers' 11-byte form: identifier (2, little-endian), DLC, 8 data bytes.
void put_frame(Bytes& out, const protocol::CanFrame& f) {
  out.push_back(static_cast<std::uint8_t>(f.id & 0xFFu));
  out.push_back(static_cast<std::uint8_t>(f.id >> 8));
  out.push_back(f.length);
  for (std::uint8_t b : f.data) out.push_back(b);
}

template <class M>
Bytes frame_of(const M& m) {
  protocol::CanFrame f;
  if (!protocol::encode(m, f).ok()) {
    std::fprintf(stderr, "make_corpus: a seed message does not encode\n");
    std::exit(1);
  }
  Bytes b;
  put_frame(b, f);
  return b;
}

void codecs() {
  using namespace protocol;
  write("fuzz_codecs", "sync", frame_of(Sync{70000, false, true}));
  write("fuzz_codecs", "reward", frame_of(Reward{69999, -1234}));
  write("fuzz_codecs", "sensor", frame_of(Sensor{3, 4464, 1500, -200, 9000}));
  write("fuzz_codecs", "motor", frame_of(Motor{2, 4464, -7000, 300, false}));
  Sample s;
  s.node = 4;
  s.cycle = 65535;
  s.output = 3;
  s.inputs = {1, kAbsentLevel, 2, kAbsentLevel};
  s.exploration = true;
  write("fuzz_codecs", "sample", frame_of(s));
  write("fuzz_codecs", "service_request_save", frame_of(ServiceRequest::save_rules(2)));
  write("fuzz_codecs", "service_request_write",
        frame_of(ServiceRequest::write_param(5, ParamId::kOptimism, 20)));
  write("fuzz_codecs", "service_request_segment", frame_of(ServiceRequest::read_rule_segment(1, 300, 4)));
  ServiceResponse r;
  r.node = 2;
  r.op = ServiceOp::kReadRuleSegment;
  r.rule = 12;
  r.segment = 4;
  r.last = true;
  r.data = {1, 2, 3};
  write("fuzz_codecs", "service_response_segment", frame_of(r));
  StatusSummary summary{};
  summary.node = 3;
  write("fuzz_codecs", "status_summary", frame_of(summary));
  StatusIoErrors io{};
  io.node = 1;
  write("fuzz_codecs", "status_io", frame_of(io));
  StatusLiveness live{};
  live.node = 4;
  live.feeder_module = 2;
  live.peers_lost = 1;
  write("fuzz_codecs", "status_liveness", frame_of(live));
  StatusMendedFrames mended{};
  mended.node = 2;
  mended.mended_samples = 3;
  write("fuzz_codecs", "status_mended", frame_of(mended));
}

void rule_record() {
  using namespace protocol;
  RuleRecord rule;
  rule.neuron = 1;
  rule.output = 2;
  rule.inputs = {3, kAbsentLevel, kAbsentLevel, 0};
  rule.estimate = 4100;
  rule.support = 77;
  rule.spread = 900;
  rule.p_value = 12;
  rule.law = true;
  RuleBytes bytes{};
  if (!encode_rule_record(rule, bytes).ok()) std::exit(1);
  Bytes seed = {7, 0};  // rule 7
  for (std::uint8_t s = 0; s < kRuleRecordSegments; ++s) {
    ServiceResponse segment;
    if (!make_rule_segment(3, 7, bytes, s, segment).ok()) std::exit(1);
    CanFrame f;
    if (!encode(segment, f).ok()) std::exit(1);
    put_frame(seed, f);
  }
  write("fuzz_rule_record", "five_segments", seed);
  Bytes record = {7, 0};
  record.insert(record.end(), bytes.begin(), bytes.end());
  write("fuzz_rule_record", "record_only", record);
}

// Module 2 of the shipped 5-joint step-alphabet snake (the profile fuzz_learner_image restores under) after
// some cycles of learning, and its saved image.
Bytes learned_image() {
  using Port = hal::InProcessPort;
  using Joint = hal::SimulatedJointIo<Port>;
  using Node = app::ModuleNode<Port, Joint, hal::ManualClock, hal::MemoryStorage>;
  const app::RobotProfile profile = app::snake_step_profile(5);
  hal::InProcessBus bus;
  hal::ManualClock clock;
  Port& plant = bus.attach(8192);
  Joint joint(bus.attach(64), 2);
  Port& node_port = bus.attach(1024);
  hal::MemoryStorage store(app::kMaxImageSize<app::Cap>);
  auto node = std::make_unique<Node>(node_port, joint, clock, &store);
  if (node->init(profile, 2, 3) != app::NodeInitError::kOk) std::exit(1);
  auto send = [&](const auto& m) {
    protocol::CanFrame f;
    if (protocol::encode(m, f).ok()) (void)plant.send(f);
  };
  for (std::uint32_t k = 0; k < 120; ++k) {
    send(protocol::Sync{k, k == 0, true});
    send(protocol::Sensor{2, protocol::cycle_low(k), static_cast<std::int16_t>((k % 7) * 900), 0,
                          protocol::kNoBearing});
    if (k > 0) send(protocol::Reward{k - 1, static_cast<std::int16_t>((k * 37) % 4000)});
    node->poll();
    for (std::uint8_t j = 1; j <= 5; ++j) {
      if (j == 2) continue;
      protocol::Sample s;
      s.node = j;
      s.cycle = protocol::cycle_low(k);
      s.output = static_cast<std::uint8_t>((k + j) % 3);
      s.inputs = {static_cast<std::uint8_t>(k % 3), protocol::kAbsentLevel, protocol::kAbsentLevel,
                  protocol::kAbsentLevel};
      s.no_rule = true;
      send(s);
    }
    node->poll();
    clock.advance_us(100000);
    node->poll();
    protocol::CanFrame drop;
    while (plant.receive(drop)) {
    }
  }
  send(protocol::ServiceRequest::save_rules(2));
  node->poll();
  return store.bytes();
}

void learner_image() {
  const Bytes image = learned_image();
  Bytes stored = {0};
  stored.insert(stored.end(), image.begin(), image.end());
  write("fuzz_learner_image", "stored", stored);
  // Mode 1: [1] rule count, then the records (header and CRC made by the harness).
  const std::size_t rules = static_cast<std::size_t>(image[12] | (image[13] << 8));
  Bytes framed = {1, static_cast<std::uint8_t>(rules % 64u)};
  framed.insert(framed.end(), image.begin() + app::kImageHeaderSize, image.end() - app::kImageTrailerSize);
  write("fuzz_learner_image", "framed", framed);
  write("fuzz_learner_image", "empty_image", Bytes{0, 'V', 'T', 'B', 'I'});
}

// The shipped step profiles' records, one in a page of erased flash, one with every optional feature set, an
// erased page, and two bodies for the harness to frame.
void provisioning() {
  auto record = [](const app::Provisioning& p) {
    Bytes b(app::kMaxProvisioningBytes);
    b.resize(app::encode_provisioning(p, b.data(), b.size()));
    if (b.empty()) std::exit(1);
    return b;
  };
  auto as_mode = [](std::uint8_t mode, const Bytes& b) {
    Bytes seed = {mode};
    seed.insert(seed.end(), b.begin(), b.end());
    return seed;
  };
  const Bytes snake = record({2, 0x0123456789ABCDEFull, app::snake_step_profile(6)});
  const Bytes multiped = record({6, 7, app::multiped_step_profile(6)});
  app::Provisioning odd{1, 1, app::snake_step_profile(7, 6, 5, 0.9f, 4, 7, true)};
  const float thresholds[] = {-0.5f, -0.1f, 0.2f, 0.6f};
  odd.profile.inputs[2].quantizer = core::Quantizer<app::Cap::kLevels>::thresholds(thresholds, 4);
  odd.profile.learner.test = core::TestKind::kFisher;
  odd.profile.learner.fixed_threshold = true;
  odd.profile.learner.sample_work_in_budget = false;
  odd.profile.experience = app::Experience::kOwn;
  const Bytes every = record(odd);
  write("fuzz_provisioning", "snake_step6", as_mode(0, snake));
  Bytes page = snake;
  page.resize(2048, 0xFF);
  write("fuzz_provisioning", "snake_step6_in_page", as_mode(0, page));
  write("fuzz_provisioning", "multiped_step6", as_mode(0, multiped));
  write("fuzz_provisioning", "every_feature", as_mode(0, every));
  write("fuzz_provisioning", "erased_page", as_mode(0, Bytes(2048, 0xFF)));
  const auto body = [](const Bytes& b) {
    return Bytes(b.begin() + app::kProvisioningHeaderBytes, b.end() - app::kProvisioningTrailerBytes);
  };
  write("fuzz_provisioning", "framed_multiped_step6", as_mode(1, body(multiped)));
  write("fuzz_provisioning", "framed_every_feature", as_mode(1, body(every)));
}

void node() {
  Bytes seed;
  for (std::uint8_t k = 0; k < 60; ++k) {
    seed.push_back(2);
    seed.push_back(static_cast<std::uint8_t>(k * 53));
    seed.push_back(k == 0 ? 1 : 0);
  }
  const Bytes save = {3, 4, 0, 0, 0, 0};    // kSaveRules
  const Bytes erase = {3, 5, 0, 0, 0, 0};   // kEraseRules
  const Bytes segment = {3, 3, 0, 1, 0, 2}; // kReadRuleSegment rule 1 segment 2
  seed.insert(seed.end(), save.begin(), save.end());
  seed.insert(seed.end(), segment.begin(), segment.end());
  seed.insert(seed.end(), {5, 9});  // restart
  for (std::uint8_t k = 0; k < 10; ++k) seed.insert(seed.end(), {2, static_cast<std::uint8_t>(k * 17), 0});
  write("fuzz_node", "learn_save_restart", seed);
  Bytes damaged = seed;
  damaged.insert(damaged.end(), {6, 40, 0, 0x10, 0});  // flip a bit of sector 0
  damaged.insert(damaged.end(), {5, 2});
  damaged.insert(damaged.end(), save.begin(), save.end());
  damaged.insert(damaged.end(), erase.begin(), erase.end());
  damaged.insert(damaged.end(), save.begin(), save.end());
  write("fuzz_node", "flip_erase_save", damaged);
  Bytes cut = seed;
  cut.insert(cut.end(), {7, 20});  // power lost 320 bytes into the next save
  cut.insert(cut.end(), save.begin(), save.end());
  cut.insert(cut.end(), {5, 3});
  write("fuzz_node", "power_cut", cut);
  Bytes raw;
  raw.push_back(0);
  put_frame(raw, [] {
    protocol::CanFrame f;
    protocol::encode(protocol::Sync{5, true, true}, f);
    return f;
  }());
  raw.insert(raw.end(), {4, 30});
  write("fuzz_node", "raw_sync_timeout", raw);
}

void slcan() {
  using namespace protocol;
  const auto text = [](const std::string& s) { return Bytes(s.begin(), s.end()); };
  const auto line = [](const CanFrame& f) {
    char out[protocol::slcan::kMaxLineBytes];
    const std::size_t n = protocol::slcan::encode(f, out, sizeof out);
    if (n == 0) std::exit(1);
    return std::string(out, n);
  };
  std::string up = "C\rS6\rF\rO\r";
  for (std::uint32_t cycle : {41u, 42u}) {
    CanFrame f;
    if (!encode(Sync{cycle, false, true}, f).ok()) std::exit(1);
    up += line(f);
    if (!encode(Sensor{2, cycle_low(cycle), 1500, -200, kNoBearing}, f).ok()) std::exit(1);
    up += line(f);
    if (!encode(Reward{cycle - 1, -1234}, f).ok()) std::exit(1);
    up += line(f);
  }
  up += "C\r";
  write("fuzz_slcan", "interface_up_down", text(up));
  CanFrame longest;
  longest.id = kMaxStandardId;
  longest.length = kMaxDataLength;
  for (std::uint8_t i = 0; i < kMaxDataLength; ++i) longest.data[i] = static_cast<std::uint8_t>(0x1F * i + 3);
  std::string lower = line(longest);
  for (char& c : lower) {
    if (c >= 'A' && c <= 'F') c = static_cast<char>(c - 'A' + 'a');
  }
  write("fuzz_slcan", "lower_case_crlf", text(lower + "\n" + "t0000\r\n" + line(longest) + "\n"));
  write("fuzz_slcan", "other_frames_and_replies", text("T12ABCDEF2AA55\rr1230\rR1FFFFFFF8\r\r\a\rV\rN\rZ1\rs031C\r"));
  write("fuzz_slcan", "overflow_then_frame", text(std::string(40, '0') + "\r" + line(longest)));
  write("fuzz_slcan", "bad_lines", text("t12G2DEAD\rt1232DEA\rt1239\rt8000\rS9\rq\rt1230\a"));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_corpus DIR\n");
    return 2;
  }
  g_root = argv[1];
  codecs();
  rule_record();
  learner_image();
  provisioning();
  node();
  slcan();
  return 0;
}
