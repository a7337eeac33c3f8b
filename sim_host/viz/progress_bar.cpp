#include "sim_host/viz/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>

namespace vertebra::viz {

ProgressBar::ProgressBar(std::string label, long total, std::FILE* stream)
    : label_(std::move(label)), total_(std::max(1L, total)), stream_(stream), terminal_(isatty(fileno(stream)) != 0) {}

void ProgressBar::draw(long done) {
  constexpr int kWidth = 30;
  const long percent = std::clamp(done * 100 / total_, 0L, 100L);
  const int filled = static_cast<int>(percent * kWidth / 100);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stream_, "%s%s [%s] %3ld%%  %ld/%ld frames%s", terminal_ ? "\r" : "", label_.c_str(), bar.c_str(), percent,
               done, total_, terminal_ ? "" : "\n");
  std::fflush(stream_);
}

void ProgressBar::update(long done) {
  const long percent = std::clamp(done * 100 / total_, 0L, 100L);
  const int step = static_cast<int>(terminal_ ? percent : percent / 10);
  if (step == shown_) return;
  shown_ = step;
  draw(done);
}

void ProgressBar::finish() {
  if (shown_ != (terminal_ ? 100 : 10)) draw(total_);
  if (terminal_) std::fputc('\n', stream_);
  std::fflush(stream_);
  shown_ = terminal_ ? 100 : 10;
}

}  // namespace vertebra::viz
