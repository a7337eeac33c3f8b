// The cross-compiled bus node image on the CAN bus (docs/hil.md, "QEMU nodes"), end to end: the same ELF that
// would be flashed onto a module, one QEMU per module, each UART attached to vcan0 by tools/vcan-run --slcan.
//   - a snake6 `vertebra hil --nodes qemu` run writes the same learning.csv, log.csv and rule files as the
//     in-process `vertebra learn` with the same seed, byte for byte;
//   - a QEMU node sent malformed and unknown frames counts them in its STATUS page, as a host node does;
//   - a QEMU node killed during a run is detected as a host node is: the simulator fails it after its timeout
//     and finishes, and `hil` exits non-zero naming the node;
//   - a QEMU node that hangs (its emulator stopped) is failed by the simulator after its timeout and taken back
//     when it goes on, as a host node is;
//   - a missing node image or emulator is a clear error before anything starts.
// Runs on the host, not under vcan-run (the emulators run beside the bus, see docs/hil.md). Needs the image
// (VERTEBRA_BUS_NODE_IMAGE, built by the cortex-m4 preset), qemu-system-arm, and what tools/vcan-run needs.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "sim_host/hil/provisioning_file.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/robot_config.hpp"
#include "tests/hil/driven_node.hpp"
#include "tests/hil/hil_support.hpp"

