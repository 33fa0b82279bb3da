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

using FitsByRe = std::map<double, std::map<double, Fit51>>;

// The tested Reynolds numbers used at `re`: the one within 0.1 % of it (a
// speed given to a few digits still means a tested Re), or the two around
// it; none outside the tested range.
std::vector<double> ReUsed(const std::vector<double>& res, double re) {
  const auto exact = std::find_if(res.begin(), res.end(), [&](double r) {
    return std::fabs(r - re) <= 1e-3 * r;
  });
  if (exact != res.end()) return {*exact};
  if (re > res.front() && re < res.back()) {
    const auto hi = std::upper_bound(res.begin(), res.end(), re);
    return {*(hi - 1), *hi};
  }
  return {};
}

// The rows of (5.1) at `re`: those of one tested Re, or the angles tested at
// both Re around it blended linearly in Re; only those with finite
// coefficients.
std::vector<Row> RowsAt(const FitsByRe& by_re,
                        const std::vector<double>& re_used, double re,
                        const TrimQuery& q) {
  auto speed_of = [&](double r) { return r * q.viscosity / q.chord; };
  std::vector<Row> rows;
  if (re_used.size() == 1) {
    for (const auto& [alpha, f] : by_re.at(re_used[0])) {
      rows.push_back(FromFit(f, speed_of(re_used[0]), q.chord));
    }
  } else {
    const double re_lo = re_used[0], re_hi = re_used[1];
    const double w = (re - re_lo) / (re_hi - re_lo);
    const auto& fits_hi = by_re.at(re_hi);
    for (const auto& [alpha, f] : by_re.at(re_lo)) {
      const auto other = fits_hi.find(alpha);
      if (other == fits_hi.end()) continue;
      rows.push_back(Blend(FromFit(f, speed_of(re_lo), q.chord),
                           FromFit(other->second, speed_of(re_hi), q.chord),
                           w));
    }
  }
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [](const Row& r) { return !Finite(r); }),
             rows.end());
  return rows;
}

// k* and C_L(alpha, k*) at one angle, and whether k* was tested.
struct Balance {
  bool valid = false;
  double k = 0, cl = 0;
};

// The coefficients linear between the tested angles; thrust balances drag
// at k* = -C_D,k0 / C_D,k, valid inside the tested k.
Balance BalanceAt(const std::vector<Row>& rows, const TrimQuery& q,
                  double alpha) {
  size_t i = 0;
  while (i + 2 < rows.size() && alpha > rows[i + 1].alpha) ++i;
  Row r = rows[i];
  if (rows.size() > 1) {
    const Row& s = rows[i + 1];
    r = Blend(r, s, (alpha - r.alpha) / (s.alpha - r.alpha));
  }
  const double k_lo = kPi * r.f_lo * q.chord / q.speed;
  const double k_hi = kPi * r.f_hi * q.chord / q.speed;
  Balance b;
  if (r.ad == 0) return b;
  b.k = -r.bd / r.ad;
  b.cl = r.al * b.k + r.bl;
  const double tol = 1e-9 * std::max(1.0, k_hi);
  b.valid = b.k >= k_lo - tol && b.k <= k_hi + tol;
  return b;
}

// The angles scanned for trim: 64 steps between successive tested angles.
std::vector<double> AlphaGrid(const std::vector<Row>& rows) {
  constexpr int kSub = 64;
  std::vector<double> grid;
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    for (int s = 0; s < kSub; ++s) {
      grid.push_back(rows[i].alpha +
                     (rows[i + 1].alpha - rows[i].alpha) * s / kSub);
    }
  }
  grid.push_back(rows.back().alpha);
  return grid;
}

TrimSolution Solution(double alpha, const Balance& b, const TrimQuery& q) {
  return {alpha, b.k, b.k * q.speed / (kPi * q.chord), b.cl};
}

