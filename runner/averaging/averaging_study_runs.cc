#include "runner/averaging/averaging_study_runs.h"

#include <algorithm>
#include <iostream>
#include <limits>

#include "assets/output_file.h"
#include "runner/averaging/averaging_json.h"
#include "runner/averaging/run_record.h"
#include "runner/averaging/vibration_run.h"
#include "runner/output/progress.h"

namespace finwing::averaging {
namespace {

double CostOf(const OptimalWaveforms& r, Cost cost) {
  return cost == Cost::kAmplitude ? r.amplitude : r.energy;
}

// The first candidate of least cost (ties within 1e-9 relative keep the
// earlier one); null if there are none.
const Candidate* LeastCost(const std::vector<Candidate>& candidates,
                           Cost cost) {
  const Candidate* best = nullptr;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) {
    if (CostOf(c.result, cost) < best_cost * (1 - 1e-9)) {
      best = &c;
      best_cost = CostOf(c.result, cost);
    }
  }
  return best;
}

VibrationRun RunCandidate(const Candidate& c, const std::string& label,
                          StudyModel& model, const AveragingStudySettings& s) {
  VibrationRunSettings run;
  run.omega = model.omega;
  run.duration = s.duration;
  run.max_step = s.max_step;
  run.q0 = model.q0;
  output::ProgressBar progress("simulate " + label, s.duration, "sim s",
                               s.progress);
  VibrationRun vr =
      RunVibration(*model.sim, *model.vibration, c.result.inputs, run);
  progress.Finish();
  return vr;
}

// Columns t, the coordinates, then the desired configuration q.
void WriteTrajectoryCsv(const std::string& path,
                        const std::vector<std::string>& names,
                        const std::vector<double>& t,
                        const std::vector<Eigen::VectorXd>& traj,
                        const Eigen::VectorXd& q) {
  assets::OutputFile f(path);
  auto& os = f.stream();
  os << "t";
  for (const auto& name : names) os << "," << name;
  for (const auto& name : names) os << ",desired_" << name;
  os << "\n";
  os.precision(10);
  for (size_t s = 0; s < t.size(); ++s) {
    os << t[s];
    for (int k = 0; k < q.size(); ++k) os << "," << traj[s][k];
    for (int k = 0; k < q.size(); ++k) os << "," << q[k];
    os << "\n";
  }
  f.Commit();
}

// The largest distance to q on the last period of the run.
double OrbitOnLastPeriod(const RunRecord& run, const Eigen::VectorXd& q,
                         double duration, double period) {
  double orbit = 0;
  for (size_t s = 0; s < run.t.size(); ++s) {
    if (run.t[s] >= duration - period - 1e-9) {
      orbit = std::max(orbit, (run.q[s] - q).norm());
    }
  }
  return orbit;
}

nlohmann::json SimulateCandidate(const Candidate& c, const std::string& label,
                                 StudyModel& model,
                                 const AveragingStudySettings& s,
                                 const FiniteDifference& fd,
                                 const Printer& print,
                                 std::vector<PlotCall>* plots) {
  const VibrationRun vr = RunCandidate(c, label, model, s);
  if (!vr.aligned) {
    std::cerr << "finwing: warning: the switches of the " << label
              << " inputs do not fall on time steps; RK4 is first order "
                 "across them (reduce --max-step)\n";
  }
  const RunRecord& run = vr.record;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.system->dof());
  const double sample = run.t.size() > 1 ? run.t[1] - run.t[0] : vr.period;
  const AveragedTrajectory avg = IntegrateAveraged(
      *model.system, c.result.shape.mu, c.result.shape.kappa, model.q0, zero,
      s.duration, s.averaged_step, sample, fd);
  const Eigen::VectorXd mean = MeanOfLastPeriods(run, s.last_periods);
  const double distance = (mean - model.q).norm();
  const double orbit = OrbitOnLastPeriod(run, model.q, s.duration, vr.period);
  const std::string csv = s.out + "/simulation_" + label + ".csv";
  const std::string avg_csv = s.out + "/averaged_" + label + ".csv";
  const std::vector<std::string> names = model.system->coordinate_names();
  WriteTrajectoryCsv(csv, names, run.t, run.q, model.q);
  WriteTrajectoryCsv(avg_csv, names, avg.t, avg.q, model.q);
  const std::string family = c.result.family.Name();
  print(
      Printf("simulated %s (%s) at omega = %g 1/s: mean over the last %d "
             "periods is %.3g from the desired configuration; the orbit "
             "stays within %.3g\n",
             label.c_str(), family.c_str(), model.omega, s.last_periods,
             distance, orbit));
  plots->push_back({"two_link_simulation.py",
                    {csv, avg_csv, label + " (" + family + ")",
                     s.out + "/fig_simulation_" + label + ".png"}});
  return {{"label", label},
          {"family", family},
          {"waveform_keys", c.result.inputs.ToString()},
          {"omega", model.omega},
          {"fast_period", vr.period},
          {"timestep", model.sim->timestep()},
          {"duration", s.duration},
          {"initial", VectorJson(model.q0)},
          {"mean_over_last_periods", VectorJson(mean)},
          {"last_periods", s.last_periods},
          {"distance_of_mean_to_desired", distance},
          {"orbit_max_distance_last_period", orbit},
          {"csv", csv},
          {"averaged_csv", avg_csv}};
}

}  // namespace

nlohmann::json SimulateLeastCosts(const std::vector<Candidate>& candidates,
                                  StudyModel& model,
                                  const AveragingStudySettings& settings,
                                  const FiniteDifference& fd,
                                  const Printer& print,
                                  std::vector<PlotCall>* plots) {
  nlohmann::json runs = nlohmann::json::array();
  // The least amplitude (square waves, Theorem 2.6; the text's Fig. 2.6) and
  // the least energy (sinusoids, Theorem 2.7) of the candidates.
  for (const Cost cost : {Cost::kAmplitude, Cost::kEnergy}) {
    const Candidate* c = LeastCost(candidates, cost);
    if (!c) continue;
    runs.push_back(SimulateCandidate(*c, "least_" + CostName(cost), model,
                                     settings, fd, print, plots));
  }
  return runs;
}

}  // namespace finwing::averaging
