#include "runner/tunnel/tunnel_sweep.h"

#include <numbers>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "runner/output/provenance.h"
#include "runner/output/validators.h"
#include "runner/sweep/axis.h"
#include "runner/sweep/journal.h"
#include "runner/tunnel/linear_model.h"

namespace finwing::tunnel {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Degrees back from radians, without the round-off digits.
std::string Degrees(double rad) {
  std::ostringstream os;
  os.precision(10);
  os << rad / kDeg;
  return os.str();
}

std::string Settings(const TunnelSettings& s) {
  return "settle_periods=" + std::to_string(s.settle_periods) +
         " periods=" + std::to_string(s.periods) +
         " min_steps=" + std::to_string(s.min_steps) +
         " hold_period=" + FormatNumber(s.hold_period);
}

void WriteTunnelCsv(const std::string& path, const sweep::Grid& grid,
                    const std::map<size_t, sweep::GridRow>& rows) {
  const auto& c = TunnelColumns();
  std::string text = "alpha_deg,re,u,freq_hz,k,CL,CD,CL_spread,CD_spread";
  for (size_t i = 6; i < c.size(); ++i) text += "," + c[i];
  text += ",status,reason\n";
  for (const auto& [index, row] : rows) {
    const auto p = grid.Point(index);
    const auto& v = row.result.values;
    text += FormatNumber(p[0]) + "," + FormatNumber(p[1]) + "," +
            FormatNumber(v[0]) + "," + FormatNumber(p[2]);
    for (size_t i = 1; i < v.size(); ++i) {
      text += ',';
      text += FormatNumber(v[i]);
    }
    std::string reason = row.result.reason;
    for (char& ch : reason) {
      if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
    }
    text += "," + row.result.status + "," + reason + "\n";
  }
  assets::WriteFileAtomically(path, text);
}

}  // namespace

const std::vector<std::string>& TunnelColumns() {
  static const std::vector<std::string> columns = {"u",
                                                   "k",
                                                   "CL",
                                                   "CD",
                                                   "CL_spread",
                                                   "CD_spread",
                                                   "lift_n",
                                                   "drag_n",
                                                   "Cm",
                                                   "power_w",
                                                   "twist_tip_mean_deg",
                                                   "twist_tip_amp_deg",
                                                   "dt",
                                                   "steps"};
  return columns;
}

sweep::Grid TunnelGrid(const TunnelOptions& o, const TunnelModel& model) {
  sweep::Axis alpha = sweep::ParseAxis("alpha_deg", o.alpha_deg, "--alpha-deg");
  for (double a : alpha.values) {
    if (a * kDeg < model.alpha_min() - 1e-12 ||
        a * kDeg > model.alpha_max() + 1e-12) {
      throw ConfigError("--alpha-deg: " + FormatNumber(a) +
                        " deg is outside the sting's range [" +
                        Degrees(model.alpha_min()) + ", " +
                        Degrees(model.alpha_max()) + "] deg (" + model.path() +
                        ", balance alpha_range_deg)");
    }
  }
  sweep::Axis re = sweep::ParseAxis("re", o.re, "--re");
  for (double r : re.values) {
    if (!(r > 0)) {
      throw ConfigError(
          "--re: a Reynolds number must be positive (U = Re nu "
          "/ c), got " +
          FormatNumber(r));
    }
  }
  sweep::Axis f = sweep::ParseAxis("freq_hz", o.freq_hz, "--freq-hz");
  for (double v : f.values) {
    if (v < 0 || v > 1000) {
      throw ConfigError(
          "--freq-hz: a flapping frequency must be in [0, 1000] "
          "Hz (0: wings held still), got " +
          FormatNumber(v));
    }
  }
  return sweep::Grid({alpha, re, f});
}

sweep::PointResult TunnelEvaluator::Evaluate(size_t /*index*/,
                                             const std::vector<double>& p) {
  const TunnelResult r =
      RunTunnelPoint(model_, p[0] * kDeg, p[1], p[2], settings_);
  sweep::PointResult out;
  out.values = {r.u,
                r.k,
                r.cl,
                r.cd,
                r.cl_spread,
                r.cd_spread,
                r.lift,
                r.drag,
                r.cm,
                r.power,
                r.twist_mean_deg,
                r.twist_amp_deg,
                r.dt,
                static_cast<double>(r.steps)};
  if (!r.warning.empty()) {
    out.status = "diverged";
    out.reason = r.warning;
  }
  return out;
}

