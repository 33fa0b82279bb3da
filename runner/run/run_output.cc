#include "runner/run/run_output.h"

#include <cmath>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/number_text.h"

namespace finwing::run {
namespace {

nlohmann::json Finite(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace

nlohmann::json SummaryJson(const RunSummary& s) {
  nlohmann::json j;
  j["mean_speed"] = Finite(s.mean_speed);
  j["mean_speed_bl"] = Finite(s.mean_speed_bl);
  j["progress_speed"] = Finite(s.progress_speed);
  j["turn_rate"] = Finite(s.turn_rate);
  j["cost_energy"] = Finite(s.cost_energy);
  j["stroke_length"] = Finite(s.stroke_length);
  j["strouhal"] = Finite(s.strouhal);
  j["strouhal_half_amplitude"] = Finite(s.strouhal_half_amplitude);
  j["mean_power"] = Finite(s.mean_power);
  j["cost_of_transport"] = Finite(s.cost_of_transport);
  j["body_length"] = Finite(s.body_length);
  j["total_mass"] = Finite(s.total_mass);
  j["omega_hz"] = Finite(s.omega_hz);
  j["period"] = Finite(s.period);
  j["max_tracking_error"] = s.max_tracking_error;
  j["average_start"] = Finite(s.average_start);
  j["average_end"] = Finite(s.average_end);
  j["steps"] = s.steps;
  j["split_steps"] = s.split_steps;
  nlohmann::json steps = nlohmann::json::array();
  for (const TimestepSegment& seg : s.timesteps) {
    const TimestepChoice& c = seg.choice;
    steps.push_back({{"from", seg.t_from},
                     {"timestep", c.timestep},
                     {"steps_per_period", c.steps_per_period},
                     {"rule", TimestepRuleName(c.rule)},
                     {"time_constant", Finite(c.time_constant)}});
  }
  j["timesteps"] = steps;
  j["sim_time"] = s.sim_time;
  j["wall_seconds"] = s.wall_seconds;
  nlohmann::json impulses = nlohmann::json::object();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& f : s.impulses) {
    impulses[f.foil] = Vec(f.impulse);
    total += f.impulse;
  }
  j["force_impulse"] = impulses;
  j["force_impulse_total"] = Vec(total);
  nlohmann::json periods = nlohmann::json::array();
  for (const auto& p : s.period_impulses) periods.push_back(Vec(p));
  j["period_impulses"] = periods;
  return j;
}

void WriteTimeSeriesCsv(const TimeSeries& series, const std::string& path) {
  assets::OutputFile file(path);
  auto& out = file.stream();
  for (size_t c = 0; c < series.columns.size(); ++c) {
    out << (c ? "," : "") << series.columns[c];
  }
  out << "\n";
  const size_t n = series.columns.size();
  for (size_t r = 0; r < series.rows(); ++r) {
    for (size_t c = 0; c < n; ++c) {
      if (c) out << ',';
      out << FormatNumber(series.values[r * n + c]);
    }
    out << '\n';
  }
  file.Commit();
}

std::string SummaryLine(const RunSummary& s) {
  std::ostringstream os;
  os.precision(4);
  if (s.fish) {
    os << "mean speed " << s.mean_speed << " m/s = " << s.mean_speed_bl
       << " BL/s, turn rate " << s.turn_rate << " rad/s, J_E " << s.cost_energy
       << ", stroke " << s.stroke_length << " m, St " << s.strouhal
       << " (peak-to-peak; half amplitude " << s.strouhal_half_amplitude << ")"
       << ", power " << s.mean_power << " W";
  } else {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (const auto& f : s.impulses) total += f.impulse;
    os << "force impulse x " << total.x() << " N s, y " << total.y()
       << " N s over " << s.sim_time << " s";
  }
  os << "\n  " << s.steps << " steps of " << DescribeTimesteps(s.timesteps)
     << "; " << s.split_steps << " in parts at force-law kinks";
  return os.str();
}

}  // namespace finwing::run
