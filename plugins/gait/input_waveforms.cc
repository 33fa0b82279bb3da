#include "plugins/gait/input_waveforms.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace finwing::gait {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string Join(const std::vector<double>& v) {
  std::ostringstream os;
  os.precision(17);
  for (size_t k = 0; k < v.size(); ++k) os << (k ? "," : "") << v[k];
  return os.str();
}

std::string FourierKey(const char* base, size_t input) {
  return std::string(base) + std::to_string(input + 1);
}

// The count of Fourier inputs given: fourier_a<i> / fourier_b<i> for
// i = 1, 2, ... without gaps.
size_t FourierInputsGiven(const Config& config) {
  size_t m = 0;
  while (config.Has(FourierKey(kInputFourierA, m)) ||
         config.Has(FourierKey(kInputFourierB, m))) {
    ++m;
  }
  return m;
}

}  // namespace

std::string ShapeName(InputWaveforms::Shape shape) {
  switch (shape) {
    case InputWaveforms::Shape::kSine:
      return "sine";
    case InputWaveforms::Shape::kSquare:
      return "square";
    case InputWaveforms::Shape::kFourier:
      return "fourier";
  }
  return "";
}

size_t InputWaveforms::size() const {
  return shape == Shape::kFourier ? fourier_a.size() : b.size();
}

double InputWaveforms::omega() const { return kTwoPi / period; }

std::vector<std::unique_ptr<Waveform>> InputWaveforms::Make() const {
  std::vector<std::unique_ptr<Waveform>> out;
  for (size_t i = 0; i < size(); ++i) {
    switch (shape) {
      case Shape::kSine:
        out.push_back(MakeSineInput(b[i], omega(), phi[i]));
        break;
      case Shape::kSquare:
        out.push_back(MakeSquareInput(b[i], period, phi[i]));
        break;
      case Shape::kFourier:
        out.push_back(std::make_unique<FourierWaveform>(
            0.0, omega(), fourier_a[i], fourier_b[i]));
        break;
    }
  }
  return out;
}

std::map<std::string, std::string> InputWaveforms::ToKeys() const {
  std::map<std::string, std::string> keys;
  keys[kInputShape] = ShapeName(shape);
  keys[kInputPeriod] = Join({period});
  if (shape == Shape::kFourier) {
    for (size_t i = 0; i < size(); ++i) {
      keys[FourierKey(kInputFourierA, i)] = Join(fourier_a[i]);
      keys[FourierKey(kInputFourierB, i)] = Join(fourier_b[i]);
    }
  } else {
    keys[kInputB] = Join(b);
    keys[kInputPhi] = Join(phi);
  }
  return keys;
}

std::string InputWaveforms::ToString() const {
  std::string out;
  for (const auto& [k, v] : ToKeys())
    out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

std::vector<std::string> InputWaveformKeys(size_t m) {
  std::vector<std::string> keys = {kInputShape, kInputPeriod, kInputB,
                                   kInputPhi, kInputPhiDeg};
  for (size_t i = 0; i < m; ++i) {
    keys.push_back(FourierKey(kInputFourierA, i));
    keys.push_back(FourierKey(kInputFourierB, i));
  }
  return keys;
}

InputWaveforms ParseInputWaveforms(Config& config, size_t m) {
  InputWaveforms w;
  const std::string shape =
      config.Choice(kInputShape, "sine", {"sine", "square", "fourier"});
  w.shape = shape == "square"    ? InputWaveforms::Shape::kSquare
            : shape == "fourier" ? InputWaveforms::Shape::kFourier
                                 : InputWaveforms::Shape::kSine;
  w.period = config.Number(kInputPeriod, kTwoPi, Range::Positive(), "s");
  if (w.shape == InputWaveforms::Shape::kFourier) {
    for (const char* key : {kInputB, kInputPhi, kInputPhiDeg}) {
      if (config.Has(key)) {
        throw ConfigError(config.KeyMessage(
            key,
            "applies to shape=sine and shape=square; shape=fourier "
            "takes fourier_a<i>, fourier_b<i>"));
      }
    }
    const size_t given = FourierInputsGiven(config);
    if (given == 0 || (m > 0 && given != m)) {
      throw ConfigError(config.KeyMessage(
          FourierKey(kInputFourierA, given),
          "shape=fourier needs fourier_a<i> and/or fourier_b<i> for i = 1.." +
              (m > 0 ? std::to_string(m) : std::string("m")) + ", found " +
              std::to_string(given) + " inputs"));
    }
    size_t l = 0;
    for (size_t i = 0; i < given; ++i) {
      w.fourier_a.push_back(config.NumberList(FourierKey(kInputFourierA, i), {},
                                              0, Range::Any(), "1/s^2"));
      w.fourier_b.push_back(config.NumberList(FourierKey(kInputFourierB, i), {},
                                              0, Range::Any(), "1/s^2"));
      l = std::max({l, w.fourier_a[i].size(), w.fourier_b[i].size()});
    }
    for (size_t i = 0; i < given; ++i) {
      w.fourier_a[i].resize(l, 0.0);
      w.fourier_b[i].resize(l, 0.0);
    }
    return w;
  }
  const bool sine = w.shape == InputWaveforms::Shape::kSine;
  const Range b_range = sine ? Range::NonNegative() : Range::Any();
  w.b = config.NumberList(kInputB, {}, m, b_range, "input units");
  if (w.b.empty()) {
    throw ConfigError(config.KeyMessage(
        kInputB,
        "required: one level B_i per input" +
            (m > 0 ? " (" + std::to_string(m) + " values)" : std::string())));
  }
  const size_t n = w.b.size();
  if (config.Has(kInputPhi) && config.Has(kInputPhiDeg)) {
    throw ConfigError(config.KeyMessage(
        kInputPhiDeg, "give either 'phi' or 'phi_deg', not both"));
  }
  if (config.Has(kInputPhiDeg)) {
    if (!sine) {
      throw ConfigError(config.KeyMessage(
          kInputPhiDeg,
          "applies to shape=sine; the phase of (2.3) is a time "
          "shift: use 'phi' in [0, v_period)"));
    }
    w.phi = config.NumberList(kInputPhiDeg, {}, n, Range::Any(), "deg");
    for (double& p : w.phi) p *= std::numbers::pi / 180.0;
  } else {
    const Range phi_range =
        sine ? Range::Any() : Range{0.0, w.period, false, true};
    w.phi = config.NumberList(kInputPhi, std::vector<double>(n, 0.0), n,
                              phi_range, sine ? "rad" : "s");
  }
  if (FourierInputsGiven(config) > 0) {
    const std::string key = config.Has(FourierKey(kInputFourierA, 0))
                                ? FourierKey(kInputFourierA, 0)
                                : FourierKey(kInputFourierB, 0);
    throw ConfigError(
        config.KeyMessage(key, "applies only with shape=fourier"));
  }
  return w;
}

}  // namespace finwing::gait
