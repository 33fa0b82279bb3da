// Input waveform optimization (Ch. 2, [Tahmasian et al., 2016]): within a
// family of input waveforms (square waves (2.3), sinusoids (2.1), truncated
// Fourier series (2.6) with l terms), the waveforms that satisfy linear
// conditions on the shape parameters mu_ij (a target set of mu_ij, or the
// equilibrium conditions (2.15)/(2.18)) at the least cost (Sec. 2.2). Solved
// with NLopt's SLSQP from several starts. Pure functions, no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "plugins/gait/input_waveforms.h"
#include "runner/averaging/input_costs.h"
#include "runner/averaging/shape_parameters.h"

namespace finwing::averaging {

struct Family {
  enum class Kind { kSquare, kSine, kFourier };
  Kind kind = Kind::kSine;
  int terms = 0;             // l, Fourier only
  std::string Name() const;  // "square", "sine", "fourier3"
};
// "square", "sine" or "fourier<l>" with l in [1, 50].
std::optional<Family> ParseFamily(const std::string& name);

// The unordered pairs (i, j), i <= j, of m inputs in the order (0,0), (0,1),
// ..., (0,m-1), (1,1), ...: the unknowns mu_ij = mu_ji.
int PairCount(int m);
int PairIndex(int i, int j, int m);
Eigen::VectorXd PairVector(const Eigen::MatrixXd& mu);

// Conditions sum_{i<=j} coef(k, PairIndex(i, j)) mu_ij = rhs(k). The
// coefficient of an off-diagonal pair multiplies mu_ij = mu_ji once: it
// counts both the mu_ij and the mu_ji terms of a sum over i, j.
struct MuConditions {
  int inputs = 0;
  Eigen::MatrixXd coef;
  Eigen::VectorXd rhs;
  // mu_ij = target_ij for every pair.
  static MuConditions Target(const Eigen::MatrixXd& target);
};

// The conditions reduced to independent rows (SVD of the row-normalised
// system; singular values below rank_tol times the largest are dropped).
// Throws std::invalid_argument when the dropped part of the right-hand side
// exceeds consistency_tol relative (the conditions contradict each other).
struct ReducedConditions {
  Eigen::MatrixXd coef;  // rank x pairs
  Eigen::VectorXd rhs;
  Eigen::VectorXd singular_values;  // of the row-normalised system
  int rank = 0;
};
ReducedConditions Reduce(const MuConditions& c, double rank_tol = 1e-7,
                         double consistency_tol = 1e-6);

struct OptimizerOptions {
  double period = 2 * 3.14159265358979323846;  // T of the inputs
  int starts = 12;  // random starts after the family's seeds
  unsigned seed = 1;
  int max_evaluations = 3000;  // per start
  // A result is feasible when every condition holds to this, relative to the
  // size of its terms.
  double feasibility_tol = 1e-7;
};

struct OptimalWaveforms {
  Family family;
  Cost cost = Cost::kEnergy;
  gait::InputWaveforms inputs;  // b/phi or Fourier coefficients, period T
  // Costs of the result, by quadrature of the waveforms (sums over inputs).
  double amplitude = 0, energy = 0, impulse = 0;
  double cost_value = 0;  // the optimised one of the three
  ShapeParameters shape;  // by quadrature (Definition 1.7)
  double residual = 0;    // max relative violation of the conditions
  int evaluations = 0;    // objective evaluations over all starts
  int feasible_starts = 0;
  int total_starts = 0;
};

// Throws std::invalid_argument for bad conditions and std::runtime_error
// when no start reaches a feasible point (e.g. the conditions need
// mu_ij^2 > mu_ii mu_jj, impossible by Theorem 1.10).
OptimalWaveforms OptimizeWaveforms(const MuConditions& conditions,
                                   const Family& family, Cost cost,
                                   const OptimizerOptions& options);

}  // namespace finwing::averaging
