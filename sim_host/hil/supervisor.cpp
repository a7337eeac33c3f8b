#include "sim_host/hil/supervisor.hpp"

#include <signal.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "sim_host/hil/spawn.hpp"

namespace vertebra::sim::hil {
namespace {

using Clock = std::chrono::steady_clock;
// Children are reaped when SIGCHLD says so; this bounds the wait if a notification is ever missed.
constexpr std::chrono::milliseconds kReapPoll{500};

// SIGCHLD as a readable descriptor for the supervisor's lifetime (the children get the default mask back).
class ChildSignals {
 public:
  ChildSignals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    if (::sigprocmask(SIG_BLOCK, &set, &old_) == 0) {
      blocked_ = true;
      fd_ = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
    }
  }
  ~ChildSignals() {
    if (fd_ >= 0) ::close(fd_);
    if (blocked_) ::sigprocmask(SIG_SETMASK, &old_, nullptr);  // SIGCHLD's default action is to ignore it
  }
  ChildSignals(const ChildSignals&) = delete;
  ChildSignals& operator=(const ChildSignals&) = delete;
  int fd() const { return fd_; }
  void drain() const {
    signalfd_siginfo info;
    while (fd_ >= 0 && ::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
    }
  }

 private:
  sigset_t old_{};
  bool blocked_ = false;
  int fd_ = -1;
};

struct Running {
  ChildOutcome outcome;
  bool ended = false;
  bool terminated_by_us = false;  // we sent SIGTERM (the run is over)
  bool killed_by_us = false;      // we had to send SIGKILL
  bool killed_on_request = false; // a NodeEvent stopped it (not a failure)
  std::uint32_t killed_at_cycle = 0;
  int status = 0;
};

// A child in a process group of its own (a Ctrl-C in the terminal reaches the supervisor alone, which stops the
// simulator first, so that it still reads the rules off the nodes, and the nodes after it), with SIGTERM as its
// parent-death signal.
pid_t start(const ChildSpec& spec, std::string& error) {
  auto spawned = spawn(spec.argv, SpawnOptions{SIGTERM, true, false, -1});
  if (!spawned) {
    error = spawned.error().message;
    return -1;
  }
  return spawned->pid;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const char* name = ::strsignal(s);
    return "killed by signal " + std::to_string(s) + " (" + (name != nullptr ? name : "?") + ")";
  }
  return "ended with wait status " + std::to_string(status);
}

void reap(std::vector<Running>& children) {
  for (Running& c : children) {
    if (c.ended || c.outcome.pid <= 0) continue;
    int status = 0;
    const pid_t r = ::waitpid(c.outcome.pid, &status, WNOHANG);
    if (r == c.outcome.pid) {
      c.ended = true;
      c.status = status;
    }
  }
}

// "node 3 (pid 177), sim (pid 180)": the children still running.
std::string still_running(const std::vector<Running>& children) {
  std::string out;
  for (const Running& c : children) {
    if (c.ended || c.outcome.pid <= 0) continue;
    out += (out.empty() ? "" : ", ") + c.outcome.name + " (pid " + std::to_string(c.outcome.pid) + ")";
  }
  return out;
}

bool all_ended(const std::vector<Running>& children) {
  for (const Running& c : children) {
    if (!c.ended) return false;
  }
  return true;
}

void signal_all(std::vector<Running>& children, int signal) {
  for (Running& c : children) {
    if (c.ended || c.outcome.pid <= 0) continue;
    ::kill(c.outcome.pid, signal);
    if (signal == SIGTERM) c.terminated_by_us = true;
    if (signal == SIGKILL) c.killed_by_us = true;
  }
}

void announce(const SupervisorOptions& options, const char* what, const std::string& name, pid_t pid,
              std::uint32_t cycle) {
  if (!options.announce) return;
  std::printf("hil: %s %s (pid %d) at cycle %u\n", name.c_str(), what, static_cast<int>(pid), cycle);
  std::fflush(stdout);
}

// Carries out every pending event whose cycle has begun; `next` is the first pending one.
void run_events(const std::vector<ChildSpec>& nodes, std::vector<Running>& children, const SupervisorOptions& options,
                std::uint32_t cycle, std::size_t& next, std::vector<NodeEventOutcome>& outcomes) {
  for (; next < options.events.size() && options.events[next].cycle <= cycle; ++next) {
    const NodeEvent& e = options.events[next];
    NodeEventOutcome& o = outcomes[next];
    if (e.node >= nodes.size()) continue;
    Running& c = children[e.node];
    if (!e.start) {
      if (c.ended || c.outcome.pid <= 0) continue;  // gone already: that is its own failure
      ::kill(c.outcome.pid, SIGKILL);
      c.killed_on_request = true;
      c.killed_at_cycle = cycle;
      o = {e, true, cycle, c.outcome.pid};
      announce(options, "killed", c.outcome.name, c.outcome.pid, cycle);
      continue;
    }
    if (!c.killed_on_request) continue;  // still running (or died unasked): not started twice
    if (!c.ended) {
      int status = 0;
      if (::waitpid(c.outcome.pid, &status, 0) == c.outcome.pid) c.status = status;  // SIGKILLed: at once
      c.ended = true;
    }
    if (options.before_restart) options.before_restart(e.node);
    Running fresh;
    fresh.outcome.name = c.outcome.name;
    std::string error;
    fresh.outcome.pid = start(nodes[e.node], error);
    if (fresh.outcome.pid < 0) {
      fresh.ended = true;
      fresh.outcome.what = "could not be started again: " + error;
    }
    c = fresh;
    o = {e, fresh.outcome.pid > 0, cycle, fresh.outcome.pid};
    if (fresh.outcome.pid > 0) announce(options, "started again", c.outcome.name, c.outcome.pid, cycle);
  }
}

}  // namespace

