#include "plugins/gait/gait.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

namespace finwing::gait {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2 * std::numbers::pi;

bool AllAngular(const GaitLayout& layout) {
  for (bool a : layout.angular) {
    if (!a) return false;
  }
  return true;
}

// One value per coordinate, in SI, from `deg_key` (degrees, angular
// coordinates only) or `si_key`.
std::vector<double> PerCoordinate(Config& config, const GaitLayout& layout,
                                  const char* deg_key, const char* si_key,
                                  double fallback, const Range& deg_range,
                                  const Range& si_range) {
  const size_t n = layout.angular.size();
  if (config.Has(deg_key) && config.Has(si_key)) {
    throw ConfigError(config.KeyMessage(si_key, std::string("give either '") +
                                                    deg_key + "' or '" +
                                                    si_key + "', not both"));
  }
  if (config.Has(si_key)) {
    auto v = config.NumberList(si_key, {}, n, si_range, "SI (m or rad)");
    // An angle in radians has the range of its degree key, so that the
    // canonical text (in degrees, ToString) reads back.
    const Range rad{deg_range.lo * kDeg, deg_range.hi * kDeg, deg_range.lo_open,
                    deg_range.hi_open};
    for (size_t k = 0; k < n; ++k) {
      if (layout.angular[k] && !rad.Contains(v[k])) {
        throw ConfigError(config.KeyMessage(
            si_key, "expected angles in " + rad.ToString() + " rad (" +
                        deg_key + " " + deg_range.ToString() + " deg), got " +
                        std::to_string(v[k])));
      }
    }
    return v;
  }
  if (config.Has(deg_key) && !AllAngular(layout)) {
    throw ConfigError(config.KeyMessage(
        deg_key, std::string("some prescribed joints are slides; use '") +
                     si_key + "' in SI units (m, rad)"));
  }
  auto v = config.NumberList(deg_key, std::vector<double>(n, fallback), n,
                             deg_range, "deg");
  for (double& x : v) x *= kDeg;
  return v;
}

Gait::Shape ParseShape(Config& config) {
  const std::string shape =
      config.Choice(kShape, "sine", {"sine", "square", "fourier", "rocker"});
  return shape == "square"    ? Gait::Shape::kSquare
         : shape == "fourier" ? Gait::Shape::kFourier
         : shape == "rocker"  ? Gait::Shape::kRocker
                              : Gait::Shape::kSine;
}

// shape=rocker: the linkage lengths, all required, and they give the stroke
// (no amplitude keys); the other shapes take no lengths.
void ParseRocker(Config& config, Gait& g) {
  if (g.shape != Gait::Shape::kRocker) {
    for (const char* key : {kCrankM, kCouplerM, kRockerM, kGroundM}) {
      if (config.Has(key)) {
        throw ConfigError(
            config.KeyMessage(key, "applies only with shape=rocker"));
      }
    }
    return;
  }
  if (config.Has(kAmpDeg) || config.Has(kAmp)) {
    throw ConfigError(config.KeyMessage(
        config.Has(kAmpDeg) ? kAmpDeg : kAmp,
        "shape=rocker takes its stroke from the linkage lengths (crank_m, "
        "coupler_m, rocker_m, ground_m); leave the amplitude out"));
  }
  const Range length = Range::Positive();
  g.rocker.crank = config.RequiredNumber(kCrankM, length, "m");
  g.rocker.coupler = config.RequiredNumber(kCouplerM, length, "m");
  g.rocker.rocker = config.RequiredNumber(kRockerM, length, "m");
  g.rocker.ground = config.RequiredNumber(kGroundM, length, "m");
  const std::string problem = CrankRockerProblem(g.rocker);
  if (!problem.empty()) {
    throw ConfigError(config.KeyMessage(kCrankM, problem));
  }
}

// Omega [rad/s] from omega_hz (required) or omega_rad_s.
double ParseOmega(Config& config) {
  if (config.Has(kOmegaHz) && config.Has(kOmegaRad)) {
    throw ConfigError(config.KeyMessage(
        kOmegaRad, "give either 'omega_hz' or 'omega_rad_s', not both"));
  }
  const Range rate{0.0, 1000.0, true, false};
  if (config.Has(kOmegaRad)) {
    return config.Number(kOmegaRad, 0, Range{0, kTwoPi * 1000, true, false},
                         "rad/s");
  }
  return kTwoPi * config.RequiredNumber(kOmegaHz, rate, "Hz");
}

// The stroke amplitude per coordinate: the crank-rocker's half stroke, or
// from amp_deg / amp.
std::vector<double> ParseAmplitude(Config& config, const GaitLayout& layout,
                                   const Gait& g) {
  if (g.shape == Gait::Shape::kRocker) {
    const RockerStroke stroke = FindStroke(g.rocker);
    return std::vector<double>(layout.angular.size(),
                               0.5 * (stroke.max - stroke.min));
  }
  return PerCoordinate(config, layout, kAmpDeg, kAmp, 0.0,
                       Range::Closed(0, 180), Range::NonNegative());
}

// Fish: psi_p,i = (i-1) wave and psi_f,i = psi_p,i + the fin's phase from
// `fin` (one for every fin or one each; none: the fins' phase is 0).
void SetPairPhases(size_t pairs, double wave, const std::vector<double>& fin,
                   std::vector<double>& phase) {
  for (size_t i = 0; i < pairs; ++i) {
    phase[2 * i] = i * wave;
    phase[2 * i + 1] =
        fin.empty() ? i * wave : i * wave + fin[fin.size() == 1 ? 0 : i];
  }
}

std::string PhaseCountProblem(const GaitLayout& layout, size_t count) {
  const size_t n = layout.angular.size();
  if (layout.pairs) {
    return "expected 1, " + std::to_string(n / 2) + " (per fin) or " +
           std::to_string(n) + " (per link) values, got " +
           std::to_string(count);
  }
  return "expected 1 or " + std::to_string(n) + " values, got " +
         std::to_string(count);
}

// The phase per coordinate [rad] from wave_deg and phase_deg (gait.h); fish
// phases shifted so psi_p,1 = 0 (App. D.1).
std::vector<double> ParsePhase(Config& config, const GaitLayout& layout) {
  const size_t n = layout.angular.size();
  std::vector<double> phase(n, 0.0);
  const size_t pairs = layout.pairs ? n / 2 : 0;
  const double wave = config.Number(kWaveDeg, 0.0, Range::Any(), "deg") * kDeg;
  if (!layout.pairs && config.Has(kWaveDeg)) {
    throw ConfigError(config.KeyMessage(
        kWaveDeg, "applies only to fish (peduncle/fin pairs)"));
  }
  if (config.Has(kPhaseDeg)) {
    auto given = config.NumberList(kPhaseDeg, {}, 0, Range::Any(), "deg");
    for (double& p : given) p *= kDeg;
    if (layout.pairs && (given.size() == 1 || given.size() == pairs)) {
      SetPairPhases(pairs, wave, given, phase);
    } else if (given.size() == n || (!layout.pairs && given.size() == 1)) {
      if (config.Has(kWaveDeg)) {
        throw ConfigError(config.KeyMessage(
            kWaveDeg, "conflicts with a phase for every link in phase_deg"));
      }
      for (size_t k = 0; k < n; ++k)
        phase[k] = given[given.size() == 1 ? 0 : k];
    } else {
      throw ConfigError(config.KeyMessage(
          kPhaseDeg, PhaseCountProblem(layout, given.size())));
    }
  } else if (layout.pairs) {
    SetPairPhases(pairs, wave, {}, phase);
  }
  if (layout.pairs) {
    const double shift = phase[0];
    for (double& p : phase) p -= shift;
  }
  return phase;
}

// shape=fourier: the harmonics of (2.6), not all zero; the other shapes
// take none.
void ParseFourier(Config& config, Gait& g) {
  if (g.shape != Gait::Shape::kFourier) {
    if (config.Has(kFourierCos) || config.Has(kFourierSin)) {
      throw ConfigError(
          config.KeyMessage(config.Has(kFourierCos) ? kFourierCos : kFourierSin,
                            "applies only with shape=fourier"));
    }
    return;
  }
  g.fourier_cos = config.NumberList(kFourierCos, {}, 0, Range::Any(), "");
  g.fourier_sin = config.NumberList(kFourierSin, {}, 0, Range::Any(), "");
  if (g.fourier_cos.empty() && g.fourier_sin.empty()) {
    throw ConfigError(config.KeyMessage(
        kFourierCos, "shape=fourier needs fourier_cos and/or fourier_sin"));
  }
  double sum = 0;
  for (double c : g.fourier_cos) sum += std::fabs(c);
  for (double c : g.fourier_sin) sum += std::fabs(c);
  if (sum == 0) {
    throw ConfigError(config.KeyMessage(
        kFourierCos, "the Fourier coefficients are all zero"));
  }
}

}  // namespace

