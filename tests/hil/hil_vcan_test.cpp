// Host-in-the-loop over SocketCAN, end to end with the `vertebra` executable. Runs under tools/vcan-run (vcan0).
//   - a snake6 `vertebra hil` run moves forward and writes the same learning.csv, log.csv and rule files as the
//     in-process `vertebra learn` with the same seed, with the same frame counts, the same summary.json keys and
//     the same module counters (one report path, fed from the frames); a candump -L log of it decodes
//     with tools/candump-decode and the project's DBC, and agrees with those counts;
//   - a `vertebra node` driven by this test as the plant survives malformed frames sent with cansend, counts
//     them in its STATUS page, keeps working across a simulator restart, and exits 0 on SIGTERM;
//   - a node killed with SIGKILL in the middle of a `vertebra hil --realtime` run: the simulator fails it after
//     its timeout, logs it, finishes the run, and `hil` exits non-zero naming the node (if the run ever hangs,
//     the failure says where each process is, from their status files and /proc);
//   - a simulator stopped (SIGSTOP) in the middle of a run is named as the stuck process, with its cycle and state,
//     by the status files of `hil --status-dir`; resumed, the run finishes and every file says so;
//   - an image a node cannot use is kept: `node` and `hil` refuse it, `--fresh-image` moves it aside;
//   - a `vertebra node --image FILE` saves its learner image when asked with cansend, restores it when
//     restarted, and removes it when asked to erase;
//   - frame loss and jitter on the nodes' ports (`hil --frame-loss --jitter`) are reported in summary.json, and
//     `hil --kill 3@T --revive 3@T2` fails module 3 and takes it back, with the run ending ok;
//   - a missing interface is a clear error for node, sim and hil.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/app/robot_profile.hpp"
#include "hal/host/socketcan_port.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"
#include "protocol/service.hpp"
#include "protocol/units.hpp"
#include "sim_host/hil/status_file.hpp"
#include "sim_host/lockstep/run_report.hpp"
#include "tests/hil/driven_node.hpp"
#include "tests/hil/hil_support.hpp"

namespace vertebra::hil_test {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  std::string line;
  while (std::getline(s, line)) lines.push_back(line);
  return lines;
}

// Starts candump -L on vcan0 writing to `log`, and returns once it is capturing (a marker frame shows up in the
// log). The marker's identifier is outside the message set; the test accounts for it.
constexpr std::uint32_t kMarkerId = 0x7AA;
// A large receive buffer, so that candump loses nothing while a write of its log stalls.
bool start_candump(std::optional<Process>& candump, const std::string& dir, const std::string& log) {
  candump.emplace(std::vector<std::string>{"candump", "-L", "-r", "8388608", kBus}, log, dir + "/candump.err");
  auto port = hal::SocketCanPort::open(kBus);
  if (!port) return false;
  CanFrame marker;
  marker.id = kMarkerId;
  marker.length = 1;
  marker.data[0] = 0x55;
  for (int attempt = 0; attempt < 200; ++attempt) {
    port.value().send(marker);
    std::this_thread::sleep_for(20ms);
    if (read_file(log).find("7AA#55") != std::string::npos) return true;
  }
  return false;
}

