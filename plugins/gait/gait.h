// Gaits: one periodic path per prescribed coordinate (Sec. 3.2.7, 2.1),
// described by key=value pairs in the model (the servo's configuration) and
// on the command line (--gait key=value).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/gait/crank_rocker.h"
#include "plugins/gait/waveform.h"

namespace finwing::gait {

// Gait keys. Angles in degrees and rates in hertz at this edge only.
inline constexpr const char* kShape = "shape";  // sine|square|fourier|rocker
inline constexpr const char* kOmegaHz = "omega_hz";      // Omega / 2 pi [Hz]
inline constexpr const char* kOmegaRad = "omega_rad_s";  // Omega [rad/s]
// Stroke amplitude phi_0 / Omega per coordinate (half peak-to-peak), [0, 180]
// deg; or `amp` in SI units of each joint (rad or m).
inline constexpr const char* kAmpDeg = "amp_deg";
inline constexpr const char* kAmp = "amp";
// Phases psi [deg]. Fish (pairs): 1 or L values give the fins' phase
// psi_f,i relative to their peduncle; 2L values give every coordinate.
// Otherwise: 1 value for all coordinates or one per coordinate.
inline constexpr const char* kPhaseDeg = "phase_deg";
// Fish: phase step between successive peduncles, psi_p,i = (i-1) wave [deg].
inline constexpr const char* kWaveDeg = "wave_deg";
// Mean stroke angle per coordinate [deg], or `mean` in SI joint units.
inline constexpr const char* kMeanDeg = "mean_deg";
inline constexpr const char* kMean = "mean";
// Fourier shape (shape=fourier): acceleration harmonics A_n, B_n of (2.6),
// rescaled so the stroke amplitude is amp.
inline constexpr const char* kFourierCos = "fourier_cos";
inline constexpr const char* kFourierSin = "fourier_sin";
// Crank-rocker shape (shape=rocker, plugins/gait/crank_rocker.h): the linkage
// lengths [m], all required; the stroke follows from them (no amp), mean_deg
// is the mid-stroke angle and phase_deg the crank's phase.
inline constexpr const char* kCrankM = "crank_m";
inline constexpr const char* kCouplerM = "coupler_m";
inline constexpr const char* kRockerM = "rocker_m";
inline constexpr const char* kGroundM = "ground_m";

std::vector<std::string> GaitKeys();

// `overrides` (a gait set at run time) over `base` (the model's gait keys).
// A quantity given in one unit replaces the base's value in either unit:
// omega_hz over omega_rad_s, amp_deg over amp, mean_deg over mean and the
// reverse. Both units in `overrides` itself stay for ParseGait to refuse.
std::map<std::string, std::string> MergeGaitKeys(
    const std::map<std::string, std::string>& base,
    const std::map<std::string, std::string>& overrides);

// How the prescribed coordinates are laid out.
struct GaitLayout {
  // Coordinate k is an angle (hinge) or a length (slide).
  std::vector<bool> angular;
  // Fish: coordinates are (phi_p1, phi_f1, phi_p2, phi_f2, ...) pairs.
  bool pairs = false;
};

struct Gait {
  enum class Shape { kSine, kSquare, kFourier, kRocker };
  Shape shape = Shape::kSine;
  double omega = 0;                 // [rad/s]
  std::vector<double> amplitude;    // SI per coordinate
  std::vector<double> phase;        // [rad] per coordinate
  std::vector<double> mean;         // SI per coordinate
  std::vector<double> fourier_cos;  // harmonic shape, before scaling
  std::vector<double> fourier_sin;
  CrankRockerLengths rocker;  // shape=rocker

  double period() const;
  double omega_hz() const;
  std::vector<std::unique_ptr<Waveform>> Waveforms() const;
  // Canonical key=value form (degrees, hertz) that ParseGait reads back.
  std::string ToString(const GaitLayout& layout) const;
};

// [from, to] shrunk to the whole gait periods inside it (their boundaries at
// multiples of `period` from t = 0), or itself when no whole period fits or
// the period is not positive: a mean over part of a period would carry part
// of the period's oscillation.
struct TimeWindow {
  double from = 0;  // [s]
  double to = 0;    // [s]
};
TimeWindow WholePeriods(double from, double to, double period);

// Reads the gait keys of `config` (others are left for the caller's Finish).
// For fish, phases are shifted so psi_p,1 = 0 (as App. D.1 does).
Gait ParseGait(Config& config, const GaitLayout& layout);

}  // namespace finwing::gait
