// The status files of the host-in-the-loop processes and their reader (sim_host/hil/status_file.hpp). No CAN
// needed: this process and a forked child write the files.
//   - the line says process, pid, cycle, state, since when and until when, and the detail; since_ms moves only
//     with a change of state or cycle; a shorter line replaces a longer one cleanly;
//   - describe_status_dir says how long each process has been in its state, lists a process whose wait should
//     have ended long ago first as STUCK, and adds what /proc says: a process asleep in ppoll without a timeout
//     is named as such, a process that is gone as gone.
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "sim_host/hil/status_file.hpp"
#include "tests/support/files.hpp"

namespace vertebra::sim::hil {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = StatusFile::Clock;
using vertebra::test::read_file;

std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vertebra-status-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string line_of(const std::string& path) {
  std::string text = read_file(path);
  EXPECT_EQ(text.size(), kStatusFileSize);
  text = text.substr(0, text.find('\n'));
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::int64_t field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(" " + key + "=");
  if (at == std::string::npos) return -1;
  return std::stoll(line.substr(at + key.size() + 2));
}

TEST(StatusFile, TheLineSaysCycleStateAndTheWaitsEnd) {
  const std::string dir = fresh_dir("line");
  const std::string path = dir + "/sim.status";
  auto opened = StatusFile::open(path, "sim");
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  StatusFile& status = opened.value();
  EXPECT_TRUE(status.enabled());
  const std::string pid = std::to_string(::getpid());
  EXPECT_EQ(line_of(path).rfind("sim pid=" + pid + " cycle=0 state=starting since_ms=", 0), 0u) << line_of(path);

  const auto until = Clock::now() + 500ms;
  status.set(27, "collecting", until, "waiting for 3 (MOTOR SAMPLE STATUS), 4 (STATUS)");
  const std::string first = line_of(path);
  EXPECT_NE(first.find(" cycle=27 state=collecting "), std::string::npos) << first;
  EXPECT_EQ(field(first, "until_ms"), steady_ms(until)) << first;
  EXPECT_NE(first.find(" detail=waiting for 3 (MOTOR SAMPLE STATUS), 4 (STATUS)"), std::string::npos) << first;
  const std::int64_t since = field(first, "since_ms");
  EXPECT_LE(std::abs(since - steady_ms(Clock::now())), 1000) << first;

  // The same state of the same cycle with a new detail: since stays. A shorter line leaves nothing behind.
  std::this_thread::sleep_for(20ms);
  status.set(27, "collecting", until, "waiting for 4 (STATUS)");
  const std::string second = line_of(path);
  EXPECT_EQ(field(second, "since_ms"), since) << second;
  EXPECT_EQ(second.substr(second.find(" detail=")), " detail=waiting for 4 (STATUS)") << second;

  // Another state: since moves; no wait: until is 0.
  status.set(27, "stepping");
  const std::string third = line_of(path);
  EXPECT_GE(field(third, "since_ms"), since + 20) << third;
  EXPECT_EQ(field(third, "until_ms"), 0) << third;
  EXPECT_EQ(third.substr(third.find(" detail=")), " detail=") << third;

  // Without a file nothing happens (and nothing fails).
  StatusFile none;
  EXPECT_FALSE(none.enabled());
  none.set(1, "pacing", Clock::now());
  fs::remove_all(dir);
}

TEST(StatusFile, AnUnwritablePathIsAnErrorNamingIt) {
  auto opened = StatusFile::open("/nonexistent-dir/sim.status", "sim");
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find("/nonexistent-dir/sim.status"), std::string::npos) << opened.error().message;
}

TEST(StatusFile, TheReaderListsAStuckProcessFirstWithWhatTheKernelSays) {
  const std::string dir = fresh_dir("reader");
  // A child that says it is pacing cycle 27, due 10 s ago, then sleeps in ppoll with no timeout: what the
  // simulator did when its pacing wait lost its limit.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto opened = StatusFile::open(dir + "/sim.status", "sim");
    if (!opened) ::_exit(1);
    opened.value().set(27, "pacing", Clock::now() - 10s, "cycle 27 of 60 is due");
    [[maybe_unused]] const ssize_t w = ::write(ready[1], "x", 1);
    pollfd none{ready[0], 0, 0};
    ::ppoll(&none, 1, nullptr, nullptr);
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  // This process: alive, in a bounded wait (not stuck).
  auto mine = StatusFile::open(dir + "/node1.status", "node 1");
  ASSERT_TRUE(mine.ok()) << mine.error().message;
  mine.value().set(26, "decided", Clock::now() + 60s, "decisions 26, missing rewards 0, missing samples 0");
  // A process that is gone: a status file left by a pid that cannot exist.
  {
    std::FILE* f = std::fopen((dir + "/node2.status").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "node 2 pid=2147483646 cycle=20 state=deciding since_ms=1 until_ms=0 detail=\n");
    std::fclose(f);
  }
  // The kernel needs a moment to show the child asleep in ppoll: until then it may show it running in ppoll,
  // still on its way in, so wait for "sleeping" itself.
  std::string report;
  for (int attempt = 0; attempt < 200; ++attempt) {
    report = describe_status_dir(dir);
    if (report.find("sleeping in system call ppoll") != std::string::npos) break;
    std::this_thread::sleep_for(10ms);
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ::close(ready[0]);
  ::close(ready[1]);

  const std::string sim = "sim (pid " + std::to_string(child) + "): cycle 27, pacing for ";
  EXPECT_EQ(report.rfind("stuck: " + sim, 0), 0u) << report;
  EXPECT_NE(report.find("its wait should have ended 10."), std::string::npos) << report;
  EXPECT_NE(report.find("STUCK; cycle 27 of 60 is due; kernel: sleeping in system call ppoll without a timeout"),
            std::string::npos)
      << report;
  const std::string node1 = "node 1 (pid " + std::to_string(::getpid()) + "): cycle 26, decided for ";
  EXPECT_NE(report.find(node1), std::string::npos) << report;
  EXPECT_NE(report.find("decided for 0.0 s, in a wait that ends in "), std::string::npos) << report;
  EXPECT_EQ(report.find("stuck: node 1"), std::string::npos) << report;
  EXPECT_NE(report.find("node 2 (pid 2147483646): cycle 20, deciding for "), std::string::npos) << report;
  EXPECT_NE(report.find("kernel: no such process"), std::string::npos) << report;
  // One "stuck:" line and one line per file.
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n'), 4) << report;
  fs::remove_all(dir);
}

TEST(StatusFile, AnEmptyDirectoryDescribesNothing) {
  const std::string dir = fresh_dir("empty");
  EXPECT_EQ(describe_status_dir(dir), "");
  EXPECT_EQ(describe_status_dir(dir + "/missing"), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vertebra::sim::hil
