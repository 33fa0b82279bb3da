// The solutions mu of two independent equilibrium conditions (2.18) on two
// inputs: a line mu(s) = particular + s direction in (mu11, mu12, mu22), and
// the s where Theorem 1.10 allows it: mu11 >= 0, mu22 >= 0,
// mu12^2 <= mu11 mu22.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "runner/averaging/waveform_optimizer.h"

namespace finwing::averaging {

struct OneParameterFamily {
  Eigen::Vector3d particular, direction;  // direction: mu11 + mu22 grows
  // Intervals of s, bounds possibly infinite; [s, s] for an isolated point.
  std::vector<std::pair<double, double>> feasible;
};

// `reduced` must hold two independent rows in the pairs of two inputs.
OneParameterFamily FamilyOfSolutions(const ReducedConditions& reduced);

// {"form", "particular", "direction", "feasible_s" (null: unbounded),
// "feasible_note"}.
nlohmann::json FamilyJson(const OneParameterFamily& family);
// "one-parameter family: mu = (...) + s (...), feasible for s in [a, b]..."
std::string FamilyText(const OneParameterFamily& family);

}  // namespace finwing::averaging
