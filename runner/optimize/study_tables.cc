#include "runner/optimize/study_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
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

std::string GaitHeader() {
  return "omega_hz,amp_deg,phi0,cost,cost_energy,stroke_length,strouhal,"
         "strouhal_half_amplitude,mean_speed,progress_speed,turn_rate,"
         "at_boundary,not_steady";
}

std::string GaitColumns(const GaitOptimum& g) {
  std::string row;
  for (double v : {g.omega_hz, g.amp_deg, g.phi0, g.cost, g.cost_energy,
                   g.stroke_length, g.strouhal, g.strouhal_half_amplitude,
                   g.mean_speed, g.progress_speed, g.turn_rate}) {
    row += FormatNumber(v) + ",";
  }
  return row + (g.optimum.at_boundary ? "1," : "0,") +
         (g.not_steady ? "1" : "0");
}

nlohmann::json GaitJson(const Slice& slice, const GaitOptimum& g) {
  return {{"slice", SliceJson(slice)},
          {"gamma", g.gamma},
          {"speed_bl", Number(g.speed_bl)},
          {"omega_hz", Number(g.omega_hz)},
          {"amp_deg", Number(g.amp_deg)},
          {"cost", Number(g.cost)},
          {"cost_energy", Number(g.cost_energy)},
          {"stroke_length", Number(g.stroke_length)},
          {"mean_speed", Number(g.mean_speed)},
          {"progress_speed", Number(g.progress_speed)},
          {"turn_rate", Number(g.turn_rate)},
          {"not_steady", g.not_steady}};
}

nlohmann::json StatusCounts(const std::vector<Slice>& slices) {
  std::map<std::string, size_t> total;
  for (const auto& s : slices) {
    for (const auto& [status, n] : s.status) total[status] += n;
  }
  return total;
}

size_t NotSteadyCount(const std::vector<GaitOptimum>& optima) {
  size_t n = 0;
  for (const auto& g : optima) n += g.not_steady;
  return n;
}

std::string OptimalCsv(const std::vector<Slice>& slices,
                       const std::vector<GaitOptimum>& optima) {
  std::ostringstream csv;
  csv << SliceHeader(slices[0]) << "gamma,speed_bl," << GaitHeader() << "\n";
  for (const auto& g : optima) {
    csv << SliceValues(slices[g.slice]) << FormatNumber(g.gamma) << ","
        << FormatNumber(g.speed_bl) << "," << GaitColumns(g) << "\n";
  }
  return csv.str();
}

std::string ParetoCsv(const std::vector<Slice>& slices,
                      const std::vector<double>& speeds_bl,
                      SpeedMetric metric) {
  CostFields fields;
  fields.speed = SpeedField(metric);
  std::ostringstream pareto;
  pareto << SliceHeader(slices[0])
         << "speed_bl,amp_deg,omega_hz,cost_energy,stroke_length\n";
  for (const auto& s : slices) {
    for (double v : speeds_bl) {
      for (const auto& p : ParetoFront(s.surface, fields, v)) {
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

std::string R2Text(const LineFit& fit) {
  if (std::isfinite(fit.r2)) {
    std::ostringstream os;
    os << fit.r2;
    return os.str();
  }
  if (fit.n < 2) {
    return "n/a (" + std::to_string(fit.n) +
           (fit.n == 1 ? " point)" : " points)");
  }
  return "n/a (all at one speed)";
}

std::string AmplitudeLimitsText(const GaitLaw& law, double grid_lo_deg,
                                double grid_hi_deg) {
  if (!std::isfinite(law.amp_low_deg) && !std::isfinite(law.amp_high_deg)) {
    return "amp low/high = n/a (no fit)";
  }
  std::ostringstream os;
  os << "amp low/high = " << law.amp_low_deg << "/" << law.amp_high_deg
     << " deg";
  const auto outside = [&](double a) {
    return std::isfinite(a) && (a < grid_lo_deg || a > grid_hi_deg);
  };
  if (outside(law.amp_low_deg) || outside(law.amp_high_deg)) {
    os << " (extrapolated past the grid's amp_deg " << grid_lo_deg << "-"
       << grid_hi_deg << ": not gaits the sweep ran)";
  }
  return os.str();
}

void PrintLaws(std::ostream& report, const std::vector<Slice>& slices,
               const std::vector<GaitLaw>& laws) {
  for (const auto& law : laws) {
    const std::vector<double>& amp_deg = slices[law.slice].surface.x();
    report << "  " << SliceJson(slices[law.slice]).dump() << " gamma "
           << law.gamma << ": n = " << law.phi0.n
           << ", R^2(phi0) = " << R2Text(law.phi0)
           << ", R^2(Omega) = " << R2Text(law.omega) << ", "
           << AmplitudeLimitsText(law, amp_deg.front(), amp_deg.back())
           << ", St " << law.strouhal_min << "-" << law.strouhal_max << "\n";
  }
}

}  // namespace finwing::optimize
