// A progress bar with rate and ETA on stderr, for long work. Quiet for work
// that finishes within a second; redraws at most 5 times a second on a
// terminal, every 10 % otherwise.
#pragma once

#include <chrono>
#include <string>

namespace finwing::output {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total, std::string unit,
              bool enabled = true);
  ~ProgressBar();
  // Sets the amount done so far (0..total).
  void Update(double done);
  void Finish();

 private:
  void Draw(double done, bool final);
  std::string label_;
  double total_;
  std::string unit_;
  bool enabled_;
  bool tty_;
  bool drawn_ = false;
  bool finished_ = false;
  int last_decile_ = -1;
  double done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace finwing::output
