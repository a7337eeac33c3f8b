// `--progress` of learn, sim/hil and sweep: how far a run is, how long it still needs, and how it is doing.
// On a terminal (the stream isatty) one bar, redrawn in place at most every 0.2 s of wall time:
//   [#########...........]  45%  t=270.0/600 s  2 min 10 s left  net 0.312 m/s (10 s)  rules: common 9.2 ...
// Elsewhere (a log file, a pipe, a test) one plain line every 10 simulated seconds (every point of a sweep):
//   t=270.0 s of 600 s  45%  2 min 10 s left  net 0.312 m/s (10 s mean)  rules: common 9.2 a module, specific 31 in all 5
// "net" is the 10 s mean of net progress: the centre of mass's straight-line displacement over the last 10 s
// divided by 10 s (progress.hpp, kRunningWindowS), the figure the time-to-X metrics watch; "time left" is the
// wall time so far scaled by the fraction still to run.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace vertebra::sim {

// Rule counts over every module, as learning.csv counts them: the mean of the modules' common rules (each
// module learns them from the same pooled window, so they agree closely) and the sum of their specific rules.
struct RuleTotals {
  double common_per_module = 0.0;
  int specific = 0;
  int modules = 0;
};

struct ProgressSnapshot {
  double done = 0.0;                  // fraction of the run done, 0..1
  double wall_s = 0.0;                // wall time since the run started
  std::string position;               // where the run is: "t=270.0 s of 600 s", "gait 12 of 96"
  std::optional<double> net_mps;      // the 10 s mean of net progress, when known
  std::optional<RuleTotals> rules;    // for runs of the module firmware
  std::string note;                   // anything else, e.g. a sweep's best so far
};

// "2 min 10 s", "1 h 05 min", "45 s"; "?" for a negative or non-finite time.
std::string duration_text(double seconds);
// The wall time still needed at this pace, or none before anything is done.
std::optional<double> time_left_s(double done, double wall_s);
// The plain line (no newline) of a snapshot.
std::string progress_line(const ProgressSnapshot& s);

class ProgressReport {
 public:
  // `terminal`: draw a bar redrawn in place instead of plain lines; by default, whether the stream is a terminal.
  explicit ProgressReport(std::FILE* stream = stderr);
  ProgressReport(std::FILE* stream, bool terminal);
  ~ProgressReport();
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;

  bool terminal() const { return terminal_; }
  // A run calls this as it goes; `milestone` marks the moments a plain line is due (every 10 simulated
  // seconds, every sweep point). On a terminal every call may redraw the bar, at most every 0.2 s of wall time.
  void update(const ProgressSnapshot& s, bool milestone);
  // Ends the bar's line on a terminal (nothing otherwise).
  void finish();

 private:
  std::FILE* stream_;
  bool terminal_;
  double last_draw_wall_s_ = -1.0;
  bool drawn_ = false;
};

}  // namespace vertebra::sim
