// `finwing trim`: the trim (trim.h) of a tunnel run's fitted model (5.1),
// read from its fits.json, for a flight speed or Reynolds number and a weight
// or mass, reported and optionally written as JSON.
#pragma once

#include <cmath>
#include <ostream>
#include <string>

namespace finwing::tunnel {

inline constexpr double kStandardGravity = 9.80665;  // [m/s^2]

// NaN: not given. A given speed, weight or mass must be > 0 and finite (mass
// times g too); the CLI's checks refuse others.
struct TrimSettings {
  std::string run;  // the --out folder of finwing tunnel
  // Exactly one of: the flight speed U [m/s], the Reynolds number U c / nu
  // with the model's chord c and viscosity nu.
  double speed = std::nan("");
  double re = std::nan("");
  // At most one of: the weight W [N], the mass [kg]; neither: the model's
  // mass.
  double weight = std::nan("");
  double mass = std::nan("");
  std::string out;  // the answer as JSON, if not empty
};

// Reports W, U, Re and the C_L required, then every trim (alpha, f, k, C_L).
// Throws ConfigError for bad settings or fits, and when there is no trim in
// the tested range (after the report of what it required; nothing written).
void AnswerTrim(const TrimSettings& settings, std::ostream& report);

}  // namespace finwing::tunnel