std::vector<std::string> GaitKeys() {
  return {kShape,      kOmegaHz, kOmegaRad, kAmpDeg,  kAmp,
          kPhaseDeg,   kWaveDeg, kMeanDeg,  kMean,    kFourierCos,
          kFourierSin, kCrankM,  kCouplerM, kRockerM, kGroundM};
}

std::map<std::string, std::string> MergeGaitKeys(
    const std::map<std::string, std::string>& base,
    const std::map<std::string, std::string>& overrides) {
  // One quantity, two units.
  constexpr std::pair<const char*, const char*> kUnits[] = {
      {kOmegaHz, kOmegaRad}, {kAmpDeg, kAmp}, {kMeanDeg, kMean}};
  std::map<std::string, std::string> merged = base;
  for (const auto& [a, b] : kUnits) {
    if (overrides.count(a) || overrides.count(b)) {
      merged.erase(a);
      merged.erase(b);
    }
  }
  for (const auto& [key, value] : overrides) merged[key] = value;
  return merged;
}

double Gait::period() const { return kTwoPi / omega; }
double Gait::omega_hz() const { return omega / kTwoPi; }

TimeWindow WholePeriods(double from, double to, double period) {
  if (!(period > 0)) return {from, to};
  // Boundaries within round-off of from or to count as inside.
  const double first = std::ceil(from / period - 1e-9);
  const double last = std::floor(to / period + 1e-9);
  if (last <= first) return {from, to};
  return {first * period, last * period};
}