TEST(Hil, Snake6RunMovesForwardAndMatchesTheInProcessRun) {
  const std::string dir = work_dir("snake6");
  const std::string hil_out = dir + "/hil";
  const std::string learn_out = dir + "/learn";
  // The log is written to tmpfs while the run lasts (inside user-mode Linux the build tree is a host
  // filesystem, slow to write to) and copied next to the other files afterwards.
  const std::string live_log = "/dev/shm/vertebra_hil_bus.log";
  const std::string log = dir + "/bus.log";
  const std::string seconds = "20";
  const std::string seed = "8";

  std::optional<Process> candump;
  ASSERT_TRUE(start_candump(candump, dir, live_log)) << "candump did not start capturing";
  const std::string hil_images = dir + "/hil_images";
  const std::string learn_images = dir + "/learn_images";
  fs::remove_all(hil_images);
  fs::remove_all(learn_images);
  const int hil = run({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", seconds, "--seed", seed, "--out",
                       hil_out, "--images", hil_images, "--progress"},
                      dir, "hil");
  std::this_thread::sleep_for(200ms);  // candump's last lines
  candump->signal(SIGINT);
  ASSERT_TRUE(candump->wait(5s));
  fs::copy_file(live_log, log, fs::copy_options::overwrite_existing);
  fs::remove(live_log);
  ASSERT_EQ(hil, 0) << read_file(dir + "/hil.out") << read_file(dir + "/hil.err");

  ASSERT_EQ(run({kExe, "learn", "--robot", kSnake6, "--seconds", seconds, "--seed", seed, "--out", learn_out,
                 "--images", learn_images, "--progress"},
                dir, "learn"),
            0)
      << read_file(dir + "/learn.err");

  // --progress (stderr is a file: plain lines) shows the same figures in both runs, past the time left.
  for (const char* at : {"t=10.0 s of 20 s   50%", "t=20.0 s of 20 s  100%"}) {
    std::string figures[2];
    const std::string errs[2] = {read_file(dir + "/hil.err"), read_file(dir + "/learn.err")};
    for (int r = 0; r < 2; ++r) {
      const std::size_t line = errs[r].find(at);
      ASSERT_NE(line, std::string::npos) << at << " in\n" << errs[r];
      const std::size_t net = errs[r].find("  net ", line);
      figures[r] = errs[r].substr(net, errs[r].find('\n', net) - net);
    }
    EXPECT_EQ(figures[0], figures[1]) << at;
    EXPECT_NE(figures[0].find("rules: common "), std::string::npos) << figures[0];
  }

  // Same seed, same frames in the same order at every node: the same learning, byte for byte.
  const std::string hil_learning = read_file(hil_out + "/learning.csv");
  ASSERT_FALSE(hil_learning.empty());
  EXPECT_EQ(lines_of(hil_learning).size(), 201u);  // header + 200 cycles
  EXPECT_EQ(hil_learning, read_file(learn_out + "/learning.csv"));
  EXPECT_EQ(read_file(hil_out + "/log.csv"), read_file(learn_out + "/log.csv"));
  for (int j = 1; j <= 5; ++j) {
    const std::string name = "/rules/module_" + std::to_string(j) + ".txt";
    EXPECT_TRUE(fs::exists(hil_out + name)) << name;
    EXPECT_EQ(read_file(hil_out + name), read_file(learn_out + name)) << name;
    // Each module saved its learner image on the simulator's request: the same bytes as the in-process node's.
    const std::string image = "/module_" + std::to_string(j) + ".image";
    const std::string hil_image = read_file(hil_images + image);
    EXPECT_GT(hil_image.size(), 1000u) << image;
    EXPECT_EQ(hil_image, read_file(learn_images + image)) << image;
  }

  const nlohmann::json h = read_json(hil_out + "/summary.json");
  const nlohmann::json l = read_json(learn_out + "/summary.json");
  ASSERT_TRUE(h.is_object());
  ASSERT_TRUE(l.is_object());
  EXPECT_EQ(h["mode"], "socketcan");
  // Forward: seed 8 goes 0.40 m in 20 s in either run; 5 cm leaves room for learner tuning.
  EXPECT_GT(h["distance_m"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(h["distance_m"].get<double>(), l["distance_m"].get<double>());
  EXPECT_EQ(h["bus"]["frames_by_type"], l["bus"]["frames_by_type"]);
  EXPECT_EQ(h["bus"]["frames"], l["bus"]["frames"]);
  EXPECT_EQ(h["socketcan"]["cycles_timed_out"], 0);
  EXPECT_EQ(h["socketcan"]["plant_receive_overruns"], 0);
  EXPECT_TRUE(h["module_failures"].empty());

  // One report path, fed from the frames in both runs: the same keys (the SocketCAN run adds its own two), and
  // every module's counters equal. Of the images, the in-process runner also says what each node restored and
  // which file it used (it handles the files itself, run_report.hpp: ImageStart); what was saved is the same.
  const auto keys_of = [](const nlohmann::json& object) {
    std::set<std::string> keys;
    for (auto it = object.begin(); it != object.end(); ++it) keys.insert(it.key());
    return keys;
  };
  std::set<std::string> h_keys = keys_of(h);
  EXPECT_EQ(h_keys.erase("socketcan") + h_keys.erase("interrupted"), 2u);
  EXPECT_EQ(h_keys, keys_of(l));
  ASSERT_EQ(h["module_stats"].size(), 5u);
  ASSERT_EQ(l["module_stats"].size(), 5u);
  for (std::size_t j = 0; j < 5; ++j) {
    nlohmann::json hm = h["module_stats"][j];
    nlohmann::json lm = l["module_stats"][j];
    const nlohmann::json h_image = hm["image"];
    const nlohmann::json l_image = lm["image"];
    hm.erase("image");
    lm.erase("image");
    // The liveness and lost-frame counters: from the STATUS pages over SocketCAN, read off the nodes in process;
    // a fault-free run has the same either way.
    for (const auto& c : sim::lockstep::kNodeReadCounters) EXPECT_FALSE(hm[c.key].is_null()) << c.key;
    for (const char* key : sim::lockstep::kNodeReadWiring) EXPECT_FALSE(hm[key].is_null()) << key;
    EXPECT_EQ(hm, lm) << "module " << j + 1;
    EXPECT_EQ(hm["decisions"], 200) << "module " << j + 1;
    EXPECT_EQ(keys_of(h_image), (std::set<std::string>{"saved_rules", "saved_samples"})) << h_image.dump();
    for (const char* key : {"saved_rules", "saved_samples"}) EXPECT_EQ(h_image[key], l_image[key]) << key;
  }
  EXPECT_EQ(h["images"]["saved"], 5);
  EXPECT_EQ(h["images"]["saved"], l["images"]["saved"]);
  EXPECT_EQ(h["images"]["save_failures"], l["images"]["save_failures"]);

  // The candump log decodes with the project's DBC; every frame is in the message set except the marker.
  const int decoded = run({kDecoder, "--summary", "--json", "--quiet", log}, dir, "decode");
  ASSERT_EQ(decoded, 0) << read_file(dir + "/decode.err");
  const std::vector<std::string> out = lines_of(read_file(dir + "/decode.out"));
  ASSERT_FALSE(out.empty());
  const nlohmann::json d = nlohmann::json::parse(out.back(), nullptr, false);
  ASSERT_TRUE(d.is_object()) << out.back();
  const nlohmann::json& by_family = d["by_family"];
  const int markers = by_family.value("UNDECODED", 0);
  EXPECT_GE(markers, 1);
  EXPECT_EQ(d["undecoded"].get<int>(), markers) << "only the marker frames should fail to decode";
  const nlohmann::json& counted = h["bus"]["frames_by_type"];
  for (const char* family : {"SYNC", "REWARD", "SENSOR", "MOTOR", "SAMPLE", "STATUS"}) {
    EXPECT_EQ(by_family.value(family, 0), counted[family].get<int>()) << family;
  }
  EXPECT_EQ(by_family.value("SYNC", 0), 200);
  // The start-up ping and the rule transfer are service traffic the cycle counts leave out.
  // (A node that is not up yet leaves a start-up ping unanswered, so there may be more requests than responses.)
  EXPECT_GT(by_family.value("SVC_RESP", 0), 0);
  EXPECT_GE(by_family.value("SVC_REQ", 0), by_family.value("SVC_RESP", 0));

  // Decoded values: the SYNC cycle numbers run 0..199 in order, with the episode start on cycle 0 only.
  ASSERT_EQ(run({kDecoder, "--json", log}, dir, "decode_frames"), 0);
  std::vector<long> syncs;
  bool episode_start_only_first = true;
  for (const std::string& line : lines_of(read_file(dir + "/decode_frames.out"))) {
    const nlohmann::json f = nlohmann::json::parse(line, nullptr, false);
    if (!f.is_object() || f["message"] != "SYNC") continue;
    const long cycle = f["signals"]["cycle"].get<long>();
    if ((f["signals"]["episode_start"].get<int>() == 1) != (cycle == 0)) episode_start_only_first = false;
    syncs.push_back(cycle);
  }
  ASSERT_EQ(syncs.size(), 200u);
  for (std::size_t k = 0; k < syncs.size(); ++k) EXPECT_EQ(syncs[k], static_cast<long>(k));
  EXPECT_TRUE(episode_start_only_first);
}

// --- A node driven by the test ------------------------------------------------------------------------------

TEST(Hil, NodeSurvivesMalformedFramesAndCountsThemInItsStatus) {
  const std::string dir = work_dir("malformed");
  Process node({kExe, "node", "--iface", kBus, "--id", std::to_string(kNode), "--robot", kSnake6, "--seed", "3"},
               dir + "/node.out", dir + "/node.err");
  auto opened = hal::SocketCanPort::open(kBus);
  ASSERT_TRUE(opened.ok()) << opened.error();
  hal::SocketCanPort& plant = opened.value();
  ASSERT_TRUE(ping(plant)) << "the node never answered: " << node.err();

  for (std::uint32_t k = 0; k < 5; ++k) ASSERT_TRUE(drive_cycle(plant, k, k == 0, k > 0).motor) << "cycle " << k;

  check_counts_malformed_frames(plant);

  // The simulator restarts (a new episode from cycle 0), then jumps ahead: the node follows both.
  EXPECT_TRUE(drive_cycle(plant, 0, true, false).motor) << "no MOTOR after a restart";
  EXPECT_TRUE(drive_cycle(plant, 1, false, true).motor);
  EXPECT_TRUE(drive_cycle(plant, 500, false, true).motor) << "no MOTOR after a jump in the cycle count";
  EXPECT_TRUE(drive_cycle(plant, 501, false, true).motor);

  node.signal(SIGTERM);
  ASSERT_TRUE(node.wait(10s)) << "the node did not stop on SIGTERM";
  EXPECT_EQ(node.exit_code(), 0) << node.err();
  EXPECT_NE(node.err().find("stopped (signal 15)"), std::string::npos) << node.err();
}

// A service answer from module kNode to `op`, within 5 s (nullopt when none came).
std::optional<protocol::ServiceResponse> await_response(hal::SocketCanPort& plant, protocol::ServiceOp op) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  CanFrame f;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!plant.receive_for(f, 100ms)) continue;
    protocol::ServiceResponse r;
    if (protocol::classify(f.id).type == protocol::MessageType::kServiceResponse && protocol::decode(f, r).ok() &&
        r.node == kNode && r.op == op) {
      return r;
    }
  }
  return std::nullopt;
}

