#include "sim_host/hil/status_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

namespace vertebra::sim::hil {

std::int64_t steady_ms(StatusFile::Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
}

Result<StatusFile> StatusFile::open(const std::string& path, std::string process) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error{"status file " + path + ": " + std::strerror(errno)};
  if (::ftruncate(fd, static_cast<off_t>(kStatusFileSize)) != 0) {
    const int e = errno;
    ::close(fd);
    return Error{"status file " + path + ": " + std::strerror(e)};
  }
  void* map = ::mmap(nullptr, kStatusFileSize, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  const int e = errno;
  ::close(fd);  // the mapping keeps the file
  if (map == MAP_FAILED) return Error{"status file " + path + ": mmap: " + std::strerror(e)};
  StatusFile file;
  file.map_ = static_cast<char*>(map);
  file.process_ = std::move(process);
  file.pid_ = static_cast<int>(::getpid());
  file.set(0, "starting");
  return file;
}

StatusFile::~StatusFile() { release(); }

StatusFile::StatusFile(StatusFile&& other) noexcept
    : map_(std::exchange(other.map_, nullptr)),
      process_(std::move(other.process_)),
      pid_(other.pid_),
      cycle_(other.cycle_),
      state_(std::move(other.state_)),
      since_ms_(other.since_ms_) {}

StatusFile& StatusFile::operator=(StatusFile&& other) noexcept {
  if (this != &other) {
    release();
    map_ = std::exchange(other.map_, nullptr);
    process_ = std::move(other.process_);
    pid_ = other.pid_;
    cycle_ = other.cycle_;
    state_ = std::move(other.state_);
    since_ms_ = other.since_ms_;
  }
  return *this;
}

void StatusFile::release() {
  if (map_ != nullptr) ::munmap(map_, kStatusFileSize);
  map_ = nullptr;
}

void StatusFile::set(std::uint32_t cycle, std::string_view state, Clock::time_point until, std::string_view detail) {
  if (map_ == nullptr) return;
  if (state != state_ || cycle != cycle_ || since_ms_ == 0) {
    state_.assign(state);
    cycle_ = cycle;
    since_ms_ = steady_ms(Clock::now());
  }
  const std::int64_t until_ms = until == Clock::time_point{} ? 0 : std::max<std::int64_t>(steady_ms(until), 1);
  char line[kStatusFileSize];
  const int n = std::snprintf(line, sizeof line, "%s pid=%d cycle=%u state=%s since_ms=%lld until_ms=%lld detail=%.*s",
                              process_.c_str(), pid_, cycle_, state_.c_str(), static_cast<long long>(since_ms_),
                              static_cast<long long>(until_ms), static_cast<int>(detail.size()), detail.data());
  const std::size_t used = n < 0 ? 0 : std::min(static_cast<std::size_t>(n), kStatusFileSize - 1);
  std::memcpy(map_, line, used);
  std::memset(map_ + used, ' ', kStatusFileSize - 1 - used);  // the rest of an earlier, longer line
  map_[kStatusFileSize - 1] = '\n';
}

namespace {

std::string first_line(const std::string& path);

}  // namespace

void frame_fault_text(const hal::FrameFaultCounters& c, char* out, std::size_t size) {
  if (size == 0) return;
  // The same words read_frame_fault_counters reads.
  std::snprintf(out, size, "; frames offered=%llu dropped=%llu delayed=%llu delay_sum_us=%llu max_delay_us=%llu",
                static_cast<unsigned long long>(c.offered),
                static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.delayed),
                static_cast<unsigned long long>(c.delay_sum_us), static_cast<unsigned long long>(c.max_delay_us));
}

