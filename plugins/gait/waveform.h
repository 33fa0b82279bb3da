// Periodic paths of a prescribed coordinate: value, rate and acceleration.
// The acceleration is the input u(t) of Sec. 2.1 / (3.54); the value is the
// shape coordinate it generates, with a zero-mean rate and a chosen mean.
#pragma once

#include <memory>
#include <vector>

namespace finwing::gait {

struct PathSample {
  double value = 0;  // q(t)
  double rate = 0;   // dq/dt
  double accel = 0;  // d2q/dt2 = u(t)
};

class Waveform {
 public:
  virtual ~Waveform() = default;
  virtual PathSample At(double t) const = 0;
  // The period T [s]; the path is T-periodic.
  virtual double Period() const = 0;
  virtual std::unique_ptr<Waveform> Clone() const = 0;
  // Times in [0, Period()) where the acceleration (the input) or one of its
  // derivatives jumps. Quadratures over a period split there so that every
  // piece is smooth (Gauss rules then converge exponentially). Default none.
  virtual std::vector<double> Breakpoints() const { return {}; }
};

// (3.63)-(3.65): q = mean - A cos(Omega t + psi), A the stroke amplitude
// (phi_0 / Omega), u = A Omega^2 cos(Omega t + psi) = phi_0 Omega cos(...),
// i.e. (2.1) with B = A Omega^2.
class SineWaveform : public Waveform {
 public:
  SineWaveform(double mean, double amplitude, double omega, double phase);
  PathSample At(double t) const override;
  double Period() const override;
  std::unique_ptr<Waveform> Clone() const override;

 private:
  double mean_, amplitude_, omega_, phase_;
};

// A square-wave acceleration (2.3), u = +B on the first half period and -B
// on the second. The generated path is piecewise parabolic; B = 32 A / T^2
// gives the stroke amplitude A (half the peak-to-peak excursion). The phase
// is aligned with SineWaveform: the path is at its minimum when
// Omega t + psi = 0 (mod 2 pi).
class SquareWaveform : public Waveform {
 public:
  SquareWaveform(double mean, double amplitude, double omega, double phase);
  PathSample At(double t) const override;
  double Period() const override;
  std::unique_ptr<Waveform> Clone() const override;
  // The two switching times of the acceleration.
  std::vector<double> Breakpoints() const override;

 private:
  double mean_, omega_, phase_, period_, b_;
};

// A truncated Fourier series acceleration (2.6):
//   u(t) = sum_n A_n cos(n Omega t) + B_n sin(n Omega t),  n = 1..l,
// integrated to a zero-mean rate and a path with the given mean.
class FourierWaveform : public Waveform {
 public:
  FourierWaveform(double mean, double omega, std::vector<double> cos_coef,
                  std::vector<double> sin_coef);
  PathSample At(double t) const override;
  double Period() const override;
  std::unique_ptr<Waveform> Clone() const override;
  const std::vector<double>& cos_coef() const { return a_; }
  const std::vector<double>& sin_coef() const { return b_; }

 private:
  double mean_, omega_;
  std::vector<double> a_, b_;
};

// `w` shifted in time: At(t) = w.At(t + shift). A common shift of all
// inputs changes kappa and lambda but not mu (Remark 1.9).
class ShiftedWaveform : public Waveform {
 public:
  ShiftedWaveform(const Waveform& w, double shift);
  PathSample At(double t) const override;
  double Period() const override;
  std::unique_ptr<Waveform> Clone() const override;
  std::vector<double> Breakpoints() const override;

 private:
  std::unique_ptr<Waveform> w_;
  double shift_;
};

// Zero-mean input waveforms v(t) (the acceleration of the path) in the
// parameters of Chapter 2; the path mean is 0.
// (2.1): v = B cos(Omega t + phi), B >= 0, phi [rad].
std::unique_ptr<Waveform> MakeSineInput(double b, double omega, double phi);
// (2.3): v = S_B(t + phi): +B while t + phi (mod T) is in [0, T/2), -B in
// [T/2, T). B may be negative (a shift by T/2); phi is a time [s].
std::unique_ptr<Waveform> MakeSquareInput(double b, double period, double phi);

// Which part of a path sample.
enum class PathComponent { kValue, kRate, kAccel };

// Half the peak-to-peak excursion of one component over a period, by dense
// sampling refined with golden-section search around the extrema.
double HalfRange(const Waveform& w, PathComponent component);
// Half the peak-to-peak excursion of the path: HalfRange of the value.
double StrokeAmplitude(const Waveform& w);

}  // namespace finwing::gait