TEST(Hil, NodeSavesItsImageOnRequestAndRestoresItWhenRestarted) {
  const std::string dir = work_dir("image");
  const std::string image = dir + "/module_2.image";
  std::remove(image.c_str());
  const std::vector<std::string> args = {kExe,     "node", "--iface",  kBus, "--id", std::to_string(kNode),
                                         "--robot", kSnake6, "--seed", "3", "--image", image};
  auto opened = hal::SocketCanPort::open(kBus);
  ASSERT_TRUE(opened.ok()) << opened.error();
  hal::SocketCanPort& plant = opened.value();
  {
    Process node(args, dir + "/node1.out", dir + "/node1.err");
    ASSERT_TRUE(ping(plant)) << "the node never answered: " << node.err();
    for (std::uint32_t k = 0; k < 12; ++k) ASSERT_TRUE(drive_cycle(plant, k, k == 0, k > 0).motor) << "cycle " << k;
    // The request as a service tool sends it: cansend, op 4 (save rules).
    ASSERT_EQ(shell("cansend " + std::string(kBus) + " 302#04"), 0);
    const auto saved = await_response(plant, protocol::ServiceOp::kSaveRules);
    ASSERT_TRUE(saved.has_value()) << "no answer to save-rules: " << node.err();
    EXPECT_EQ(saved->status, protocol::ServiceError::kOk);
    EXPECT_GT(saved->rule, 0);
    EXPECT_TRUE(std::filesystem::exists(image));
    node.signal(SIGTERM);
    ASSERT_TRUE(node.wait(10s));
  }
  {
    Process node(args, dir + "/node2.out", dir + "/node2.err");
    ASSERT_TRUE(ping(plant)) << "the restarted node never answered: " << node.err();
    // "node 2: restored R rules and S samples from FILE": its own samples of the rewarded cycles.
    const std::string err = node.err();
    const std::size_t at = err.find(" rules and ");
    ASSERT_NE(at, std::string::npos) << err;
    EXPECT_NE(err.find("samples from " + image), std::string::npos) << err;
    EXPECT_GT(std::atoi(err.c_str() + at + 11), 0) << err;
    ASSERT_EQ(shell("cansend " + std::string(kBus) + " 302#05"), 0);  // op 5: erase rules
    const auto erased = await_response(plant, protocol::ServiceOp::kEraseRules);
    ASSERT_TRUE(erased.has_value()) << "no answer to erase-rules: " << node.err();
    EXPECT_EQ(erased->status, protocol::ServiceError::kOk);
    EXPECT_FALSE(std::filesystem::exists(image));
    node.signal(SIGTERM);
    ASSERT_TRUE(node.wait(10s));
    EXPECT_EQ(node.exit_code(), 0) << node.err();
  }
}

