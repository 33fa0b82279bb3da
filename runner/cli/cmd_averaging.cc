// finwing averaging MODEL --inputs J1,J2 --at J=V,... [--out DIR]
// The equilibrium conditions (2.18) of a model with vibrational inputs at a
// configuration, from numerical symmetric products; the family of mu that
// satisfy them; the waveforms of least energy and amplitude (Theorems 2.6,
// 2.7, Fig. 2.5); and a MuJoCo run with them against the averaged dynamics
// (Fig. 2.6).
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "assets/output_file.h"
#include "runner/averaging/averaging_json.h"
#include "runner/averaging/mujoco_system.h"
#include "runner/averaging/run_record.h"
#include "runner/averaging/symmetric_product.h"
#include "runner/averaging/vibration_run.h"
#include "runner/averaging/waveform_optimizer.h"
#include "runner/cli/commands.h"
#include "runner/output/plot.h"
#include "runner/output/progress.h"
#include "runner/output/provenance.h"

namespace finwing::cli {
namespace {

using averaging::Cost;
using averaging::Family;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct AveragingOptions {
  std::string model;
  std::vector<std::string> inputs;
  std::string at;
  bool absolute = false;
  double step = 1e-3;
  std::vector<std::string> costs = {"energy", "amplitude"};
  std::vector<std::string> families = {"square", "sine", "fourier1", "fourier3",
                                       "fourier5"};
  double period = 2 * std::numbers::pi;
  std::string out;
  bool no_simulate = false;
  double omega = 0;
  double duration = 20;
  std::string initial;
  double max_step = 2e-4;
  double averaged_step = 1e-3;
  int last_periods = 10;
  bool no_plot = false;
  bool quiet = false;
};

// mu(s) = particular + s direction for a one-parameter family of two
// inputs, and the s where Theorem 1.10 allows it: mu11 >= 0, mu22 >= 0,
// mu12^2 <= mu11 mu22.
struct OneParameterFamily {
  Eigen::Vector3d particular, direction;
  std::vector<std::pair<double, double>> feasible;  // intervals, may be inf
};

bool FeasibleMu(const Eigen::Vector3d& mu) {
  const double tol = 1e-12 * (1 + mu.cwiseAbs().maxCoeff());
  return mu[0] >= -tol && mu[2] >= -tol && mu[1] * mu[1] <= mu[0] * mu[2] + tol;
}

OneParameterFamily FamilyOfSolutions(const averaging::ReducedConditions& r) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      r.coef, Eigen::ComputeFullV | Eigen::ComputeThinU);
  OneParameterFamily f;
  f.particular = svd.solve(r.rhs);
  f.direction = svd.matrixV().col(2);
  if (f.direction[0] + f.direction[2] < 0) f.direction = -f.direction;
  // Breakpoints: roots of mu11(s), mu22(s) and of
  // q(s) = mu12(s)^2 - mu11(s) mu22(s); feasibility is constant between.
  const Eigen::Vector3d p = f.particular, n = f.direction;
  std::vector<double> cuts;
  for (int k : {0, 2}) {
    if (n[k] != 0) cuts.push_back(-p[k] / n[k]);
  }
  const double a = n[1] * n[1] - n[0] * n[2];
  const double b = 2 * p[1] * n[1] - p[0] * n[2] - p[2] * n[0];
  const double c = p[1] * p[1] - p[0] * p[2];
  if (std::fabs(a) > 1e-14 * (std::fabs(b) + std::fabs(c) + 1e-300)) {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      cuts.push_back((-b - std::sqrt(disc)) / (2 * a));
      cuts.push_back((-b + std::sqrt(disc)) / (2 * a));
    }
  } else if (b != 0) {
    cuts.push_back(-c / b);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> edges = {-kInf};
  edges.insert(edges.end(), cuts.begin(), cuts.end());
  edges.push_back(kInf);
  auto at = [&](double s) { return Eigen::Vector3d(p + s * n); };
  for (size_t k = 0; k + 1 < edges.size(); ++k) {
    const double lo = edges[k], hi = edges[k + 1];
    const double mid = std::isinf(lo) && std::isinf(hi) ? 0.0
                       : std::isinf(lo)                 ? hi - 1 - std::fabs(hi)
                       : std::isinf(hi)                 ? lo + 1 + std::fabs(lo)
                                                        : 0.5 * (lo + hi);
    const bool ok = FeasibleMu(at(mid));
    if (ok && !f.feasible.empty() && f.feasible.back().second == lo) {
      f.feasible.back().second = hi;
    } else if (ok) {
      f.feasible.emplace_back(lo, hi);
    } else if (!std::isinf(lo) && FeasibleMu(at(lo)) &&
               (f.feasible.empty() || f.feasible.back().second != lo)) {
      f.feasible.emplace_back(lo, lo);  // an isolated feasible point
    }
  }
  return f;
}