namespace vertebra::hil_test {
namespace {

const std::string kImage = VERTEBRA_BUS_NODE_IMAGE;
const std::string kVcanRun = kSource + "/tools/vcan-run";
const std::string kInner = VERTEBRA_QEMU_INNER;

void require_image() {
  ASSERT_TRUE(fs::exists(kImage)) << kImage << " is missing: build it with `cmake --preset cortex-m4 && cmake "
                                                "--build build/cortex-m4 --target vertebra_bus_node_image`";
}

// Waits (up to 2 minutes) until module `module`'s console in the hil run OUT says it has had its first cycle,
// then 2 s more, so that the run is under way; false when it never did.
bool wait_for_first_cycle(const std::string& out, int module) {
  const std::string log = out + "/qemu/module_" + std::to_string(module) + ".log";
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (read_file(log).find("first cycle") == std::string::npos) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  std::this_thread::sleep_for(2s);
  return true;
}

TEST(QemuHil, Snake6RunIsByteForByteTheInProcessRun) {
  require_image();
  const std::string dir = work_dir("qemu_snake6");
  const std::string hil_out = dir + "/hil";
  const std::string learn_out = dir + "/learn";
  const std::string seconds = "20";
  const std::string seed = "8";
  // Generous timeouts, node and simulator: five emulated modules and the bus's kernel share two host cores, and a
  // QEMU held off a core for over a second would otherwise time a cycle out, and a node that acts without its
  // REWARD learns other rules than the in-process run (it did, in about one run of three, with the 1 s defaults).
  const int hil = run({kExe, "hil", "--nodes", "qemu", "--node-image", kImage, "--robot", kSnake6, "--seconds", seconds,
                       "--seed", seed, "--timeout-ms", "30000", "--node-cycle-timeout-ms", "30000", "--out", hil_out},
                      dir, "hil", 600s);
  ASSERT_EQ(hil, 0) << read_file(dir + "/hil.out") << read_file(dir + "/hil.err")
                    << read_file(hil_out + "/qemu/module_1.log");
  ASSERT_EQ(run({kExe, "learn", "--robot", kSnake6, "--seconds", seconds, "--seed", seed, "--out", learn_out}, dir,
                "learn"),
            0)
      << read_file(dir + "/learn.err");

  const std::string learning = read_file(hil_out + "/learning.csv");
  ASSERT_FALSE(learning.empty());
  EXPECT_EQ(learning, read_file(learn_out + "/learning.csv"));
  EXPECT_EQ(read_file(hil_out + "/log.csv"), read_file(learn_out + "/log.csv"));
  for (int j = 1; j <= 5; ++j) {
    const std::string name = "/rules/module_" + std::to_string(j) + ".txt";
    ASSERT_TRUE(fs::exists(hil_out + name)) << name;
    EXPECT_EQ(read_file(hil_out + name), read_file(learn_out + name)) << name;
    // Every module's console says it was the image that ran, as which module.
    const std::string log = read_file(hil_out + "/qemu/module_" + std::to_string(j) + ".log");
    EXPECT_NE(log.find("bus node image: module " + std::to_string(j) + " of 5"), std::string::npos) << log;
  }
  const nlohmann::json summary = read_json(hil_out + "/summary.json");
  ASSERT_TRUE(summary.is_object());
  EXPECT_GT(summary["socketcan"]["simulated_s_per_wall_s"].get<double>(), 0.0);
  EXPECT_EQ(summary["socketcan"]["cycles_timed_out"].get<int>(), 0);
}

TEST(QemuHil, NodeCountsMalformedFramesInItsStatus) {
  require_image();
  const std::string dir = work_dir("qemu_malformed");
  // Module kNode of snake6 in a run of seed 3, as `vertebra hil --nodes qemu` would provision it.
  auto loaded = sim::load_robot_config(kSnake6);
  ASSERT_TRUE(loaded) << loaded.error().message;
  auto profile = sim::lockstep::load_profile(*loaded);
  ASSERT_TRUE(profile) << profile.error().message;
  auto provisioning = sim::hil::node_provisioning(*profile, kNode, 3, 1000000);
  ASSERT_TRUE(provisioning) << provisioning.error().message;
  const std::string record = dir + "/module.provisioning";
  ASSERT_TRUE(sim::hil::write_provisioning_file(record, *provisioning));
  const std::string link = dir + "/module.tty";
  Process node({kExe, "qemu-node", "--image", kImage, "--provisioning", record, "--tty-link", link, "--log",
                dir + "/module.log"},
               dir + "/node.out", dir + "/node.err");
  for (int i = 0; i < 500 && !fs::exists(link); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(fs::exists(link)) << node.err();

  const int inner = run({kVcanRun, "--timeout", "300", "--slcan", link, "--", kInner}, dir, "inner", 400s);
  EXPECT_EQ(inner, 0) << read_file(dir + "/inner.out") << read_file(dir + "/inner.err");

  node.signal(SIGTERM);
  ASSERT_TRUE(node.wait(10s)) << "qemu-node did not stop on SIGTERM";
  EXPECT_EQ(node.exit_code(), 0) << node.err();
  EXPECT_FALSE(fs::exists(fs::symlink_status(link))) << "the pty link was left behind";
  EXPECT_NE(read_file(dir + "/module.log").find("bus node image: module 2 of 5"), std::string::npos);
}

TEST(QemuHil, AKilledQemuNodeIsDetectedAndTheRunFinishes) {
  require_image();
  const std::string dir = work_dir("qemu_killed");
  const std::string out = dir + "/hil";
  Process hil({kExe, "hil", "--nodes", "qemu", "--node-image", kImage, "--robot", kSnake6, "--seconds", "12",
               "--seed", "4", "--realtime", "--timeout-ms", "500", "--progress", "--out", out},
              dir + "/hil.out", dir + "/hil.err");
  // Once the run is under way, its emulator is killed.
  ASSERT_TRUE(wait_for_first_cycle(out, 3)) << read_file(dir + "/hil.err");
  // The bracket keeps the pattern from matching the shell that runs pkill.
  ASSERT_EQ(shell("pkill -KILL -f -- 'qemu-system-ar[m].*" + out + "/qemu/module_3.provisioning'"), 0);
  ASSERT_TRUE(hil.wait(300s)) << "hil did not finish after a node was killed";
  EXPECT_NE(hil.exit_code(), 0);
  const std::string err = read_file(dir + "/hil.err");
  EXPECT_NE(err.find("node 3"), std::string::npos) << err;
  const nlohmann::json summary = read_json(out + "/summary.json");
  ASSERT_TRUE(summary.is_object()) << err;
  bool failed = false;
  for (const nlohmann::json& f : summary["module_failures"]) failed = failed || f["module"].get<int>() == 3;
  EXPECT_TRUE(failed) << summary["module_failures"].dump();
}

TEST(QemuHil, AHungQemuNodeIsFailedByTheSimulatorAndTakenBackWhenItResumes) {
  require_image();
  const std::string dir = work_dir("qemu_hung");
  const std::string out = dir + "/hil";
  Process hil({kExe, "hil", "--nodes", "qemu", "--node-image", kImage, "--robot", kSnake6, "--seconds", "12",
               "--seed", "4", "--realtime", "--timeout-ms", "500", "--out", out},
              dir + "/hil.out", dir + "/hil.err");
  ASSERT_TRUE(wait_for_first_cycle(out, 3)) << read_file(dir + "/hil.err");
  // Module 3's emulator stops (as a module that hangs) for 2 s, then goes on.
  const std::string pattern = "'qemu-system-ar[m].*" + out + "/qemu/module_3.provisioning'";
  ASSERT_EQ(shell("pkill -STOP -f -- " + pattern), 0);
  std::this_thread::sleep_for(2s);
  ASSERT_EQ(shell("pkill -CONT -f -- " + pattern), 0);
  ASSERT_TRUE(hil.wait(300s)) << "hil did not finish after a node hung";
  EXPECT_EQ(hil.exit_code(), 0) << read_file(dir + "/hil.err");  // the node came back and stopped cleanly
  const nlohmann::json summary = read_json(out + "/summary.json");
  ASSERT_TRUE(summary.is_object()) << read_file(dir + "/hil.err");
  bool failed = false;
  bool back = false;
  for (const nlohmann::json& f : summary["module_failures"]) {
    if (f["module"].get<int>() != 3) continue;
    failed = failed || !f["recovered"].get<bool>();
    back = back || f["recovered"].get<bool>();
  }
  EXPECT_TRUE(failed) << summary["module_failures"].dump();
  EXPECT_TRUE(back) << summary["module_failures"].dump();
}

TEST(QemuHil, AMissingNodeImageOrEmulatorIsAClearError) {
  const std::string dir = work_dir("qemu_missing");
  const int hil = run({kExe, "hil", "--nodes", "qemu", "--node-image", dir + "/none.elf", "--robot", kSnake6,
                       "--seconds", "1", "--out", dir + "/out"},
                      dir, "hil");
  EXPECT_NE(hil, 0);
  const std::string err = read_file(dir + "/hil.err");
  EXPECT_NE(err.find("none.elf: no such file. Build it"), std::string::npos) << err;
  // So is a missing emulator.
  require_image();
  ASSERT_NE(run({kExe, "hil", "--nodes", "qemu", "--node-image", kImage, "--qemu", dir + "/no-qemu", "--robot",
                 kSnake6, "--seconds", "1", "--out", dir + "/out2"},
                dir, "hil2"),
            0);
  const std::string err2 = read_file(dir + "/hil2.err");
  EXPECT_NE(err2.find("no-qemu: not found (install it: tools/install-deps --cross)"), std::string::npos) << err2;
}

}  // namespace
}  // namespace vertebra::hil_test
