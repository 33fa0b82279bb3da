#include "plugins/gait/waveform.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace finwing::gait {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Golden-section search for the extremum of f on [a, b]; sign = +1 for a
// maximum, -1 for a minimum. Returns the extreme value.
double Refine(const std::function<double(double)>& f, double a, double b,
              double sign) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = sign * f(c), fd = sign * f(d);
  for (int i = 0; i < 80; ++i) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = sign * f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = sign * f(d);
    }
  }
  return sign * std::max(fc, fd);
}

}  // namespace

SineWaveform::SineWaveform(double mean, double amplitude, double omega,
                           double phase)
    : mean_(mean), amplitude_(amplitude), omega_(omega), phase_(phase) {}

PathSample SineWaveform::At(double t) const {
  const double arg = omega_ * t + phase_;
  const double c = std::cos(arg), s = std::sin(arg);
  return {mean_ - amplitude_ * c, amplitude_ * omega_ * s,
          amplitude_ * omega_ * omega_ * c};
}

double SineWaveform::Period() const { return kTwoPi / omega_; }

std::unique_ptr<Waveform> SineWaveform::Clone() const {
  return std::make_unique<SineWaveform>(*this);
}

SquareWaveform::SquareWaveform(double mean, double amplitude, double omega,
                               double phase)
    : mean_(mean), omega_(omega), phase_(phase), period_(kTwoPi / omega) {
  b_ = 32.0 * amplitude / (period_ * period_);
}

PathSample SquareWaveform::At(double t) const {
  // tau = 0 is where the acceleration switches to +B; the path minimum is at
  // tau = T/4, placed at Omega t + psi = 0.
  const double T = period_;
  double tau = std::fmod(t + phase_ / omega_ + T / 4, T);
  if (tau < 0) tau += T;
  PathSample s;
  if (tau < T / 2) {
    s.accel = b_;
    s.rate = -b_ * T / 4 + b_ * tau;
    s.value = mean_ - b_ * T * tau / 4 + 0.5 * b_ * tau * tau;
  } else {
    const double sigma = tau - T / 2;
    s.accel = -b_;
    s.rate = b_ * T / 4 - b_ * sigma;
    s.value = mean_ + b_ * T * sigma / 4 - 0.5 * b_ * sigma * sigma;
  }
  return s;
}

double SquareWaveform::Period() const { return period_; }

std::unique_ptr<Waveform> SquareWaveform::Clone() const {
  return std::make_unique<SquareWaveform>(*this);
}

FourierWaveform::FourierWaveform(double mean, double omega,
                                 std::vector<double> cos_coef,
                                 std::vector<double> sin_coef)
    : mean_(mean),
      omega_(omega),
      a_(std::move(cos_coef)),
      b_(std::move(sin_coef)) {
  const size_t l = std::max(a_.size(), b_.size());
  a_.resize(l, 0.0);
  b_.resize(l, 0.0);
}

PathSample FourierWaveform::At(double t) const {
  PathSample s;
  s.value = mean_;
  for (size_t k = 0; k < a_.size(); ++k) {
    const double n = static_cast<double>(k + 1);
    const double w = n * omega_;
    const double c = std::cos(w * t), sn = std::sin(w * t);
    s.accel += a_[k] * c + b_[k] * sn;
    s.rate += (a_[k] * sn - b_[k] * c) / w;
    s.value += -(a_[k] * c + b_[k] * sn) / (w * w);
  }
  return s;
}

double FourierWaveform::Period() const { return kTwoPi / omega_; }

std::unique_ptr<Waveform> FourierWaveform::Clone() const {
  return std::make_unique<FourierWaveform>(*this);
}

double StrokeAmplitude(const Waveform& w) {
  const double T = w.Period();
  const int n = 2048;
  const double dt = T / n;
  int i_max = 0, i_min = 0;
  double v_max = w.At(0).value, v_min = v_max;
  for (int i = 1; i < n; ++i) {
    const double v = w.At(i * dt).value;
    if (v > v_max) v_max = v, i_max = i;
    if (v < v_min) v_min = v, i_min = i;
  }
  auto value = [&w](double t) { return w.At(t).value; };
  v_max = Refine(value, (i_max - 1) * dt, (i_max + 1) * dt, +1.0);
  v_min = Refine(value, (i_min - 1) * dt, (i_min + 1) * dt, -1.0);
  return 0.5 * (v_max - v_min);
}

}  // namespace finwing::gait
