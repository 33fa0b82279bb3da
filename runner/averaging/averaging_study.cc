#include "runner/averaging/averaging_study.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/averaging/averaging_json.h"
#include "runner/averaging/averaging_study_runs.h"
#include "runner/averaging/solution_family.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"

namespace finwing::averaging {
namespace {

// The model at the configuration; for the runs also the vibration plugin,
// omega and the initial configuration, checked before the optimization
// (seconds) so that a bad --initial fails at once.
StudyModel LoadModel(const AveragingStudySettings& s) {
  StudyModel model;
  model.sim = Simulation::Load(s.model);
  model.system = std::make_unique<MujocoSystem>(*model.sim, s.inputs);
  model.q = model.system->ParseConfiguration(s.at, "--at");
  if (s.out.empty() || !s.simulate) return model;
  auto plugins = model.sim->plugins().All<VibrationPlugin>();
  if (plugins.size() != 1) {
    throw ConfigError(
        s.model +
        ": the simulation needs exactly one "
        "vibration plugin (an instance of finwing.vibration), found " +
        std::to_string(plugins.size()) +
        "; use --no-simulate for the conditions alone");
  }
  model.vibration = plugins[0];
  model.omega = s.omega > 0 ? s.omega : model.vibration->omega();
  model.q0 = s.initial.empty()
                 ? model.system->DefaultConfiguration()
                 : model.system->ParseConfiguration(s.initial, "--initial");
  const double fast_period = s.period / model.omega;
  if (s.duration < fast_period) {
    std::ostringstream os;
    os << s.model << ": --duration " << s.duration
       << " s is shorter than one input period T / omega = " << fast_period
       << " s (--period " << s.period << ", omega " << model.omega
       << " 1/s); give --duration >= " << fast_period << " s";
    throw ConfigError(os.str());
  }
  return model;
}

std::string EquationsText(const MuConditions& c,
                          const std::vector<std::string>& names,
                          const char* title) {
  std::string text = Printf("%s\n", title);
  for (int k = 0; k < c.coef.rows(); ++k) {
    text += Printf("  %-12s", names[k].c_str());
    for (int i = 0; i < c.inputs; ++i) {
      for (int j = i; j < c.inputs; ++j) {
        text += Printf(" %+.6f %s", c.coef(k, PairIndex(i, j, c.inputs)),
                       PairName(i, j).c_str());
      }
    }
    text += Printf(" = %+.6f\n", c.rhs[k]);
  }
  return text;
}

// The model, the configuration, the input vector fields, their symmetric
// products, the drift and the rows of (2.18).
nlohmann::json ConditionsJson(const AveragingStudySettings& s,
                              const StudyModel& model,
                              const EquilibriumConditions& e,
                              const FiniteDifference& fd) {
  const std::vector<std::string> names = model.system->coordinate_names();
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"file", s.model},
                {"sha256", output::Sha256Hex(assets::ReadFile(s.model))}};
  j["coordinates"] = names;
  j["inputs"] = s.inputs;
  for (int k = 0; k < model.q.size(); ++k) j["at"][names[k]] = model.q[k];
  double worst = 0;
  for (const auto& err : e.products.error)
    worst = std::max(worst, err.maxCoeff());
  j["finite_difference"] = {
      {"step", fd.step},
      {"scheme",
       "central differences along g_j / |g_j| with steps h and "
       "h/2 and one Richardson extrapolation, error O(h^4)"},
      {"max_error_estimate", worst}};
  const int m = model.system->inputs();
  for (int i = 0; i < m; ++i) {
    j["input_vector_fields"][Printf("g%d", i + 1)] =
        VectorJson(e.products.g.col(i));
    for (int k = i; k < m; ++k) {
      j["symmetric_products"][Printf("<g%d:g%d>", i + 1, k + 1)] =
          VectorJson(e.products.At(i, k));
    }
  }
  j["drift_acceleration"] = VectorJson(e.drift);
  j["rows"] = ConditionRowsJson(e.conditions, names);
  j["rows_note"] =
      "(2.18), acceleration rows: sum_i mu_ii <g_i:g_i> + sum_{i<j} mu_ij "
      "2 <g_i:g_j> = drift acceleration; the mu_ij coefficient counts both "
      "the mu_ij and mu_ji terms";
  return j;
}

// The rows in absolute link angles p = A q: the vectors map by A.
void AddAbsoluteAngles(StudyModel& model, const MuConditions& c,
                       nlohmann::json& j, const Printer& print) {
  mjData* d = model.sim->data();
  for (int k = 0; k < model.q.size(); ++k) d->qpos[k] = model.q[k];
  model.sim->Forward(false);
  std::vector<std::string> names;
  const Eigen::MatrixXd a = AbsoluteAngleMap(model.sim->model(), d, &names);
  MuConditions t = c;
  t.coef = a * c.coef;
  t.rhs = a * c.rhs;
  j["absolute_angles"] = {{"coordinates", names},
                          {"map", MatrixJson(a)},
                          {"rows", ConditionRowsJson(t, names)}};
  print(EquationsText(t, names, "... in absolute link angles:"));
}

// The independent rows of the conditions, and with two inputs and two rows
// the family of their solutions.
void AddSolutions(const AveragingStudySettings& s, const StudyModel& model,
                  const MuConditions& c, nlohmann::json& j,
                  const Printer& print) {
  ReducedConditions reduced;
  try {
    reduced = Reduce(c);
  } catch (const std::invalid_argument& ex) {
    throw ConfigError(s.model + ": the equilibrium conditions at --at " + s.at +
                      " cannot hold: " + ex.what());
  }
  j["independent_rows"] = reduced.rank;
  j["singular_values"] = VectorJson(reduced.singular_values);
  std::string text = Printf("independent rows: %d of %d (singular values",
                            reduced.rank, model.system->dof());
  for (int k = 0; k < reduced.singular_values.size(); ++k) {
    text += Printf(" %g", reduced.singular_values[k]);
  }
  print(text + ")\n");
  if (model.system->inputs() == 2 && reduced.rank == 2) {
    const OneParameterFamily family = FamilyOfSolutions(reduced);
    j["solutions"] = FamilyJson(family);
    print(FamilyText(family));
  }
}

