#include "runner/tunnel/tunnel_sweep.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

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

std::string ReynoldsRange() {
  return "[" + FormatNumber(kMinReynolds) + ", " + FormatNumber(kMaxReynolds) +
         "]";
}

std::string Settings(const TunnelSettings& s) {
  return "settle_periods=" + std::to_string(s.settle_periods) +
         " periods=" + std::to_string(s.periods) +
         " min_steps=" + std::to_string(s.min_steps) +
         " hold_period=" + FormatNumber(s.hold_period);
}

// The result columns of a point, by name, in order.
using TunnelField = std::pair<std::string, double (*)(const TunnelResult&)>;

const std::vector<TunnelField>& TunnelFields() {
  static const std::vector<TunnelField> fields = {
      {"u", [](const TunnelResult& r) { return r.u; }},
      {"k", [](const TunnelResult& r) { return r.k; }},
      {"CL", [](const TunnelResult& r) { return r.cl; }},
      {"CD", [](const TunnelResult& r) { return r.cd; }},
      {"CL_spread", [](const TunnelResult& r) { return r.cl_spread; }},
      {"CD_spread", [](const TunnelResult& r) { return r.cd_spread; }},
      {"lift_n", [](const TunnelResult& r) { return r.lift; }},
      {"drag_n", [](const TunnelResult& r) { return r.drag; }},
      {"Cm", [](const TunnelResult& r) { return r.cm; }},
      {"power_w", [](const TunnelResult& r) { return r.power; }},
      {"twist_tip_mean_deg",
       [](const TunnelResult& r) { return r.twist_mean_deg; }},
      {"twist_tip_amp_deg",
       [](const TunnelResult& r) { return r.twist_amp_deg; }},
      {"dt", [](const TunnelResult& r) { return r.dt; }},
      {"steps",
       [](const TunnelResult& r) { return static_cast<double>(r.steps); }}};
  return fields;
}

// The value of result column `name` in a journal row.
double Value(const sweep::GridRow& row, const std::string& name) {
  const auto& c = TunnelColumns();
  return row.result.values[std::find(c.begin(), c.end(), name) - c.begin()];
}

}  // namespace

const std::vector<std::string>& TunnelColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> names;
    for (const auto& [name, value] : TunnelFields()) names.push_back(name);
    return names;
  }();
  return columns;
}

const RequestKeys<TunnelOptions>& TunnelKeys() {
  using O = TunnelOptions;
  static const RequestKeys<O> keys = [] {
    RequestKeys<O> k("tunnel");
    k.Text(
         "model", [](O& o) -> std::string& { return o.model; },
         "Ornithopter model (MJCF with a finwing.balance)", true, true)
        .Text(
            "alpha_deg", [](O& o) -> std::string& { return o.alpha_deg; },
            "Angles of attack [deg]: start:stop:count or a list")
        .Text(
            "re", [](O& o) -> std::string& { return o.re; },
            "Reynolds numbers U c / nu (Table 5.2), each in " + ReynoldsRange())
        .Text(
            "freq_hz", [](O& o) -> std::string& { return o.freq_hz; },
            "Flapping frequencies [Hz], each in [0, 1000]; 0: held still")
        .Text(
            "out", [](O& o) -> std::string& { return o.out; }, "Output folder",
            true)
        .Whole(
            "threads", [](O& o) -> int& { return o.threads; }, 0, 4096,
            "Worker threads (0: all cores)")
        .Whole(
            "settle_periods",
            [](O& o) -> int& { return o.settings.settle_periods; }, 0, 1000,
            "Periods discarded as transient")
        .Whole(
            "periods", [](O& o) -> int& { return o.settings.periods; }, 1, 1000,
            "Periods averaged")
        .Whole(
            "steps_per_period",
            [](O& o) -> int& { return o.settings.min_steps; }, 8, 1000000,
            "Time steps per flapping period at least")
        .Number(
            "hold_period",
            [](O& o) -> double& { return o.settings.hold_period; }, "s",
            Range::Positive(), "Averaging window length at f = 0");
    return k;
  }();
  return keys;
}

