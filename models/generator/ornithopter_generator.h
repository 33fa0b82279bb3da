// Writes the MJCF model of the ornithopter of Ch. 5 in a simulated wind
// tunnel: a fuselage on a sting welded to the world at an angle of attack,
// a six-axis balance at the mount, two flapping wings split into spanwise
// blade elements (one foil each) with an optional passive twist about the
// spar, a horizontal tail in the wings' downwash, and the gait servo that
// prescribes the flapping angle (sinusoid or crank-rocker). Table 5.1 fixes
// span, mean aerodynamic chord, mass and the flapping limits; the rest of the
// model (planform, twist spring and damper, rocker lengths, tail, masses) is
// ours and documented in docs/ornithopter.md.
//
// Frames. World = the tunnel (Sec. 5.1.2, the Mini40's axes): x along the
// flow (downstream), z up. Fuselage: x towards the nose, y towards the left
// wing, z up; its origin is the root of the wings' leading edge, where the
// sting holds it. The angle of attack is the angle between the flow and the
// line through the fixed roots of the leading and trailing edges (Sec.
// 5.1.3), i.e. the fuselage x axis; alpha > 0 is nose up.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "models/generator/planform.h"
#include "plugins/config/request_keys.h"
#include "plugins/gait/crank_rocker.h"

namespace finwing::ornithopter {

struct OrnithopterDesign {
  // Table 5.1.
  double span = 0.334;        // b [m]
  double mac = 0.065;         // mean aerodynamic chord [m]
  double mass = 0.013;        // W / g, the whole ornithopter [kg]
  double flap_up_deg = 35;    // (Gamma)_max, upstroke limit [deg]
  double flap_down_deg = 20;  // (Gamma)_min, downstroke limit [deg]
  // Planform: chords proportional to chord_shape at chord_stations (eta),
  // scaled to `mac`.
  std::vector<double> chord_stations = {0, 1.0 / 3, 2.0 / 3, 1};
  std::vector<double> chord_shape = {1.0, 0.97, 0.85, 0.5};
  int elements = 8;  // blade elements per wing
  // Force law per foil: dickinson | allen | flat_plate, with its
  // coefficients (allen: c_l = cl sin a, c_d = cd |sin a|; flat_plate:
  // c_l = cl sin a cos a, c_d = cd0 + cd sin^2 a).
  std::string law = "dickinson";
  double cl = 6.283185307179586;  // 2 pi
  double cd = 2.0;
  double cd0 = 0.02;
  double cd_linear = 0;  // [m/s]
  // Masses [kg]: each wing (spar_fraction of it on the spar, the rest spread
  // over the blade elements by area) and the tail; the fuselage carries the
  // rest of `mass`.
  double wing_mass = 0.0015;
  double spar_fraction = 0.4;
  double tail_mass = 0.001;
  // Passive twist about the spar (the flexible trailing edge): each blade
  // element on its own hinge at the spar with a spring and a damper
  // (TwistStiffness; damping beta k). rigid = no twist joints.
  bool rigid = false;
  double twist_gj = 5e-3;    // torsional rigidity GJ [N m^2/rad]
  double twist_beta = 1e-3;  // stiffness-proportional damping [s]
  // Horizontal tail in the wings' downwash (downwash plugin, (3.20)).
  bool tail = true;
  double tail_span = 0.14;   // [m]
  double tail_chord = 0.05;  // [m]
  double tail_le_x = -0.13;  // leading edge behind the wing root [m]
  int tail_elements = 2;
  // Drive: sine (between the limits) | rocker (crank-rocker linkage).
  std::string drive = "sine";
  gait::CrankRockerLengths rocker = {0.003, 0.020, 0.006568, 0.020};
  double freq_hz = 12;  // default flapping frequency of the model
  // The test point the file is written for (the tunnel changes both).
  double alpha_deg = 10;
  std::array<double, 2> alpha_range_deg = {-20, 60};  // the sting's range
  double re = 13000;                                  // U = Re nu / mac
  double density = 1.225;                             // [kg/m^3]
  double viscosity = 1.5e-5;                          // nu [m^2/s]
  double timestep = 5e-4;                             // the largest step [s]
  std::string name = "ornithopter";
  std::string comment;  // e.g. the command that made the file
  // One finwing.foil_sensor per foil, "FOIL_forces" (docs/plugins.md).
  bool foil_sensors = true;

  Planform planform() const;
  double speed() const { return re * viscosity / mac; }  // U [m/s]
};

// The design's keys, units and ranges (those of `finwing model ornithopter`
// and finwing.ornithopter, docs/ornithopter.md).
const RequestKeys<OrnithopterDesign>& OrnithopterDesignKeys();

// Checks every parameter: its range (OrnithopterDesignKeys()) and how the
// parameters fit together; throws ConfigError naming the key.
void Validate(const OrnithopterDesign& d);

std::string OrnithopterMjcf(const OrnithopterDesign& d);

// The twist spring of a blade element [N m/rad]: the strip carries the
// moment of a uniform load over its width and twists as a torsion beam of
// rigidity GJ clamped at the root (where the trailing edge is held, Sec.
// 5.1.3) does at the strip's middle y under that load:
//   theta(y) = (m / GJ) (s y - y^2 / 2), s = b/2  =>  k = GJ dy / (s y -
//   y^2/2).
// Stiff near the root, soft at the tip; each strip twists on its own.
double TwistStiffness(double gj, double half_span, const BladeElement& e);

// Orientation of the fuselage in the sting's (= tunnel's) frame at angle of
// attack alpha [rad]: nose upstream (-x) and pitched up. MuJoCo order w,x,y,z.
std::array<double, 4> FuselageQuat(double alpha);

// Names used by the generator (and by the tunnel and the tests).
inline constexpr const char* kStingBody = "sting";
inline constexpr const char* kFuselageBody = "fuselage";
inline constexpr const char* kBalanceSite = "balance";
inline constexpr const char* kServo = "flap";
inline constexpr const char* kBalance = "balance";
std::string ElementName(char side, int i);  // "wl1".."wr8" (side 'l'/'r')
std::string FlapJoint(char side);           // "flap_l", "flap_r"

}  // namespace finwing::ornithopter
