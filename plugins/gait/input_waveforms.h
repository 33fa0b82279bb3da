// The vibrational input waveforms v_1..v_m of Chapter 2 (zero mean, common
// period T), described by key=value pairs: in the vibration plugin's
// configuration and on the command line (finwing waveform params).
//   shape=sine     v_i = B_i cos(Omega t + phi_i)              (2.1)
//   shape=square   v_i = S_{B_i}(t + phi_i)                    (2.3)
//   shape=fourier  v_i = sum_n A_i,n cos(n Omega t)
//                          + B_i,n sin(n Omega t)              (2.6)
// with Omega = 2 pi / T. The waveforms are the accelerations of zero-mean
// gait::Waveform paths, so quadratures and the servo see one interface.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/gait/waveform.h"

namespace finwing::gait {

inline constexpr const char* kInputShape = "shape";  // sine|square|fourier
// T, the period of v [s, or the time unit of v], (0, inf); default 2 pi.
inline constexpr const char* kInputPeriod = "v_period";
// B_i per input: (2.1) amplitude >= 0; (2.3) level, any sign.
inline constexpr const char* kInputB = "b";
// phi_i per input: (2.1) phase [rad]; (2.3) time shift in [0, T) [s]. Default
// 0.
inline constexpr const char* kInputPhi = "phi";
// (2.1) only: phi_i in degrees.
inline constexpr const char* kInputPhiDeg = "phi_deg";
// shape=fourier: A_i,n and B_i,n (n = 1..l) of input i (1-based), e.g.
// fourier_a1=0,0.5 fourier_b1=1.
inline constexpr const char* kInputFourierA = "fourier_a";
inline constexpr const char* kInputFourierB = "fourier_b";

struct InputWaveforms {
  enum class Shape { kSine, kSquare, kFourier };
  Shape shape = Shape::kSine;
  double period = 0;  // T
  // Sine and square: B_i and phi_i.
  std::vector<double> b, phi;
  // Fourier: A_i,n and B_i,n, one vector per input (equal lengths l).
  std::vector<std::vector<double>> fourier_a, fourier_b;

  size_t size() const;
  double omega() const;  // 2 pi / T
  std::vector<std::unique_ptr<Waveform>> Make() const;
  // The keys that ParseInputWaveforms reads back to this description.
  std::map<std::string, std::string> ToKeys() const;
  std::string ToString() const;  // "key=value ..." of ToKeys
};

std::string ShapeName(InputWaveforms::Shape shape);

// The input-waveform keys for m inputs (the Fourier keys are numbered).
std::vector<std::string> InputWaveformKeys(size_t m);

// Reads the input-waveform keys of `config`. m > 0 requires m inputs; m == 0
// takes the count from the lists given. Throws ConfigError naming the key.
InputWaveforms ParseInputWaveforms(Config& config, size_t m);

}  // namespace finwing::gait