// The optimum of one cost within one family, with the eigenvalues of the
// averaged Jacobian at q (hyperbolic stability, Theorem 1.8).
Candidate OptimizeCandidate(const AveragingStudySettings& s,
                            const StudyModel& model, const MuConditions& c,
                            Cost cost, const Family& family,
                            const FiniteDifference& fd) {
  Candidate candidate;
  candidate.label = CostName(cost) + "_" + family.Name();
  OptimizerOptions options;
  options.period = s.period;
  try {
    candidate.result = OptimizeWaveforms(c, family, cost, options);
  } catch (const std::runtime_error& ex) {
    throw ConfigError(s.model + ": " + ex.what() + " at --at " + s.at);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.system->dof());
  candidate.eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(
          AveragedJacobian(*model.system, candidate.result.shape.mu, model.q,
                           zero, 1e-5, fd))
          .eigenvalues();
  return candidate;
}

double MaxRealPart(const Eigen::VectorXcd& eigenvalues) {
  double max_re = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < eigenvalues.size(); ++k) {
    max_re = std::max(max_re, eigenvalues[k].real());
  }
  return max_re;
}

nlohmann::json CandidateJson(const Candidate& c) {
  nlohmann::json j = OptimalJson(c.result);
  nlohmann::json eig = nlohmann::json::array();
  for (int k = 0; k < c.eigenvalues.size(); ++k) {
    eig.push_back({c.eigenvalues[k].real(), c.eigenvalues[k].imag()});
  }
  j["averaged_jacobian_eigenvalues"] = eig;
  j["hyperbolically_stable"] = MaxRealPart(c.eigenvalues) < 0;
  return j;
}

// Every cost within every family, printed as they come.
std::vector<Candidate> OptimizeCandidates(const AveragingStudySettings& s,
                                          const StudyModel& model,
                                          const MuConditions& c,
                                          const FiniteDifference& fd,
                                          nlohmann::json& j,
                                          const Printer& print) {
  std::vector<Candidate> candidates;
  nlohmann::json optimal = nlohmann::json::array();
  for (const Cost cost : s.costs) {
    for (const Family& family : s.families) {
      const Candidate candidate =
          OptimizeCandidate(s, model, c, cost, family, fd);
      const OptimalWaveforms& r = candidate.result;
      optimal.push_back(CandidateJson(candidate));
      print(Printf(
          "  %-18s amplitude %.6f energy %.6f impulse %.6f  max Re "
          "lambda %.4f  %s\n",
          candidate.label.c_str(), r.amplitude, r.energy, r.impulse,
          MaxRealPart(candidate.eigenvalues), r.inputs.ToString().c_str()));
      candidates.push_back(candidate);
    }
  }
  j["optimal"] = optimal;
  return candidates;
}

// The files of a study with an output folder; the figures are drawn once
// every data file is written.
void WriteStudy(const std::vector<Candidate>& candidates, StudyModel& model,
                const AveragingStudySettings& s, const FiniteDifference& fd,
                nlohmann::json& j, const Printer& print) {
  std::vector<std::pair<std::string, gait::InputWaveforms>> sets;
  for (const auto& c : candidates) sets.emplace_back(c.label, c.result.inputs);
  WriteWaveformCsv(s.out + "/optimal_waveforms.csv", sets, 1000);
  std::vector<PlotCall> plots;
  if (s.simulate) {
    j["simulation"] =
        SimulateLeastCosts(candidates, model, s, fd, print, &plots);
  }
  plots.push_back({"two_link_waveforms.py",
                   {s.out + "/optimal_waveforms.csv",
                    s.out + "/fig_optimal_waveforms.png"}});
  assets::WriteFileAtomically(s.out + "/averaging.json", j.dump(2) + "\n");
  if (s.plot) {
    for (const auto& [script, args] : plots) output::RunPlot(script, args);
  }
}

}  // namespace

nlohmann::json RunAveragingStudy(const AveragingStudySettings& settings,
                                 const Printer& print) {
  StudyModel model = LoadModel(settings);
  // Made before the optimization, so that a bad folder fails at once;
  // removed again if the study fails.
  std::optional<assets::OutputFolder> folder;
  if (!settings.out.empty()) folder.emplace(settings.out);
  FiniteDifference fd;
  fd.step = settings.step;
  const EquilibriumConditions e = EquilibriumConditionsAt(
      *model.system, model.q, Eigen::VectorXd::Zero(model.system->dof()), fd);
  nlohmann::json j = ConditionsJson(settings, model, e, fd);
  print(EquationsText(
      e.conditions, model.system->coordinate_names(),
      "Equilibrium conditions (2.18) in the model's coordinates:"));
  if (settings.absolute_angles) {
    AddAbsoluteAngles(model, e.conditions, j, print);
  }
  AddSolutions(settings, model, e.conditions, j, print);
  const std::vector<Candidate> candidates =
      OptimizeCandidates(settings, model, e.conditions, fd, j, print);
  if (folder) {
    WriteStudy(candidates, model, settings, fd, j, print);
    folder->Keep();
  }
  return j;
}

}  // namespace finwing::averaging
