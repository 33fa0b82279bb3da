#include "runner/tunnel/trim.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

namespace finwing::tunnel {
namespace {

constexpr double kPi = std::numbers::pi;

// (5.1)'s coefficients at one tested angle, at the trim Reynolds number, and
// the tested frequency range [Hz].
struct Row {
  double alpha = 0;
  double al = 0, bl = 0, ad = 0, bd = 0;
  double f_lo = 0, f_hi = 0;
};

Row FromFit(const Fit51& f, double speed, double chord) {
  return {f.alpha_deg,
          f.cl.slope,
          f.cl.intercept,
          f.cd.slope,
          f.cd.intercept,
          f.k_min * speed / (kPi * chord),
          f.k_max * speed / (kPi * chord)};
}

Row Blend(const Row& a, const Row& b, double w) {
  auto mix = [w](double x, double y) { return (1 - w) * x + w * y; };
  return {mix(a.alpha, b.alpha),   mix(a.al, b.al), mix(a.bl, b.bl),
          mix(a.ad, b.ad),         mix(a.bd, b.bd), std::max(a.f_lo, b.f_lo),
          std::min(a.f_hi, b.f_hi)};
}

bool Finite(const Row& r) {
  return std::isfinite(r.al) && std::isfinite(r.bl) && std::isfinite(r.ad) &&
         std::isfinite(r.bd);
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

TrimAnswer SolveTrim(const std::vector<Fit51>& fits, const TrimQuery& q) {
  TrimAnswer a;
  a.re = q.speed * q.chord / q.viscosity;
  const double qs = 0.5 * q.density * q.speed * q.speed * q.area;
  a.cl_required = q.weight / qs;
  std::map<double, std::map<double, Fit51>> by_re;
  for (const auto& f : fits) by_re[f.re][f.alpha_deg] = f;
  if (by_re.empty()) {
    a.reason = "no fits of (5.1) to use";
    return a;
  }
  // The tested Reynolds numbers at or around re.
  std::vector<double> res;
  for (const auto& [re, unused] : by_re) res.push_back(re);
  std::vector<Row> rows;
  auto speed_of = [&](double re) { return re * q.viscosity / q.chord; };
  // A speed given to a few digits still means a tested Re (0.1 %).
  const auto exact = std::find_if(res.begin(), res.end(), [&](double r) {
    return std::fabs(r - a.re) <= 1e-3 * r;
  });
  if (exact != res.end()) {
    a.re_used = {*exact};
    for (const auto& [alpha, f] : by_re[*exact]) {
      rows.push_back(FromFit(f, speed_of(*exact), q.chord));
    }
  } else if (a.re > res.front() && a.re < res.back()) {
    const auto hi = std::upper_bound(res.begin(), res.end(), a.re);
    const double re_lo = *(hi - 1), re_hi = *hi;
    a.re_used = {re_lo, re_hi};
    const double w = (a.re - re_lo) / (re_hi - re_lo);
    for (const auto& [alpha, f] : by_re[re_lo]) {
      const auto other = by_re[re_hi].find(alpha);
      if (other == by_re[re_hi].end()) continue;
      rows.push_back(Blend(FromFit(f, speed_of(re_lo), q.chord),
                           FromFit(other->second, speed_of(re_hi), q.chord),
                           w));
    }
  } else {
    a.reason = "Re = " + Num(a.re) + " (U = " + Num(q.speed) +
               " m/s) is outside the tested range [" + Num(res.front()) + ", " +
               Num(res.back()) + "]";
    return a;
  }
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [](const Row& r) { return !Finite(r); }),
             rows.end());
  if (rows.empty()) {
    a.reason = "the fits of (5.1) at this Re have too few points";
    return a;
  }
  // Thrust balances drag at k* = -C_D,k0 / C_D,k; valid inside the tested k.
  auto at = [&](double alpha, double* k, double* cl) {
    size_t i = 0;
    while (i + 2 < rows.size() && alpha > rows[i + 1].alpha) ++i;
    Row r = rows[i];
    if (rows.size() > 1) {
      const Row& s = rows[i + 1];
      r = Blend(r, s, (alpha - r.alpha) / (s.alpha - r.alpha));
    }
    const double k_lo = kPi * r.f_lo * q.chord / q.speed;
    const double k_hi = kPi * r.f_hi * q.chord / q.speed;
    if (r.ad == 0) return false;
    *k = -r.bd / r.ad;
    *cl = r.al * *k + r.bl;
    const double tol = 1e-9 * std::max(1.0, k_hi);
    return *k >= k_lo - tol && *k <= k_hi + tol;
  };
  constexpr int kSub = 64;
  std::vector<double> grid;
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    for (int s = 0; s < kSub; ++s) {
      grid.push_back(rows[i].alpha +
                     (rows[i + 1].alpha - rows[i].alpha) * s / kSub);
    }
  }
  grid.push_back(rows.back().alpha);
  bool any_valid = false;
  double best_cl = -INFINITY, worst_cl = INFINITY;
  bool prev_valid = false;
  double prev_alpha = 0, prev_g = 0;
  for (double alpha : grid) {
    double k = 0, cl = 0;
    const bool valid = at(alpha, &k, &cl);
    const double g = cl - a.cl_required;
    if (valid) {
      any_valid = true;
      best_cl = std::max(best_cl, cl);
      worst_cl = std::min(worst_cl, cl);
      if (g == 0) {
        a.solutions.push_back({alpha, k, k * q.speed / (kPi * q.chord), cl});
      } else if (prev_valid && (prev_g < 0) != (g < 0) && prev_g != 0) {
        double lo = prev_alpha, hi = alpha, g_lo = prev_g;
        for (int it = 0; it < 100; ++it) {
          const double mid = 0.5 * (lo + hi);
          double km = 0, clm = 0;
          at(mid, &km, &clm);
          if ((clm - a.cl_required < 0) == (g_lo < 0)) {
            lo = mid;
            g_lo = clm - a.cl_required;
          } else {
            hi = mid;
          }
        }
        const double root = 0.5 * (lo + hi);
        double kr = 0, clr = 0;
        at(root, &kr, &clr);
        a.solutions.push_back({root, kr, kr * q.speed / (kPi * q.chord), clr});
      }
    }
    prev_valid = valid;
    prev_alpha = alpha;
    prev_g = g;
  }
  if (!a.solutions.empty()) return a;
  if (!any_valid) {
    a.reason =
        "C_D = 0 is not reached at any tested angle within the tested "
        "frequencies at Re = " +
        Num(a.re) + ": the flapping never balances the drag there";
  } else if (best_cl < a.cl_required) {
    a.reason =
        "where thrust balances drag the lift coefficient reaches at "
        "most " +
        Num(best_cl) + ", but the weight needs C_L = " + Num(a.cl_required) +
        " at U = " + Num(q.speed) + " m/s";
  } else {
    a.reason = "where thrust balances drag the lift coefficient is at least " +
               Num(worst_cl) + ", above the C_L = " + Num(a.cl_required) +
               " the weight needs at U = " + Num(q.speed) +
               " m/s (level flight would climb)";
  }
  return a;
}

}  // namespace finwing::tunnel