// An image the node cannot use (here module 2's, offered to module 3) is never overwritten: `node` refuses to
// start and names it; with --fresh-image it moves the file aside and starts. `hil --images` refuses such a
// folder before it starts any process.
TEST(Hil, AnImageTheNodeCannotUseIsKept) {
  const std::string dir = work_dir("kept_image");
  const std::string image = dir + "/module_2.image";
  std::remove(image.c_str());
  auto opened = hal::SocketCanPort::open(kBus);
  ASSERT_TRUE(opened.ok()) << opened.error();
  hal::SocketCanPort& plant = opened.value();
  {
    Process node({kExe, "node", "--iface", kBus, "--id", std::to_string(kNode), "--robot", kSnake6, "--seed", "3",
                  "--image", image},
                 dir + "/save.out", dir + "/save.err");
    ASSERT_TRUE(ping(plant)) << "the node never answered: " << node.err();
    for (std::uint32_t k = 0; k < 12; ++k) ASSERT_TRUE(drive_cycle(plant, k, k == 0, k > 0).motor) << "cycle " << k;
    ASSERT_EQ(shell("cansend " + std::string(kBus) + " 302#04"), 0);
    const auto saved = await_response(plant, protocol::ServiceOp::kSaveRules);
    ASSERT_TRUE(saved.has_value() && saved->status == protocol::ServiceError::kOk) << node.err();
    node.signal(SIGTERM);
    ASSERT_TRUE(node.wait(10s));
  }
  const std::string bytes = read_file(image);
  ASSERT_FALSE(bytes.empty());
  const std::vector<std::string> as_three = {kExe, "node", "--iface", kBus, "--id", "3", "--robot", kSnake6,
                                             "--image", image};
  EXPECT_EQ(run(as_three, dir, "refused", 60s), 2);
  const std::string err = read_file(dir + "/refused.err");
  EXPECT_NE(err.find(image + " cannot be used: image saved by another module"), std::string::npos) << err;
  EXPECT_NE(err.find("--fresh-image"), std::string::npos) << err;
  EXPECT_EQ(read_file(image), bytes);

  // hil: module 1's image is module 2's. Refused before any process starts; nothing touched.
  const std::string images = dir + "/images";
  fs::create_directories(images);
  fs::copy_file(image, images + "/module_1.image", fs::copy_options::overwrite_existing);
  EXPECT_EQ(run({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", "1", "--out", dir + "/hil",
                 "--images", images},
                dir, "hil_refused", 60s),
            2);
  const std::string hil_err = read_file(dir + "/hil_refused.err");
  EXPECT_NE(hil_err.find("module 1: " + images + "/module_1.image: image saved by another module"),
            std::string::npos)
      << hil_err;
  EXPECT_EQ(read_file(dir + "/hil_refused.out").find("started "), std::string::npos);
  EXPECT_EQ(read_file(images + "/module_1.image"), bytes);

  std::vector<std::string> fresh = as_three;
  fresh.emplace_back("--fresh-image");
  {
    Process node(fresh, dir + "/fresh.out", dir + "/fresh.err");
    // Module 3 says it moved the image aside before it starts running (bounded wait).
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (node.err().find("starting with no rules") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(50ms);
    }
    node.signal(SIGTERM);
    ASSERT_TRUE(node.wait(10s));
    EXPECT_EQ(node.exit_code(), 0) << node.err();
    EXPECT_NE(node.err().find("moved to " + image + ".other-module"), std::string::npos) << node.err();
  }
  EXPECT_FALSE(fs::exists(image));
  EXPECT_EQ(read_file(image + ".other-module"), bytes);
}

// --- Failure and errors -------------------------------------------------------------------------------------

// The pid `hil` announced for `name` ("sim", "node 3"), or -1.
pid_t started_pid(const Process& hil, const std::string& name) {
  const std::string text = hil.out();
  const std::string started = "started " + name + " (pid ";
  const auto at = text.find(started);
  return at == std::string::npos ? -1 : static_cast<pid_t>(std::stol(text.substr(at + started.size())));
}

