// Steady, straight and level flight from the fitted linear model (5.1)
// (Sec. 5.2): for a weight W and a flight speed U (hence Re = U c / nu),
// find the angle of attack alpha and the reduced frequency k with
//   W = (1/2) rho U^2 S C_L(alpha, k, Re)   (lift equals weight; the text
//       writes it without S, a coefficient needs the planform area)
//   C_D(alpha, k, Re) = 0                  (thrust balances drag),
// i.e. k*(alpha) = -C_D,k0 / C_D,k and C_L(alpha, k*(alpha)) = W / (q S).
// The coefficients are linear between the tested angles, and between the
// two tested Reynolds numbers around Re (a Re within 0.1 % of a tested one
// uses that one's fits); only k inside the tested frequency range counts (no
// extrapolation).
#pragma once

#include <string>
#include <vector>

#include "runner/tunnel/linear_model.h"

namespace finwing::tunnel {

struct TrimQuery {
  double weight = 0;     // W [N]
  double speed = 0;      // U [m/s]
  double density = 0;    // rho [kg/m^3]
  double area = 0;       // S [m^2]
  double chord = 0;      // c [m]
  double viscosity = 0;  // nu [m^2/s]
};

struct TrimSolution {
  double alpha_deg = 0, k = 0, freq_hz = 0, cl = 0;
};

struct TrimAnswer {
  double re = 0;
  double cl_required = 0;  // W / (q S)
  // The tested Reynolds numbers used (one, or the two around re).
  std::vector<double> re_used;
  std::vector<TrimSolution> solutions;  // by increasing alpha
  std::string reason;  // why there is none, when solutions is empty
};

TrimAnswer SolveTrim(const std::vector<Fit51>& fits, const TrimQuery& q);

}  // namespace finwing::tunnel
