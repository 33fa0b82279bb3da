#include "plugins/gait/gait.h"

#include <cmath>
#include <numbers>
#include <sstream>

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

}  // namespace

std::vector<std::string> GaitKeys() {
  return {kShape,      kOmegaHz, kOmegaRad, kAmpDeg,  kAmp,
          kPhaseDeg,   kWaveDeg, kMeanDeg,  kMean,    kFourierCos,
          kFourierSin, kCrankM,  kCouplerM, kRockerM, kGroundM};
}

double Gait::period() const { return kTwoPi / omega; }
double Gait::omega_hz() const { return omega / kTwoPi; }

Gait ParseGait(Config& config, const GaitLayout& layout) {
  const size_t n = layout.angular.size();
  Gait g;
  const std::string shape =
      config.Choice(kShape, "sine", {"sine", "square", "fourier", "rocker"});
  g.shape = shape == "square"    ? Gait::Shape::kSquare
            : shape == "fourier" ? Gait::Shape::kFourier
            : shape == "rocker"  ? Gait::Shape::kRocker
                                 : Gait::Shape::kSine;
  if (g.shape == Gait::Shape::kRocker) {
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
  } else {
    for (const char* key : {kCrankM, kCouplerM, kRockerM, kGroundM}) {
      if (config.Has(key)) {
        throw ConfigError(
            config.KeyMessage(key, "applies only with shape=rocker"));
      }
    }
  }
  if (config.Has(kOmegaHz) && config.Has(kOmegaRad)) {
    throw ConfigError(config.KeyMessage(
        kOmegaRad, "give either 'omega_hz' or 'omega_rad_s', not both"));
  }
  const Range rate{0.0, 1000.0, true, false};
  if (config.Has(kOmegaRad)) {
    g.omega = config.Number(kOmegaRad, 0, Range{0, kTwoPi * 1000, true, false},
                            "rad/s");
  } else {
    g.omega = kTwoPi * config.RequiredNumber(kOmegaHz, rate, "Hz");
  }
  if (g.shape == Gait::Shape::kRocker) {
    const RockerStroke stroke = FindStroke(g.rocker);
    g.amplitude.assign(n, 0.5 * (stroke.max - stroke.min));
  } else {
    g.amplitude = PerCoordinate(config, layout, kAmpDeg, kAmp, 0.0,
                                Range::Closed(0, 180), Range::NonNegative());
  }
  g.mean = PerCoordinate(config, layout, kMeanDeg, kMean, 0.0,
                         Range::Closed(-180, 180), Range::Any());
  g.phase.assign(n, 0.0);
  const size_t pairs = layout.pairs ? n / 2 : 0;
  const double wave = config.Number(kWaveDeg, 0.0, Range::Any(), "deg") * kDeg;
  if (!layout.pairs && config.Has(kWaveDeg)) {
    throw ConfigError(config.KeyMessage(
        kWaveDeg, "applies only to fish (peduncle/fin pairs)"));
  }
  if (config.Has(kPhaseDeg)) {
    auto phase = config.NumberList(kPhaseDeg, {}, 0, Range::Any(), "deg");
    for (double& p : phase) p *= kDeg;
    if (layout.pairs && (phase.size() == 1 || phase.size() == pairs)) {
      for (size_t i = 0; i < pairs; ++i) {
        g.phase[2 * i] = i * wave;
        g.phase[2 * i + 1] = i * wave + phase[phase.size() == 1 ? 0 : i];
      }
    } else if (phase.size() == n || (!layout.pairs && phase.size() == 1)) {
      if (config.Has(kWaveDeg)) {
        throw ConfigError(config.KeyMessage(
            kWaveDeg, "conflicts with a phase for every link in phase_deg"));
      }
      for (size_t k = 0; k < n; ++k)
        g.phase[k] = phase[phase.size() == 1 ? 0 : k];
    } else {
      throw ConfigError(config.KeyMessage(
          kPhaseDeg, layout.pairs
                         ? "expected 1, " + std::to_string(pairs) +
                               " (per fin) or " + std::to_string(n) +
                               " (per link) values, got " +
                               std::to_string(phase.size())
                         : "expected 1 or " + std::to_string(n) +
                               " values, got " + std::to_string(phase.size())));
    }
  } else if (layout.pairs) {
    for (size_t i = 0; i < pairs; ++i) {
      g.phase[2 * i] = i * wave;
      g.phase[2 * i + 1] = i * wave;
    }
  }
  if (layout.pairs) {
    const double shift = g.phase[0];
    for (double& p : g.phase) p -= shift;
  }
  if (g.shape == Gait::Shape::kFourier) {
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
  } else if (config.Has(kFourierCos) || config.Has(kFourierSin)) {
    throw ConfigError(
        config.KeyMessage(config.Has(kFourierCos) ? kFourierCos : kFourierSin,
                          "applies only with shape=fourier"));
  }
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