SupervisorOutcome supervise(const std::vector<ChildSpec>& nodes, const ChildSpec& sim, const SupervisorOptions& options,
                            StopSignals& stop) {
  SupervisorOutcome result;
  StatusFile no_status;
  StatusFile& own = options.status != nullptr ? *options.status : no_status;
  const ChildSignals child_signals;
  std::vector<Running> children;  // nodes, then the simulator last
  std::vector<ChildSpec> specs = nodes;
  specs.push_back(sim);
  bool start_failed = false;
  for (const ChildSpec& spec : specs) {
    Running r;
    r.outcome.name = spec.name;
    std::string error;
    r.outcome.pid = start(spec, error);
    if (r.outcome.pid < 0) {
      r.ended = true;
      r.outcome.what = error;
      children.push_back(r);
      start_failed = true;
      break;
    }
    if (options.announce) {
      std::printf("hil: started %s (pid %d)\n", spec.name.c_str(), static_cast<int>(r.outcome.pid));
      std::fflush(stdout);
    }
    children.push_back(r);
  }
  Running* simulator = start_failed ? nullptr : &children.back();

  // Phase 1: until the simulator ends. Nodes that end meanwhile are noted (they have failed).
  bool sim_done = simulator == nullptr;
  bool interrupted = false;
  result.events.resize(options.events.size());
  for (std::size_t i = 0; i < options.events.size(); ++i) result.events[i].event = options.events[i];
  std::size_t next_event = 0;
  while (!sim_done) {
    reap(children);
    sim_done = simulator->ended;
    if (sim_done) break;
    const bool following = options.cycles != nullptr && next_event < options.events.size();
    if (following) {
      if (const std::optional<std::uint32_t> cycle = options.cycles->cycle()) {
        run_events(nodes, children, options, *cycle, next_event, result.events);
      }
    }
    if (own.enabled()) {
      own.set(0, interrupted ? "interrupting" : "running", {},
              "waiting for the simulator (pid " + std::to_string(simulator->outcome.pid) +
                  "); running: " + still_running(children));
    }
    const int cycle_fd = following && next_event < options.events.size() ? options.cycles->fd() : -1;
    const unsigned ready = wait_readable({stop.fd(), child_signals.fd(), cycle_fd}, kReapPoll);
    if ((ready & 2u) != 0) child_signals.drain();
    if ((ready & 1u) != 0 && stop.requested() && !interrupted) {
      interrupted = true;
      result.stop_signal = stop.signal();
      ::kill(simulator->outcome.pid, SIGTERM);  // it writes the files of the cycles run; the nodes stop after it
    }
  }
  std::vector<bool> ended_early(children.size(), false);
  for (std::size_t i = 0; i < children.size(); ++i) ended_early[i] = children[i].ended && &children[i] != simulator;

  // Phase 2: stop the nodes.
  signal_all(children, SIGTERM);
  const auto grace = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.grace_s));
  const auto grace_end = Clock::now() + grace;
  while (!all_ended(children) && Clock::now() < grace_end) {
    reap(children);
    if (all_ended(children)) break;
    const auto left = grace_end - Clock::now();
    if (left <= Clock::duration::zero()) break;
    if (own.enabled()) {
      own.set(0, "stopping", grace_end, "waiting for " + still_running(children) + " to end after SIGTERM");
    }
    if ((wait_readable({child_signals.fd()}, std::min<Clock::duration>(left, kReapPoll)) & 1u) != 0) {
      child_signals.drain();
    }
  }
  if (!all_ended(children)) {
    if (own.enabled()) own.set(0, "killing", {}, "SIGKILL to " + still_running(children));
    signal_all(children, SIGKILL);
    for (Running& c : children) {
      if (c.ended || c.outcome.pid <= 0) continue;
      int status = 0;
      if (::waitpid(c.outcome.pid, &status, 0) == c.outcome.pid) c.status = status;
      c.ended = true;
    }
  }

  own.set(0, "done");
  result.ok = !start_failed && !interrupted;
  for (std::size_t i = 0; i < children.size(); ++i) {
    Running& c = children[i];
    ChildOutcome& o = c.outcome;
    if (o.pid < 0) {
      o.ok = false;  // did not start; `what` says why
    } else if (&c == simulator) {
      // Asked to stop, it ends with status 130 after writing its files: that is what an interrupted run does.
      o.ok = WIFEXITED(c.status) && (WEXITSTATUS(c.status) == 0 || (interrupted && WEXITSTATUS(c.status) == 130));
      o.what = describe_status(c.status);
    } else if (c.killed_on_request && c.ended) {
      o.ok = true;  // asked for: not a failure
      o.what = "killed as asked at cycle " + std::to_string(c.killed_at_cycle) + " (" + describe_status(c.status) + ")";
    } else if (c.killed_by_us) {
      o.ok = false;
      o.what = "did not stop within " + std::to_string(options.grace_s) + " s of SIGTERM: killed";
    } else if (ended_early[i]) {
      o.ok = false;
      o.what = describe_status(c.status) + " before the simulator finished";
    } else {
      o.ok = WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
      o.what = describe_status(c.status) + " when stopped";
    }
    result.ok = result.ok && o.ok;
    result.children.push_back(o);
  }
  return result;
}

}  // namespace vertebra::sim::hil
