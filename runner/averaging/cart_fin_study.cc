#include "runner/averaging/cart_fin_study.h"

#include <algorithm>
#include <map>
#include <memory>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "runner/averaging/cart_fin_run.h"
#include "runner/output/paths.h"
#include "runner/output/plot.h"
#include "runner/output/progress.h"
#include "runner/output/provenance.h"

namespace finwing::averaging {
namespace {

// The servo's gait keys from --gait and --phase-deg.
std::map<std::string, std::string> GaitKeys(const CartFinStudySettings& s) {
  std::map<std::string, std::string> gait = ParsePairs(s.gait, "--gait");
  if (std::isnan(s.phase_deg)) return gait;
  if (gait.count("phase_deg")) {
    throw ConfigError("--phase-deg: give it or --gait phase_deg=..., not both");
  }
  // y = y0 cos(W t), theta = theta0 cos(W t + phi): the servo's paths are
  // mean - A cos(W t + psi), psi = phi + 180 deg.
  gait["phase_deg"] = "180," + std::to_string(s.phase_deg + 180);
  return gait;
}

// The model with the settings' gait; the comparison is of period means, so
// the run must hold at least one whole period.
std::unique_ptr<Simulation> LoadModel(const CartFinStudySettings& s,
                                      const std::string& model) {
  auto sim = Simulation::Load(model);
  auto servos = sim->plugins().All<GaitServoPlugin>();
  const std::map<std::string, std::string> gait = GaitKeys(s);
  if (!gait.empty()) {
    if (servos.size() != 1) throw ConfigError(model + ": no gait servo to set");
    servos[0]->SetGait(gait, "--gait/--phase-deg");
  }
  if (servos.size() == 1 && s.duration < servos[0]->gait().period()) {
    std::ostringstream os;
    os << model << ": --duration " << s.duration
       << " s is shorter than one period of the gait ("
       << servos[0]->gait().period()
       << " s); give --duration >= " << servos[0]->gait().period() << " s";
    throw ConfigError(os.str());
  }
  return sim;
}

template <class T, class X, class V>
void WriteSeriesCsv(const std::string& path, size_t rows, T t, X x, V v) {
  assets::OutputFile f(path);
  f.stream() << "t,x,xdot\n";
  f.stream().precision(10);
  for (size_t k = 0; k < rows; ++k) {
    f.stream() << t(k) << "," << x(k) << "," << v(k) << "\n";
  }
  f.Commit();
}

// The cart's samples, actual and averaged, and the period means.
void WriteCsvFiles(const std::string& out, const Simulation& sim,
                   const std::string& cart, const CartFinResult& r) {
  const mjModel* m = sim.model();
  const int joint = mj_name2id(m, mjOBJ_JOINT, cart.c_str());
  const int xq = m->jnt_qposadr[joint], xv = m->jnt_dofadr[joint];
  WriteSeriesCsv(
      out + "/cart_fin_actual.csv", r.actual.t.size(),
      [&](size_t k) { return r.actual.t[k]; },
      [&](size_t k) { return r.actual.q[k][xq]; },
      [&](size_t k) { return r.actual.qd[k][xv]; });
  WriteSeriesCsv(
      out + "/cart_fin_averaged.csv", r.averaged.t.size(),
      [&](size_t k) { return r.averaged.t[k]; },
      [&](size_t k) { return r.averaged.x[k]; },
      [&](size_t k) { return r.averaged.v[k]; });
  assets::OutputFile f(out + "/cart_fin_periods.csv");
  f.stream() << "period_start,mean_xdot_actual,mean_xdot_averaged,difference\n";
  f.stream().precision(10);
  for (size_t k = 0; k < r.period_start.size(); ++k) {
    f.stream() << r.period_start[k] << "," << r.mean_speed_actual[k] << ","
               << r.mean_speed_averaged[k] << ","
               << r.mean_speed_actual[k] - r.mean_speed_averaged[k] << "\n";
  }
  f.Commit();
}

// The periods that start after `from` [s]: their count and the largest
// difference of the period means.
struct LateComparison {
  double from = 0, max_difference = 0;
  int periods = 0;
};

LateComparison CompareLatePeriods(const CartFinResult& r, double from) {
  LateComparison late;
  late.from = from;
  for (size_t k = 0; k < r.period_start.size(); ++k) {
    if (r.period_start[k] >= from) {
      late.max_difference = std::max(
          late.max_difference,
          std::fabs(r.mean_speed_actual[k] - r.mean_speed_averaged[k]));
      ++late.periods;
    }
  }
  return late;
}

nlohmann::json StudyJson(const std::string& model, const Simulation& sim,
                         double duration, const CartFinResult& r,
                         const LateComparison& late) {
  const GaitServoPlugin* servo = sim.plugins().All<GaitServoPlugin>()[0];
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"file", model},
                {"sha256", output::Sha256Hex(assets::ReadFile(model))}};
  j["gait"] = servo->gait().ToString(servo->layout());
  j["mass"] = r.cart.mass;
  j["mass_coupling"] = r.coupling;
  j["v_inf"] = {r.cart.v_inf.x(), r.cart.v_inf.y(), r.cart.v_inf.z()};
  j["period"] = r.period;
  j["timestep"] = sim.timestep();
  j["duration"] = duration;
  j["averaged"] = {{"static_force", r.static_force},
                   {"terminal_speed", r.terminal_speed},
                   {"relaxation_time", r.relaxation_time}};
  j["comparison"] = {
      {"final_period_mean_speed_actual", r.mean_speed_actual.back()},
      {"final_period_mean_speed_averaged", r.mean_speed_averaged.back()},
      {"late_from", late.from},
      {"late_periods", late.periods},
      {"late_max_abs_difference", late.max_difference}};
  return j;
}

}  // namespace

