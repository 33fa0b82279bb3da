#include "runner/averaging/solution_family.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runner/averaging/averaging_json.h"
#include "runner/averaging/study_text.h"

namespace finwing::averaging {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool FeasibleMu(const Eigen::Vector3d& mu) {
  const double tol = 1e-12 * (1 + mu.cwiseAbs().maxCoeff());
  return mu[0] >= -tol && mu[2] >= -tol && mu[1] * mu[1] <= mu[0] * mu[2] + tol;
}

// The s where feasibility may change: the roots of mu11(s), mu22(s) and of
// q(s) = mu12(s)^2 - mu11(s) mu22(s), sorted.
std::vector<double> Breakpoints(const Eigen::Vector3d& p,
                                const Eigen::Vector3d& n) {
  std::vector<double> cuts;
  for (int k : {0, 2}) {
    if (n[k] != 0) cuts.push_back(-p[k] / n[k]);
  }
  const double a = n[1] * n[1] - n[0] * n[2];
  const double b = 2 * p[1] * n[1] - p[0] * n[2] - p[2] * n[0];
  const double c = p[1] * p[1] - p[0] * p[2];
  if (std::fabs(a) > 1e-14 * (std::fabs(b) + std::fabs(c) + 1e-300)) {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      cuts.push_back((-b - std::sqrt(disc)) / (2 * a));
      cuts.push_back((-b + std::sqrt(disc)) / (2 * a));
    }
  } else if (b != 0) {
    cuts.push_back(-c / b);
  }
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

// A point inside (lo, hi), either bound possibly infinite.
double Inside(double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return 0.0;
  if (std::isinf(lo)) return hi - 1 - std::fabs(hi);
  if (std::isinf(hi)) return lo + 1 + std::fabs(lo);
  return 0.5 * (lo + hi);
}

nlohmann::json Bound(double v) {
  return std::isinf(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

nlohmann::json MuPairs(const Eigen::Vector3d& v) {
  nlohmann::json j;
  for (int i = 0; i < 2; ++i) {
    for (int k = i; k < 2; ++k) j[PairName(i, k)] = v[PairIndex(i, k, 2)];
  }
  return j;
}

}  // namespace

OneParameterFamily FamilyOfSolutions(const ReducedConditions& reduced) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      reduced.coef, Eigen::ComputeFullV | Eigen::ComputeThinU);
  OneParameterFamily f;
  f.particular = svd.solve(reduced.rhs);
  f.direction = svd.matrixV().col(2);
  if (f.direction[0] + f.direction[2] < 0) f.direction = -f.direction;
  const Eigen::Vector3d p = f.particular, n = f.direction;
  std::vector<double> edges = {-kInf};
  const std::vector<double> cuts = Breakpoints(p, n);
  edges.insert(edges.end(), cuts.begin(), cuts.end());
  edges.push_back(kInf);
  auto at = [&](double s) { return Eigen::Vector3d(p + s * n); };
  // Feasibility is constant between breakpoints.
  for (size_t k = 0; k + 1 < edges.size(); ++k) {
    const double lo = edges[k], hi = edges[k + 1];
    const bool ok = FeasibleMu(at(Inside(lo, hi)));
    if (ok && !f.feasible.empty() && f.feasible.back().second == lo) {
      f.feasible.back().second = hi;
    } else if (ok) {
      f.feasible.emplace_back(lo, hi);
    } else if (!std::isinf(lo) && FeasibleMu(at(lo)) &&
               (f.feasible.empty() || f.feasible.back().second != lo)) {
      f.feasible.emplace_back(lo, lo);  // an isolated feasible point
    }
  }
  return f;
}

nlohmann::json FamilyJson(const OneParameterFamily& f) {
  nlohmann::json feasible = nlohmann::json::array();
  for (const auto& [lo, hi] : f.feasible)
    feasible.push_back({Bound(lo), Bound(hi)});
  return {{"form", "mu = particular + s direction"},
          {"particular", MuPairs(f.particular)},
          {"direction", MuPairs(f.direction)},
          {"feasible_s", feasible},
          {"feasible_note",
           "intervals of s (null: unbounded) where mu11, mu22 >= 0 "
           "and mu12^2 <= mu11 mu22 (Theorem 1.10)"}};
}

std::string FamilyText(const OneParameterFamily& f) {
  std::string text = Printf(
      "one-parameter family: mu = (%.6f, %.6f, %.6f) + s (%.6f, "
      "%.6f, %.6f), feasible for s in",
      f.particular[0], f.particular[1], f.particular[2], f.direction[0],
      f.direction[1], f.direction[2]);
  for (const auto& [lo, hi] : f.feasible) text += Printf(" [%g, %g]", lo, hi);
  return text + (f.feasible.empty() ? " (none)\n" : "\n");
}

}  // namespace finwing::averaging
