// A progress bar with rate and ETA on stderr, redrawn in place on a
// terminal and printed every tenth of the way otherwise (logs, CI).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace finwing::render {

class Progress {
 public:
  // `unit` names what is counted ("frames"); `enabled` false prints nothing.
  Progress(std::string label, long total, std::string unit,
           bool enabled = true, std::FILE* out = stderr);
  void Update(long done);
  // Prints the final line (once).
  void Finish();
  double elapsed() const;

 private:
  std::string label_, unit_;
  long total_;
  bool enabled_;
  std::FILE* out_;
  bool tty_;
  bool finished_ = false;
  long done_ = 0;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace finwing::render
