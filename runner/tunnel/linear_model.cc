#include "runner/tunnel/linear_model.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "plugins/config/config.h"
#include "runner/optimize/linear_fit.h"

namespace finwing::tunnel {
namespace {

nlohmann::json Number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

double Read(const nlohmann::json& j, const char* key,
            const std::string& where) {
  if (!j.contains(key)) {
    throw ConfigError(where + ": missing '" + std::string(key) + "'");
  }
  const auto& v = j.at(key);
  if (v.is_null()) return std::nan("");
  if (!v.is_number()) {
    throw ConfigError(where + ": '" + std::string(key) + "' is not a number");
  }
  return v.get<double>();
}

nlohmann::json LineJson(const LineWithIntervals& l, const char* slope,
                        const char* intercept) {
  return {{slope, Number(l.slope)},
          {std::string(slope) + "_3sigma", Number(l.slope_3sigma)},
          {intercept, Number(l.intercept)},
          {std::string(intercept) + "_3sigma", Number(l.intercept_3sigma)},
          {"r2", Number(l.r2)},
          {"n", l.n}};
}

LineWithIntervals LineFromJson(const nlohmann::json& j, const char* slope,
                               const char* intercept,
                               const std::string& where) {
  LineWithIntervals l;
  l.slope = Read(j, slope, where);
  l.slope_3sigma = Read(j, (std::string(slope) + "_3sigma").c_str(), where);
  l.intercept = Read(j, intercept, where);
  l.intercept_3sigma =
      Read(j, (std::string(intercept) + "_3sigma").c_str(), where);
  l.r2 = Read(j, "r2", where);
  l.n = static_cast<int>(Read(j, "n", where));
  return l;
}

}  // namespace

LineWithIntervals FitWithIntervals(const std::vector<double>& x,
                                   const std::vector<double>& y) {
  const optimize::LineFit f = optimize::FitLine(x, y);
  LineWithIntervals out;
  out.n = f.n;
  out.slope = f.slope;
  out.intercept = f.intercept;
  out.r2 = f.r2;
  out.slope_3sigma = out.intercept_3sigma = std::nan("");
  if (f.n < 3 || !std::isfinite(f.slope)) return out;
  double mx = 0;
  for (double v : x) mx += v;
  mx /= f.n;
  double sxx = 0, ss_res = 0;
  for (int i = 0; i < f.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    const double r = y[i] - (f.slope * x[i] + f.intercept);
    ss_res += r * r;
  }
  // Standard errors of ordinary least squares (e.g. Montgomery & Runger,
  // Sec. 11-4): s^2 = SS_res / (n - 2).
  const double s2 = ss_res / (f.n - 2);
  out.slope_3sigma = 3 * std::sqrt(s2 / sxx);
  out.intercept_3sigma = 3 * std::sqrt(s2 * (1.0 / f.n + mx * mx / sxx));
  return out;
}

std::vector<Fit51> FitModel51(const std::vector<TestPoint>& points) {
  std::map<std::pair<double, double>, std::vector<const TestPoint*>> groups;
  for (const auto& p : points) groups[{p.alpha_deg, p.re}].push_back(&p);
  std::vector<Fit51> out;
  for (const auto& [key, group] : groups) {
    std::vector<double> k, cl, cd;
    for (const TestPoint* p : group) {
      k.push_back(p->k);
      cl.push_back(p->cl);
      cd.push_back(p->cd);
    }
    Fit51 f;
    f.alpha_deg = key.first;
    f.re = key.second;
    f.k_min = *std::min_element(k.begin(), k.end());
    f.k_max = *std::max_element(k.begin(), k.end());
    f.cl = FitWithIntervals(k, cl);
    f.cd = FitWithIntervals(k, cd);
    out.push_back(f);
  }
  return out;
}

nlohmann::json ToJson(const Fit51& f) {
  return {{"alpha_deg", f.alpha_deg},
          {"re", f.re},
          {"k_min", f.k_min},
          {"k_max", f.k_max},
          {"lift", LineJson(f.cl, "CL_k", "CL_k0")},
          {"drag", LineJson(f.cd, "CD_k", "CD_k0")}};
}

Fit51 Fit51FromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("lift") || !j.contains("drag")) {
    throw ConfigError(where + ": expected an object with lift and drag fits");
  }
  Fit51 f;
  f.alpha_deg = Read(j, "alpha_deg", where);
  f.re = Read(j, "re", where);
  f.k_min = Read(j, "k_min", where);
  f.k_max = Read(j, "k_max", where);
  f.cl = LineFromJson(j.at("lift"), "CL_k", "CL_k0", where + " lift");
  f.cd = LineFromJson(j.at("drag"), "CD_k", "CD_k0", where + " drag");
  return f;
}

}  // namespace finwing::tunnel
