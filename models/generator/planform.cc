#include "models/generator/planform.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace finwing::ornithopter {
namespace {

// int_{y0}^{y1} c^p dy over one linear piece with end chords c0, c1.
double PieceIntegral(double c0, double c1, double dy, int power) {
  if (power == 1) return 0.5 * (c0 + c1) * dy;
  return (c0 * c0 + c0 * c1 + c1 * c1) / 3.0 * dy;
}

double IntegralTo(const Planform& p, double y, int power) {
  const double half = 0.5 * p.span;
  const double eta_end = std::clamp(y / half, 0.0, 1.0);
  double sum = 0;
  for (size_t k = 0; k + 1 < p.stations.size(); ++k) {
    const double e0 = p.stations[k];
    if (e0 >= eta_end) break;
    const double e1 = std::min(p.stations[k + 1], eta_end);
    sum += PieceIntegral(p.chords[k], p.Chord(e1), (e1 - e0) * half, power);
  }
  return sum;
}

}  // namespace

double Planform::Chord(double eta) const {
  if (eta <= stations.front()) return chords.front();
  for (size_t k = 0; k + 1 < stations.size(); ++k) {
    if (eta <= stations[k + 1]) {
      const double s = (eta - stations[k]) / (stations[k + 1] - stations[k]);
      return chords[k] + s * (chords[k + 1] - chords[k]);
    }
  }
  return chords.back();
}

double Planform::AreaTo(double y) const { return IntegralTo(*this, y, 1); }

double Planform::ChordSquaredTo(double y) const {
  return IntegralTo(*this, y, 2);
}

double Planform::Area() const { return 2 * AreaTo(0.5 * span); }

double Planform::MeanAerodynamicChord() const {
  return 2 * ChordSquaredTo(0.5 * span) / Area();
}

std::string PlanformProblem(const Planform& p, const std::string& where) {
  std::ostringstream os;
  if (!(p.span > 0) || !std::isfinite(p.span)) {
    os << where << ": the span must be positive, got " << p.span << " m";
    return os.str();
  }
  if (p.stations.size() < 2 || p.stations.size() != p.chords.size()) {
    os << where << ": expected as many chords as stations (at least 2), got "
       << p.chords.size() << " chords for " << p.stations.size() << " stations";
    return os.str();
  }
  if (p.stations.front() != 0 || p.stations.back() != 1) {
    os << where << ": the stations must run from 0 (root) to 1 (tip)";
    return os.str();
  }
  for (size_t k = 0; k < p.stations.size(); ++k) {
    if (k > 0 && !(p.stations[k] > p.stations[k - 1])) {
      os << where << ": the stations must increase";
      return os.str();
    }
    if (!(p.chords[k] > 0) || !std::isfinite(p.chords[k])) {
      os << where << ": chord " << k + 1 << " must be positive, got "
         << p.chords[k];
      return os.str();
    }
  }
  return "";
}

Planform ScaledToMac(double span, const std::vector<double>& stations,
                     const std::vector<double>& shape, double mac) {
  Planform p{span, stations, shape};
  const double scale = mac / p.MeanAerodynamicChord();
  for (double& c : p.chords) c *= scale;
  return p;
}

std::vector<BladeElement> BladeElements(const Planform& p, int n) {
  std::vector<BladeElement> out;
  const double half = 0.5 * p.span;
  for (int i = 0; i < n; ++i) {
    BladeElement e;
    e.inner = half * i / n;
    e.outer = i + 1 == n ? half : half * (i + 1) / n;
    e.chord = (p.AreaTo(e.outer) - p.AreaTo(e.inner)) / e.width();
    out.push_back(e);
  }
  return out;
}

}  // namespace finwing::ornithopter