std::optional<hal::FrameFaultCounters> read_frame_fault_counters(const std::string& status_path) {
  const std::string line = first_line(status_path);
  const std::size_t at = line.find("; frames offered=");
  if (at == std::string::npos) return std::nullopt;
  unsigned long long v[5] = {};
  if (std::sscanf(line.c_str() + at,
                  "; frames offered=%llu dropped=%llu delayed=%llu delay_sum_us=%llu max_delay_us=%llu", &v[0], &v[1],
                  &v[2], &v[3], &v[4]) != 5) {
    return std::nullopt;
  }
  return hal::FrameFaultCounters{v[0], v[1], v[2], v[3], v[4]};
}

namespace {

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\0' || line.back() == '\r')) line.pop_back();
  return line;
}

struct StatusLine {
  std::string process;
  long long pid = 0;
  std::string cycle;
  std::string state;
  long long since_ms = 0;
  long long until_ms = 0;
  std::string detail;
  bool ok = false;
};

// "name pid=N cycle=N state=S since_ms=N until_ms=N detail=TEXT"; the name may hold spaces, detail is the rest.
StatusLine parse(const std::string& line) {
  StatusLine s;
  const std::size_t pid_at = line.find(" pid=");
  const std::size_t detail_at = line.find(" detail=");
  if (pid_at == std::string::npos || detail_at == std::string::npos || detail_at < pid_at) return s;
  s.process = line.substr(0, pid_at);
  s.detail = line.substr(detail_at + 8);
  std::istringstream fields(line.substr(pid_at + 1, detail_at - pid_at - 1));
  std::string field;
  int seen = 0;
  while (fields >> field) {
    const std::size_t eq = field.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = field.substr(0, eq);
    const std::string value = field.substr(eq + 1);
    try {
      if (key == "pid") {
        s.pid = std::stoll(value);
      } else if (key == "cycle") {
        s.cycle = value;
      } else if (key == "state") {
        s.state = value;
      } else if (key == "since_ms") {
        s.since_ms = std::stoll(value);
      } else if (key == "until_ms") {
        s.until_ms = std::stoll(value);
      } else {
        continue;
      }
      ++seen;
    } catch (const std::exception&) {
      return s;  // not a number where one belongs: unreadable
    }
  }
  s.ok = seen == 5 && s.pid > 0;
  return s;
}

const char* run_state(char c) {
  switch (c) {
    case 'R': return "running";
    case 'S': return "sleeping";
    case 'D': return "in uninterruptible sleep";
    case 'T': return "stopped";
    case 't': return "stopped by a tracer";
    case 'Z': return "a zombie (ended, not reaped)";
    case 'X': return "dead";
    case 'I': return "idle";
    default: return "in an unknown state";
  }
}

const char* syscall_name(long nr) {
  switch (nr) {
#ifdef SYS_ppoll
    case SYS_ppoll: return "ppoll";
#endif
#ifdef SYS_poll
    case SYS_poll: return "poll";
#endif
#ifdef SYS_pselect6
    case SYS_pselect6: return "pselect6";
#endif
#ifdef SYS_epoll_pwait
    case SYS_epoll_pwait: return "epoll_pwait";
#endif
#ifdef SYS_clock_nanosleep
    case SYS_clock_nanosleep: return "clock_nanosleep";
#endif
#ifdef SYS_nanosleep
    case SYS_nanosleep: return "nanosleep";
#endif
#ifdef SYS_wait4
    case SYS_wait4: return "wait4";
#endif
#ifdef SYS_read
    case SYS_read: return "read";
#endif
#ifdef SYS_write
    case SYS_write: return "write";
#endif
#ifdef SYS_futex
    case SYS_futex: return "futex";
#endif
    default: return nullptr;
  }
}

// The system call in a /proc/PID/stack listing ("[<0>] sys_ppoll+0xa2/0xcd", "[<0>] __x64_sys_ppoll+0x..."), or "".
std::string syscall_in_stack(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t start = line.find("] ");
    if (start == std::string::npos) continue;
    std::string name = line.substr(start + 2, line.find('+', start) - start - 2);
    for (const char* prefix : {"__x64_sys_", "__ia32_sys_", "__arm64_sys_", "__se_sys_", "__do_sys_", "sys_"}) {
      if (name.rfind(prefix, 0) == 0) return name.substr(std::strlen(prefix));
    }
  }
  return "";
}

