// The ornithopter's wing planform and its spanwise blade elements. Pure
// geometry, SI units. The chord is piecewise linear in the spanwise station
// eta = y / (b/2) (0 at the root, 1 at the tip), given at a few stations as
// Fig. 5.5 gives "four main chord values ... at fixed positions in the
// spanwise direction" (their values are not in the text; ours are in
// docs/ornithopter.md). The leading edge is straight: it is the main spar.
#pragma once

#include <string>
#include <vector>

namespace finwing::ornithopter {

struct Planform {
  double span = 0;               // b [m], tip to tip (both wings)
  std::vector<double> stations;  // eta, increasing, from 0 to 1
  std::vector<double> chords;    // c(eta) [m] at the stations, > 0

  // c(eta) [m], linear between stations.
  double Chord(double eta) const;
  // Integrals over one wing from the root to the spanwise distance y [m]
  // (0 <= y <= b/2), exact for the piecewise-linear chord.
  double AreaTo(double y) const;          // int c dy [m^2]
  double ChordSquaredTo(double y) const;  // int c^2 dy [m^3]
  // S [m^2]: the planform area of both wings.
  double Area() const;
  // MAC = (2 / S) int_0^{b/2} c^2 dy [m] (both wings).
  double MeanAerodynamicChord() const;
  double AspectRatio() const { return span * span / Area(); }
};

// Empty when the planform is usable, else what is wrong (naming `where`).
std::string PlanformProblem(const Planform& p, const std::string& where);

// The planform with chords proportional to `shape` at `stations`, scaled so
// that its mean aerodynamic chord is `mac`.
Planform ScaledToMac(double span, const std::vector<double>& stations,
                     const std::vector<double>& shape, double mac);

// A strip of one wing between the spanwise distances inner and outer [m]
// from the root. Its chord is the strip's mean chord (area / width), so the
// strips add up to the planform area exactly.
struct BladeElement {
  double inner = 0, outer = 0;  // [m]
  double width() const { return outer - inner; }
  double mid() const { return 0.5 * (inner + outer); }
  double chord = 0;  // [m]
  double area() const { return chord * width(); }
};

// n strips of equal width over one wing (0 .. b/2).
std::vector<BladeElement> BladeElements(const Planform& p, int n);

}  // namespace finwing::ornithopter
