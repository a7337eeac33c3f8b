#include "sim_host/run_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace vertebra::sim {
namespace {

constexpr double kRedrawWallS = 0.2;
constexpr int kBarWidth = 20;

std::string percent_text(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "%3.0f%%", 100.0 * std::floor(fraction * 100.0) / 100.0);
  return text;
}

std::string speed_text(double mps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", mps);
  return text;
}

std::string rules_text(const RuleTotals& r) {
  char text[128];
  std::snprintf(text, sizeof text, "rules: common %.1f a module, specific %d in all %d", r.common_per_module,
                r.specific, r.modules);
  return text;
}

}  // namespace

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long s = std::lround(seconds);
  char text[48];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

std::optional<double> time_left_s(double done, double wall_s) {
  if (!(done > 0.0) || !std::isfinite(wall_s)) return std::nullopt;
  return wall_s * (1.0 - std::min(done, 1.0)) / done;
}

std::string progress_line(const ProgressSnapshot& s) {
  const double done = std::clamp(s.done, 0.0, 1.0);
  std::string line = s.position + "  " + percent_text(done);
  const std::optional<double> left = time_left_s(done, s.wall_s);
  line += "  " + (left ? duration_text(*left) : std::string("?")) + " left";
  if (s.net_mps) line += "  net " + speed_text(*s.net_mps) + " m/s (10 s mean)";
  if (s.rules) line += "  " + rules_text(*s.rules);
  if (!s.note.empty()) line += "  " + s.note;
  return line;
}

ProgressReport::ProgressReport(std::FILE* stream) : ProgressReport(stream, isatty(fileno(stream)) != 0) {}

ProgressReport::ProgressReport(std::FILE* stream, bool terminal) : stream_(stream), terminal_(terminal) {}

ProgressReport::~ProgressReport() { finish(); }

void ProgressReport::update(const ProgressSnapshot& s, bool milestone) {
  if (!terminal_) {
    if (!milestone) return;
    std::fprintf(stream_, "%s\n", progress_line(s).c_str());
    std::fflush(stream_);
    return;
  }
  const bool end = s.done >= 1.0;
  if (drawn_ && !end && s.wall_s - last_draw_wall_s_ < kRedrawWallS) return;
  last_draw_wall_s_ = s.wall_s;
  const double done = std::clamp(s.done, 0.0, 1.0);
  const int filled = static_cast<int>(done * kBarWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kBarWidth - filled), '.');
  // \033[K clears what a longer earlier line left to the right.
  std::fprintf(stream_, "\r[%s] %s\033[K", bar.c_str(), progress_line(s).c_str());
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressReport::finish() {
  if (terminal_ && drawn_) {
    std::fputc('\n', stream_);
    std::fflush(stream_);
  }
  drawn_ = false;
}

}  // namespace vertebra::sim