void RunCartFinStudy(const CartFinStudySettings& settings,
                     const Printer& print) {
  const std::string model = settings.model.empty()
                                ? output::BundledModel("cart_fin.xml")
                                : settings.model;
  auto sim = LoadModel(settings, model);
  CartFinSettings run;
  run.duration = settings.duration;
  run.max_step = settings.max_step;
  run.sample = settings.sample;
  assets::OutputFolder folder(settings.out);  // removed again on failure
  CartFinResult r;
  {
    output::ProgressBar progress("cart-fin", 1, "run", settings.progress);
    r = RunCartFin(*sim, run);
    progress.Finish();
  }
  if (r.period_start.empty()) {
    throw ConfigError(model + ": no complete period in --duration " +
                      std::to_string(settings.duration) + " s");
  }
  WriteCsvFiles(settings.out, *sim, run.cart, r);
  const LateComparison late =
      CompareLatePeriods(r, settings.settle_periods * r.relaxation_time);
  const nlohmann::json j = StudyJson(model, *sim, settings.duration, r, late);
  assets::WriteFileAtomically(settings.out + "/cart_fin.json",
                              j.dump(2) + "\n");
  print(Printf(
      "%s: m = %g kg, T = %g s, averaged F(0) = %.6g N, terminal speed %.6g "
      "m/s, relaxation time %.4g s\n  final period mean speed: actual %.6g, "
      "averaged %.6g m/s; after %.4g s the period means differ by at most "
      "%.3g m/s\n",
      model.c_str(), r.cart.mass, r.period, r.static_force, r.terminal_speed,
      r.relaxation_time, r.mean_speed_actual.back(),
      r.mean_speed_averaged.back(), late.from, late.max_difference));
  if (settings.plot) {
    output::RunPlot("cart_fin.py", {settings.out + "/cart_fin_actual.csv",
                                    settings.out + "/cart_fin_averaged.csv",
                                    settings.out + "/fig_cart_fin.png"});
  }
  folder.Keep();
}

}  // namespace finwing::averaging
