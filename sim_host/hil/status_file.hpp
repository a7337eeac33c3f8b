// Where each host-in-the-loop process is, for whoever finds a run stuck. A process given a status file
// (`--status-file`, or `vertebra hil --status-dir DIR` for all of them) keeps one line in it, which it rewrites
// whenever its cycle or state changes:
//
//   sim pid=1234 cycle=27 state=pacing since_ms=81234 until_ms=81300 detail=cycle 27 of 60 is due at 2.700 s
//
// since_ms is when the process entered this state of this cycle; until_ms when the wait it is in should end (0:
// it is not in a bounded wait). Both are milliseconds of the steady clock (CLOCK_MONOTONIC), which every process
// of one machine, or of one user-mode Linux guest, shares. A line whose until_ms is long past belongs to a
// process that is stuck where the line says. The file is a small shared mapping written with plain stores, so an
// update costs no system call (only a change of state reads the clock); a reader may see a line half rewritten
// while the process is busy, never once it is stuck.
//
// describe_status_dir() reads every *.status file of a directory and adds, for each process, what the kernel
// says about it (/proc: run state, the system call it sleeps in and, where /proc/PID/syscall exists, whether
// that has a timeout).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "hal/host/frame_faults.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::hil {

inline constexpr std::size_t kStatusFileSize = 512;  // bytes; a line longer than this is cut

class StatusFile {
 public:
  using Clock = std::chrono::steady_clock;

  StatusFile() = default;  // no file: set() does nothing
  // Creates (or truncates) `path` and maps it. `process` names the process in the line ("sim", "node 3").
  static Result<StatusFile> open(const std::string& path, std::string process);
  ~StatusFile();
  StatusFile(StatusFile&& other) noexcept;
  StatusFile& operator=(StatusFile&& other) noexcept;
  StatusFile(const StatusFile&) = delete;
  StatusFile& operator=(const StatusFile&) = delete;

  bool enabled() const { return map_ != nullptr; }
  // In `state` (one word) of `cycle`, in a wait that ends at `until` (none when default), with `detail` for a
  // person. since_ms moves only when the state or the cycle changes.
  void set(std::uint32_t cycle, std::string_view state, Clock::time_point until = {}, std::string_view detail = {});

 private:
  void release();

  char* map_ = nullptr;
  std::string process_;
  int pid_ = 0;
  std::uint32_t cycle_ = 0;
  std::string state_;
  std::int64_t since_ms_ = 0;
};

// A node's frame-fault counters in its status line's detail ("; frames offered=N dropped=N delayed=N
// delay_sum_us=N max_delay_us=N"), written into `out` (of `size` bytes, cut to fit) without allocating, and read
// back from a status file's line (nullopt when the line has none: a node without frame faults, or no file).
// `vertebra hil` sums them over its nodes into summary.json's faults.bus.
void frame_fault_text(const hal::FrameFaultCounters& counters, char* out, std::size_t size);
std::optional<hal::FrameFaultCounters> read_frame_fault_counters(const std::string& status_path);

// Milliseconds of the steady clock, as the status lines carry them.
std::int64_t steady_ms(StatusFile::Clock::time_point t);

// One line per status file in `dir` (sorted by name), each with how long the process has been in its state,
// "STUCK" when its wait should have ended more than `overdue` ago, and what /proc says about the process; the
// stuck ones are listed first. "" when the directory holds no status file.
std::string describe_status_dir(const std::string& dir, std::chrono::milliseconds overdue = std::chrono::seconds(2));

}  // namespace vertebra::sim::hil