// What the kernel says about `pid`: "kernel: sleeping in system call ppoll without a timeout".
std::string kernel_view(long long pid) {
  const std::string proc = "/proc/" + std::to_string(pid);
  const std::string stat = first_line(proc + "/stat");
  const std::size_t paren = stat.rfind(')');
  if (stat.empty() || paren == std::string::npos || paren + 2 >= stat.size()) return "kernel: no such process";
  std::string out = std::string("kernel: ") + run_state(stat[paren + 2]);
  const std::string call = first_line(proc + "/syscall");  // "NR arg1 .. arg6 sp pc", "-1 sp pc" or "running"
  std::istringstream words(call);
  long nr = -1;
  if (!call.empty() && call != "running" && (words >> nr) && nr >= 0) {
    std::vector<unsigned long long> args;
    std::string word;
    while (words >> word) args.push_back(std::strtoull(word.c_str(), nullptr, 16));
    const char* known = syscall_name(nr);
    const std::string name = known != nullptr ? known : std::to_string(nr);
    out += " in system call " + name;
    // The timeout argument of the waits: a pointer (null: no limit) for ppoll and pselect6, milliseconds (negative:
    // no limit) for poll.
    if (name == "ppoll" && args.size() > 2) out += args[2] == 0 ? " without a timeout" : " with a timeout";
    if (name == "pselect6" && args.size() > 4) out += args[4] == 0 ? " without a timeout" : " with a timeout";
    if (name == "poll" && args.size() > 2) {
      out += static_cast<int>(args[2]) < 0 ? " without a timeout" : " with a timeout";
    }
  }
  if (out.find(" in system call ") == std::string::npos) {
    // No /proc/PID/syscall (user-mode Linux has none): the kernel stack names the system call, without its
    // arguments. Readable by root only.
    const std::string call_frame = syscall_in_stack(proc + "/stack");
    if (!call_frame.empty()) {
      out += " in system call " + call_frame + " (kernel stack)";
    } else {
      const std::string wchan = first_line(proc + "/wchan");
      if (!wchan.empty() && wchan != "0") out += " (wchan " + wchan + ")";
    }
  }
  return out;
}

std::string seconds_text(long long ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", static_cast<double>(ms) / 1000.0);
  return text;
}

}  // namespace

std::string describe_status_dir(const std::string& dir, std::chrono::milliseconds overdue) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".status") paths.push_back(e.path().string());
  }
  std::sort(paths.begin(), paths.end());
  const long long now = steady_ms(StatusFile::Clock::now());
  std::string stuck;
  std::string all;
  for (const std::string& path : paths) {
    const std::string line = first_line(path);
    const StatusLine s = parse(line);
    if (!s.ok) {
      all += fs::path(path).filename().string() + ": unreadable status line '" + line + "'\n";
      continue;
    }
    std::string text = s.process + " (pid " + std::to_string(s.pid) + "): cycle " + s.cycle + ", " + s.state +
                       " for " + seconds_text(now - s.since_ms);
    const bool is_stuck = s.until_ms > 0 && now - s.until_ms > overdue.count();
    if (s.until_ms > 0) {
      text += now > s.until_ms ? ", its wait should have ended " + seconds_text(now - s.until_ms) + " ago"
                               : ", in a wait that ends in " + seconds_text(s.until_ms - now);
    }
    if (is_stuck) text += ": STUCK";
    if (!s.detail.empty()) text += "; " + s.detail;
    text += "; " + kernel_view(s.pid) + "\n";
    all += text;
    if (is_stuck) stuck += "stuck: " + text;
  }
  return stuck + all;
}

}  // namespace vertebra::sim::hil
