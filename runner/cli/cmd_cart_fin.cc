// finwing cart-fin [MODEL] --out DIR [--duration S] [--phase-deg PHI]
// The fin on a cart of Sec. 3.2.3.5 (Fig. 3.11-3.12): MuJoCo with the gait
// servo and the foil plugin against the directly averaged dynamics.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "runner/averaging/cart_fin_run.h"
#include "runner/cli/commands.h"
#include "runner/output/paths.h"
#include "runner/output/plot.h"
#include "runner/output/progress.h"
#include "runner/output/provenance.h"

namespace finwing::cli {
namespace {

struct CartFinOptions {
  std::string model;
  std::string out;
  double duration = 100;
  double phase_deg = std::nan("");
  std::vector<std::string> gait;
  double max_step = 0.002;
  double sample = 0.05;
  int settle_periods = 10;
  bool no_plot = false;
  bool quiet = false;
};

void CartFinCommand(const CartFinOptions& o) {
  const std::string model =
      o.model.empty() ? output::BundledModel("cart_fin.xml") : o.model;
  auto sim = Simulation::Load(model);
  auto servos = sim->plugins().All<GaitServoPlugin>();
  std::map<std::string, std::string> gait = ParsePairs(o.gait, "--gait");
  if (!std::isnan(o.phase_deg)) {
    if (!std::isfinite(o.phase_deg) || std::fabs(o.phase_deg) > 360) {
      throw ConfigError("--phase-deg: expected phi_theta in [-360, 360] deg");
    }
    if (gait.count("phase_deg")) {
      throw ConfigError(
          "--phase-deg: give it or --gait phase_deg=..., not both");
    }
    // y = y0 cos(W t), theta = theta0 cos(W t + phi): the servo's paths are
    // mean - A cos(W t + psi), psi = phi + 180 deg.
    gait["phase_deg"] = "180," + std::to_string(o.phase_deg + 180);
  }
  if (!gait.empty()) {
    if (servos.size() != 1) throw ConfigError(model + ": no gait servo to set");
    servos[0]->SetGait(gait, "--gait/--phase-deg");
  }
  if (!(o.duration > 0) || !std::isfinite(o.duration)) {
    throw ConfigError("--duration: expected > 0 s");
  }
  if (!(o.max_step > 0) || !(o.sample > 0)) {
    throw ConfigError("--max-step and --sample-dt: expected > 0 s");
  }
  if (o.settle_periods < 0) {
    throw ConfigError("--settle: expected a whole number >= 0, got " +
                      std::to_string(o.settle_periods));
  }
  // The comparison is of period means: at least one whole period.
  if (servos.size() == 1 && o.duration < servos[0]->gait().period()) {
    std::ostringstream os;
    os << model << ": --duration " << o.duration
       << " s is shorter than one period of the gait ("
       << servos[0]->gait().period()
       << " s); give --duration >= " << servos[0]->gait().period() << " s";
    throw ConfigError(os.str());
  }
  averaging::CartFinSettings settings;
  settings.duration = o.duration;
  settings.max_step = o.max_step;
  settings.sample = o.sample;
  assets::OutputFolder folder(o.out);  // removed again if the run fails
  averaging::CartFinResult r;
  {
    output::ProgressBar progress("cart-fin", 1, "run", !o.quiet);
    r = averaging::RunCartFin(*sim, settings);
    progress.Finish();
  }
  if (r.period_start.empty()) {
    throw ConfigError(model + ": no complete period in --duration " +
                      std::to_string(o.duration) + " s");
  }
  const mjModel* m = sim->model();
  const int xq =
      m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, settings.cart.c_str())];
  const int xv =
      m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, settings.cart.c_str())];
  auto write = [&](const std::string& path, size_t rows, auto t, auto x,
                   auto v) {
    assets::OutputFile f(path);
    f.stream() << "t,x,xdot\n";
    f.stream().precision(10);
    for (size_t k = 0; k < rows; ++k) {
      f.stream() << t(k) << "," << x(k) << "," << v(k) << "\n";
    }
    f.Commit();
  };
  write(
      o.out + "/cart_fin_actual.csv", r.actual.t.size(),
      [&](size_t k) { return r.actual.t[k]; },
      [&](size_t k) { return r.actual.q[k][xq]; },
      [&](size_t k) { return r.actual.qd[k][xv]; });
  write(
      o.out + "/cart_fin_averaged.csv", r.averaged.t.size(),
      [&](size_t k) { return r.averaged.t[k]; },
      [&](size_t k) { return r.averaged.x[k]; },
      [&](size_t k) { return r.averaged.v[k]; });
  {
    assets::OutputFile f(o.out + "/cart_fin_periods.csv");
    f.stream()
        << "period_start,mean_xdot_actual,mean_xdot_averaged,difference\n";
    f.stream().precision(10);
    for (size_t k = 0; k < r.period_start.size(); ++k) {
      f.stream() << r.period_start[k] << "," << r.mean_speed_actual[k] << ","
                 << r.mean_speed_averaged[k] << ","
                 << r.mean_speed_actual[k] - r.mean_speed_averaged[k] << "\n";
    }
    f.Commit();
  }
  // The late periods, after `settle_periods` relaxation times.
  double late_max = 0;
  int late = 0;
  for (size_t k = 0; k < r.period_start.size(); ++k) {
    if (r.period_start[k] >= o.settle_periods * r.relaxation_time) {
      late_max = std::max(late_max, std::fabs(r.mean_speed_actual[k] -
                                              r.mean_speed_averaged[k]));
      ++late;
    }
  }
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"file", model},
                {"sha256", output::Sha256Hex(assets::ReadFile(model))}};
  j["gait"] = servos[0]->gait().ToString(servos[0]->layout());
  j["mass"] = r.cart.mass;
  j["mass_coupling"] = r.coupling;
  j["v_inf"] = {r.cart.v_inf.x(), r.cart.v_inf.y(), r.cart.v_inf.z()};
  j["period"] = r.period;
  j["timestep"] = sim->timestep();
  j["duration"] = o.duration;
  j["averaged"] = {{"static_force", r.static_force},
                   {"terminal_speed", r.terminal_speed},
                   {"relaxation_time", r.relaxation_time}};
  j["comparison"] = {
      {"final_period_mean_speed_actual", r.mean_speed_actual.back()},
      {"final_period_mean_speed_averaged", r.mean_speed_averaged.back()},
      {"late_from", o.settle_periods * r.relaxation_time},
      {"late_periods", late},
      {"late_max_abs_difference", late_max}};
  assets::WriteFileAtomically(o.out + "/cart_fin.json", j.dump(2) + "\n");
  std::printf(
      "%s: m = %g kg, T = %g s, averaged F(0) = %.6g N, terminal speed %.6g "
      "m/s, relaxation time %.4g s\n  final period mean speed: actual %.6g, "
      "averaged %.6g m/s; after %.4g s the period means differ by at most "
      "%.3g m/s\n",
      model.c_str(), r.cart.mass, r.period, r.static_force, r.terminal_speed,
      r.relaxation_time, r.mean_speed_actual.back(),
      r.mean_speed_averaged.back(), o.settle_periods * r.relaxation_time,
      late_max);
  if (!o.no_plot) {
    output::RunPlot("cart_fin.py", {o.out + "/cart_fin_actual.csv",
                                    o.out + "/cart_fin_averaged.csv",
                                    o.out + "/fig_cart_fin.png"});
  }
  folder.Keep();
  std::cout << "wrote " << o.out
            << "/cart_fin.json, cart_fin_actual.csv, cart_fin_averaged.csv, "
               "cart_fin_periods.csv"
            << (o.no_plot ? "" : ", fig_cart_fin.png") << "\n";
}

}  // namespace

void AddCartFinCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("cart-fin",
                         "The fin on a cart (Sec. 3.2.3.5, Fig. 3.12): MuJoCo "
                         "against the averaged dynamics");
  auto o = std::make_shared<CartFinOptions>();
  cmd->add_option("model", o->model, "MJCF model (bundled cart_fin.xml)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--duration", o->duration, "Simulated time [s] (100)");
  cmd->add_option("--phase-deg", o->phase_deg,
                  "phi_theta [deg] of theta = theta0 cos(W t + phi) (model's)");
  cmd->add_option("--gait", o->gait, "Gait keys key=value for the servo")
      ->expected(1, -1);
  cmd->add_option("--max-step", o->max_step,
                  "Largest time step [s] (0.002; it divides the period)");
  cmd->add_option("--sample-dt", o->sample, "Time-series interval [s] (0.05)");
  cmd->add_option("--settle", o->settle_periods,
                  "Compare period means after this many relaxation times (10)");
  cmd->add_flag("--no-plot", o->no_plot, "Do not draw the PNG figure");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { CartFinCommand(*o); });
}

}  // namespace finwing::cli
