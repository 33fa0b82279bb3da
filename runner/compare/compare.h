// The comparison of the plugin model (MuJoCo with finwing's plugins) with the
// independent analytic model (runner/analytic) on the same fish and gait, and
// optionally with a third opinion, the same fish under MuJoCo's own ellipsoid
// fluid model.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/generator/morphology.h"
#include "plugins/host/simulation.h"
#include "runner/analytic/analytic_run.h"
#include "runner/run/gait_run.h"

namespace finwing::compare {

// The acceptance rule of the comparison (docs/analytic.md): the mean speeds
// within 0.1 %, the headings within 0.01 rad and the noses within
// max(0.01 l0, 1e-4 of the distance swum) at every sample, the distance swum
// being the analytic model's nose path length over the compared run.
struct Tolerances {
  static constexpr double kMeanSpeedRel = 1e-3;         // relative
  static constexpr double kHeadingRad = 1e-2;           // [rad]
  static constexpr double kPositionFloorBl = 1e-2;      // [l0]
  static constexpr double kPositionPerDistance = 1e-4;  // [-]
  // The nose tolerance [l0] of a run whose nose swam distance_bl [l0].
  static double PositionBl(double distance_bl);
  // The rule in words, for reports.
  static std::string Describe();
};

// The rule applied to one comparison's errors.
struct Acceptance {
  double distance_swum_bl = 0;       // analytic nose path length [l0]
  double position_tolerance_bl = 0;  // Tolerances::PositionBl [l0]
  bool mean_speed = false;           // each criterion met
  bool position = false;
  bool heading = false;
  bool agree() const { return mean_speed && position && heading; }
};

Acceptance Judge(double mean_speed_rel_err, double max_position_err_bl,
                 double max_heading_err_rad, double distance_swum_bl);

struct CompareSettings {
  double duration = 30;                     // [s]
  double average_from = 10;                 // [s]
  double initial_speed = 0.3;               // [m/s]
  std::map<std::string, std::string> gait;  // --gait overrides
  std::optional<double> timestep;           // plugin model [s]
  double rtol = 1e-9;                       // analytic model
  double atol = 1e-10;
  bool check_mass_matrix = true;
  // When the models disagree, rerun each more accurately to tell which one
  // drifts.
  bool diagnose = true;
  // "mujoco-ellipsoid": also run MuJoCo's own fluid model.
  std::string reference;
  // Both models poll assets::InterruptSignal() and throw
  // assets::Interrupted once it is set; the caller holds an
  // assets::InterruptScope.
  bool interruptible = false;
};

struct TrajectoryRow {
  double t = 0;
  Eigen::Vector3d plugin = Eigen::Vector3d::Zero();  // x, y, theta_b
  Eigen::Vector3d analytic = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> reference;
};

struct ReferenceResult {
  std::string name;
  double mean_speed = 0;
  double mean_speed_rel_err = 0;  // against the analytic model
  double max_position_err_bl = 0;
  double max_heading_err_rad = 0;
  double wall_seconds = 0;
};

struct CompareResult {
  run::RunSummary plugin;
  analytic::AnalyticResult analytic;
  double mean_speed_rel_err = 0;
  double max_position_err_bl = 0;
  double max_heading_err_rad = 0;
  double mass_matrix_max_rel_err = 0;
  double max_tracking_error = 0;  // plugin model's servo [rad]
  Acceptance acceptance;
  std::string verdict;  // one line
  std::vector<TrajectoryRow> rows;
  std::optional<ReferenceResult> reference;
  std::string gait;  // canonical gait keys
  // CPU time of each model's run [s] (wall times are in plugin/analytic;
  // on a shared machine the CPU time is the fairer side-by-side figure).
  double cpu_seconds_plugin = 0;
  double cpu_seconds_analytic = 0;
};

// The criteria r misses with their figures, "; "-separated ("nose 0.023 l0
// > 0.01 l0"); empty when the models agree.
std::string MissedCriteria(const CompareResult& r);

// The fish of MODEL_OR_MORPHOLOGY: a generated MJCF (morphology read from
// it), a morphology TOML file or a preset name.
struct FishSource {
  std::unique_ptr<Simulation> sim;
  fish::Morphology morphology;
  std::string label;
  std::string model_xml;  // the MJCF text (generated or read)
};
FishSource LoadFish(const std::string& model_or_morphology);
// The fish the generator makes of `morphology` (its default gait).
FishSource GeneratedFish(const fish::Morphology& morphology,
                         const std::string& label);

// Runs both models (and the reference) and measures their differences.
CompareResult Compare(FishSource& fish, const CompareSettings& settings);

// max |M_analytic - T^T M_mj T| / max |M_analytic| at the plugin model's
// configuration q (dissertation coordinates), M_mj read with mj_fullM after
// the hooked forward pass.
double MassMatrixRelError(Simulation& sim, const fish::Morphology& morphology,
                          const Eigen::VectorXd& q);

// The same fish with MuJoCo's ellipsoid fluid model in place of finwing's
// hydrodynamic plugins (the gait servo kept).
std::string EllipsoidReferenceXml(const fish::Morphology& morphology,
                                  const std::string& gait);

}  // namespace finwing::compare