namespace {

// Everything that changes results, for the journal's fingerprint.
std::string Plan(const TunnelModel& model, const TunnelSettings& settings,
                 const sweep::Grid& grid) {
  std::string plan = "model " + model.sha256() + "\n" + Settings(settings);
  for (const auto& a : grid.axes()) {
    plan.append("\n").append(a.name).append(":");
    for (double v : a.values) plan.append(" ").append(FormatNumber(v));
  }
  for (const auto& c : TunnelColumns()) {
    plan += '\n';
    plan += c;
  }
  return plan;
}

// The test setup, in fits.json and tunnel.json.
nlohmann::json SetupJson(const TunnelModel& model) {
  return {{"file", model.path()},
          {"sha256", model.sha256()},
          {"area_m2", model.area()},
          {"chord_m", model.chord()},
          {"density_kg_m3", model.density()},
          {"viscosity_m2_s", model.viscosity()},
          {"mass_kg", model.mass()},
          {"rest_angle_deg", model.rest_angle() / kDeg}};
}

nlohmann::json Definitions() {
  return {
      {"u", "U = Re nu / c (Table 5.2), c the mean aerodynamic chord"},
      {"k", "k = pi f c / U, the reduced frequency"},
      {"CL", "cycle-averaged lift (normal to the stream, up) / (q S)"},
      {"CD", "cycle-averaged drag (along the stream; < 0 is thrust) / (q S)"},
      {"q", "rho U^2 / 2; S the planform area of the wings"},
      {"model_5_1",
       "C_L = C_L,k k + C_L,k0; C_D = C_D,k k + C_D,k0 per "
       "(alpha, Re); 3sigma = 3 standard errors"}};
}

// The points with status ok, for the fits of (5.1).
std::vector<TestPoint> OkPoints(const sweep::Grid& grid,
                                const std::map<size_t, sweep::GridRow>& rows) {
  std::vector<TestPoint> points;
  for (const auto& [index, row] : rows) {
    if (row.result.status != "ok") continue;
    const auto p = grid.Point(index);
    const auto& v = row.result.values;
    points.push_back({p[0], p[1], v[1], v[2], v[3]});
  }
  return points;
}

void WriteFits(const std::string& path, const nlohmann::json& setup,
               const std::vector<TestPoint>& points) {
  nlohmann::json fits = nlohmann::json::array();
  for (const Fit51& f : FitModel51(points)) fits.push_back(ToJson(f));
  nlohmann::json j = {{"provenance", output::Provenance()},
                      {"model", setup},
                      {"definitions", Definitions()},
                      {"fits", fits}};
  assets::WriteFileAtomically(path, j.dump(2) + "\n");
}

void WriteRunJson(const std::string& path, const sweep::Grid& grid,
                  const nlohmann::json& setup, const TunnelSettings& settings,
                  const std::string& fingerprint,
                  const sweep::GridRunReport& run) {
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : grid.axes()) {
    axes.push_back({{"key", a.name}, {"spec", a.spec}, {"values", a.values}});
  }
  nlohmann::json status = nlohmann::json::object();
  for (const auto& [k, v] : run.status_counts) status[k] = v;
  nlohmann::json t = {{"provenance", output::Provenance()},
                      {"model", setup},
                      {"definitions", Definitions()},
                      {"axes", axes},
                      {"settings", Settings(settings)},
                      {"fingerprint", fingerprint},
                      {"timings",
                       {{"wall_seconds", run.wall_seconds},
                        {"busy_seconds", run.busy_seconds},
                        {"workers", run.workers},
                        {"resumed", run.resumed},
                        {"evaluated", run.evaluated}}},
                      {"status", status}};
  assets::WriteFileAtomically(path, t.dump(2) + "\n");
}

}  // namespace

TunnelReport RunTunnel(const TunnelOptions& o) {
  TunnelModel model(o.model);
  const sweep::Grid grid = TunnelGrid(o, model);
  const std::string fingerprint =
      output::Sha256Hex(Plan(model, o.settings, grid));
  sweep::GridRunOptions run;
  run.out_dir = o.out;
  run.fingerprint = fingerprint;
  run.result_columns = TunnelColumns();
  run.threads = sweep::WorkerThreads(o.threads);
  run.progress = o.progress;
  run.label = "tunnel";
  const TunnelSettings settings = o.settings;
  TunnelReport report;
  report.run = sweep::RunGrid(
      grid,
      [&model, settings] {
        return std::make_unique<TunnelEvaluator>(model, settings);
      },
      run);
  sweep::Journal journal(o.out + "/journal.tsv", fingerprint, TunnelColumns());
  WriteTunnelCsv(o.out + "/tunnel.csv", grid, journal.rows());
  const std::vector<TestPoint> points = OkPoints(grid, journal.rows());
  report.ok = points.size();
  const nlohmann::json setup = SetupJson(model);
  WriteFits(o.out + "/fits.json", setup, points);
  WriteRunJson(o.out + "/tunnel.json", grid, setup, o.settings, fingerprint,
               report.run);
  return report;
}

}  // namespace finwing::tunnel