sweep::Grid TunnelGrid(const TunnelOptions& o, const TunnelModel& model) {
  sweep::Axis alpha =
      sweep::ParseAxis("alpha_deg", o.alpha_deg, "tunnel: key 'alpha_deg'");
  for (double a : alpha.values) {
    if (a * kDeg < model.alpha_min() - 1e-12 ||
        a * kDeg > model.alpha_max() + 1e-12) {
      throw ConfigError("tunnel: key 'alpha_deg': " + FormatNumber(a) +
                        " deg is outside the sting's range [" +
                        Degrees(model.alpha_min()) + ", " +
                        Degrees(model.alpha_max()) + "] deg (" + model.path() +
                        ", balance alpha_range_deg)");
    }
  }
  sweep::Axis re = sweep::ParseAxis("re", o.re, "tunnel: key 're'");
  for (double r : re.values) {
    if (!(r >= kMinReynolds && r <= kMaxReynolds)) {
      throw ConfigError("tunnel: key 're': a Reynolds number must be in " +
                        ReynoldsRange() + " (U = Re nu / c), got " +
                        FormatNumber(r));
    }
  }
  sweep::Axis f =
      sweep::ParseAxis("freq_hz", o.freq_hz, "tunnel: key 'freq_hz'");
  for (double v : f.values) {
    if (v < 0 || v > 1000) {
      throw ConfigError(
          "tunnel: key 'freq_hz': a flapping frequency must be in [0, 1000] "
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
  for (const auto& [name, value] : TunnelFields()) {
    out.values.push_back(value(r));
  }
  if (!r.warning.empty()) {
    out.status = "diverged";
    out.reason = r.warning;
    return out;
  }
  const auto& columns = TunnelColumns();
  for (size_t i = 0; i < out.values.size(); ++i) {
    // The twist is NaN by definition on rigid wings.
    const bool rigid_twist =
        std::isnan(out.values[i]) && columns[i].starts_with("twist");
    if (std::isfinite(out.values[i]) || rigid_twist) continue;
    out.status = "nonphysical";
    out.reason = columns[i] + " = " + FormatNumber(out.values[i]);
    return out;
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

// tunnel.csv: the axes and the results by name, freq_hz beside the speed.
void WriteTunnelCsv(const std::string& path, const sweep::Grid& grid,
                    const std::map<size_t, sweep::GridRow>& rows) {
  std::vector<std::string> columns = {"alpha_deg", "re"};
  for (const auto& c : TunnelColumns()) {
    columns.push_back(c);
    if (c == "u") columns.emplace_back("freq_hz");
  }
  std::string text;
  for (const auto& c : columns) text += c + ",";
  text += "status,reason\n";
  for (const auto& [index, row] : rows) {
    const auto p = grid.Point(index);
    const std::map<std::string, double> axes = {
        {"alpha_deg", p[0]}, {"re", p[1]}, {"freq_hz", p[2]}};
    for (const auto& c : columns) {
      const auto axis = axes.find(c);
      text += FormatNumber(axis != axes.end() ? axis->second : Value(row, c));
      text += ',';
    }
    std::string reason = row.result.reason;
    for (char& ch : reason) {
      if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
    }
    text += row.result.status + "," + reason + "\n";
  }
  assets::WriteFileAtomically(path, text);
}

// The points with status ok, for the fits of (5.1).
std::vector<TestPoint> OkPoints(const sweep::Grid& grid,
                                const std::map<size_t, sweep::GridRow>& rows) {
  std::vector<TestPoint> points;
  for (const auto& [index, row] : rows) {
    if (row.result.status != "ok") continue;
    const auto p = grid.Point(index);
    points.push_back(
        {p[0], p[1], Value(row, "k"), Value(row, "CL"), Value(row, "CD")});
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
  TunnelKeys().Check(o);
  TunnelModel model(o.model);
  const sweep::Grid grid = TunnelGrid(o, model);
  const std::string fingerprint =
      output::Sha256Hex(Plan(model, o.settings, grid));
  sweep::GridRunOptions run;
  run.out_dir = o.out;
  run.out_is_temporary = o.out_is_temporary;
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
