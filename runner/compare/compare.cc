#include "runner/compare/compare.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <sstream>

#include "assets/interrupt.h"
#include "assets/output_file.h"
#include "models/generator/fish_generator.h"
#include "plugins/added_mass/added_mass_plugin.h"
#include "plugins/downwash/downwash_plugin.h"

namespace finwing::compare {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int Column(const run::TimeSeries& series, const std::string& name) {
  const auto it = std::find(series.columns.begin(), series.columns.end(), name);
  if (it == series.columns.end()) {
    throw std::logic_error("compare: no column '" + name + "' in the series");
  }
  return static_cast<int>(it - series.columns.begin());
}

// q in the dissertation's coordinates (x, y, theta_b, phi_1..phi_2L) at row
// r of a plugin run's series (its phi_ columns are body-relative already).
Eigen::VectorXd SeriesQ(const run::TimeSeries& s, const fish::Morphology& m,
                        size_t r) {
  const size_t nc = s.columns.size();
  Eigen::VectorXd q(3 + 2 * m.links);
  q[0] = s.values[r * nc + Column(s, "x")];
  q[1] = s.values[r * nc + Column(s, "y")];
  q[2] = s.values[r * nc + Column(s, "theta")];
  for (int i = 0; i < m.links; ++i) {
    q[3 + 2 * i] = s.values[r * nc + Column(s, "phi_" + fish::PeduncleName(i))];
    q[4 + 2 * i] = s.values[r * nc + Column(s, "phi_" + fish::FinName(i))];
  }
  return q;
}

run::RunSettings PluginSettings(const CompareSettings& o) {
  run::RunSettings r;
  r.duration = o.duration;
  r.average_from = o.average_from;
  r.initial_speed = o.initial_speed;
  r.gait = o.gait;
  r.timestep = o.timestep;
  r.record = true;
  r.interruptible = o.interruptible;
  return r;
}

// Stops the analytic model's run at an observation time once a signal has
// come (CompareSettings::interruptible).
void StopAnalyticIfInterrupted(double t, double duration) {
  if (const int signal = assets::InterruptSignal()) {
    std::ostringstream os;
    os << "the analytic model: " << assets::SignalName(signal)
       << " at t = " << t << " s of " << duration << " s";
    throw assets::Interrupted(os.str(), signal);
  }
}

std::vector<double> Times(const run::TimeSeries& s) {
  std::vector<double> t;
  for (size_t r = 0; r < s.rows(); ++r)
    t.push_back(s.values[r * s.columns.size()]);
  return t;
}

struct Errors {
  double position_bl = 0;
  double heading = 0;
};

Errors TrajectoryErrors(const run::TimeSeries& s, const fish::Morphology& m,
                        const analytic::AnalyticResult& a) {
  Errors e;
  const size_t rows = std::min(s.rows(), a.samples.size());
  for (size_t r = 0; r < rows; ++r) {
    const Eigen::VectorXd q = SeriesQ(s, m, r);
    const Eigen::VectorXd& qa = a.samples[r].q;
    e.position_bl =
        std::max(e.position_bl, (q.head<2>() - qa.head<2>()).norm() / m.l0);
    e.heading = std::max(e.heading, std::fabs(q[2] - qa[2]));
  }
  return e;
}

double RelErr(double value, double reference) {
  return std::fabs(value - reference) / std::fabs(reference);
}

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

std::string Fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

std::string Sci(double v) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << v;
  return os.str();
}

