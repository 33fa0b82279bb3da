// The crank-rocker four-bar linkage that flaps the ornithopter's wings
// (Sec. 5.1.3: "a motor which drives a rocker mechanism ... connected to the
// main spar"). The motor turns the crank at a constant rate; the rocker is
// the spar's lever at the flapping hinge, so the flapping angle follows the
// rocker angle. Pure functions, SI units; the model of the drive is ours
// (docs/ornithopter.md).
//
// Geometry (one plane, normal to the flapping hinge): crank axle O2 at the
// origin, rocker pivot O4 at (d, 0); crank pin A = a (cos q2, sin q2); rocker
// pin B = O4 + c (cos q4, sin q4); coupler |B - A| = b. Of the two assembly
// branches, B lies to the right of the line from O4 to A.
#pragma once

#include <memory>
#include <string>

#include "plugins/gait/waveform.h"

namespace finwing::gait {

struct CrankRockerLengths {
  double crank = 0;    // a [m]
  double coupler = 0;  // b [m]
  double rocker = 0;   // c [m]
  double ground = 0;   // d [m], O2 to O4
};

// Rocker angle q4 and its first two derivatives with respect to time for a
// crank angle q2 turning at the constant rate w2 (velocity and acceleration
// analysis of the loop a e^{i q2} + b e^{i q3} = d + c e^{i q4}).
struct RockerState {
  double angle = 0;  // q4 [rad]
  double rate = 0;   // dq4/dt [rad/s]
  double accel = 0;  // d2q4/dt2 [rad/s^2]
};

// Empty when the lengths make a crank-rocker (all positive, the crank the
// shortest link and the loop closing at every crank angle with a
// transmission angle strictly between 0 and 180 deg: d - a > |b - c| and
// d + a < b + c, Grashof's condition with the crank adjacent to the ground);
// otherwise the reason, naming the lengths.
std::string CrankRockerProblem(const CrankRockerLengths& l);

RockerState RockerAt(const CrankRockerLengths& l, double crank_angle,
                     double crank_rate);

// The rocker's extreme positions (crank and coupler collinear).
struct RockerStroke {
  double crank_at_min = 0;  // crank angle q2 of the lowest rocker angle
  double crank_at_max = 0;
  double min = 0, max = 0;  // rocker angles [rad]
  // Crank turn from min to max over the turn from max back to min (the
  // quick-return ratio; 1 for a symmetric stroke).
  double time_ratio = 1;
};
RockerStroke FindStroke(const CrankRockerLengths& l);

// The flapping path driven by the linkage: the crank turns at omega
// (counter-clockwise), q(t) = mean + q4(q2(t)) - (q4_max + q4_min) / 2 with
// q2(t) = crank_at_min + omega t + phase, so that, as for SineWaveform, the
// path is at its minimum when omega t + phase = 0 (mod 2 pi). The stroke
// amplitude (half the peak-to-peak excursion) follows from the lengths.
class CrankRockerWaveform : public Waveform {
 public:
  CrankRockerWaveform(const CrankRockerLengths& lengths, double mean,
                      double omega, double phase);
  PathSample At(double t) const override;
  double Period() const override;
  std::unique_ptr<Waveform> Clone() const override;
  const RockerStroke& stroke() const { return stroke_; }

 private:
  CrankRockerLengths l_;
  double mean_, omega_, phase_;
  RockerStroke stroke_;
  double mid_ = 0;
};

}  // namespace finwing::gait
