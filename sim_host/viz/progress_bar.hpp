// A one-line progress bar on a terminal stream (stderr), redrawn in place when the whole percent changes:
//   render [##########..........]  50%  150/300 frames
// On a stream that is not a terminal (a log file, a test) it prints only at every tenth, one line each, so a
// log is not flooded with carriage returns.
#pragma once

#include <cstdio>
#include <string>

namespace vertebra::viz {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total, std::FILE* stream = stderr);
  void update(long done);
  // Draws 100% and ends the line.
  void finish();

 private:
  void draw(long done);
  std::string label_;
  long total_;
  std::FILE* stream_;
  bool terminal_;
  int shown_ = -1;  // the percent (terminal) or tenth (otherwise) last drawn
};

}  // namespace vertebra::viz