nlohmann::json Bound(double v) {
  return std::isinf(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

nlohmann::json MuPairs(const Eigen::VectorXd& v, int m) {
  nlohmann::json j;
  for (int i = 0; i < m; ++i) {
    for (int k = i; k < m; ++k)
      j[averaging::PairName(i, k)] = v[averaging::PairIndex(i, k, m)];
  }
  return j;
}

// The conditions with the vectors (columns, right-hand side) mapped by a.
averaging::MuConditions Transformed(const averaging::MuConditions& c,
                                    const Eigen::MatrixXd& a) {
  averaging::MuConditions t = c;
  t.coef = a * c.coef;
  t.rhs = a * c.rhs;
  return t;
}

// Human-readable progress: stdout with --out, stderr without (stdout then
// carries only the JSON).
FILE* info_stream = stdout;

void Info(const char* format, ...) __attribute__((format(printf, 1, 2)));
void Info(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vfprintf(info_stream, format, args);
  va_end(args);
}

void PrintEquations(const averaging::MuConditions& c,
                    const std::vector<std::string>& names, const char* title) {
  Info("%s\n", title);
  for (int k = 0; k < c.coef.rows(); ++k) {
    Info("  %-12s", names[k].c_str());
    for (int i = 0; i < c.inputs; ++i) {
      for (int j = i; j < c.inputs; ++j) {
        Info(" %+.6f %s", c.coef(k, averaging::PairIndex(i, j, c.inputs)),
             averaging::PairName(i, j).c_str());
      }
    }
    Info(" = %+.6f\n", c.rhs[k]);
  }
}

struct Candidate {
  std::string label;
  averaging::OptimalWaveforms result;
  Eigen::VectorXcd eigenvalues;
};

void AveragingCommand(const AveragingOptions& o) {
  std::vector<Cost> costs;
  for (const auto& name : o.costs) {
    const auto cost = averaging::ParseCost(name);
    if (!cost) {
      throw ConfigError("--cost: expected amplitude, energy or impulse, got '" +
                        name + "'");
    }
    costs.push_back(*cost);
  }
  std::vector<Family> families;
  for (const auto& name : o.families) {
    const auto family = averaging::ParseFamily(name);
    if (!family) {
      throw ConfigError(
          "--families: expected square, sine or fourier<l> "
          "with l in [1, 50], got '" +
          name + "'");
    }
    families.push_back(*family);
  }
  if (!(o.period > 0) || !std::isfinite(o.period)) {
    throw ConfigError("--period: expected T > 0");
  }
  if (o.omega < 0 || !std::isfinite(o.omega)) {
    throw ConfigError("--omega: expected omega > 0 1/s (or 0: the model's)");
  }
  if (!(o.duration > 0) || !std::isfinite(o.duration)) {
    throw ConfigError("--duration: expected > 0 s");
  }
  if (!(o.max_step > 0) || !(o.averaged_step > 0)) {
    throw ConfigError("--max-step, --averaged-step: expected > 0 s");
  }
  if (o.last_periods < 1) {
    throw ConfigError("--last-periods: expected a whole number >= 1");
  }
  info_stream = o.out.empty() ? stderr : stdout;
  auto sim = Simulation::Load(o.model);
  const averaging::MujocoSystem system(*sim, o.inputs);
  const int m = system.inputs(), n = system.dof();
  if (o.at.empty()) throw ConfigError("--at: the configuration is required");
  const Eigen::VectorXd q = system.ParseConfiguration(o.at, "--at");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  if (!(o.step > 0 && o.step < 0.1)) {
    throw ConfigError(
        "--step: expected a finite-difference step in (0, 0.1) "
        "(m or rad), got " +
        std::to_string(o.step));
  }
  // The run's inputs are checked, and the output folder made, before the
  // optimization (seconds): a bad --initial or --out fails at once, and the
  // folder is removed again if the command fails.
  std::optional<assets::OutputFolder> folder;
  VibrationPlugin* vibration = nullptr;
  double omega = 0;
  Eigen::VectorXd q0;
  if (!o.out.empty() && !o.no_simulate) {
    auto plugins = sim->plugins().All<VibrationPlugin>();
    if (plugins.size() != 1) {
      throw ConfigError(
          o.model +
          ": the simulation needs exactly one "
          "vibration plugin (an instance of finwing.vibration), found " +
          std::to_string(plugins.size()) +
          "; use --no-simulate for the conditions alone");
    }
    vibration = plugins[0];
    omega = o.omega > 0 ? o.omega : vibration->omega();
    q0 = o.initial.empty() ? system.DefaultConfiguration()
                           : system.ParseConfiguration(o.initial, "--initial");
    const double fast_period = o.period / omega;
    if (o.duration < fast_period) {
      std::ostringstream os;
      os << o.model << ": --duration " << o.duration
         << " s is shorter than one input period T / omega = " << fast_period
         << " s (--period " << o.period << ", omega " << omega
         << " 1/s); give --duration >= " << fast_period << " s";
      throw ConfigError(os.str());
    }
  }
  if (!o.out.empty()) folder.emplace(o.out);
  averaging::FiniteDifference fd;
  fd.step = o.step;
  const averaging::EquilibriumConditions e =
      averaging::EquilibriumConditionsAt(system, q, zero, fd);
  const std::vector<std::string> names = system.coordinate_names();

  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"file", o.model},
                {"sha256", output::Sha256Hex(assets::ReadFile(o.model))}};
  j["coordinates"] = names;
  j["inputs"] = o.inputs;
  for (int k = 0; k < n; ++k) j["at"][names[k]] = q[k];
  double worst = 0;
  for (const auto& err : e.products.error)
    worst = std::max(worst, err.maxCoeff());
  j["finite_difference"] = {
      {"step", fd.step},
      {"scheme",
       "central differences along g_j / |g_j| with steps h and "
       "h/2 and one Richardson extrapolation, error O(h^4)"},
      {"max_error_estimate", worst}};
  for (int i = 0; i < m; ++i) {
    j["input_vector_fields"]["g" + std::to_string(i + 1)] =
        averaging::VectorJson(e.products.g.col(i));
    for (int k = i; k < m; ++k) {
      const std::string key =
          "<g" + std::to_string(i + 1) + ":g" + std::to_string(k + 1) + ">";
      j["symmetric_products"][key] = averaging::VectorJson(e.products.At(i, k));
    }
  }
  j["drift_acceleration"] = averaging::VectorJson(e.drift);
  j["rows"] = averaging::ConditionRowsJson(e.conditions, names);
  j["rows_note"] =
      "(2.18), acceleration rows: sum_i mu_ii <g_i:g_i> + sum_{i<j} mu_ij "
      "2 <g_i:g_j> = drift acceleration; the mu_ij coefficient counts both "
      "the mu_ij and mu_ji terms";
  PrintEquations(e.conditions, names,
                 "Equilibrium conditions (2.18) in the model's coordinates:");
  if (o.absolute) {
    std::vector<std::string> abs_names;
    mjData* d = sim->data();
    for (int k = 0; k < n; ++k) d->qpos[k] = q[k];
    sim->Forward(false);
    const Eigen::MatrixXd a =
        averaging::AbsoluteAngleMap(sim->model(), d, &abs_names);
    const averaging::MuConditions t = Transformed(e.conditions, a);
    j["absolute_angles"] = {
        {"coordinates", abs_names},
        {"map", averaging::MatrixJson(a)},
        {"rows", averaging::ConditionRowsJson(t, abs_names)}};
    PrintEquations(t, abs_names, "... in absolute link angles:");
  }

  averaging::ReducedConditions reduced;
  try {
    reduced = averaging::Reduce(e.conditions);
  } catch (const std::invalid_argument& ex) {
    throw ConfigError(o.model + ": the equilibrium conditions at --at " + o.at +
                      " cannot hold: " + ex.what());
  }
  j["independent_rows"] = reduced.rank;
  j["singular_values"] = averaging::VectorJson(reduced.singular_values);
  Info("independent rows: %d of %d (singular values", reduced.rank, n);
  for (int k = 0; k < reduced.singular_values.size(); ++k) {
    Info(" %g", reduced.singular_values[k]);
  }
  Info(")\n");
  if (m == 2 && reduced.rank == 2) {
    const OneParameterFamily f = FamilyOfSolutions(reduced);
    nlohmann::json feasible = nlohmann::json::array();
    for (const auto& [lo, hi] : f.feasible)
      feasible.push_back({Bound(lo), Bound(hi)});
    j["solutions"] = {{"form", "mu = particular + s direction"},
                      {"particular", MuPairs(f.particular, 2)},
                      {"direction", MuPairs(f.direction, 2)},
                      {"feasible_s", feasible},
                      {"feasible_note",
                       "intervals of s (null: unbounded) where mu11, mu22 >= 0 "
                       "and mu12^2 <= mu11 mu22 (Theorem 1.10)"}};
    Info(
        "one-parameter family: mu = (%.6f, %.6f, %.6f) + s (%.6f, "
        "%.6f, %.6f), feasible for s in",
        f.particular[0], f.particular[1], f.particular[2], f.direction[0],
        f.direction[1], f.direction[2]);
    for (const auto& [lo, hi] : f.feasible) Info(" [%g, %g]", lo, hi);
    Info("%s\n", f.feasible.empty() ? " (none)" : "");
  }

  // Optimal waveforms and the stability of the averaged equilibrium.
  averaging::OptimizerOptions options;
  options.period = o.period;
  std::vector<Candidate> candidates;
  nlohmann::json optimal = nlohmann::json::array();
  for (const Cost cost : costs) {
    const std::string cost_name = averaging::CostName(cost);
    for (const Family& family : families) {
      Candidate c;
      c.label = cost_name + "_" + family.Name();
      try {
        c.result =
            averaging::OptimizeWaveforms(e.conditions, family, cost, options);
      } catch (const std::runtime_error& ex) {
        throw ConfigError(o.model + ": " + ex.what() + " at --at " + o.at);
      }
      c.eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(
                          averaging::AveragedJacobian(system, c.result.shape.mu,
                                                      q, zero, 1e-5, fd))
                          .eigenvalues();
      nlohmann::json r = averaging::OptimalJson(c.result);
      nlohmann::json eig = nlohmann::json::array();
      double max_re = -kInf;
      for (int k = 0; k < c.eigenvalues.size(); ++k) {
        eig.push_back({c.eigenvalues[k].real(), c.eigenvalues[k].imag()});
        max_re = std::max(max_re, c.eigenvalues[k].real());
      }
      r["averaged_jacobian_eigenvalues"] = eig;
      r["hyperbolically_stable"] = max_re < 0;
      optimal.push_back(r);
      Info(
          "  %-18s amplitude %.6f energy %.6f impulse %.6f  max Re "
          "lambda %.4f  %s\n",
          c.label.c_str(), c.result.amplitude, c.result.energy,
          c.result.impulse, max_re, c.result.inputs.ToString().c_str());
      candidates.push_back(std::move(c));
    }
  }
  j["optimal"] = optimal;
  if (o.out.empty()) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  // Figures are drawn once every data file is written.
  std::vector<std::pair<std::string, std::vector<std::string>>> plots;
  {
    std::vector<std::pair<std::string, gait::InputWaveforms>> sets;
    for (const auto& c : candidates)
      sets.emplace_back(c.label, c.result.inputs);
    averaging::WriteWaveformCsv(o.out + "/optimal_waveforms.csv", sets, 1000);
  }
  if (!o.no_simulate) {
    // The least amplitude (square waves, Theorem 2.6; the text's Fig. 2.6)
    // and the least energy (sinusoids, Theorem 2.7) of the candidates.
    auto best = [&](Cost cost) -> const Candidate* {
      const Candidate* b = nullptr;
      for (const auto& c : candidates) {
        const double v =
            cost == Cost::kAmplitude ? c.result.amplitude : c.result.energy;
        const double bv = b ? (cost == Cost::kAmplitude ? b->result.amplitude
                                                        : b->result.energy)
                            : kInf;
        if (v < bv * (1 - 1e-9)) b = &c;
      }
      return b;
    };
    nlohmann::json sims = nlohmann::json::array();
    for (Cost cost : {Cost::kAmplitude, Cost::kEnergy}) {
      const Candidate* c = best(cost);
      if (!c) continue;
      const std::string label = "least_" + averaging::CostName(cost);
      averaging::VibrationRunSettings settings;
      settings.omega = omega;
      settings.duration = o.duration;
      settings.max_step = o.max_step;
      settings.q0 = q0;
      averaging::VibrationRun vr;
      {
        output::ProgressBar progress("simulate " + label, o.duration, "sim s",
                                     !o.quiet);
        vr = averaging::RunVibration(*sim, *vibration, c->result.inputs,
                                     settings);
        progress.Finish();
      }
      if (!vr.aligned) {
        std::cerr << "finwing: warning: the switches of the " << label
                  << " inputs do not fall on time steps; RK4 is first order "
                     "across them (reduce --max-step)\n";
      }
      const averaging::RunRecord& run = vr.record;
      const double fast_period = vr.period;
      const double sample =
          run.t.size() > 1 ? run.t[1] - run.t[0] : fast_period;
      const averaging::AveragedTrajectory avg = averaging::IntegrateAveraged(
          system, c->result.shape.mu, c->result.shape.kappa, q0, zero,
          o.duration, o.averaged_step, sample, fd);
      const Eigen::VectorXd mean =
          averaging::MeanOfLastPeriods(run, o.last_periods);
      double orbit = 0;  // the largest distance to q on the last period
      for (size_t s = 0; s < run.t.size(); ++s) {
        if (run.t[s] >= o.duration - fast_period - 1e-9) {
          orbit = std::max(orbit, (run.q[s] - q).norm());
        }
      }
      const std::string csv = o.out + "/simulation_" + label + ".csv";
      const std::string avg_csv = o.out + "/averaged_" + label + ".csv";
      auto write = [&](const std::string& path, const std::vector<double>& t,
                       const std::vector<Eigen::VectorXd>& traj) {
        assets::OutputFile f(path);
        auto& os = f.stream();
        os << "t";
        for (const auto& nm : names) os << "," << nm;
        for (const auto& nm : names) os << ",desired_" << nm;
        os << "\n";
        os.precision(10);
        for (size_t s = 0; s < t.size(); ++s) {
          os << t[s];
          for (int k = 0; k < n; ++k) os << "," << traj[s][k];
          for (int k = 0; k < n; ++k) os << "," << q[k];
          os << "\n";
        }
        f.Commit();
      };
      write(csv, run.t, run.q);
      write(avg_csv, avg.t, avg.q);
      sims.push_back({{"label", label},
                      {"family", c->result.family.Name()},
                      {"waveform_keys", c->result.inputs.ToString()},
                      {"omega", omega},
                      {"fast_period", fast_period},
                      {"timestep", sim->timestep()},
                      {"duration", o.duration},
                      {"initial", averaging::VectorJson(q0)},
                      {"mean_over_last_periods", averaging::VectorJson(mean)},
                      {"last_periods", o.last_periods},
                      {"distance_of_mean_to_desired", (mean - q).norm()},
                      {"orbit_max_distance_last_period", orbit},
                      {"csv", csv},
                      {"averaged_csv", avg_csv}});
      Info(
          "simulated %s (%s) at omega = %g 1/s: mean over the last %d "
          "periods is %.3g from the desired configuration; the orbit "
          "stays within %.3g\n",
          label.c_str(), c->result.family.Name().c_str(), omega, o.last_periods,
          (mean - q).norm(), orbit);
      plots.push_back(
          {"two_link_simulation.py",
           {csv, avg_csv, label + " (" + c->result.family.Name() + ")",
            o.out + "/fig_simulation_" + label + ".png"}});
    }
    j["simulation"] = sims;
  }
  plots.push_back({"two_link_waveforms.py",
                   {o.out + "/optimal_waveforms.csv",
                    o.out + "/fig_optimal_waveforms.png"}});
  assets::WriteFileAtomically(o.out + "/averaging.json", j.dump(2) + "\n");
  if (!o.no_plot) {
    for (const auto& [script, args] : plots) output::RunPlot(script, args);
  }
  folder->Keep();
  std::cout << "wrote " << o.out << "/averaging.json, optimal_waveforms.csv"
            << (o.no_simulate ? "" : ", simulation_*.csv, averaged_*.csv")
            << (o.no_plot ? "" : ", fig_*.png") << "\n";
}

}  // namespace

void AddAveragingCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "averaging",
      "Equilibrium conditions (2.18) of vibrational inputs from numerical "
      "symmetric products, optimal waveforms, and a run (Sec. 2.5)");
  auto o = std::make_shared<AveragingOptions>();
  cmd->add_option("model", o->model, "MJCF model (hinges and slides)")
      ->required();
  cmd->add_option("--inputs", o->inputs, "Input joints J1,J2,...")
      ->required()
      ->delimiter(',');
  cmd->add_option("--at", o->at,
                  "Configuration JOINT=VALUE,... (m, rad or e.g. 20deg); "
                  "other joints at qpos0")
      ->required();
  cmd->add_flag("--absolute-angles", o->absolute,
                "Also report the rows in absolute link angles (planar chains)");
  cmd->add_option("--step", o->step,
                  "Finite-difference step h along g_j [m or rad] (1e-3)");
  cmd->add_option("--cost", o->costs, "Costs to optimise (energy,amplitude)")
      ->delimiter(',');
  cmd->add_option("--families", o->families,
                  "Families (square,sine,fourier1,fourier3,fourier5)")
      ->delimiter(',');
  cmd->add_option("--period", o->period, "T of the input waveforms v (2 pi)");
  cmd->add_option("--out", o->out,
                  "Output folder (else the JSON goes to stdout, no run)");
  cmd->add_flag("--no-simulate", o->no_simulate, "No MuJoCo run");
  cmd->add_option("--omega", o->omega,
                  "omega [1/s] of u = omega v(omega t) (the model's)");
  cmd->add_option("--duration", o->duration, "Simulated time [s] (20)");
  cmd->add_option("--initial", o->initial,
                  "Initial configuration JOINT=VALUE,... (qpos0)");
  cmd->add_option("--max-step", o->max_step,
                  "Largest time step [s] (2e-4; it divides the input period)");
  cmd->add_option("--averaged-step", o->averaged_step,
                  "RK4 step of the averaged system [s] (1e-3)");
  cmd->add_option("--last-periods", o->last_periods,
                  "Periods at the end for the mean configuration (10)");
  cmd->add_flag("--no-plot", o->no_plot, "Do not draw the PNG figures");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { AveragingCommand(*o); });
}

}  // namespace finwing::cli
