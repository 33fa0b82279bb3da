// The waveform shape parameters kappa_i, lambda_ij, mu_ij of Definition 1.7:
//   kappa_i     = (1/T) int_0^T int_0^t v_i
//   lambda_ij   = (1/T) int_0^T (int_0^t v_i)(int_0^t v_j) dt
//   mu_ij       = (lambda_ij - kappa_i kappa_j) / 2
// by quadrature for any zero-mean T-periodic inputs, and in closed form for
// sinusoids (2.2), square waves (2.4) and truncated Fourier series (2.7).
// Pure functions, no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "plugins/gait/waveform.h"

namespace finwing::averaging {

struct ShapeParameters {
  Eigen::VectorXd kappa;
  Eigen::MatrixXd lambda;
  Eigen::MatrixXd mu;
  // Quadrature: the largest change of any entry when the panels were last
  // doubled (an error estimate); 0 for the closed forms.
  double error = 0;
};

// Definition 1.7 by nested composite Gauss quadrature of the inputs'
// accelerations v_i = At(t).accel (split at their breakpoints): the inner
// integral int_0^t v_i is a cumulative panel sum plus a Gauss rule on the
// last partial panel; the outer integrals use the same panels. Panels double
// until the entries change by less than rel_tol times the largest |lambda|.
ShapeParameters QuadratureShapeParameters(
    const std::vector<const gait::Waveform*>& inputs, double rel_tol = 1e-14);

// (2.2): v_i = B_i cos(Omega t + phi_i); with B~_i = B_i / Omega,
// kappa_i = -B~_i sin(phi_i), mu_ij = B~_i B~_j cos(phi_i - phi_j) / 4.
ShapeParameters SineShapeParameters(const std::vector<double>& b,
                                    const std::vector<double>& phi,
                                    double omega);

// (2.4): v_i = S_{B_i}(t + phi_i), phi_i a time shift:
// kappa_i = B_i (T/4 - phi_i), mu_ij = T^2 B_i B_j c(phi_ij / T) / 96 with
// c(x) = 32 x^3 - 24 x^2 + 1. The text states (2.4) for phi_i in [0, T/2]
// and phi_ij >= 0; here any phi_i is reduced (a shift by T/2 flips the sign
// of B_i) and c is used as the even, 1-periodic function it is (the
// correlation of two triangle waves), c(x) = SquareCorrelation(x).
ShapeParameters SquareShapeParameters(const std::vector<double>& b,
                                      const std::vector<double>& phi,
                                      double period);
// c(x) of (2.4) for any x: even, 1-periodic, c(0) = 1, c(1/2) = -1.
double SquareCorrelation(double x);
// dc/dx (continuous; zero at x = 0 and x = 1/2).
double SquareCorrelationSlope(double x);

// (2.7): v_i = sum_n A_i,n cos(n Omega t) + B_i,n sin(n Omega t); with
// a = A / Omega, b = B / Omega: kappa_i = sum_n b_i,n / n,
// mu_ij = (1/4) sum_n (a_i,n a_j,n + b_i,n b_j,n) / n^2.
ShapeParameters FourierShapeParameters(
    const std::vector<std::vector<double>>& cos_coef,
    const std::vector<std::vector<double>>& sin_coef, double omega);

}  // namespace finwing::averaging