// Refines each model once to tell which one drifts: the analytic model at
// 100 times tighter tolerances, the plugin model at half its time step(s).
std::string Diagnose(FishSource& fish, const CompareSettings& o,
                     const CompareResult& base,
                     const analytic::AnalyticFish& model,
                     const analytic::AnalyticSettings& as) {
  analytic::AnalyticSettings fine = as;
  fine.rtol /= 100;
  fine.atol /= 100;
  const analytic::AnalyticResult a2 = model.Run(fine);
  auto sim2 = Simulation::FromModel(fish.sim->model(), fish.sim->source());
  run::RunSettings ps = PluginSettings(o);
  if (ps.timestep) {
    *ps.timestep /= 2;
  } else {
    ps.timestep_policy.divisor *= 2;
  }
  run::GaitRun run2(*sim2, ps);
  const run::RunSummary p2 = run2.Run();
  const double da = RelErr(a2.mean_speed, base.analytic.mean_speed);
  const double dp = RelErr(p2.mean_speed, base.plugin.mean_speed);
  // Each refined run against the other model's base run.
  const double p2_vs_a = RelErr(p2.mean_speed, base.analytic.mean_speed);
  const std::string figures =
      "halving the plugin time step moves its mean speed by " +
      Fixed(100 * dp, 3) + " % (now " + Fixed(100 * p2_vs_a, 3) +
      " % from the analytic), 100x tighter analytic tolerances by " +
      Fixed(100 * da, 3) + " %";
  const std::string head = "disagree (" + MissedCriteria(base) + "): ";
  if (dp > 3 * da && dp > 0.1 * base.mean_speed_rel_err) {
    return head + "the plugin model drifts (" + figures + ")";
  }
  if (da > 3 * dp && da > 0.1 * base.mean_speed_rel_err) {
    return head + "the analytic model drifts (" + figures + ")";
  }
  return head + "neither model moves when refined (" + figures +
         "); the physics differ, mass matrix rel. error " +
         Sci(base.mass_matrix_max_rel_err);
}

void RunReference(const FishSource& fish, const CompareSettings& o,
                  const std::string& gait, CompareResult* out) {
  auto sim = Simulation::FromXml(EllipsoidReferenceXml(fish.morphology, gait),
                                 fish.label + " (mujoco-ellipsoid reference)");
  run::RunSettings ps = PluginSettings(o);
  ps.gait.clear();  // the reference model carries the gait in its servo
  run::GaitRun run(*sim, ps);
  const run::RunSummary s = run.Run();
  ReferenceResult ref;
  ref.name = o.reference;
  ref.mean_speed = s.mean_speed;
  ref.mean_speed_rel_err = RelErr(s.mean_speed, out->analytic.mean_speed);
  ref.wall_seconds = s.wall_seconds;
  const run::TimeSeries& series = run.series();
  const size_t rows = std::min(series.rows(), out->rows.size());
  for (size_t r = 0; r < rows; ++r) {
    const Eigen::VectorXd q = SeriesQ(series, fish.morphology, r);
    TrajectoryRow& row = out->rows[r];
    row.reference = q.head<3>();
    ref.max_position_err_bl = std::max(
        ref.max_position_err_bl,
        (q.head<2>() - row.analytic.head<2>()).norm() / fish.morphology.l0);
    ref.max_heading_err_rad =
        std::max(ref.max_heading_err_rad, std::fabs(q[2] - row.analytic[2]));
  }
  out->reference = ref;
}

// The plugin model must make the choices the morphology states (downwash
// strength, added-mass form, docs/physics.md): an MJCF whose plugin
// configuration was edited apart from its finwing:morphology text would
// compare two different models.
void CheckSameChoices(Simulation& sim, const fish::Morphology& m,
                      const std::string& label) {
  const auto am = sim.plugins().All<AddedMassPlugin>();
  const auto dw = sim.plugins().All<DownwashPlugin>();
  auto fail = [&](const std::string& key, const std::string& what) {
    throw ConfigError(label + ": the morphology says " + key + " but " + what +
                      "; regenerate the model with `finwing model fish`");
  };
  if (m.added_mass != !am.empty()) {
    fail(std::string("added_mass=") + (m.added_mass ? "true" : "false"),
         "the model has " + std::to_string(am.size()) + " added_mass plugins");
  }
  if (m.downwash != !dw.empty()) {
    fail(std::string("downwash=") + (m.downwash ? "true" : "false"),
         "the model has " + std::to_string(dw.size()) + " downwash plugins");
  }
  const bool plate = m.added_mass_form == "flat_plate";
  for (const auto* p : am) {
    if ((p->form() == laws::AddedMassForm::kFlatPlate) != plate) {
      fail("added_mass_form=" + m.added_mass_form,
           "its added_mass plugin uses the other form");
    }
  }
  const bool eq331 = m.downwash_form == "eq331";
  for (const auto* p : dw) {
    if ((p->form() == laws::DownwashForm::kEquation331) != eq331) {
      fail("downwash_form=" + m.downwash_form,
           "its downwash plugin uses the other form");
    }
  }
}

}  // namespace