// Waits (up to 60 s) until `watch` hears SYNC(cycle) or a later one; `seen` is shown every frame on the way.
bool reach_cycle(hal::SocketCanPort& watch, std::uint32_t cycle,
                 const std::function<void(const CanFrame&)>& seen = {}) {
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    CanFrame f;
    if (!watch.receive_for(f, 100ms)) continue;
    if (seen) seen(f);
    protocol::Sync sync;
    if (protocol::classify(f.id).type == protocol::MessageType::kSync && protocol::decode(f, sync).ok() &&
        sync.cycle >= cycle) {
      return true;
    }
  }
  return false;
}

// What a failed wait for `hil` prints: where each process of the run is, by its status file and /proc.
std::string where_is_everyone(const std::string& status_dir) {
  const std::string report = sim::hil::describe_status_dir(status_dir);
  return "\nwhere each process is (" + status_dir + "):\n" + (report.empty() ? "no status files\n" : report);
}

TEST(Hil, KilledNodeIsDetectedAfterTheTimeoutAndTheRunFinishes) {
  const std::string dir = work_dir("kill");
  const std::string out = dir + "/run";
  const std::string status = dir + "/status";
  constexpr std::uint32_t kKillAtCycle = 20;  // 2 s into a 6 s run
  auto watch = hal::SocketCanPort::open(kBus);  // hears the simulator's SYNCs and node 3's MOTORs
  ASSERT_TRUE(watch.ok()) << watch.error();
  Process hil({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", "6", "--seed", "5", "--out", out,
               "--realtime", "--timeout-ms", "500", "--status-dir", status},
              dir + "/hil.out", dir + "/hil.err");
  ASSERT_TRUE(hil.wait_for_output("started sim", 30s)) << hil.out() << hil.err();
  const pid_t victim = started_pid(hil, "node 3");
  ASSERT_GT(victim, 0) << hil.out();

  // The last MOTOR node 3 sent: the simulator must fail module 3 in the cycle after it. (This process may hear
  // SYNC(20) a cycle or two late on a loaded machine, so the kill can land in a later cycle.)
  std::optional<std::uint32_t> last_motor;
  const auto note_motor = [&last_motor](const CanFrame& f) {
    protocol::Motor m;
    if (protocol::classify(f.id).type == protocol::MessageType::kMotor && protocol::decode(f, m).ok() &&
        m.node == 3) {
      last_motor = m.cycle;
    }
  };

  // The SAMPLEs of nodes 2, 3 and 4 by cycle: node 4's phase input shows whom it follows (docs/robustness.md).
  std::map<std::uint16_t, protocol::Sample> samples[3];
  const auto note = [&](const CanFrame& f) {
    note_motor(f);
    protocol::Sample s;
    if (protocol::classify(f.id).type == protocol::MessageType::kSample && protocol::decode(f, s).ok() &&
        s.node >= 2 && s.node <= 4) {
      samples[s.node - 2][s.cycle] = s;
    }
  };

  // Kill node 3 once cycle kKillAtCycle has begun.
  ASSERT_TRUE(reach_cycle(watch.value(), kKillAtCycle, note))
      << "the run never reached cycle " << kKillAtCycle << where_is_everyone(status);
  ASSERT_EQ(::kill(victim, SIGKILL), 0);

  // Until hil ends, keep listening (node 3's MOTORs sent before the kill may still be queued).
  const auto give_up = std::chrono::steady_clock::now() + 120s;
  bool finished = false;
  while (!finished && std::chrono::steady_clock::now() < give_up) {
    CanFrame f;
    while (watch.value().receive(f)) note(f);
    finished = hil.wait(5ms);
  }
  ASSERT_TRUE(finished) << "hil did not finish" << where_is_everyone(status) << "stderr of hil:\n" << hil.err();
  EXPECT_EQ(hil.exit_code(), 1) << hil.out() << hil.err();
  const std::string err = hil.err();
  EXPECT_NE(err.find("node 3 (pid " + std::to_string(victim) + ") failed: killed by signal 9"), std::string::npos)
      << err;
  EXPECT_EQ(err.find("sim (pid"), std::string::npos) << "the simulator itself should have succeeded: " << err;
  EXPECT_NE(err.find("plant: module 3 sent no MOTOR"), std::string::npos) << err;

  const nlohmann::json s = read_json(out + "/summary.json");
  ASSERT_TRUE(s.is_object()) << "no summary.json";
  EXPECT_FALSE(s["interrupted"].get<bool>());
  EXPECT_EQ(s["socketcan"]["cycles"], 60) << "the run did not finish all cycles";
  // Module 3 went silent once and for good. (A module that merely answered late on a loaded machine would show
  // as failed and then recovered; only module 3 may end the run failed.)
  std::vector<nlohmann::json> lost;
  for (const nlohmann::json& f : s["module_failures"]) {
    if (f["module"] == 3) lost.push_back(f);
    if (f["module"] != 3) {
      EXPECT_TRUE(f["recovered"].get<bool>()) << f;
    }
  }
  ASSERT_EQ(lost.size(), 1u) << s["module_failures"];
  EXPECT_FALSE(lost[0]["recovered"].get<bool>());
  // The node may still have answered the cycle it was killed in; the next one finds it silent.
  const auto cycle = lost[0]["cycle"].get<std::uint32_t>();
  EXPECT_GE(cycle, kKillAtCycle);
  ASSERT_TRUE(last_motor.has_value()) << "no MOTOR from node 3 heard";
  EXPECT_EQ(watch.value().counters().receive_overruns, 0u) << "the test's socket lost frames";
  EXPECT_EQ(cycle, *last_motor + 1) << "node 3's last MOTOR was for cycle " << *last_motor;
  // Node 4 re-wired over SocketCAN as in process: its phase input was node 3's last phase before the kill, and,
  // from two cycles after node 3's last frames on, node 2's last phase one step back (snake6: 6 phases, the
  // step alphabet's deviations 0, +1, -1, +2, -2; a follower commands its input + its deviation).
  // The phase a follower stepped to, as the firmware computes it (a turn output's step depends on the phase):
  // configs/snake6.toml's profile is snake_step_profile(5) (ProfileConfig.DefaultsAreTheFirmwaresProfiles).
  const app::RobotProfile profile = app::snake_step_profile(5);
  const auto phase = [&profile](const protocol::Sample& sample) {
    core::Levels<app::Cap> levels = core::absent_levels<app::Cap>();
    for (std::size_t k = 0; k < levels.size() && k < sample.inputs.size(); ++k) levels[k] = sample.inputs[k];
    return static_cast<int>(profile.target_index(1, sample.output, levels));
  };
  int before = 0;
  int after = 0;
  for (const auto& [c, s4] : samples[2]) {
    const auto feeder = [&](int i) { return samples[i].find(static_cast<std::uint16_t>(c - 1)); };
    if (c >= 5 && c + 1u < kKillAtCycle && feeder(1) != samples[1].end()) {
      EXPECT_EQ(s4.inputs[0], phase(feeder(1)->second)) << "cycle " << c << ": node 4 follows node 3";
      ++before;
    }
    if (c >= *last_motor + 4u && feeder(0) != samples[0].end()) {
      EXPECT_EQ(s4.inputs[0], (phase(feeder(0)->second) + 5) % 6) << "cycle " << c << ": node 4 follows node 2";
      ++after;
    }
  }
  EXPECT_GE(before, 10);
  EXPECT_GE(after, 20);
  EXPECT_TRUE(s["module_stats"][2]["failed"].get<bool>());
  // That cycle waited out the timeout; later ones do not wait for the failed module. A node killed between its
  // MOTOR and its SAMPLE and STATUS of one cycle is not failed in that cycle (its MOTOR came), which waits out
  // the timeout for the other two frames: one timed-out cycle more than the failures.
  EXPECT_GE(s["socketcan"]["cycles_timed_out"].get<int>(), 1);
  EXPECT_LE(s["socketcan"]["cycles_timed_out"].get<int>(), static_cast<int>(s["module_failures"].size()) + 1);
  EXPECT_GE(s["socketcan"]["longest_cycle_wait_ms"].get<double>(), 500.0);
  // The others' rules were read; the dead module's could not be.
  EXPECT_TRUE(s["module_stats"][2].contains("rules_error"));
  EXPECT_TRUE(fs::exists(out + "/rules/module_1.txt"));
  EXPECT_FALSE(fs::exists(out + "/rules/module_3.txt"));
  // Every status file says how its process ended; module 3's node says the cycle it was killed in.
  const std::string report = sim::hil::describe_status_dir(status);
  EXPECT_NE(report.find("): cycle 60, done for "), std::string::npos) << report;
  EXPECT_NE(report.find("hil (pid "), std::string::npos) << report;
  EXPECT_EQ(report.find("stuck:"), std::string::npos) << report;
  EXPECT_NE(report.find("node 3 (pid " + std::to_string(victim) + "): cycle "), std::string::npos) << report;
}