// The angle in [lo, hi] where C_L(alpha, k*) crosses `cl_required`, by 100
// bisections; g_lo is C_L - cl_required at lo.
double Bisect(const std::vector<Row>& rows, const TrimQuery& q,
              double cl_required, double lo, double hi, double g_lo) {
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double cl = BalanceAt(rows, q, mid).cl;
    if ((cl - cl_required < 0) == (g_lo < 0)) {
      lo = mid;
      g_lo = cl - cl_required;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// What the scan saw of C_L where thrust balances drag, for the reason when
// no angle trims.
struct BalancedLift {
  bool any_valid = false;
  double best_cl = -INFINITY, worst_cl = INFINITY;
};

// Scans the angles for lift = weight where thrust balances drag, adding
// each trim to a.solutions (by increasing alpha).
BalancedLift ScanForTrim(const std::vector<Row>& rows, const TrimQuery& q,
                         TrimAnswer& a) {
  BalancedLift seen;
  bool prev_valid = false;
  double prev_alpha = 0, prev_g = 0;
  for (double alpha : AlphaGrid(rows)) {
    const Balance b = BalanceAt(rows, q, alpha);
    const double g = b.cl - a.cl_required;
    if (b.valid) {
      seen.any_valid = true;
      seen.best_cl = std::max(seen.best_cl, b.cl);
      seen.worst_cl = std::min(seen.worst_cl, b.cl);
      if (g == 0) {
        a.solutions.push_back(Solution(alpha, b, q));
      } else if (prev_valid && (prev_g < 0) != (g < 0) && prev_g != 0) {
        const double root =
            Bisect(rows, q, a.cl_required, prev_alpha, alpha, prev_g);
        a.solutions.push_back(Solution(root, BalanceAt(rows, q, root), q));
      }
    }
    prev_valid = b.valid;
    prev_alpha = alpha;
    prev_g = g;
  }
  return seen;
}

// Why no angle trims: thrust never balances drag, or the lift there is
// always too small or always too large.
std::string NoTrimReason(const BalancedLift& seen, const TrimAnswer& a,
                         const TrimQuery& q) {
  if (!seen.any_valid) {
    return "C_D = 0 is not reached at any tested angle within the tested "
           "frequencies at Re = " +
           Num(a.re) + ": the flapping never balances the drag there";
  }
  if (seen.best_cl < a.cl_required) {
    return "where thrust balances drag the lift coefficient reaches at "
           "most " +
           Num(seen.best_cl) +
           ", but the weight needs C_L = " + Num(a.cl_required) +
           " at U = " + Num(q.speed) + " m/s";
  }
  return "where thrust balances drag the lift coefficient is at least " +
         Num(seen.worst_cl) + ", above the C_L = " + Num(a.cl_required) +
         " the weight needs at U = " + Num(q.speed) +
         " m/s (level flight would climb)";
}

}  // namespace

TrimAnswer SolveTrim(const std::vector<Fit51>& fits, const TrimQuery& q) {
  TrimAnswer a;
  a.re = q.speed * q.chord / q.viscosity;
  const double qs = 0.5 * q.density * q.speed * q.speed * q.area;
  a.cl_required = q.weight / qs;
  FitsByRe by_re;
  for (const auto& f : fits) by_re[f.re][f.alpha_deg] = f;
  if (by_re.empty()) {
    a.reason = "no fits of (5.1) to use";
    return a;
  }
  std::vector<double> res;
  for (const auto& [re, unused] : by_re) res.push_back(re);
  a.re_used = ReUsed(res, a.re);
  if (a.re_used.empty()) {
    a.reason = "Re = " + Num(a.re) + " (U = " + Num(q.speed) +
               " m/s) is outside the tested range [" + Num(res.front()) + ", " +
               Num(res.back()) + "]";
    return a;
  }
  const std::vector<Row> rows = RowsAt(by_re, a.re_used, a.re, q);
  if (rows.empty()) {
    a.reason = "the fits of (5.1) at this Re have too few points";
    return a;
  }
  const BalancedLift seen = ScanForTrim(rows, q, a);
  if (a.solutions.empty()) a.reason = NoTrimReason(seen, a, q);
  return a;
}

}  // namespace finwing::tunnel
