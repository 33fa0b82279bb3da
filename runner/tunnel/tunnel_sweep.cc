#include "runner/tunnel/tunnel_sweep.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <thread>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "runner/output/provenance.h"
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

void CheckSettings(const TunnelSettings& s) {
  if (s.settle_periods < 0 || s.settle_periods > 1000) {
    throw ConfigError(
        "--settle-periods: expected a whole number in [0, "
        "1000], got " +
        std::to_string(s.settle_periods));
  }
  if (s.periods < 1 || s.periods > 1000) {
    throw ConfigError("--periods: expected a whole number in [1, 1000], got " +
                      std::to_string(s.periods));
  }
  if (s.min_steps < 8 || s.min_steps > 1000000) {
    throw ConfigError(
        "--steps-per-period: expected a whole number in [8, "
        "1000000], got " +
        std::to_string(s.min_steps));
  }
  if (!(s.hold_period > 0) || !std::isfinite(s.hold_period)) {
    throw ConfigError("--hold-period: expected a positive time in s, got " +
                      FormatNumber(s.hold_period));
  }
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

TunnelReport RunTunnel(const TunnelOptions& o) {
  CheckSettings(o.settings);
  if (o.threads < 0) {
    throw ConfigError(
        "--threads: expected a whole number >= 1 (0: all "
        "cores), got " +
        std::to_string(o.threads));
  }
  if (o.out.empty()) throw ConfigError("--out: a folder is required");
  TunnelModel model(o.model);
  const sweep::Grid grid = TunnelGrid(o, model);
  model.Prepare(grid.axes()[1].values);
  std::string plan = "model " + model.sha256() + "\n" + Settings(o.settings);
  for (const auto& a : grid.axes()) {
    plan += "\n" + a.name + ":";
    for (double v : a.values) plan += " " + FormatNumber(v);
  }
  for (const auto& c : TunnelColumns()) {
    plan += '\n';
    plan += c;
  }
  const std::string fingerprint = output::Sha256Hex(plan);
  sweep::GridRunOptions run;
  run.out_dir = o.out;
  run.fingerprint = fingerprint;
  run.result_columns = TunnelColumns();
  run.threads =
      o.threads > 0
          ? o.threads
          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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
  const auto& rows = journal.rows();
  WriteTunnelCsv(o.out + "/tunnel.csv", grid, rows);
  std::vector<TestPoint> points;
  for (const auto& [index, row] : rows) {
    if (row.result.status != "ok") continue;
    ++report.ok;
    const auto p = grid.Point(index);
    const auto& v = row.result.values;
    points.push_back({p[0], p[1], v[1], v[2], v[3]});
  }
  nlohmann::json fits = nlohmann::json::array();
  for (const Fit51& f : FitModel51(points)) fits.push_back(ToJson(f));
  nlohmann::json setup = {{"file", model.path()},
                          {"sha256", model.sha256()},
                          {"area_m2", model.area()},
                          {"chord_m", model.chord()},
                          {"density_kg_m3", model.density()},
                          {"viscosity_m2_s", model.viscosity()},
                          {"mass_kg", model.mass()},
                          {"rest_angle_deg", model.rest_angle() / kDeg}};
  nlohmann::json definitions = {
      {"u", "U = Re nu / c (Table 5.2), c the mean aerodynamic chord"},
      {"k", "k = pi f c / U, the reduced frequency"},
      {"CL", "cycle-averaged lift (normal to the stream, up) / (q S)"},
      {"CD", "cycle-averaged drag (along the stream; < 0 is thrust) / (q S)"},
      {"q", "rho U^2 / 2; S the planform area of the wings"},
      {"model_5_1",
       "C_L = C_L,k k + C_L,k0; C_D = C_D,k k + C_D,k0 per "
       "(alpha, Re); 3sigma = 3 standard errors"}};
  nlohmann::json j = {{"provenance", output::Provenance()},
                      {"model", setup},
                      {"definitions", definitions},
                      {"fits", fits}};
  assets::WriteFileAtomically(o.out + "/fits.json", j.dump(2) + "\n");
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : grid.axes()) {
    axes.push_back({{"key", a.name}, {"spec", a.spec}, {"values", a.values}});
  }
  nlohmann::json status = nlohmann::json::object();
  for (const auto& [k, v] : report.run.status_counts) status[k] = v;
  nlohmann::json t = {{"provenance", output::Provenance()},
                      {"model", setup},
                      {"definitions", definitions},
                      {"axes", axes},
                      {"settings", Settings(o.settings)},
                      {"fingerprint", fingerprint},
                      {"timings",
                       {{"wall_seconds", report.run.wall_seconds},
                        {"busy_seconds", report.run.busy_seconds},
                        {"workers", report.run.workers},
                        {"resumed", report.run.resumed},
                        {"evaluated", report.run.evaluated}}},
                      {"status", status}};
  assets::WriteFileAtomically(o.out + "/tunnel.json", t.dump(2) + "\n");
  return report;
}

}  // namespace finwing::tunnel