double Tolerances::PositionBl(double distance_bl) {
  return std::max(kPositionFloorBl, kPositionPerDistance * distance_bl);
}

std::string Tolerances::Describe() {
  return "mean speed within " + Fixed(100 * kMeanSpeedRel, 1) +
         " %, heading within " + Fixed(kHeadingRad, 2) +
         " rad, nose within max(" + Fixed(kPositionFloorBl, 2) + " l0, " +
         Sci(kPositionPerDistance) + " x the distance swum)";
}

Acceptance Judge(double mean_speed_rel_err, double max_position_err_bl,
                 double max_heading_err_rad, double distance_swum_bl) {
  Acceptance a;
  a.distance_swum_bl = distance_swum_bl;
  a.position_tolerance_bl = Tolerances::PositionBl(distance_swum_bl);
  a.mean_speed = mean_speed_rel_err < Tolerances::kMeanSpeedRel;
  a.position = max_position_err_bl < a.position_tolerance_bl;
  a.heading = max_heading_err_rad < Tolerances::kHeadingRad;
  return a;
}

std::string MissedCriteria(const CompareResult& r) {
  const Acceptance& a = r.acceptance;
  std::string missed;
  auto add = [&missed](const std::string& text) {
    missed += (missed.empty() ? "" : "; ") + text;
  };
  if (!a.mean_speed) {
    add("mean speed " + Sci(r.mean_speed_rel_err) + " > " +
        Sci(Tolerances::kMeanSpeedRel) + " relative");
  }
  if (!a.heading) {
    add("heading " + Sci(r.max_heading_err_rad) + " > " +
        Sci(Tolerances::kHeadingRad) + " rad");
  }
  if (!a.position) {
    add("nose " + Sci(r.max_position_err_bl) + " > " +
        Sci(a.position_tolerance_bl) + " l0");
  }
  return missed;
}

FishSource GeneratedFish(const fish::Morphology& morphology,
                         const std::string& label) {
  FishSource f;
  f.label = label;
  f.morphology = morphology;
  fish::FishModelOptions options;
  options.name = "compare";
  f.model_xml = fish::FishMjcf(f.morphology, options);
  f.sim = Simulation::FromXml(f.model_xml, label);
  CheckSameChoices(*f.sim, f.morphology, label);
  return f;
}

FishSource LoadFish(const std::string& arg) {
  FishSource f;
  f.label = arg;
  if (EndsWith(arg, ".xml")) {
    f.model_xml = assets::ReadFile(arg);
    f.sim = Simulation::Load(arg);
    auto m = run::ModelMorphology(f.sim->model(), arg);
    if (!m) {
      throw ConfigError(arg +
                        ": no <text name=\"finwing:morphology\">; compare "
                        "needs a fish made by `finwing model fish`");
    }
    f.morphology = *m;
    CheckSameChoices(*f.sim, f.morphology, arg);
    return f;
  }
  std::optional<fish::Morphology> m;
  if (EndsWith(arg, ".toml")) {
    m = fish::LoadMorphologyFile(arg);
  } else {
    m = fish::Preset(arg);
  }
  if (!m) {
    throw ConfigError(
        "MODEL_OR_MORPHOLOGY '" + arg +
        "': expected an MJCF file (.xml) made by `finwing model fish`, a "
        "morphology file (.toml) or a preset (" +
        fish::PresetList() + ")");
  }
  return GeneratedFish(*m, arg);
}