TEST(Hil, StuckProcessIsNamedWithItsCycleAndState) {
  const std::string dir = work_dir("stuck");
  const std::string out = dir + "/run";
  const std::string status = dir + "/status";
  auto watch = hal::SocketCanPort::open(kBus);
  ASSERT_TRUE(watch.ok()) << watch.error();
  Process hil({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", "4", "--seed", "5", "--out", out,
               "--realtime", "--timeout-ms", "500", "--status-dir", status},
              dir + "/hil.out", dir + "/hil.err");
  ASSERT_TRUE(hil.wait_for_output("started sim", 30s)) << hil.out() << hil.err();
  const pid_t sim = started_pid(hil, "sim");
  ASSERT_GT(sim, 0) << hil.out();
  ASSERT_TRUE(reach_cycle(watch.value(), 10)) << where_is_everyone(status);

  // Stop the simulator while it is in a bounded wait (pacing or collecting; not while it steps the physics).
  const std::string sim_status = status + "/sim.status";
  bool waiting = false;
  for (int attempt = 0; attempt < 100 && !waiting; ++attempt) {
    ASSERT_EQ(::kill(sim, SIGSTOP), 0);
    std::this_thread::sleep_for(20ms);  // the stop takes effect
    const std::string line = read_file(sim_status);
    waiting = line.find("state=pacing") != std::string::npos || line.find("state=collecting") != std::string::npos;
    if (!waiting) {
      ::kill(sim, SIGCONT);
      std::this_thread::sleep_for(7ms);
    }
  }
  ASSERT_TRUE(waiting) << read_file(sim_status);
  std::this_thread::sleep_for(1500ms);  // its wait (at most 500 ms) is long over
  const std::string report = sim::hil::describe_status_dir(status, 500ms);
  ::kill(sim, SIGCONT);

  // The report opens with the simulator: stuck, its cycle and state, stopped by the kernel's account.
  const std::string head = "stuck: sim (pid " + std::to_string(sim) + "): cycle ";
  ASSERT_EQ(report.rfind(head, 0), 0u) << report;
  const std::string first = report.substr(0, report.find('\n'));
  EXPECT_GE(std::stoul(first.substr(head.size())), 10u) << first;
  EXPECT_TRUE(first.find(", pacing for ") != std::string::npos || first.find(", collecting for ") != std::string::npos)
      << first;
  EXPECT_NE(first.find("its wait should have ended "), std::string::npos) << first;
  EXPECT_NE(first.find("kernel: stopped"), std::string::npos) << first;
  // Only the simulator is stuck; hil says it waits for it, and every node says where it is.
  EXPECT_EQ(report.find("stuck:", 1), std::string::npos) << report;
  EXPECT_NE(report.find("hil (pid "), std::string::npos) << report;
  EXPECT_NE(report.find("waiting for the simulator (pid " + std::to_string(sim) + ")"), std::string::npos) << report;
  for (int j = 1; j <= 5; ++j) {
    EXPECT_NE(report.find("node " + std::to_string(j) + " (pid "), std::string::npos) << j << ": " << report;
  }

  // Resumed, the run finishes, and the files say how each process ended.
  ASSERT_TRUE(hil.wait(60s)) << "hil did not finish" << where_is_everyone(status);
  EXPECT_EQ(hil.exit_code(), 0) << hil.out() << hil.err();
  const std::string after = sim::hil::describe_status_dir(status);
  EXPECT_NE(after.find("sim (pid " + std::to_string(sim) + "): cycle 40, done for "), std::string::npos) << after;
  EXPECT_NE(after.find("hil (pid " + std::to_string(hil.pid()) + "): cycle 0, done for "), std::string::npos) << after;
  for (int j = 1; j <= 5; ++j) {
    const std::size_t at = after.find("node " + std::to_string(j) + " (pid ");
    ASSERT_NE(at, std::string::npos) << after;
    EXPECT_NE(after.substr(at, after.find('\n', at) - at).find(", stopped for "), std::string::npos) << after;
  }
  EXPECT_EQ(std::count(after.begin(), after.end(), '\n'), 7) << after;  // hil, sim and 5 nodes
  EXPECT_EQ(after.find("stuck:"), std::string::npos) << after;
}

