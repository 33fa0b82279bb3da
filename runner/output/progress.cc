#include "runner/output/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace finwing::output {

ProgressBar::ProgressBar(std::string label, double total, std::string unit,
                         bool enabled)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(double done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0) return;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_draw_).count() < 0.2) return;
  } else {
    const int decile = static_cast<int>(10 * done / std::max(total_, 1e-300));
    if (decile == last_decile_) return;
    last_decile_ = decile;
  }
  last_draw_ = now;
  Draw(done, false);
}

void ProgressBar::Finish() {
  if (finished_) return;
  finished_ = true;
  if (enabled_ && drawn_) Draw(done_, true);
}

void ProgressBar::Draw(double done, bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  const double fraction = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 1;
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : NAN;
  constexpr int kWidth = 28;
  const int filled = static_cast<int>(fraction * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = 0;
  std::fprintf(stderr, "%s%s [%s] %5.1f%%  %.4g %s/s  %.0f s elapsed",
               tty_ ? "\r" : "", label_.c_str(), bar, 100 * fraction, rate,
               unit_.c_str(), elapsed);
  if (!final && std::isfinite(eta)) std::fprintf(stderr, ", ETA %.0f s", eta);
  std::fprintf(stderr, tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace finwing::output