double MassMatrixRelError(Simulation& sim, const fish::Morphology& morph,
                          const Eigen::VectorXd& q) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const int n = 3 + 2 * morph.links;
  // Joint of each dissertation coordinate and q_mj = T q_dis with
  // T = blockdiag(I3, D), D the difference matrix theta_k = phi_k - phi_k-1.
  std::vector<std::string> names = {"x", "y", "theta"};
  for (int i = 0; i < morph.links; ++i) {
    names.push_back(fish::PeduncleName(i));
    names.push_back(fish::FinName(i));
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  for (int k = 4; k < n; ++k) T(k, k - 1) = -1.0;
  const Eigen::VectorXd q_mj = T * q;
  std::vector<int> dof(n);
  mju_zero(d->qvel, m->nv);
  for (int c = 0; c < n; ++c) {
    const int j = mj_name2id(m, mjOBJ_JOINT, names[c].c_str());
    if (j < 0) {
      throw ConfigError(sim.source() + ": no joint '" + names[c] +
                        "'; not a fish made by `finwing model fish`");
    }
    d->qpos[m->jnt_qposadr[j]] = q_mj[c];
    dof[c] = m->jnt_dofadr[j];
  }
  // MuJoCo's mass matrix holds the added mass only after the hooked forward
  // pass (Stepper::kHooked).
  const Stepper stepper = sim.stepper();
  sim.set_stepper(Stepper::kHooked);
  sim.Forward(false);
  sim.set_stepper(stepper);
  std::vector<mjtNum> full(m->nv * m->nv);
  mj_fullM(m, d, full.data());
  Eigen::MatrixXd M_mj(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) M_mj(r, c) = full[dof[r] * m->nv + dof[c]];
  }
  const Eigen::MatrixXd M_dis = T.transpose() * M_mj * T;
  const analytic::FishDynamics dynamics(morph);
  const Eigen::MatrixXd M_a = dynamics.MassMatrix(q);
  return (M_a - M_dis).cwiseAbs().maxCoeff() / M_a.cwiseAbs().maxCoeff();
}

CompareResult Compare(FishSource& fish, const CompareSettings& o) {
  if (!o.reference.empty() && o.reference != "mujoco-ellipsoid") {
    throw ConfigError("--reference: expected mujoco-ellipsoid, got '" +
                      o.reference + "'");
  }
  CompareResult out;
  run::GaitRun run(*fish.sim, PluginSettings(o));
  if (!run.servo()) {
    throw ConfigError(fish.label + ": the model has no gait servo");
  }
  const double cpu0 = CpuSeconds();
  out.plugin = run.Run();
  out.cpu_seconds_plugin = CpuSeconds() - cpu0;
  out.max_tracking_error = out.plugin.max_tracking_error;
  const gait::Gait& gait = run.servo()->gait();
  out.gait = gait.ToString(run.servo()->layout());
  const run::TimeSeries& series = run.series();

  const analytic::FishDynamics dynamics(fish.morphology);
  const analytic::AnalyticFish model(dynamics, gait);
  analytic::AnalyticSettings as;
  as.duration = o.duration;
  as.average_from = o.average_from;
  as.initial_speed = o.initial_speed;
  as.rtol = o.rtol;
  as.atol = o.atol;
  as.sample_times = Times(series);
  if (o.interruptible) {
    as.on_observe = [d = o.duration](double t) {
      StopAnalyticIfInterrupted(t, d);
    };
  }
  const double cpu1 = CpuSeconds();
  out.analytic = model.Run(as);
  out.cpu_seconds_analytic = CpuSeconds() - cpu1;

  out.mean_speed_rel_err =
      RelErr(out.plugin.mean_speed, out.analytic.mean_speed);
  const Errors e = TrajectoryErrors(series, fish.morphology, out.analytic);
  out.max_position_err_bl = e.position_bl;
  out.max_heading_err_rad = e.heading;
  for (size_t r = 0; r < std::min(series.rows(), out.analytic.samples.size());
       ++r) {
    TrajectoryRow row;
    row.t = out.analytic.samples[r].t;
    row.plugin = SeriesQ(series, fish.morphology, r).head<3>();
    row.analytic = out.analytic.samples[r].q.head<3>();
    out.rows.push_back(row);
  }
  if (o.check_mass_matrix) {
    // Every sample of the plugin model's trajectory, at most ~2000.
    const size_t stride = std::max<size_t>(1, series.rows() / 2000);
    for (size_t r = 0; r < series.rows(); r += stride) {
      out.mass_matrix_max_rel_err =
          std::max(out.mass_matrix_max_rel_err,
                   MassMatrixRelError(*fish.sim, fish.morphology,
                                      SeriesQ(series, fish.morphology, r)));
    }
  }
  out.acceptance = Judge(out.mean_speed_rel_err, out.max_position_err_bl,
                         out.max_heading_err_rad,
                         out.analytic.distance / fish.morphology.l0);
  if (out.acceptance.agree()) {
    out.verdict = "agree: " + Tolerances::Describe() + " (" +
                  Fixed(out.acceptance.distance_swum_bl, 1) +
                  " l0 swum: " + Sci(out.acceptance.position_tolerance_bl) +
                  " l0)";
  } else if (o.diagnose) {
    out.verdict = Diagnose(fish, o, out, model, as);
  } else {
    out.verdict = "disagree beyond tolerance: " + MissedCriteria(out) +
                  " (rerun without --no-diagnose to tell which model drifts)";
  }
  if (o.reference == "mujoco-ellipsoid") RunReference(fish, o, out.gait, &out);
  return out;
}