// The body's faults over SocketCAN (docs/robustness.md): the simulator's plant node sticks a motor and adds noise
// to the angles its SENSOR frames carry, as in process, and reports both; the node of the stuck joint runs on.
TEST(Hil, AStuckMotorAndSensorNoiseAreInjectedByTheSimulator) {
  const std::string dir = work_dir("plant_faults");
  const std::string out = dir + "/run";
  ASSERT_EQ(run({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", "4", "--seed", "2", "--out", out,
                 "--stick", "3@1=0.4", "--sensor-noise", "0.02"},
                dir, "hil"),
            0)
      << read_file(dir + "/hil.out") << read_file(dir + "/hil.err");
  const nlohmann::json s = read_json(out + "/summary.json");
  ASSERT_TRUE(s.is_object()) << "no summary.json";
  EXPECT_EQ(s["faults"]["stuck_cycles"], 30);
  EXPECT_EQ(s["faults"]["sensor_noise"]["readings"], 40 * 5 * 2);
  EXPECT_NEAR(s["faults"]["sensor_noise"]["measured_sd_rad"].get<double>(), 0.02, 0.003);
  EXPECT_TRUE(s["module_failures"].empty()) << s["module_failures"];
  // log.csv: joint 3 stays at 0.4 rad from 1.5 s on.
  std::istringstream log(read_file(out + "/log.csv"));
  std::string line;
  std::getline(log, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), "j3_h") - header.begin());
  ASSERT_LT(col, header.size());
  int rows = 0;
  while (std::getline(log, line)) {
    std::vector<std::string> cells;
    for (std::istringstream r(line); std::getline(r, line, ',');) cells.push_back(line);
    if (std::stod(cells[0]) < 1.5) continue;
    EXPECT_NEAR(std::stod(cells[col]), 0.4, 0.1) << "t = " << cells[0];
    ++rows;
  }
  EXPECT_EQ(rows, 26);
}

// Frame loss and jitter on every node's port (docs/robustness.md): the run finishes, and summary.json's
// faults.bus sums what the nodes' ports did, read from their status files.
TEST(Hil, FrameLossAndJitterOnTheNodesPortsAreReported) {
  const std::string dir = work_dir("frame_loss");
  const std::string out = dir + "/run";
  // A node that lost its REWARD decides after its cycle timeout: short here, well inside the simulator's wait.
  ASSERT_EQ(run({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", "3", "--seed", "4", "--out", out,
                 "--frame-loss", "0.05", "--jitter", "0.002", "--node-cycle-timeout-ms", "50", "--timeout-ms", "3000"},
                dir, "hil", 120s),
            0)
      << read_file(dir + "/hil.out") << read_file(dir + "/hil.err");
  const nlohmann::json s = read_json(out + "/summary.json");
  ASSERT_TRUE(s.is_object()) << "no summary.json";
  EXPECT_FALSE(s["interrupted"].get<bool>());
  EXPECT_EQ(s["socketcan"]["cycles"], 30);
  ASSERT_TRUE(s["faults"].contains("bus")) << s["faults"];
  const nlohmann::json& bus = s["faults"]["bus"];
  EXPECT_EQ(bus["frame_loss"], 0.05);
  EXPECT_EQ(bus["jitter_s"], 0.002);
  // Every node hears the whole bus on its port: some 25 frames a cycle each, 30 cycles, 5 nodes.
  const auto offered = bus["deliveries_offered"].get<std::uint64_t>();
  EXPECT_GT(offered, 2000u) << bus;
  EXPECT_NEAR(bus["dropped_share"].get<double>(), 0.05, 0.015) << bus;
  const double dropped = bus["dropped_share"].get<double>() * static_cast<double>(offered);
  EXPECT_EQ(bus["deliveries_dropped"].get<std::uint64_t>(), static_cast<std::uint64_t>(std::llround(dropped)));
  EXPECT_GT(bus["deliveries_delayed"].get<std::uint64_t>(), offered * 8 / 10) << bus;
  EXPECT_LE(bus["max_delay_s"].get<double>(), 0.002);
  EXPECT_NEAR(bus["mean_delay_s"].get<double>(), 0.001, 0.0002) << bus;
  EXPECT_TRUE(s["faults"]["kills"].empty());
  EXPECT_NE(read_file(dir + "/hil.out").find("hil: frame faults on the nodes' ports: "), std::string::npos)
      << read_file(dir + "/hil.out");
}

