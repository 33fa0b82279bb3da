#include "render/progress.h"

#include <unistd.h>

#include <algorithm>

namespace finwing::render {
namespace {

std::string Clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, long total, std::string unit,
                   bool enabled, std::FILE* out)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(std::max(total, 1L)),
      enabled_(enabled),
      out_(out),
      tty_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start_)
      .count();
}

void Progress::Update(long done) {
  done_ = std::min(done, total_);
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const int decile = static_cast<int>(10 * done_ / total_);
  if (tty_) {
    // Redraw at most 10 times a second; a terminal is slow to scroll.
    if (done_ < total_ &&
        std::chrono::duration<double>(now - last_draw_).count() < 0.1) {
      return;
    }
  } else if (decile == last_decile_) {
    return;
  }
  last_draw_ = now;
  last_decile_ = decile;
  const double t = elapsed();
  const double rate = t > 0 ? done_ / t : 0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done_ / total_);
  const std::string bar =
      std::string(filled, '#') + std::string(kWidth - filled, '.');
  std::fprintf(out_, "%s%s [%s] %3d%% %ld/%ld %s, %.1f %s/s, ETA %s%s",
               tty_ ? "\r" : "", label_.c_str(), bar.c_str(),
               static_cast<int>(100 * done_ / total_), done_, total_,
               unit_.c_str(), rate, unit_.c_str(), Clock(eta).c_str(),
               tty_ ? "" : "\n");
  std::fflush(out_);
}

void Progress::Finish() {
  if (!enabled_ || finished_) return;
  Update(total_);
  finished_ = true;
  if (tty_) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace finwing::render
