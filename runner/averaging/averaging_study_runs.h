// The MuJoCo runs of `finwing averaging` (Fig. 2.6): the candidate waveforms
// of least amplitude and least energy run on the model's vibration plugin,
// each against the averaged dynamics (1.10) from the same start.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "plugins/host/simulation.h"
#include "plugins/vibration/vibration_plugin.h"
#include "runner/averaging/averaging_study.h"
#include "runner/averaging/mujoco_system.h"
#include "runner/averaging/study_text.h"
#include "runner/averaging/symmetric_product.h"

namespace finwing::averaging {

// The study's model and configuration.
struct StudyModel {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<MujocoSystem> system;  // of *sim
  Eigen::VectorXd q;  // where the equilibrium conditions are taken
  // The runs' plugin, input frequency and initial configuration (set only
  // when the study runs the model).
  VibrationPlugin* vibration = nullptr;
  double omega = 0;
  Eigen::VectorXd q0;
};

// One optimum of the study: a cost within a family, "<cost>_<family>", and
// the eigenvalues of the averaged Jacobian at q with its mu.
struct Candidate {
  std::string label;
  OptimalWaveforms result;
  Eigen::VectorXcd eigenvalues;
};

// A figure to draw once every data file is written: script and arguments.
using PlotCall = std::pair<std::string, std::vector<std::string>>;

// Runs the candidates of least amplitude and of least energy, writes
// simulation_<label>.csv and averaged_<label>.csv into settings.out and
// adds their figures to `plots`; returns the runs' JSON entries.
nlohmann::json SimulateLeastCosts(const std::vector<Candidate>& candidates,
                                  StudyModel& model,
                                  const AveragingStudySettings& settings,
                                  const FiniteDifference& fd,
                                  const Printer& print,
                                  std::vector<PlotCall>* plots);

}  // namespace finwing::averaging