// --kill and --revive: the supervisor kills node 3 at 1 s of simulated time and starts it again at 1.5 s; the
// simulator fails module 3 and takes it back, and the run ends ok (a kill asked for is no failure). The revived
// node is heard again only seconds after its start inside user-mode Linux: at 5.8 s of the run on an idle
// machine, and not within the 9.5 s that an 11 s run left it on a loaded one. So the run is 25 s, which leaves
// the node 23.5 s to come back and the others' liveness pages (one every 10 cycles, seven in turn) time to say so.
TEST(Hil, AKilledAndRevivedNodeIsFailedAndTakenBack) {
  const std::string dir = work_dir("kill_revive");
  const std::string out = dir + "/run";
  ASSERT_EQ(run({kExe, "hil", "--iface", kBus, "--robot", kSnake6, "--seconds", "25", "--seed", "6", "--out", out,
                 "--realtime", "--timeout-ms", "500", "--kill", "3@1", "--revive", "3@1.5"},
                dir, "hil", 120s),
            0)
      << read_file(dir + "/hil.out") << read_file(dir + "/hil.err");
  const std::string hil_out = read_file(dir + "/hil.out");
  EXPECT_NE(hil_out.find("hil: node 3 killed (pid "), std::string::npos) << hil_out;
  EXPECT_NE(hil_out.find("hil: node 3 started again (pid "), std::string::npos) << hil_out;
  const nlohmann::json s = read_json(out + "/summary.json");
  ASSERT_TRUE(s.is_object()) << "no summary.json";
  EXPECT_EQ(s["socketcan"]["cycles"], 250);
  // Module 3: failed once, from the kill on, then back after the revive. Any other module may only have
  // answered late once (failed and recovered in the same way on a loaded machine).
  std::vector<nlohmann::json> three;
  for (const nlohmann::json& f : s["module_failures"]) {
    if (f["module"] == 3) three.push_back(f);
  }
  ASSERT_EQ(three.size(), 2u) << s["module_failures"] << "\n" << read_file(dir + "/hil.err");
  EXPECT_FALSE(three[0]["recovered"].get<bool>());
  EXPECT_GE(three[0]["cycle"].get<int>(), 10);
  EXPECT_LT(three[0]["cycle"].get<int>(), 15);
  EXPECT_TRUE(three[1]["recovered"].get<bool>());
  EXPECT_GE(three[1]["cycle"].get<int>(), 15);
  EXPECT_FALSE(s["module_stats"][2]["failed"].get<bool>()) << "module 3 ends the run alive";
  // The other nodes' liveness pages say it: module 4 lost its feeder, re-wired to module 2 and back again.
  const nlohmann::json& four = s["module_stats"][3];
  EXPECT_GE(four["peers_lost"].get<int>(), 1) << four;
  EXPECT_GE(four["peers_back"].get<int>(), 1) << four;
  EXPECT_GE(four["rewirings"].get<int>(), 2) << four;
  EXPECT_EQ(four["feeder_module"], 3) << four;
  EXPECT_FALSE(four["plays_head"].get<bool>()) << four;
  const nlohmann::json& faults = s["faults"];
  ASSERT_EQ(faults["kills"].size(), 1u) << faults;
  EXPECT_EQ(faults["kills"][0]["module"], 3);
  EXPECT_GE(faults["kills"][0]["done_at_s"].get<double>(), 1.0 - 1e-9);
  ASSERT_EQ(faults["revives"].size(), 1u) << faults;
  EXPECT_GE(faults["revives"][0]["done_at_s"].get<double>(), 1.5 - 1e-9);
  EXPECT_FALSE(faults.contains("bus"));
}

TEST(Hil, MissingInterfaceIsAClearError) {
  const std::string dir = work_dir("missing");
  const std::vector<std::vector<std::string>> commands = {
      {kExe, "node", "--iface", "vcan9", "--id", "1", "--robot", kSnake6},
      {kExe, "sim", "--iface", "vcan9", "--robot", kSnake6, "--out", dir + "/sim"},
      {kExe, "hil", "--iface", "vcan9", "--robot", kSnake6, "--out", dir + "/hil"},
  };
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::string name = "cmd" + std::to_string(i);
    EXPECT_EQ(run(commands[i], dir, name, 60s), 2) << commands[i][1];
    const std::string err = read_file(dir + "/" + name + ".err");
    EXPECT_NE(err.find("'vcan9' does not exist"), std::string::npos) << commands[i][1] << ": " << err;
  }
}

}  // namespace
}  // namespace vertebra::hil_test
