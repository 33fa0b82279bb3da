#include "runner/optimize/study_tables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plugins/config/number_text.h"

namespace finwing::optimize {
namespace {

// NaN and infinities as JSON null.
nlohmann::json Number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json FitJson(const LineFit& f) {
  return {{"n", f.n},
          {"slope", Number(f.slope)},
          {"intercept", Number(f.intercept)},
          {"r2", Number(f.r2)}};
}

}  // namespace

std::string SliceHeader(const Slice& slice) {
  std::string h;
  for (const auto& [k, v] : slice.fixed) h += k + ",";
  return h;
}

std::string SliceValues(const Slice& slice) {
  std::string h;
  for (const auto& [k, v] : slice.fixed) h += FormatNumber(v) + ",";
  return h;
}

nlohmann::json SliceJson(const Slice& slice) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : slice.fixed) j[k] = v;
  return j;
}

std::string OptimalCsv(const std::vector<Slice>& slices,
                       const std::vector<GaitOptimum>& optima) {
  std::ostringstream csv;
  csv << SliceHeader(slices[0])
      << "gamma,speed_bl,omega_hz,amp_deg,phi0,cost,cost_energy,stroke_length,"
         "strouhal,mean_speed,at_boundary\n";
  for (const auto& g : optima) {
    csv << SliceValues(slices[g.slice]) << FormatNumber(g.gamma) << ","
        << FormatNumber(g.speed_bl) << "," << FormatNumber(g.omega_hz) << ","
        << FormatNumber(g.amp_deg) << "," << FormatNumber(g.phi0) << ","
        << FormatNumber(g.cost) << "," << FormatNumber(g.cost_energy) << ","
        << FormatNumber(g.stroke_length) << "," << FormatNumber(g.strouhal)
        << "," << FormatNumber(g.mean_speed) << ","
        << (g.optimum.at_boundary ? 1 : 0) << "\n";
  }
  return csv.str();
}

std::string ParetoCsv(const std::vector<Slice>& slices,
                      const std::vector<double>& speeds_bl) {
  std::ostringstream pareto;
  pareto << SliceHeader(slices[0])
         << "speed_bl,amp_deg,omega_hz,cost_energy,stroke_length\n";
  for (const auto& s : slices) {
    for (double v : speeds_bl) {
      for (const auto& p : ParetoFront(s.surface, {}, v)) {
        pareto << SliceValues(s) << FormatNumber(v) << "," << FormatNumber(p.x)
               << "," << FormatNumber(p.y) << "," << FormatNumber(p.cost_energy)
               << "," << FormatNumber(p.stroke_length) << "\n";
      }
    }
  }
  return pareto.str();
}

nlohmann::json LawsJson(const std::vector<Slice>& slices,
                        const std::vector<GaitLaw>& laws) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& law : laws) {
    list.push_back(
        {{"slice", SliceJson(slices[law.slice])},
         {"gamma", law.gamma},
         {"phi0_vs_speed", FitJson(law.phi0)},
         {"omega_vs_speed", FitJson(law.omega)},
         {"amp_low_speed_deg", Number(law.amp_low_deg)},
         {"amp_high_speed_deg", Number(law.amp_high_deg)},
         {"strouhal_min", Number(law.strouhal_min)},
         {"strouhal_max", Number(law.strouhal_max)},
         {"strouhal_at_top_speed", Number(law.strouhal_at_top_speed)}});
  }
  return list;
}

nlohmann::json StrouhalRange(const std::vector<GaitLaw>& laws) {
  double st_lo = INFINITY, st_hi = -INFINITY;
  for (const auto& law : laws) {
    if (std::isfinite(law.strouhal_min))
      st_lo = std::min(st_lo, law.strouhal_min);
    if (std::isfinite(law.strouhal_max))
      st_hi = std::max(st_hi, law.strouhal_max);
  }
  if (st_lo <= st_hi) return {st_lo, st_hi};
  return nullptr;
}

void PrintLaws(std::ostream& report, const std::vector<Slice>& slices,
               const std::vector<GaitLaw>& laws) {
  for (const auto& law : laws) {
    report << "  " << SliceJson(slices[law.slice]).dump() << " gamma "
           << law.gamma << ": n = " << law.phi0.n
           << ", R^2(phi0) = " << law.phi0.r2
           << ", R^2(Omega) = " << law.omega.r2
           << ", amp low/high = " << law.amp_low_deg << "/" << law.amp_high_deg
           << " deg, St " << law.strouhal_min << "-" << law.strouhal_max
           << "\n";
  }
}

}  // namespace finwing::optimize