std::string EllipsoidReferenceXml(const fish::Morphology& morphology,
                                  const std::string& gait) {
  fish::Morphology m = morphology;
  m.added_mass = false;
  m.downwash = false;
  fish::FishModelOptions options;
  options.name = "mujoco_ellipsoid_reference";
  options.gait = gait;
  options.foil_sensors = false;  // no foils to read
  options.comment =
      "finwing compare --reference mujoco-ellipsoid: MuJoCo's ellipsoid fluid "
      "model in place of finwing's foil, downwash and added-mass plugins";
  std::istringstream in(fish::FishMjcf(m, options));
  std::ostringstream out;
  const std::string nu =
      std::isnan(m.viscosity) ? "0" : std::to_string(m.viscosity);
  std::string line;
  bool skip = false, in_medium = false;
  while (std::getline(in, line)) {
    // MuJoCo's fluid forces replace the foils and dampers: their <plugin>
    // elements of <extension> go (the generator writes one element a line).
    if (line.find("<plugin plugin=\"finwing.foil\">") != std::string::npos ||
        line.find("<plugin plugin=\"finwing.damper\">") != std::string::npos) {
      skip = true;
    }
    if (skip) {
      if (line.find("</plugin>") != std::string::npos) skip = false;
      continue;
    }
    auto replace = [&line](const std::string& from, const std::string& to) {
      const auto at = line.find(from);
      if (at != std::string::npos) line.replace(at, from.size(), to);
    };
    replace("density=\"0\" viscosity=\"0\"", "density=\"" +
                                                 std::to_string(m.density) +
                                                 "\" viscosity=\"" + nu + "\"");
    if (line.find("<plugin plugin=\"finwing.medium\">") != std::string::npos) {
      in_medium = true;
    }
    if (in_medium && line.find("</instance>") != std::string::npos) {
      out << line.substr(0, line.find('<'))
          << "  <config key=\"allow_mujoco_fluid\" value=\"true\"/>\n";
      in_medium = false;
    }
    replace("<geom contype=\"0\" conaffinity=\"0\" group=\"1\"/>",
            "<geom contype=\"0\" conaffinity=\"0\" group=\"1\" "
            "fluidshape=\"ellipsoid\"/>");
    out << line << "\n";
  }
  return out.str();
}

}  // namespace finwing::compare
