// Cost functionals of input waveforms (Sec. 2.2), by quadrature for any
// waveform; the sums over the inputs are (2.8), the energy of Theorem 2.4 and
// (2.11). Pure functions, no MuJoCo types.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plugins/gait/waveform.h"

namespace finwing::averaging {

enum class Cost {
  kAmplitude,  // (2.8): sum_i amp(v_i), Definition 2.1
  kEnergy,     // ||v||^2_{T,2} (Definition 2.3), by Theorem 2.4 equivalent
               // to the input energy (2.10); Remark 2.5 for Fourier series
  kImpulse,    // (2.11): sum_i int_0^T |v_i| dt
};

std::string CostName(Cost cost);
std::optional<Cost> ParseCost(const std::string& name);

// Definition 2.1: (max v - min v) / 2 over a period.
double Amplitude(const gait::Waveform& v);
// (1/T) int_0^T v^2 dt: one input's share of ||v||^2_{T,2}.
double MeanSquare(const gait::Waveform& v);
// int_0^T |v| dt, split at the sign changes of v (located to 1e-15 T).
double Impulse(const gait::Waveform& v);

// The cost of a set of inputs: the sum over them.
double CostValue(Cost cost, const std::vector<const gait::Waveform*>& inputs);

// Times in [0, T) where v changes sign, from `samples` equally spaced samples
// (plus the breakpoints), each refined by TOMS 748 bracketing.
std::vector<double> SignChanges(const gait::Waveform& v, int samples = 2048);

}  // namespace finwing::averaging