Gait ParseGait(Config& config, const GaitLayout& layout) {
  Gait g;
  g.shape = ParseShape(config);
  ParseRocker(config, g);
  g.omega = ParseOmega(config);
  g.amplitude = ParseAmplitude(config, layout, g);
  g.mean = PerCoordinate(config, layout, kMeanDeg, kMean, 0.0,
                         Range::Closed(-180, 180), Range::Any());
  g.phase = ParsePhase(config, layout);
  ParseFourier(config, g);
  return g;
}

std::vector<std::unique_ptr<Waveform>> Gait::Waveforms() const {
  std::vector<std::unique_ptr<Waveform>> out;
  for (size_t k = 0; k < amplitude.size(); ++k) {
    switch (shape) {
      case Shape::kSine:
        out.push_back(std::make_unique<SineWaveform>(mean[k], amplitude[k],
                                                     omega, phase[k]));
        break;
      case Shape::kSquare:
        out.push_back(std::make_unique<SquareWaveform>(mean[k], amplitude[k],
                                                       omega, phase[k]));
        break;
      case Shape::kRocker:
        out.push_back(std::make_unique<CrankRockerWaveform>(rocker, mean[k],
                                                            omega, phase[k]));
        break;
      case Shape::kFourier: {
        // Unit-amplitude shape, then scaled; the phase delays time by
        // phase / omega.
        FourierWaveform unit(0.0, omega, fourier_cos, fourier_sin);
        const double a0 = StrokeAmplitude(unit);
        std::vector<double> a(fourier_cos.size(), 0.0);
        std::vector<double> b(fourier_sin.size(), 0.0);
        a.resize(std::max(a.size(), b.size()), 0.0);
        b.resize(a.size(), 0.0);
        for (size_t h = 0; h < a.size(); ++h) {
          const double ca = h < fourier_cos.size() ? fourier_cos[h] : 0.0;
          const double sb = h < fourier_sin.size() ? fourier_sin[h] : 0.0;
          // cos(n W (t + phase/W)) expanded in cos(n W t), sin(n W t).
          const double shift = (h + 1) * phase[k];
          const double scale = amplitude[k] / a0;
          a[h] = scale * (ca * std::cos(shift) + sb * std::sin(shift));
          b[h] = scale * (sb * std::cos(shift) - ca * std::sin(shift));
        }
        out.push_back(std::make_unique<FourierWaveform>(mean[k], omega, a, b));
        break;
      }
    }
  }
  return out;
}

std::string Gait::ToString(const GaitLayout& layout) const {
  std::ostringstream os;
  os.precision(12);
  auto list = [&os](const std::vector<double>& v, double scale) {
    for (size_t i = 0; i < v.size(); ++i) {
      os << (i ? "," : "") << v[i] * scale;
    }
  };
  os << kShape << "="
     << (shape == Shape::kSquare    ? "square"
         : shape == Shape::kFourier ? "fourier"
         : shape == Shape::kRocker  ? "rocker"
                                    : "sine")
     << " " << kOmegaHz << "=" << omega_hz() << " ";
  const bool deg = AllAngular(layout);
  if (shape == Shape::kRocker) {
    os << kCrankM << "=" << rocker.crank << " " << kCouplerM << "="
       << rocker.coupler << " " << kRockerM << "=" << rocker.rocker << " "
       << kGroundM << "=" << rocker.ground;
  } else {
    os << (deg ? kAmpDeg : kAmp) << "=";
    list(amplitude, deg ? 1 / kDeg : 1.0);
  }
  os << " " << kPhaseDeg << "=";
  list(phase, 1 / kDeg);
  os << " " << (deg ? kMeanDeg : kMean) << "=";
  list(mean, deg ? 1 / kDeg : 1.0);
  // An empty list is left out: "fourier_sin=" would not read back.
  if (shape == Shape::kFourier && !fourier_cos.empty()) {
    os << " " << kFourierCos << "=";
    list(fourier_cos, 1.0);
  }
  if (shape == Shape::kFourier && !fourier_sin.empty()) {
    os << " " << kFourierSin << "=";
    list(fourier_sin, 1.0);
  }
  return os.str();
}

}  // namespace finwing::gait
